// A folder database's save is one step even across a kill (StagedFiles::commit with a log): a save
// cut short after its commit point is finished by the next open, one cut short before it left the
// files as they were.
#include "database_test_support.h"

#include "model/core/atomic_file.h"
#include "model/core/errors.h"

#include <map>

namespace gw::model::dbtest {
namespace {

void write(const fs::path &file, const std::string &text)
{
    std::ofstream(file, std::ios::binary) << text;
}

/// A database with subtree files, saved, then edited and saved in a copy: the states before and after.
struct BeforeAndAfter {
    TempDir dir;
    std::map<std::string, std::string> before, after;
    BeforeAndAfter()
    {
        DatabaseOptions o;
        o.leafCapacity = 4;
        o.nodeCapacity = 4;
        o.splitEntries = 20;
        generated(dir.path / "db", 80, o).save();
        before = filesOf(dir.path / "db");
        fs::copy(dir.path / "db", dir.path / "after", fs::copy_options::recursive);
        Database db = Database::open(dir.path / "after");
        const std::vector<DatabaseEntry> all = db.entries(firstLeaf(db));
        db.rename(all.front().name, "renamed");
        db.remove(all.back().name);
        db.save();
        after = filesOf(dir.path / "after");
    }
};

TEST(StagedCommit, ASaveCutShortAfterItsLogIsFinishedByTheNextOpen)
{
    BeforeAndAfter s;
    // The kill came after the log was written and the first rename done: every changed file is
    // staged beside its target, the first already in place.
    const fs::path db = s.dir.path / "db";
    std::string log = "graspwright commit 1\n";
    bool first = true;
    for (const auto &[name, text] : s.after) {
        if (s.before.count(name) && s.before.at(name) == text)
            continue;
        if (first)
            write(db / name, text);
        else {
            write(db / (name + ".tmp-1"), text);
        }
        log += "rename\t" + name + ".tmp-1\t" + name + "\n";
        first = false;
    }
    for (const auto &[name, text] : s.before)
        if (!s.after.count(name))
            log += "remove\t" + name + "\n";
    ASSERT_FALSE(first) << "the edit changed no file";
    write(db / "commit.log", log);
    EXPECT_NE(filesOf(db), s.after);

    const Database opened = Database::open(db);
    EXPECT_EQ(filesOf(db), s.after); // the log is gone too
    EXPECT_TRUE(opened.find("renamed"));
    EXPECT_TRUE(opened.check().empty());
}

TEST(StagedCommit, ASaveCutShortBeforeItsLogLeftTheFilesAsTheyWere)
{
    BeforeAndAfter s;
    const fs::path db = s.dir.path / "db";
    for (const auto &[name, text] : s.after)
        write(db / (name + ".tmp-424242"), text); // staged, never committed
    const Database opened = Database::open(db);
    auto files = filesOf(db);
    std::erase_if(files, [](const auto &f) { return f.first.find(".tmp-") != std::string::npos; });
    EXPECT_EQ(files, s.before);
    EXPECT_FALSE(opened.find("renamed"));
}

TEST(StagedCommit, ALogThatNamesAFileOutsideTheFolderIsRefused)
{
    BeforeAndAfter s;
    const fs::path db = s.dir.path / "db";
    write(s.dir.path / "victim", "keep me");
    write(db / "commit.log", "graspwright commit 1\nremove\t../victim\n");
    try {
        Database::open(db);
        FAIL() << "expected LoadError";
    } catch (const LoadError &e) {
        EXPECT_EQ(std::string(e.what()),
            (db / "commit.log").string() + ":2:1: '../victim' is not a file of the database's folder");
    }
    EXPECT_TRUE(fs::exists(s.dir.path / "victim"));
    write(db / "commit.log", "graspwright commit 1\nmove\tindex.xml\tx\n");
    try {
        Database::open(db);
        FAIL() << "expected LoadError";
    } catch (const LoadError &e) {
        EXPECT_EQ(
            std::string(e.what()), (db / "commit.log").string() + ":2:1: a step of a commit is 'rename' or 'remove'");
    }
    EXPECT_EQ(filesOf(db).count("index.xml"), 1u);
}

} // namespace
} // namespace gw::model::dbtest
