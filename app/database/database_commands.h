#pragma once

#include "model/database/database.h"

#include <QString>
#include <QUndoCommand>

#include <functional>

namespace gw::app {

class DatabaseController;

/// One edit of the open database (add, add a grasp, rename, move, delete) on the document's undo
/// stack. The edit is done once before the command is pushed (so a refused edit never reaches the
/// stack); undo and redo run the inverse and the edit again and show the entry they touched. A
/// command whose database has since been closed or replaced does nothing.
class DatabaseCommand : public QUndoCommand {
public:
    using Edit = std::function<void(model::Database &)>;

    /// `redoEntry` and `undoEntry` are the entries to show after redo and undo (empty: none).
    DatabaseCommand(DatabaseController *controller, const QString &text, Edit redo, Edit undo, QString redoEntry,
        QString undoEntry);

    void redo() override;
    void undo() override;

private:
    void run(const Edit &edit, const QString &entry);

    DatabaseController *m_controller;
    quint64 m_generation;
    Edit m_redo, m_undo;
    QString m_redoEntry, m_undoEntry;
    bool m_first = true;
};

/// The leaf that holds an entry, found by a search for its own descriptor; nullopt when it is not
/// among the 16 nearest (16 entries with its very descriptor) or not there at all.
std::optional<model::NodePath> leafOf(const model::Database &database, const std::string &entryName);

} // namespace gw::app
