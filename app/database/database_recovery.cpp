// The open database's unsaved edits by name, for the recovery of unsaved work (recovery/recovery.h):
// noted as they are made, undone and redone, and made again on the database as it was saved.
#include "database/database_controller.h"

#include "attempt.h"
#include "database/database_commands.h"

#include <QUndoStack>

namespace gw::app {

QString DatabaseController::path() const
{
    if (!m_database)
        return {};
    return QString::fromStdString((m_database->isFolder() ? m_database->folder() : m_database->rootFile()).string());
}

std::optional<std::vector<model::DatabaseEdit>> DatabaseController::unsavedEdits() const
{
    if (!m_database || (isModified() && !m_unsavedKnown))
        return std::nullopt;
    return isModified() ? m_unsaved : std::vector<model::DatabaseEdit>{};
}

void DatabaseController::noteEdits(const std::vector<model::DatabaseEdit> &edits)
{
    m_unsaved.insert(m_unsaved.end(), edits.begin(), edits.end());
}

bool DatabaseController::restoreEdits(
    const QString &path, const std::vector<model::DatabaseEdit> &edits, QString *error)
{
    if (!open(path, error))
        return false;
    using Kind = model::DatabaseEdit::Kind;
    m_undoStack->beginMacro(tr("Restore Unsaved Edits"));
    bool made = true;
    for (std::size_t i = 0; i < edits.size() && made; ++i) {
        const model::DatabaseEdit &e = edits[i];
        const QString entry = QString::fromStdString(e.kind == Kind::Add ? e.added.name : e.entry);
        switch (e.kind) {
        case Kind::Add:
            made = push(std::make_unique<AddEntryCommand>(this, tr("Add %1").arg(entry), e.added), error);
            break;
        case Kind::AddGrasp:
            made = e.grasps.size() == 1
                && push(std::make_unique<AddGraspCommand>(
                            this, tr("Add a grasp to %1").arg(entry), e.entry, e.grasps.front()),
                    error);
            break;
        case Kind::SetGrasps:
            made = setEntryGrasps(tr("Set the grasps of %1").arg(entry), { { e.entry, e.grasps } }, error);
            break;
        case Kind::Rename:
            made = renameEntry(entry, QString::fromStdString(e.to), error);
            break;
        case Kind::Move:
            made = moveEntry(entry, e.leaf, error);
            break;
        case Kind::Remove:
            made = removeEntry(entry, error);
            break;
        }
        if (!made && error)
            *error = tr("edit %1 of %2 (%3): %4").arg(i + 1).arg(edits.size()).arg(entry, *error);
    }
    m_undoStack->endMacro();
    if (!made)
        m_undoStack->undo(); // what was made of them, undone
    return made;
}

} // namespace gw::app
