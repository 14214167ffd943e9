#include "database/database_commands.h"

#include "database/database_controller.h"

#include <iostream>

namespace gw::app {

DatabaseCommand::DatabaseCommand(
    DatabaseController *controller, const QString &text, Edit redo, Edit undo, QString redoEntry, QString undoEntry)
    : QUndoCommand(text)
    , m_controller(controller)
    , m_generation(controller->generation())
    , m_redo(std::move(redo))
    , m_undo(std::move(undo))
    , m_redoEntry(std::move(redoEntry))
    , m_undoEntry(std::move(undoEntry))
{
}

void DatabaseCommand::redo()
{
    if (m_first) { // the controller already made the edit
        m_first = false;
        return;
    }
    run(m_redo, m_redoEntry);
}

void DatabaseCommand::undo()
{
    run(m_undo, m_undoEntry);
}

void DatabaseCommand::run(const Edit &edit, const QString &entry)
{
    model::Database *database = m_controller->database();
    if (!database || m_controller->generation() != m_generation)
        return;
    try {
        edit(*database);
    } catch (const std::exception &e) {
        // The inverse of an edit that succeeded does not fail unless the tree was changed by hand.
        m_controller->reportEditFailure(text(), QString::fromStdString(e.what()));
    }
    m_controller->databaseEdited(entry);
}

std::optional<model::NodePath> leafOf(const model::Database &database, const std::string &entryName)
{
    const std::optional<model::DatabaseEntry> entry = database.find(entryName);
    if (!entry)
        return std::nullopt;
    model::QueryOptions options;
    options.k = 16;
    for (const model::QueryHit &hit : database.query(entry->descriptor, options).hits)
        if (hit.entry.name == entryName)
            return hit.leaf;
    return std::nullopt;
}

} // namespace gw::app
