#pragma once

#include "model/database/database.h"
#include "model/database/database_journal.h"
#include "widgets/database/database_browser.h"

#include <QString>
#include <QUndoCommand>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace gw::app {

class DatabaseController;

/// One edit of the open database on its undo stack, one class per kind of edit (like the world's in
/// editing/document_commands.h). The controller makes the edit once with make() and pushes the
/// command only when it succeeded, so a refused edit never reaches the stack. Each edit keeps what it
/// changed in a model::DatabaseUndo, and undo() hands it back: the tree returns exactly as it was
/// (model::Database::undo), files and all; redo() makes the edit again and keeps a new one. After
/// Save As the steps go on in the copy, whose tree was built anew: there an undo is the edit's
/// inverse by name (the old name back, the removed entry added again, the grasps as they were),
/// the same entries though not the same tree. An undo or redo that fails (a subtree file that no longer loads) leaves
/// the database as it was and asks the controller to clear the history, which no longer matches it. A command whose
/// database has since been closed or replaced does nothing.
class DatabaseCommand : public QUndoCommand {
public:
    /// Makes the edit the first time: false, with `error` set and the database as it was, when it
    /// is refused.
    bool make(QString *error);
    void redo() override;
    void undo() override;
    /// The edit by name, as the recovery of unsaved edits keeps it (model::DatabaseEdit), and its
    /// inverse by name (what invert() does), for a history undone past its last save.
    virtual std::vector<model::DatabaseEdit> edits() const = 0;
    virtual std::vector<model::DatabaseEdit> inverseEdits() const = 0;

protected:
    /// `done` and `undone`: what the browser shows after the edit, and after its undo.
    DatabaseCommand(DatabaseController *controller, const QString &text, widgets::DatabaseChange done,
        widgets::DatabaseChange undone);
    using Undos = std::vector<model::DatabaseUndo>;
    /// The edit: each change of the database made with a DatabaseUndo of `undos`'s (emplace_back).
    virtual void apply(model::Database &database, Undos &undos) const = 0;
    /// Keeps, before the edit is first made, what its inverse by name needs.
    virtual void remember(const model::Database &) { }
    /// The edit's inverse by name, for a database whose tree the undos did not keep (a copy).
    virtual void invert(model::Database &database) const = 0;

private:
    /// The edit, all or nothing: what it did before it failed is undone, and the error rethrown.
    void applyAll(model::Database &database);
    model::Database *current() const;

    DatabaseController *m_controller;
    quint64 m_generation;
    widgets::DatabaseChange m_done, m_undone;
    Undos m_undos;
    bool m_made = false;
};

using EntryGrasps = std::vector<std::pair<std::string, std::vector<model::Grasp>>>;

/// A new entry with its first grasp.
class AddEntryCommand : public DatabaseCommand {
public:
    AddEntryCommand(DatabaseController *controller, const QString &text, model::DatabaseEntry entry);

protected:
    void apply(model::Database &database, Undos &undos) const override;
    void invert(model::Database &database) const override;
    std::vector<model::DatabaseEdit> edits() const override;
    std::vector<model::DatabaseEdit> inverseEdits() const override;

private:
    model::DatabaseEntry m_entry;
};

/// One more grasp for an entry that is there.
class AddGraspCommand : public DatabaseCommand {
public:
    AddGraspCommand(DatabaseController *controller, const QString &text, std::string entry, model::Grasp grasp);

protected:
    void apply(model::Database &database, Undos &undos) const override;
    void invert(model::Database &database) const override;
    std::vector<model::DatabaseEdit> edits() const override;
    std::vector<model::DatabaseEdit> inverseEdits() const override;

    void remember(const model::Database &database) override;

private:
    std::string m_entry;
    model::Grasp m_grasp;
    std::vector<model::Grasp> m_before;
};

/// Every grasp of some entries replaced (Refine All's results).
class SetGraspsCommand : public DatabaseCommand {
public:
    SetGraspsCommand(DatabaseController *controller, const QString &text, EntryGrasps grasps);

protected:
    void apply(model::Database &database, Undos &undos) const override;
    void invert(model::Database &database) const override;
    std::vector<model::DatabaseEdit> edits() const override;
    std::vector<model::DatabaseEdit> inverseEdits() const override;

    void remember(const model::Database &database) override;

private:
    EntryGrasps m_grasps, m_before;
};

class RenameEntryCommand : public DatabaseCommand {
public:
    RenameEntryCommand(DatabaseController *controller, const QString &text, std::string from, std::string to);

protected:
    void apply(model::Database &database, Undos &undos) const override;
    void invert(model::Database &database) const override;
    std::vector<model::DatabaseEdit> edits() const override;
    std::vector<model::DatabaseEdit> inverseEdits() const override;

private:
    std::string m_from, m_to;
};

/// An entry into another leaf.
class MoveEntryCommand : public DatabaseCommand {
public:
    MoveEntryCommand(DatabaseController *controller, const QString &text, std::string entry, model::NodePath leaf);

protected:
    void apply(model::Database &database, Undos &undos) const override;
    void invert(model::Database &database) const override;
    std::vector<model::DatabaseEdit> edits() const override;
    std::vector<model::DatabaseEdit> inverseEdits() const override;

private:
    std::string m_entry;
    model::NodePath m_leaf;
};

class RemoveEntryCommand : public DatabaseCommand {
public:
    RemoveEntryCommand(DatabaseController *controller, const QString &text, std::string entry);

protected:
    void apply(model::Database &database, Undos &undos) const override;
    void invert(model::Database &database) const override;
    std::vector<model::DatabaseEdit> edits() const override;
    std::vector<model::DatabaseEdit> inverseEdits() const override;

    void remember(const model::Database &database) override;

private:
    std::string m_entry;
    std::optional<model::DatabaseEntry> m_removed;
};

} // namespace gw::app
