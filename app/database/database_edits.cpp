// The database's edits: each one step of its own history (DatabaseCommand), made once before the
// push so that a refused edit never reaches the stack; and a stored grasp put on the hand, a step of
// the world's.
#include "database/database_controller.h"

#include "attempt.h"
#include "database/database_commands.h"
#include "database/database_refinement.h"
#include "editing/document.h"

#include "model/matching/descriptor.h"
#include "widgets/database/database_browser.h"

#include <QMainWindow>
#include <QStatusBar>
#include <QTimer>
#include <QUndoStack>

#include <filesystem>

namespace fs = std::filesystem;

namespace gw::app {

bool DatabaseController::push(std::unique_ptr<DatabaseCommand> command, QString *error)
{
    if (!command->make(error)) // "no database is open" too
        return false;
    m_undoStack->push(command.release());
    return true;
}

void DatabaseController::commandApplied(const widgets::DatabaseChange &change)
{
    emit databaseEdited(change);
    updateStatus();
    emit databaseChanged();
}

void DatabaseController::commandFailed(const QString &what, const QString &message)
{
    report(tr("Cannot %1").arg(what), message + tr("; the database is as it was, and its history is cleared"));
    QTimer::singleShot(0, this, [this] {
        m_undoStack->clear();
        if (m_database && m_database->isDirty()) {
            m_undoStack->resetClean(); // its unsaved edits are still unsaved
            m_unsavedKnown = false;    // and no longer known by name
        }
        emit databaseEdited({ widgets::DatabaseChange::Kind::HistoryCleared, {}, {} });
    });
}

void DatabaseController::reportEditFailure(const QString &what, const QString &message)
{
    report(tr("Cannot %1").arg(what), message);
}

bool DatabaseController::addCurrentGrasp(const QString &family, QString *error, QString *entryName)
{
    if (!m_database)
        return fail(error, tr("no database is open"));
    const model::GraspObject *object = m_document->object();
    if (!m_document->hand() || !object)
        return fail(error, tr("a grasp needs a hand and an object: load both first"));
    model::Grasp grasp = m_document->grasp();
    if (!m_database->handName().empty() && grasp.hand != m_database->handName())
        return fail(error,
            tr("the database is for the hand %1, the grasp is made with %2")
                .arg(QString::fromStdString(m_database->handName()), QString::fromStdString(grasp.hand)));
    const std::string name = object->name;
    if (entryName)
        *entryName = QString::fromStdString(name);
    std::optional<model::DatabaseEntry> before;
    if (!attempt([&] { before = m_database->find(name); }, error))
        return false;
    grasp.name = "grasp " + std::to_string((before ? before->grasps.size() : 0) + 1);
    const QString text = tr("Add %1 to %2").arg(QString::fromStdString(grasp.name), QString::fromStdString(name));
    if (before)
        return push(std::make_unique<AddGraspCommand>(this, text, name, grasp), error);
    model::DatabaseEntry entry;
    entry.name = name;
    entry.family = family.trimmed().toStdString();
    entry.surface = object->surface;
    if (object->mass.mass > 0)
        entry.mass = object->mass.mass;
    const fs::path file = object->descriptionFile.empty() ? object->file : object->descriptionFile;
    entry.href = fs::absolute(file)
                     .lexically_normal()
                     .lexically_relative(fs::absolute(m_database->folder()).lexically_normal())
                     .generic_string();
    entry.grasps.push_back(grasp);
    if (!attempt(
            [&] {
                entry.descriptor
                    = model::describeObject(*object, model::descriptorMethod(m_database->options().descriptor));
            },
            error))
        return false;
    return push(std::make_unique<AddEntryCommand>(this, text, std::move(entry)), error);
}

bool DatabaseController::renameEntry(const QString &from, const QString &to, QString *error)
{
    return push(std::make_unique<RenameEntryCommand>(this, tr("Rename %1 to %2").arg(from, to.trimmed()),
                    from.toStdString(), to.trimmed().toStdString()),
        error);
}

bool DatabaseController::removeEntry(const QString &name, QString *error)
{
    return push(std::make_unique<RemoveEntryCommand>(this, tr("Delete %1").arg(name), name.toStdString()), error);
}

bool DatabaseController::moveEntry(const QString &name, const model::NodePath &leaf, QString *error)
{
    return push(std::make_unique<MoveEntryCommand>(this, tr("Move %1").arg(name), name.toStdString(), leaf), error);
}

bool DatabaseController::setEntryGrasps(const QString &text, const EntryGrasps &grasps, QString *error)
{
    return push(std::make_unique<SetGraspsCommand>(this, text, grasps), error);
}

bool DatabaseController::loadGrasp(const QString &entryName, int graspIndex, QString *error)
{
    if (!m_database)
        return fail(error, tr("no database is open"));
    std::optional<model::DatabaseEntry> entry;
    if (!attempt([&] { entry = m_database->find(entryName.toStdString()); }, error))
        return false;
    if (!entry)
        return fail(error, tr("the database has no entry %1").arg(entryName));
    if (graspIndex < 0 || graspIndex >= static_cast<int>(entry->grasps.size()))
        return fail(error, tr("%1 has no grasp %2").arg(entryName).arg(graspIndex + 1));
    if (!m_document->hand())
        return fail(
            error, tr("load the hand %1 to put a grasp on it").arg(QString::fromStdString(m_database->handName())));
    const model::Grasp &grasp = entry->grasps[static_cast<std::size_t>(graspIndex)];
    const QString graspName
        = grasp.name.empty() ? tr("grasp %1").arg(graspIndex + 1) : QString::fromStdString(grasp.name);
    const QString text = tr("Load %1 of %2").arg(graspName, entryName);
    QUndoStack *stack = m_document->undoStack();
    stack->beginMacro(text);
    // The grasp comes with its object: the entry's object file replaces the editor's object (at its
    // pose) unless it is that one already.
    QString objectError;
    if (!entry->href.empty()) {
        const fs::path file = fs::absolute(m_database->folder() / entry->href).lexically_normal();
        const model::GraspObject *object = m_document->object();
        auto same = [&](const fs::path &p) { return !p.empty() && fs::absolute(p).lexically_normal() == file; };
        if (!object || !(same(object->descriptionFile) || same(object->file))) {
            std::error_code ec;
            if (!fs::is_regular_file(file, ec))
                objectError = tr("%1: no such file; the grasp is put on the object in the editor")
                                  .arg(QString::fromStdString(file.string()));
            else
                m_document->replaceObject(QString::fromStdString(file.string()), &objectError);
        }
    }
    m_document->setGrasp(grasp, text);
    stack->endMacro();
    if (!objectError.isEmpty())
        m_window->statusBar()->showMessage(objectError, 10000);
    return true;
}

} // namespace gw::app
