#include "devices/hid_enumeration.h"

#include <hidapi.h>

#include <cwchar>

namespace gw::devices {

static std::string narrow(const wchar_t *w)
{
    std::string out;
    if (!w)
        return out;
    for (; *w; ++w)
        out += (*w >= 0x20 && *w < 0x7f) ? static_cast<char>(*w) : '?';
    return out;
}

std::vector<HidDeviceInfo> enumerateHidDevices(std::uint16_t vendorId, std::uint16_t productId, std::string *error)
{
    std::vector<HidDeviceInfo> out;
    if (hid_init() != 0) {
        if (error)
            *error = "cannot initialise HID access (hidapi): " + narrow(hid_error(nullptr));
        return out;
    }
    hid_device_info *list = hid_enumerate(vendorId, productId);
    for (hid_device_info *d = list; d; d = d->next) {
        HidDeviceInfo info;
        info.path = d->path ? d->path : "";
        info.vendorId = d->vendor_id;
        info.productId = d->product_id;
        info.manufacturer = narrow(d->manufacturer_string);
        info.product = narrow(d->product_string);
        info.serial = narrow(d->serial_number);
        info.interfaceNumber = d->interface_number;
        out.push_back(std::move(info));
    }
    hid_free_enumeration(list);
    return out;
}

} // namespace gw::devices
