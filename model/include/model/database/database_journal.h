#pragma once
// Unsaved edits of a database kept apart from it (the application's recovery of unsaved work): a
// journal of the edits by name, in the order they were made, that replays them on the database as
// it was last saved.

#include "model/database/database.h"

#include <filesystem>
#include <string>
#include <vector>

namespace gw::model {

/// One edit of a database, by name, as Database's edit members make it.
struct DatabaseEdit {
    enum class Kind { Add, AddGrasp, SetGrasps, Rename, Move, Remove };
    Kind kind = Kind::Add;
    std::string entry;         ///< the entry it changes (not Add's: its name is added.name)
    std::string to;            ///< Rename: the new name
    NodePath leaf;             ///< Move: the leaf it goes to
    DatabaseEntry added;       ///< Add: the new entry
    std::vector<Grasp> grasps; ///< AddGrasp: the grasp added; SetGrasps: the entry's grasps after it

    bool operator==(const DatabaseEdit &) const = default;
};

/// Makes the edit (Database::add, addGrasp, setGrasps, rename, move or remove), filling `undo` where
/// given. Throws what that member throws.
void applyEdit(Database &database, const DatabaseEdit &edit, DatabaseUndo *undo = nullptr);

/// A database's unsaved edits, and the database they were made on.
struct DatabaseJournal {
    std::filesystem::path database; ///< its root file, as Database::rootFile() gives it
    std::vector<DatabaseEdit> edits;
};

/// Writes the journal of edits made on `database` to `file` (a .gwdb.xml), atomically: a database
/// file of its own for the same hand and descriptor, the edits listed in its metadata, each edit's
/// entry or grasps in an entry of its own ("edit-000001", ...), so that one schema-validated
/// reader reads it back. Throws SaveError naming the file.
void writeDatabaseJournal(
    const std::filesystem::path &file, const Database &database, const std::vector<DatabaseEdit> &edits);
/// Reads a journal back. Throws LoadError naming the file (and the edit that is wrong).
DatabaseJournal readDatabaseJournal(const std::filesystem::path &file);

} // namespace gw::model
