#pragma once

#include <QJSValue>
#include <QObject>

class QJSEngine;

namespace gw::app {

class DatabaseController;

/// `app.database` of the JavaScript API (docs/scripting/graspwright.d.ts): the open grasp database.
/// Edits push the same undo commands as the browser; failures throw an Error with the message the
/// GUI shows.
class DatabaseApi : public QObject {
    Q_OBJECT
    Q_PROPERTY(QString name READ name)
    Q_PROPERTY(QString path READ path)
    Q_PROPERTY(QString hand READ hand)
    Q_PROPERTY(int size READ size)
    Q_PROPERTY(bool dirty READ dirty)
    Q_PROPERTY(int undoCount READ undoCount)
    Q_PROPERTY(int undoIndex READ undoIndex)

public:
    DatabaseApi(DatabaseController *controller, QJSEngine *engine, QObject *parent = nullptr);

    QString name() const;
    QString path() const;
    QString hand() const;
    int size() const;
    bool dirty() const;
    int undoCount() const;
    int undoIndex() const;

    /// Every entry as {name, family, grasps (count), types}, in tree order.
    Q_INVOKABLE QJSValue entries();
    /// One entry with all it holds (descriptor, surface, grasps with wrist, joints, path, contacts,
    /// provenance), or null.
    Q_INVOKABLE QJSValue entry(const QString &name);
    /// The k entries nearest to the object being edited: [{name, family, distance}].
    Q_INVOKABLE QJSValue query(int k = 5, const QString &type = QString());
    /// Grasp > Find Similar: the k entries most like the object being edited, nearest first, each
    /// {name, family, distance, components: {size, proportions, ...}, grasps: [{name, type, algorithm}]}.
    Q_INVOKABLE QJSValue findSimilar(int k = 5);
    /// Adds the grasp being edited (see DatabaseController::addCurrentGrasp); returns the entry name.
    Q_INVOKABLE QString addCurrentGrasp(const QString &family = QString());
    /// Database > Export Grasps: the grasps of `entry` (all when empty) to `path` in `format` ("moveit",
    /// "simox", "dexgraspbench", "acronym"; empty: by the extension). Returns how many.
    Q_INVOKABLE int exportGrasps(
        const QString &path, const QString &format = QString(), const QString &entry = QString());
    /// Database > Import Grasps: adds a file's grasps to their objects' entries (or `entry`), one
    /// undo step. Returns how many.
    Q_INVOKABLE int importGrasps(
        const QString &path, const QString &format = QString(), const QString &entry = QString());
    /// Shows an entry (and its grasp `grasp`) in the browser; with a grasp, loads it as a click does.
    Q_INVOKABLE void select(const QString &entry, int grasp = -1);
    Q_INVOKABLE void loadGrasp(const QString &entry, int grasp = 0);
    Q_INVOKABLE void rename(const QString &from, const QString &to);
    Q_INVOKABLE void remove(const QString &name);
    Q_INVOKABLE void move(const QString &name, const QJSValue &leaf);
    /// [{path: number[], label}] of every leaf.
    Q_INVOKABLE QJSValue leaves();
    /// The database's own history, apart from the world's (app.undo, app.redo).
    Q_INVOKABLE void undo();
    Q_INVOKABLE void redo();
    Q_INVOKABLE void save();
    Q_INVOKABLE void saveAs(const QString &path);
    Q_INVOKABLE void revert();
    Q_INVOKABLE void close();
    /// {used, budget} in MB, loadedSubtrees, evictions, text ("Cache 0.1 of 256 MB").
    Q_INVOKABLE QJSValue cache();
    Q_INVOKABLE void setCacheBudget(int megabytes);

private:
    bool check(const char *function);
    void failed(bool ok, const QString &error);

    DatabaseController *m_controller;
    QJSEngine *m_engine;
};

} // namespace gw::app
