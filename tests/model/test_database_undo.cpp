// Database::undo puts the tree back exactly: after any sequence of edits undone in reverse, a save
// writes every file byte for byte as it was.
#include "database_test_support.h"

#include <map>

namespace gw::model::dbtest {
namespace {

/// Every entry's name, walking the tree as the browser does.
void collectNames(const Database &db, const NodePath &at, bool leaf, std::vector<std::string> &out)
{
    if (leaf) {
        for (const DatabaseEntry &e : db.entries(at))
            out.push_back(e.name);
        return;
    }
    const auto children = db.children(at);
    for (std::size_t i = 0; i < children.size(); ++i) {
        NodePath p = at;
        p.push_back(int(i));
        collectNames(db, p, children[i].leaf, out);
    }
}

DatabaseEntry newEntry(const Database &db, const std::string &name, unsigned seed)
{
    std::mt19937 rng(seed);
    DatabaseEntry e = db.entries(firstLeaf(db)).front();
    e.name = name;
    e.descriptor = randomQuery(rng);
    return e;
}

/// The edits of the test, each kept for undo: renames, moves into a full leaf (which splits it),
/// a whole leaf removed (its node goes), new entries (which split leaves on the way), grasps set.
std::vector<DatabaseUndo> editEverything(Database &db)
{
    std::vector<DatabaseUndo> undo;
    auto keep = [&](auto &&edit) {
        undo.emplace_back();
        edit(&undo.back());
    };
    const std::vector<DatabaseEntry> first = db.entries(firstLeaf(db));
    const std::string a = first.front().name, b = first.back().name;
    keep([&](DatabaseUndo *u) { db.rename(a, "renamed", u); });
    keep([&](DatabaseUndo *u) { db.move(b, lastLeaf(db), u); });
    keep([&](DatabaseUndo *u) { db.move("renamed", lastLeaf(db), u); });
    for (const DatabaseEntry &e : db.entries(firstLeaf(db))) // the leaf goes, and its node
        keep([&](DatabaseUndo *u) { db.remove(e.name, u); });
    for (unsigned i = 0; i < 12; ++i)
        keep([&](DatabaseUndo *u) { db.add(newEntry(db, "new " + std::to_string(i), 100 + i), u); });
    keep([&](DatabaseUndo *u) { db.setGrasps("new 3", {}, u); });
    keep([&](DatabaseUndo *u) { db.addGrasp(b, db.find(b)->grasps.front(), u); });
    keep([&](DatabaseUndo *u) { db.remove(b, u); });
    return undo;
}

TEST(DatabaseUndo, EditsUndoneInReverseLeaveEveryFileAsItWas)
{
    TempDir dir;
    const fs::path path = dir.path / "db";
    DatabaseOptions o;
    o.leafCapacity = 4;
    o.nodeCapacity = 4;
    o.splitEntries = 40; // subtree files, several levels of branches
    generated(path, 300, o).save();
    const auto before = filesOf(path);
    ASSERT_GT(before.size(), 10u);

    Database db = Database::open(path);
    const std::size_t size = db.size();
    const std::size_t inFirstLeaf = db.entries(firstLeaf(db)).size();
    std::vector<DatabaseUndo> undo = editEverything(db);
    EXPECT_EQ(db.size(), size - (inFirstLeaf - 2) + 12 - 1); // two of the first leaf moved out first
    EXPECT_TRUE(db.check().empty());
    for (auto u = undo.rbegin(); u != undo.rend(); ++u)
        db.undo(std::move(*u));
    EXPECT_EQ(db.size(), size);
    EXPECT_TRUE(db.check().empty());
    db.save();
    EXPECT_EQ(filesOf(path), before);

    // Again, the edits redone and undone a second time (as the undo stack does), then saved
    // half way: the files of the edited tree are written, and undo writes the old ones back.
    undo = editEverything(db);
    db.save();
    EXPECT_NE(filesOf(path), before);
    for (auto u = undo.rbegin(); u != undo.rend(); ++u)
        db.undo(std::move(*u));
    db.save();
    EXPECT_EQ(filesOf(path), before);
    Database back = Database::open(path);
    EXPECT_TRUE(back.check().empty());
    EXPECT_EQ(back.size(), size);
}

TEST(DatabaseUndo, EveryEntryIsFoundByNameAfterEachUndo)
{
    // Two entries a leaf and a file per subtree (the browser test's database), saved between the
    // edits and their undos: the name filters a save rebuilt must hold the names that come back.
    TempDir dir;
    const fs::path path = dir.path / "db";
    DatabaseOptions o;
    o.leafCapacity = 2;
    o.nodeCapacity = 2;
    o.splitEntries = 2;
    generated(path, 9, o).save();
    const auto before = filesOf(path);
    Database db = Database::open(path);
    std::vector<std::string> all;
    collectNames(db, {}, false, all);
    ASSERT_EQ(all.size(), 9u);
    std::vector<DatabaseUndo> undo(7);
    db.move(all[0], lastLeaf(db), &undo[0]);
    db.rename(all[1], "renamed", &undo[1]);
    db.move(all[2], firstLeaf(db), &undo[2]);
    db.remove(all[3], &undo[3]);
    db.add(newEntry(db, "new", 5), &undo[4]);
    db.remove(all[4], &undo[5]);
    const std::string inFirst = db.entries(firstLeaf(db)).front().name;
    db.move(inFirst, firstLeaf(db), &undo[6]); // where it is: nothing changes, and its undo changes nothing
    db.save();
    for (int i = 6; i >= 0; --i) {
        db.undo(std::move(undo[std::size_t(i)]));
        EXPECT_EQ(db.check(), std::vector<std::string>{}) << "after undo " << i;
        if (i <= 1) {
            for (const std::string &name : all)
                EXPECT_TRUE(db.find(name)) << name << " after undo " << i;
        }
    }
    db.save();
    EXPECT_EQ(filesOf(path), before);
}

TEST(DatabaseUndo, OnlyTheLastEditCanBeUndone)
{
    TempDir dir;
    Database db = generated(dir.path / "e.gwdb.xml", 20); // one leaf, the root
    const std::string a = db.entries({}).front().name;
    DatabaseUndo first, second;
    db.rename(a, "one", &first);
    db.rename("one", "two", &second);
    try {
        db.undo(std::move(first));
        FAIL() << "expected std::logic_error";
    } catch (const std::logic_error &e) {
        EXPECT_STREQ(e.what(), "cannot undo an edit of the database that is not its last one");
    }
    EXPECT_TRUE(db.find("two"));
    db.undo(std::move(second));
    db.undo(std::move(first));
    EXPECT_TRUE(db.find(a));
    EXPECT_FALSE(db.find("one"));
    // A refused edit fills no undo and counts as no edit.
    DatabaseUndo refused;
    EXPECT_THROW(db.remove("nobody", &refused), std::invalid_argument);
    EXPECT_FALSE(refused);
}

TEST(DatabaseUndo, TheLastEntryRemovedAndTheFirstAddedComeBack)
{
    TempDir dir;
    const fs::path file = dir.path / "one.gwdb.xml";
    Database db = generated(file, 1);
    db.save();
    const auto before = filesOf(file);
    const DatabaseEntry only = db.entries({}).front();
    DatabaseUndo removed;
    db.remove(only.name, &removed);
    EXPECT_EQ(db.size(), 0u);
    DatabaseUndo added;
    db.add(only, &added);
    db.undo(std::move(added));
    EXPECT_EQ(db.size(), 0u);
    db.undo(std::move(removed));
    ASSERT_EQ(db.size(), 1u);
    db.save();
    EXPECT_EQ(filesOf(file), before);
}

} // namespace
} // namespace gw::model::dbtest
