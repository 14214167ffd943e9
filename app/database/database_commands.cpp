#include "database/database_commands.h"

#include "database/database_controller.h"

#include <algorithm>

namespace gw::app {

using Kind = widgets::DatabaseChange::Kind;

DatabaseCommand::DatabaseCommand(DatabaseController *controller, const QString &text)
    : QUndoCommand(text)
    , m_controller(controller)
    , m_generation(controller->generation())
{
}

model::Database *DatabaseCommand::current() const
{
    model::Database *database = m_controller->database();
    return database && m_controller->generation() == m_generation ? database : nullptr;
}

void DatabaseCommand::applyAll(model::Database &database)
{
    Undos undos;
    try {
        apply(database, undos);
    } catch (...) {
        for (auto u = undos.rbegin(); u != undos.rend(); ++u)
            database.undo(std::move(*u));
        throw;
    }
    m_undos = std::move(undos);
}

bool DatabaseCommand::make(QString *error)
{
    model::Database *database = current();
    if (!database) {
        if (error)
            *error = DatabaseController::tr("no database is open");
        return false;
    }
    try {
        remember(*database);
        applyAll(*database);
    } catch (const std::exception &e) {
        if (error)
            *error = QString::fromStdString(e.what());
        return false;
    }
    m_made = true;
    m_controller->commandApplied(done());
    return true;
}

void DatabaseCommand::redo()
{
    if (m_made) { // make() did it
        m_made = false;
        return;
    }
    model::Database *database = current();
    if (!database)
        return;
    try {
        applyAll(*database);
    } catch (const std::exception &e) {
        m_controller->commandFailed(text(), QString::fromStdString(e.what()));
        return;
    }
    m_controller->commandApplied(done());
}

void DatabaseCommand::undo()
{
    model::Database *database = current();
    if (!database)
        return;
    try {
        const bool kept = std::all_of(
            m_undos.begin(), m_undos.end(), [&](const model::DatabaseUndo &u) { return database->owns(u); });
        if (kept)
            for (auto u = m_undos.rbegin(); u != m_undos.rend(); ++u)
                database->undo(std::move(*u));
        else
            invert(*database); // a copy's tree (Save As), built anew
        m_undos.clear();
    } catch (const std::exception &e) {
        m_controller->commandFailed(text(), QString::fromStdString(e.what()));
        return;
    }
    m_controller->commandApplied(undone());
}

// ---- the edits ----------------------------------------------------------------------------------

AddEntryCommand::AddEntryCommand(DatabaseController *controller, const QString &text, model::DatabaseEntry entry)
    : DatabaseCommand(controller, text)
    , m_entry(std::move(entry))
{
}

void AddEntryCommand::apply(model::Database &database, Undos &undos) const
{
    database.add(m_entry, &undos.emplace_back());
}

void AddEntryCommand::invert(model::Database &database) const
{
    database.remove(m_entry.name);
}

widgets::DatabaseChange AddEntryCommand::done() const
{
    return { Kind::Added, QString::fromStdString(m_entry.name), {} };
}

widgets::DatabaseChange AddEntryCommand::undone() const
{
    return { Kind::Removed, QString::fromStdString(m_entry.name), {} };
}

AddGraspCommand::AddGraspCommand(
    DatabaseController *controller, const QString &text, std::string entry, model::Grasp grasp)
    : DatabaseCommand(controller, text)
    , m_entry(std::move(entry))
    , m_grasp(std::move(grasp))
{
}

void AddGraspCommand::apply(model::Database &database, Undos &undos) const
{
    database.addGrasp(m_entry, m_grasp, &undos.emplace_back());
}

void AddGraspCommand::remember(const model::Database &database)
{
    if (const std::optional<model::DatabaseEntry> e = database.find(m_entry))
        m_before = e->grasps;
}

void AddGraspCommand::invert(model::Database &database) const
{
    database.setGrasps(m_entry, m_before);
}

widgets::DatabaseChange AddGraspCommand::done() const
{
    return { Kind::GraspsChanged, QString::fromStdString(m_entry), {} };
}

widgets::DatabaseChange AddGraspCommand::undone() const
{
    return done();
}

SetGraspsCommand::SetGraspsCommand(DatabaseController *controller, const QString &text, EntryGrasps grasps)
    : DatabaseCommand(controller, text)
    , m_grasps(std::move(grasps))
{
}

void SetGraspsCommand::apply(model::Database &database, Undos &undos) const
{
    for (const auto &[name, list] : m_grasps)
        database.setGrasps(name, list, &undos.emplace_back());
}

void SetGraspsCommand::remember(const model::Database &database)
{
    m_before.clear();
    for (const auto &[name, list] : m_grasps)
        if (const std::optional<model::DatabaseEntry> e = database.find(name))
            m_before.emplace_back(name, e->grasps);
}

void SetGraspsCommand::invert(model::Database &database) const
{
    for (const auto &[name, list] : m_before)
        database.setGrasps(name, list);
}

widgets::DatabaseChange SetGraspsCommand::done() const
{
    // One entry is shown; after many, none is picked out.
    return { Kind::GraspsChanged, m_grasps.size() == 1 ? QString::fromStdString(m_grasps.front().first) : QString(),
        {} };
}

widgets::DatabaseChange SetGraspsCommand::undone() const
{
    return done();
}

RenameEntryCommand::RenameEntryCommand(
    DatabaseController *controller, const QString &text, std::string from, std::string to)
    : DatabaseCommand(controller, text)
    , m_from(std::move(from))
    , m_to(std::move(to))
{
}

void RenameEntryCommand::apply(model::Database &database, Undos &undos) const
{
    database.rename(m_from, m_to, &undos.emplace_back());
}

void RenameEntryCommand::invert(model::Database &database) const
{
    database.rename(m_to, m_from);
}

widgets::DatabaseChange RenameEntryCommand::done() const
{
    return { Kind::Renamed, QString::fromStdString(m_to), QString::fromStdString(m_from) };
}

widgets::DatabaseChange RenameEntryCommand::undone() const
{
    return { Kind::Renamed, QString::fromStdString(m_from), QString::fromStdString(m_to) };
}

MoveEntryCommand::MoveEntryCommand(
    DatabaseController *controller, const QString &text, std::string entry, model::NodePath leaf)
    : DatabaseCommand(controller, text)
    , m_entry(std::move(entry))
    , m_leaf(std::move(leaf))
{
}

void MoveEntryCommand::apply(model::Database &database, Undos &undos) const
{
    database.move(m_entry, m_leaf, &undos.emplace_back());
}

void MoveEntryCommand::invert(model::Database &) const
{
    // The copy's tree was built anew: the leaf it came from is not there, and the entries are the
    // same wherever it is.
}

widgets::DatabaseChange MoveEntryCommand::done() const
{
    return { Kind::Moved, QString::fromStdString(m_entry), {} };
}

widgets::DatabaseChange MoveEntryCommand::undone() const
{
    return done();
}

RemoveEntryCommand::RemoveEntryCommand(DatabaseController *controller, const QString &text, std::string entry)
    : DatabaseCommand(controller, text)
    , m_entry(std::move(entry))
{
}

void RemoveEntryCommand::apply(model::Database &database, Undos &undos) const
{
    database.remove(m_entry, &undos.emplace_back());
}

void RemoveEntryCommand::remember(const model::Database &database)
{
    m_removed = database.find(m_entry);
}

void RemoveEntryCommand::invert(model::Database &database) const
{
    if (m_removed)
        database.add(*m_removed);
}

widgets::DatabaseChange RemoveEntryCommand::done() const
{
    return { Kind::Removed, QString::fromStdString(m_entry), {} };
}

widgets::DatabaseChange RemoveEntryCommand::undone() const
{
    return { Kind::Added, QString::fromStdString(m_entry), {} };
}

} // namespace gw::app
