#pragma once

#include "model/package_path.h"
#include "model/world.h"

#include <QObject>
#include <QString>

class QUndoStack;

namespace gw::app {

/// The world being edited: hand, objects and environment, the file it came from and the undo stack
/// of every edit. Widgets and scripts change it only through undo commands; it emits what changed.
class Document : public QObject {
    Q_OBJECT

public:
    explicit Document(model::PackagePath packages, QObject *parent = nullptr);
    ~Document() override;

    /// Replaces the document with a file: a world (.gwworld.xml), or a hand URDF (then the world
    /// holds only that hand). On failure the document is unchanged and `error` says why, with file,
    /// line and column.
    bool open(const QString &path, QString *error);
    /// Adds a file's body as an object (URDF or mesh) to the current world; not undoable, for
    /// start-up.
    bool addObject(const QString &path, QString *error);
    /// Writes the world to `path` atomically; on failure nothing on disk changes.
    bool save(const QString &path, QString *error);
    /// An empty, untitled world.
    void clear();

    QString filePath() const { return m_filePath; }
    /// The name a window shows: the file name, or "untitled".
    QString displayName() const;
    bool isModified() const;

    const model::World &world() const { return m_world; }
    const model::Body *hand() const { return m_world.hand ? &*m_world.hand : nullptr; }
    QUndoStack *undoStack() const { return m_undoStack; }

    /// The name of the joint behind configuration coordinate `qIndex` ("" when there is none).
    QString jointName(int qIndex) const;
    /// The coordinate of the actuated joint of that name, -1 when there is none.
    int jointIndex(const QString &name) const;

    /// The edit every entry point uses: pushes a SetJointValue command (value clamped to the
    /// limits).
    void setJointValue(int qIndex, double value, int mergeKey = 0);
    /// Applies a joint value without the undo stack (the commands call this).
    void applyJointValue(int qIndex, double value);

signals:
    /// The world was replaced: views rebuild from it.
    void worldReset();
    /// The hand's configuration changed.
    void handStateChanged();
    void filePathChanged(const QString &path);
    void modifiedChanged(bool modified);

private:
    void replaceWorld(model::World world, const QString &path);

    model::PackagePath m_packages;
    model::World m_world;
    QString m_filePath;
    QUndoStack *m_undoStack;
};

} // namespace gw::app
