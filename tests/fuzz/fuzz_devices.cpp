// The device protocol parsers, fed as the devices feed them (devices/): a P5 glove report, a
// 3Dconnexion HID report, a Polhemus and a CyberGlove byte stream (cut into the chunks a serial
// port delivers, so records that straddle reads are parsed too), and a recording file; the first
// byte picks which, the second the chunk size or the glove's sensor count.
#include "fuzz_support.h"

#include "devices/cyberglove.h"
#include "devices/hid_devices.h"
#include "devices/polhemus.h"
#include "devices/recording.h"

#include <algorithm>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace gw;
    if (size < 2)
        return 0;
    const std::uint8_t kind = data[0] % 5, knob = data[1];
    const std::uint8_t *body = data + 2;
    const std::size_t n = size - 2;
    switch (kind) {
    case 0:
        devices::parseP5Report(body, n);
        break;
    case 1: {
        devices::SpaceMouseState state;
        for (std::size_t at = 0; at < n; at += 7) // reports of 7 bytes, and the rest
            devices::applySpaceMouseReport(body + at, std::min<std::size_t>(7, n - at), state);
        break;
    }
    case 2:
    case 3: {
        std::string buffer;
        const std::size_t chunk = 1 + knob % 64;
        for (std::size_t at = 0; at < n; at += chunk) {
            buffer.append(reinterpret_cast<const char *>(body + at), std::min(chunk, n - at));
            if (kind == 2)
                devices::takePolhemusRecords(buffer);
            else
                devices::takeCyberGloveRecords(buffer, knob & 1 ? 22 : 18);
            if (buffer.size() > 4096)
                __builtin_trap(); // a parser that keeps what it cannot read grows without end under a flood
        }
        break;
    }
    default:
        fuzz::expectAnswer([&] { devices::loadRecording(fuzz::asFile(body, n, "in.gwrec")); });
    }
    return 0;
}
