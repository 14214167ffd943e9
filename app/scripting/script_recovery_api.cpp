#include "scripting/script_recovery_api.h"

#include "recovery/recovery.h"

#include <QJSEngine>

namespace gw::app {

RecoveryApi::RecoveryApi(Recovery *recovery, QJSEngine *engine, QObject *parent)
    : QObject(parent)
    , m_recovery(recovery)
    , m_engine(engine)
{
}

void RecoveryApi::fail(const QString &function, const QString &why)
{
    m_engine->throwError(QJSValue::GenericError, QStringLiteral("recovery.%1: %2").arg(function, why));
}

QJSValue RecoveryApi::sessions()
{
    const std::vector<RecoverySession> all = Recovery::abandoned();
    QJSValue out = m_engine->newArray(uint(all.size()));
    for (std::size_t i = 0; i < all.size(); ++i) {
        const RecoverySession &s = all[i];
        QJSValue o = m_engine->newObject();
        o.setProperty("folder", s.folder);
        o.setProperty("written", s.written.toString(Qt::ISODateWithMs));
        o.setProperty("world", s.world);
        o.setProperty("worldModified", s.worldModified);
        o.setProperty("database", s.database);
        o.setProperty("databaseEdits", s.databaseEdits);
        o.setProperty("description", s.describe());
        out.setProperty(quint32(i), o);
    }
    return out;
}

void RecoveryApi::restore(int index)
{
    const std::vector<RecoverySession> all = Recovery::abandoned();
    if (index < 0 || index >= int(all.size()))
        return fail("restore", tr("there is no session %1 to restore (%2 left unsaved)").arg(index).arg(all.size()));
    QString error;
    if (!m_recovery->restore(all[std::size_t(index)], &error))
        fail("restore", error);
}

void RecoveryApi::discard(int index)
{
    const std::vector<RecoverySession> all = Recovery::abandoned();
    if (index < 0 || index >= int(all.size()))
        return fail("discard", tr("there is no session %1 to discard (%2 left unsaved)").arg(index).arg(all.size()));
    Recovery::discard(all[std::size_t(index)]);
}

void RecoveryApi::write()
{
    QString error;
    if (!m_recovery->write(&error))
        fail("write", error);
}

QString RecoveryApi::folder() const
{
    return m_recovery->folder();
}

int RecoveryApi::writes() const
{
    return m_recovery->writes();
}

void RecoveryApi::setInterval(int seconds)
{
    m_recovery->setIntervalSeconds(seconds);
}

} // namespace gw::app
