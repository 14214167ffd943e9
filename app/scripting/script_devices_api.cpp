#include "scripting/script_devices_api.h"

#include "input/device_manager.h"

#include "devices/device_factory.h"

#include <QJSEngine>

#include <algorithm>

namespace gw::app {

namespace {

QJSValue deviceValue(QJSEngine *engine, const DeviceManager::Device &d)
{
    QJSValue o = engine->newObject();
    o.setProperty("spec", d.spec);
    o.setProperty("name", QString::fromStdString(d.device->name()));
    o.setProperty("kind", QString::fromUtf8(devices::kindName(d.device->kind())));
    o.setProperty("status", DeviceManager::statusText(d.status));
    o.setProperty("message", d.message);
    o.setProperty("samples", double(d.samples));
    QJSValue values = engine->newArray(uint(d.last.values.size()));
    for (std::size_t i = 0; i < d.last.values.size(); ++i)
        values.setProperty(quint32(i), d.last.values[i]);
    o.setProperty("values", values);
    o.setProperty("buttons", double(d.last.buttons));
    return o;
}

} // namespace

DevicesApi::DevicesApi(DeviceManager *devices, QJSEngine *engine, QObject *parent)
    : QObject(parent)
    , m_devices(devices)
    , m_engine(engine)
{
}

void DevicesApi::fail(const QString &function, const QString &why)
{
    m_engine->throwError(QJSValue::GenericError, QStringLiteral("devices.%1: %2").arg(function, why));
}

QJSValue DevicesApi::list()
{
    const QStringList specs = m_devices->specs();
    QJSValue out = m_engine->newArray(uint(specs.size()));
    for (int i = 0; i < specs.size(); ++i)
        out.setProperty(quint32(i), deviceValue(m_engine, *m_devices->device(specs[i])));
    return out;
}

QJSValue DevicesApi::attached()
{
    const std::vector<devices::AttachedDevice> found = devices::attachedDevices();
    QJSValue out = m_engine->newArray(uint(found.size()));
    for (std::size_t i = 0; i < found.size(); ++i) {
        QJSValue o = m_engine->newObject();
        o.setProperty("spec", QString::fromStdString(found[i].spec));
        o.setProperty("description", QString::fromStdString(found[i].description));
        out.setProperty(quint32(i), o);
    }
    return out;
}

void DevicesApi::connect(const QString &spec)
{
    QString error;
    if (!m_devices->connectDevice(spec, &error))
        fail("connect", error);
}

void DevicesApi::disconnect(const QString &spec)
{
    if (!m_devices->disconnectDevice(spec))
        fail("disconnect", tr("no device %1").arg(spec));
}

QJSValue DevicesApi::status(const QString &spec)
{
    const DeviceManager::Device *d = m_devices->device(spec);
    if (!d) {
        fail("status", tr("no device %1").arg(spec));
        return {};
    }
    return deviceValue(m_engine, *d);
}

void DevicesApi::setClutch(const QString &spec, bool held)
{
    if (!m_devices->setClutch(spec, held))
        fail("setClutch", tr("%1 is not a tracker connected").arg(spec));
}

void DevicesApi::setTarget(const QString &spec, const QString &target)
{
    if (target != "wrist" && target != "camera") {
        fail("setTarget", tr("the target is \"wrist\" or \"camera\", not '%1'").arg(target));
        return;
    }
    if (!m_devices->setTarget(spec, target == "camera" ? DeviceManager::Target::Camera : DeviceManager::Target::Wrist))
        fail("setTarget", tr("%1 is not a 6-DOF mouse connected").arg(spec));
}

void DevicesApi::setShaping(const QString &spec, double sensitivity, double deadZone, bool dominantAxis)
{
    if (!m_devices->setSixDofShaping(spec, sensitivity, deadZone, dominantAxis))
        fail("setShaping", tr("needs a device connected, a sensitivity above 0 and a dead zone of 0 or more"));
}

void DevicesApi::captureOpen(const QString &spec)
{
    if (!m_devices->captureOpen(spec))
        fail("captureOpen", tr("%1 is not a glove that has sent a sample").arg(spec));
}

void DevicesApi::captureFist(const QString &spec)
{
    if (!m_devices->captureFist(spec))
        fail("captureFist", tr("%1 is not a glove that has sent a sample").arg(spec));
}

void DevicesApi::record(const QString &spec)
{
    QString error;
    if (!m_devices->startRecording(spec, &error))
        fail("record", error);
}

void DevicesApi::stopRecording(const QString &spec, const QString &file)
{
    QString error;
    if (!m_devices->stopRecording(spec, file, &error))
        fail("stopRecording", error);
}

QJSValue DevicesApi::latency()
{
    std::vector<double> l = m_devices->latencies();
    QJSValue o = m_engine->newObject();
    o.setProperty("count", int(l.size()));
    if (!l.empty()) {
        std::nth_element(l.begin(), l.begin() + std::ptrdiff_t(l.size() / 2), l.end());
        o.setProperty("median", l[l.size() / 2]);
        o.setProperty("max", *std::max_element(l.begin(), l.end()));
    }
    return o;
}

} // namespace gw::app
