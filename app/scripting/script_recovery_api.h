#pragma once

#include <QJSValue>
#include <QObject>

class QJSEngine;

namespace gw::app {

class Recovery;

/// The `recovery` global: the recovery of unsaved edits (recovery/recovery.h), as the start-up's
/// offer has it; a batch run restores with it, since it asks nothing.
class RecoveryApi : public QObject {
    Q_OBJECT

public:
    RecoveryApi(Recovery *recovery, QJSEngine *engine, QObject *parent = nullptr);

    /// [{folder, written, world, worldModified, database, databaseEdits, description}] of the
    /// sessions runs left unsaved, newest first.
    Q_INVOKABLE QJSValue sessions();
    /// Restores session `index` of sessions(); throws an Error "recovery.restore: sentence".
    Q_INVOKABLE void restore(int index = 0);
    Q_INVOKABLE void discard(int index = 0);
    /// Keeps this run's unsaved edits now; throws when they cannot be kept.
    Q_INVOKABLE void write();
    /// This run's folder, and how many states it has kept.
    Q_INVOKABLE QString folder() const;
    Q_INVOKABLE int writes() const;
    /// The time between two keepings of the unsaved edits (60 s by default).
    Q_INVOKABLE void setInterval(int seconds);

private:
    void fail(const QString &function, const QString &why);

    Recovery *m_recovery;
    QJSEngine *m_engine;
};

} // namespace gw::app
