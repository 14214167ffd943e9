// The journal of unsaved database edits (the application's recovery): the edits written, read back
// and replayed on the database as it was saved give, file for file, what saving them would have.
#include "database_test_support.h"

#include "model/core/errors.h"
#include "model/database/database_journal.h"

#include <map>

namespace gw::model::dbtest {
namespace {

DatabaseEdit edit(DatabaseEdit::Kind kind, std::string entry = {}, std::string to = {})
{
    DatabaseEdit e;
    e.kind = kind;
    e.entry = std::move(entry);
    e.to = std::move(to);
    return e;
}

/// Edits of every kind, made on `db` as they are recorded: a new entry that splits leaves, a grasp
/// added, grasps replaced (with none), a rename, a move into another leaf, a removal, and a name
/// taken again by a new entry after its removal.
std::vector<DatabaseEdit> editEverything(Database &db)
{
    std::vector<DatabaseEdit> edits;
    auto make = [&](DatabaseEdit e) {
        applyEdit(db, e);
        edits.push_back(std::move(e));
    };
    const std::vector<DatabaseEntry> first = db.entries(lastLeaf(db));
    const std::string a = first.front().name, b = first.back().name;
    std::mt19937 rng(11);
    for (int i = 0; i < 6; ++i) {
        DatabaseEdit add = edit(DatabaseEdit::Kind::Add);
        add.added = first.front();
        add.added.name = "new <" + std::to_string(i) + "> & \"quoted\"";
        add.added.descriptor = randomQuery(rng);
        make(add);
    }
    DatabaseEdit grasp = edit(DatabaseEdit::Kind::AddGrasp, b);
    grasp.grasps = { db.find(b)->grasps.front() };
    grasp.grasps.front().name = "another";
    make(grasp);
    make(edit(DatabaseEdit::Kind::SetGrasps, "new <2> & \"quoted\""));
    make(edit(DatabaseEdit::Kind::Rename, a, "renamed"));
    DatabaseEdit move = edit(DatabaseEdit::Kind::Move, "renamed");
    move.leaf = NodePath(lastLeaf(db));
    make(move);
    make(edit(DatabaseEdit::Kind::Remove, b));
    DatabaseEdit again = edit(DatabaseEdit::Kind::Add);
    again.added = db.find("renamed").value();
    again.added.name = b;
    make(again);
    return edits;
}

TEST(DatabaseJournal, ReplayedOnTheSavedDatabaseTheEditsWriteWhatTheirSaveWould)
{
    TempDir dir;
    DatabaseOptions o;
    o.leafCapacity = 4;
    o.nodeCapacity = 4;
    o.splitEntries = 40; // subtree files
    generated(dir.path / "edited", 120, o).save();
    fs::copy(dir.path / "edited", dir.path / "replayed", fs::copy_options::recursive);

    Database edited = Database::open(dir.path / "edited");
    const std::vector<DatabaseEdit> edits = editEverything(edited);
    const fs::path journalFile = dir.path / "unsaved.gwdb.xml";
    writeDatabaseJournal(journalFile, edited, edits);
    edited.save();

    const DatabaseJournal journal = readDatabaseJournal(journalFile);
    EXPECT_EQ(journal.database, edited.rootFile());
    ASSERT_EQ(journal.edits.size(), edits.size());
    for (std::size_t i = 0; i < edits.size(); ++i)
        EXPECT_EQ(journal.edits[i], edits[i]) << "edit " << i + 1;
    Database replayed = Database::open(dir.path / "replayed");
    for (const DatabaseEdit &e : journal.edits)
        applyEdit(replayed, e);
    replayed.save();
    EXPECT_EQ(filesOf(dir.path / "replayed"), filesOf(dir.path / "edited"));
    EXPECT_TRUE(Database::open(dir.path / "replayed").check().empty());
}

TEST(DatabaseJournal, AJournalThatIsNotOneSaysWhatIsWrong)
{
    TempDir dir;
    Database plain = generated(dir.path / "plain.gwdb.xml", 5);
    plain.save();
    try {
        readDatabaseJournal(dir.path / "plain.gwdb.xml");
        FAIL() << "expected LoadError";
    } catch (const LoadError &e) {
        EXPECT_EQ(
            e.what(), (dir.path / "plain.gwdb.xml").string() + ": this is no journal of edits: no 'journal.database'");
    }
    // An edit whose entry is gone: the journal's edit 1 names its carrier, which is not there.
    DatabaseEdit grasp = edit(DatabaseEdit::Kind::AddGrasp, "x");
    grasp.grasps = { plain.entries({}).front().grasps.front() };
    writeDatabaseJournal(dir.path / "j.gwdb.xml", plain, { grasp });
    Database broken = Database::open(dir.path / "j.gwdb.xml");
    broken.remove("edit-000001");
    broken.save();
    try {
        readDatabaseJournal(dir.path / "j.gwdb.xml");
        FAIL() << "expected LoadError";
    } catch (const LoadError &e) {
        EXPECT_EQ(e.what(), (dir.path / "j.gwdb.xml").string() + ": edit 1 has no entry 'edit-000001'");
    }
    // An edit a database refuses is refused on replay as it was when made.
    Database db = generated(dir.path / "d.gwdb.xml", 5);
    EXPECT_THROW(applyEdit(db, edit(DatabaseEdit::Kind::Remove, "nobody")), std::invalid_argument);
    EXPECT_EQ(db.size(), 5u);
}

} // namespace
} // namespace gw::model::dbtest
