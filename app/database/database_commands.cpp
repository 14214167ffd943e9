#include "database/database_commands.h"

#include "database/database_controller.h"

#include <algorithm>

namespace gw::app {

using Kind = widgets::DatabaseChange::Kind;

DatabaseCommand::DatabaseCommand(
    DatabaseController *controller, const QString &text, widgets::DatabaseChange done, widgets::DatabaseChange undone)
    : QUndoCommand(text)
    , m_controller(controller)
    , m_generation(controller->generation())
    , m_done(std::move(done))
    , m_undone(std::move(undone))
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
    m_controller->noteEdits(edits());
    m_controller->commandApplied(m_done);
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
    m_controller->noteEdits(edits());
    m_controller->commandApplied(m_done);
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
    m_controller->noteEdits(inverseEdits());
    m_controller->commandApplied(m_undone);
}

// ---- the edits ----------------------------------------------------------------------------------

AddEntryCommand::AddEntryCommand(DatabaseController *controller, const QString &text, model::DatabaseEntry entry)
    : DatabaseCommand(controller, text, { Kind::Added, QString::fromStdString(entry.name), {} },
        { Kind::Removed, QString::fromStdString(entry.name), {} })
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

AddGraspCommand::AddGraspCommand(
    DatabaseController *controller, const QString &text, std::string entry, model::Grasp grasp)
    : DatabaseCommand(controller, text, { Kind::GraspsChanged, QString::fromStdString(entry), {} },
        { Kind::GraspsChanged, QString::fromStdString(entry), {} })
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

namespace {

/// One entry's grasps changed is shown; after many, none is picked out.
widgets::DatabaseChange graspsChanged(const EntryGrasps &grasps)
{
    return { Kind::GraspsChanged, grasps.size() == 1 ? QString::fromStdString(grasps.front().first) : QString(), {} };
}

} // namespace

SetGraspsCommand::SetGraspsCommand(DatabaseController *controller, const QString &text, EntryGrasps grasps)
    : DatabaseCommand(controller, text, graspsChanged(grasps), graspsChanged(grasps))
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

RenameEntryCommand::RenameEntryCommand(
    DatabaseController *controller, const QString &text, std::string from, std::string to)
    : DatabaseCommand(controller, text, { Kind::Renamed, QString::fromStdString(to), QString::fromStdString(from) },
        { Kind::Renamed, QString::fromStdString(from), QString::fromStdString(to) })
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

MoveEntryCommand::MoveEntryCommand(
    DatabaseController *controller, const QString &text, std::string entry, model::NodePath leaf)
    : DatabaseCommand(controller, text, { Kind::Moved, QString::fromStdString(entry), {} },
        { Kind::Moved, QString::fromStdString(entry), {} })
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

RemoveEntryCommand::RemoveEntryCommand(DatabaseController *controller, const QString &text, std::string entry)
    : DatabaseCommand(controller, text, { Kind::Removed, QString::fromStdString(entry), {} },
        { Kind::Added, QString::fromStdString(entry), {} })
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

// ---- the edits by name, for the recovery of unsaved edits -------------------------------------

namespace {

using Edit = model::DatabaseEdit;
using Edits = std::vector<Edit>;

Edit byName(Edit::Kind kind, std::string entry, std::string to = {})
{
    Edit e;
    e.kind = kind;
    e.entry = std::move(entry);
    e.to = std::move(to);
    return e;
}

Edit setGrasps(const std::string &entry, std::vector<model::Grasp> grasps)
{
    Edit e = byName(Edit::Kind::SetGrasps, entry);
    e.grasps = std::move(grasps);
    return e;
}

Edit added(model::DatabaseEntry entry)
{
    Edit e = byName(Edit::Kind::Add, {});
    e.added = std::move(entry);
    return e;
}

} // namespace

Edits AddEntryCommand::edits() const
{
    return { added(m_entry) };
}

Edits AddEntryCommand::inverseEdits() const
{
    return { byName(Edit::Kind::Remove, m_entry.name) };
}

Edits AddGraspCommand::edits() const
{
    Edit e = byName(Edit::Kind::AddGrasp, m_entry);
    e.grasps = { m_grasp };
    return { e };
}

Edits AddGraspCommand::inverseEdits() const
{
    return { setGrasps(m_entry, m_before) };
}

Edits SetGraspsCommand::edits() const
{
    Edits out;
    for (const auto &[name, list] : m_grasps)
        out.push_back(setGrasps(name, list));
    return out;
}

Edits SetGraspsCommand::inverseEdits() const
{
    Edits out;
    for (const auto &[name, list] : m_before)
        out.push_back(setGrasps(name, list));
    return out;
}

Edits RenameEntryCommand::edits() const
{
    return { byName(Edit::Kind::Rename, m_from, m_to) };
}

Edits RenameEntryCommand::inverseEdits() const
{
    return { byName(Edit::Kind::Rename, m_to, m_from) };
}

Edits MoveEntryCommand::edits() const
{
    Edit e = byName(Edit::Kind::Move, m_entry);
    e.leaf = m_leaf;
    return { e };
}

Edits MoveEntryCommand::inverseEdits() const
{
    return {}; // as invert(): the entries are the same wherever it is
}

Edits RemoveEntryCommand::edits() const
{
    return { byName(Edit::Kind::Remove, m_entry) };
}

Edits RemoveEntryCommand::inverseEdits() const
{
    return m_removed ? Edits{ added(*m_removed) } : Edits{};
}

} // namespace gw::app
