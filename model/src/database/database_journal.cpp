// The journal of a database's unsaved edits (database_journal.h): a database file of its own, so
// that the entries and grasps the edits carry are written and read back by the database's own
// writer and schema-validated reader; the edits themselves are its metadata, in order.
#include "model/database/database_journal.h"

#include "model/core/errors.h"

#include <array>
#include <cstdio>
#include <map>
#include <sstream>

namespace fs = std::filesystem;

namespace gw::model {

namespace {

constexpr std::array<const char *, 6> kKindNames{ "add", "add-grasp", "set-grasps", "rename", "move", "remove" };
const std::string kDatabaseKey = "journal.database";
const std::string kCountKey = "journal.edits";

/// "edit-000042": the key of an edit's metadata and the name of the entry that carries its data.
std::string editName(std::size_t index)
{
    char b[32];
    std::snprintf(b, sizeof b, "edit-%06zu", index + 1);
    return b;
}

bool carriesEntry(DatabaseEdit::Kind k)
{
    return k == DatabaseEdit::Kind::Add || k == DatabaseEdit::Kind::AddGrasp || k == DatabaseEdit::Kind::SetGrasps;
}

} // namespace

void applyEdit(Database &database, const DatabaseEdit &edit, DatabaseUndo *undo)
{
    switch (edit.kind) {
    case DatabaseEdit::Kind::Add:
        database.add(edit.added, undo);
        return;
    case DatabaseEdit::Kind::AddGrasp:
        if (edit.grasps.size() != 1)
            throw std::invalid_argument("an added grasp is one grasp");
        database.addGrasp(edit.entry, edit.grasps.front(), undo);
        return;
    case DatabaseEdit::Kind::SetGrasps:
        database.setGrasps(edit.entry, edit.grasps, undo);
        return;
    case DatabaseEdit::Kind::Rename:
        database.rename(edit.entry, edit.to, undo);
        return;
    case DatabaseEdit::Kind::Move:
        database.move(edit.entry, edit.leaf, undo);
        return;
    case DatabaseEdit::Kind::Remove:
        database.remove(edit.entry, undo);
        return;
    }
}

void writeDatabaseJournal(const fs::path &file, const Database &database, const std::vector<DatabaseEdit> &edits)
{
    DatabaseOptions options = database.options();
    options.name = "unsaved edits of " + database.name();
    Database journal = Database::create(file, database.handFile(), database.handName(), options);
    journal.setMetadata(kDatabaseKey, database.rootFile().string());
    journal.setMetadata(kCountKey, std::to_string(edits.size()));
    const std::vector<float> noDescriptor(static_cast<std::size_t>(database.dimensions()), 0.0f);
    for (std::size_t i = 0; i < edits.size(); ++i) {
        const DatabaseEdit &e = edits[i];
        const std::string key = editName(i);
        journal.setMetadata(key + ".kind", kKindNames[static_cast<std::size_t>(e.kind)]);
        journal.setMetadata(key + ".entry", e.kind == DatabaseEdit::Kind::Add ? e.added.name : e.entry);
        if (e.kind == DatabaseEdit::Kind::Rename)
            journal.setMetadata(key + ".to", e.to);
        if (e.kind == DatabaseEdit::Kind::Move) {
            std::string leaf;
            for (int c : e.leaf)
                leaf += (leaf.empty() ? "" : " ") + std::to_string(c);
            journal.setMetadata(key + ".leaf", leaf);
        }
        if (!carriesEntry(e.kind))
            continue;
        DatabaseEntry carrier;
        if (e.kind == DatabaseEdit::Kind::Add)
            carrier = e.added;
        else {
            carrier.descriptor = noDescriptor; // it carries grasps only: a stand-in object, never read
            carrier.shape = ParametricShape{ ParametricShape::Kind::Sphere, { 0.01 } };
            carrier.grasps = e.grasps;
        }
        carrier.name = key;
        try {
            journal.add(std::move(carrier));
        } catch (const std::invalid_argument &x) {
            throw SaveError(file.string() + ": edit " + std::to_string(i + 1) + " cannot be kept: " + x.what());
        }
    }
    journal.save();
}

DatabaseJournal readDatabaseJournal(const fs::path &file)
{
    const Database journal = Database::open(file);
    std::map<std::string, std::string> meta;
    for (const auto &[k, v] : journal.metadata())
        meta[k] = v;
    auto value = [&](const std::string &key, std::size_t edit) -> const std::string & {
        const auto it = meta.find(key);
        if (it == meta.end())
            throw LoadError(file.string(),
                edit ? "edit " + std::to_string(edit) + " has no '" + key + "'"
                     : "this is no journal of edits: no '" + key + "'");
        return it->second;
    };
    DatabaseJournal out;
    out.database = value(kDatabaseKey, 0);
    std::size_t count = 0;
    try {
        count = std::stoul(value(kCountKey, 0));
    } catch (const std::logic_error &) {
        throw LoadError(file.string(), "'" + kCountKey + "' is not a count of edits");
    }
    for (std::size_t i = 0; i < count; ++i) {
        const std::string key = editName(i);
        DatabaseEdit e;
        const std::string &kind = value(key + ".kind", i + 1);
        std::size_t k = 0;
        while (k < kKindNames.size() && kind != kKindNames[k])
            ++k;
        if (k == kKindNames.size())
            throw LoadError(file.string(), "edit " + std::to_string(i + 1) + " is of no known kind: '" + kind + "'");
        e.kind = static_cast<DatabaseEdit::Kind>(k);
        e.entry = value(key + ".entry", i + 1);
        if (e.kind == DatabaseEdit::Kind::Rename)
            e.to = value(key + ".to", i + 1);
        if (e.kind == DatabaseEdit::Kind::Move) {
            std::istringstream in(value(key + ".leaf", i + 1));
            for (int c; in >> c;)
                e.leaf.push_back(c);
            if (!in.eof())
                throw LoadError(file.string(), "edit " + std::to_string(i + 1) + " names no leaf");
        }
        if (carriesEntry(e.kind)) {
            std::optional<DatabaseEntry> carrier = journal.find(key);
            if (!carrier)
                throw LoadError(file.string(), "edit " + std::to_string(i + 1) + " has no entry '" + key + "'");
            if (e.kind == DatabaseEdit::Kind::Add) {
                e.added = std::move(*carrier);
                e.added.name = std::move(e.entry);
                e.entry.clear();
            } else
                e.grasps = std::move(carrier->grasps);
        }
        out.edits.push_back(std::move(e));
    }
    return out;
}

} // namespace gw::model
