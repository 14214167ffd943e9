// Hostile and broken inputs (issue "Nothing lost, nothing let in"): each is refused within a
// second, with bounded memory, by a sentence that names the file (and its line and column where
// it has them), before anything is allocated for it or a parser that recurses sees it.
#include "error_text.h"
#include "model/bodies/hand.h"
#include "model/bodies/object.h"
#include "model/core/errors.h"
#include "model/core/limits.h"
#include "model/database/database.h"
#include "model/database/database_generator.h"
#include "model/geometry/mesh.h"
#include "scratch.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <map>

using namespace gw::model;
using gw::test::errorOf;
namespace fs = std::filesystem;

namespace {

void write(const fs::path &file, const std::string &text)
{
    std::ofstream(file, std::ios::binary) << text;
}

/// A URDF whose one link holds `depth` nested elements.
std::string nested(int depth)
{
    std::string s = "<robot name=\"deep\">\n<link name=\"a\">";
    for (int i = 0; i < depth; ++i)
        s += "<visual>";
    for (int i = 0; i < depth; ++i)
        s += "</visual>";
    return s + "</link>\n</robot>\n";
}

} // namespace

TEST(BoundedInputs, AUrdfNested100000DeepIsRefusedBeforeUrdfdomRecurses)
{
    const fs::path file = gw::test::scratchFolder("deep") / "deep.urdf";
    write(file, nested(100000));
    const std::string expected = file.string() + ":2:2048: the XML nests elements deeper than 256 levels.";
    EXPECT_EQ(errorOf([&] { loadHand(file); }), expected);
    EXPECT_EQ(errorOf([&] { loadObject(file); }), expected);
    // 255 levels under the robot are within the limit (and then no URDF urdfdom takes).
    write(file, nested(254));
    EXPECT_EQ(errorOf([&] { loadObject(file); }).find("nests"), std::string::npos);
}

TEST(BoundedInputs, OnlyRegularFilesAreOpened)
{
    const fs::path dir = gw::test::scratchFolder("fifo");
    ASSERT_EQ(::mkfifo((dir / "pipe.stl").c_str(), 0600), 0);
    EXPECT_EQ(errorOf([&] { loadMesh(dir / "pipe.stl"); }), (dir / "pipe.stl").string() + ": is a FIFO, not a file");
    EXPECT_EQ(errorOf([&] { loadObject(dir / "pipe.stl"); }), (dir / "pipe.stl").string() + ": is a FIFO, not a file");
    ASSERT_EQ(::mkfifo((dir / "pipe.urdf").c_str(), 0600), 0);
    EXPECT_EQ(errorOf([&] { loadHand(dir / "pipe.urdf"); }), (dir / "pipe.urdf").string() + ": is a FIFO, not a file");
    fs::create_symlink("/dev/zero", dir / "zero.urdf");
    EXPECT_EQ(
        errorOf([&] { loadHand(dir / "zero.urdf"); }), (dir / "zero.urdf").string() + ": is a device, not a file");
}

TEST(BoundedInputs, ADatabaseWhoseFilesAreHugeOrNotFilesIsRefused)
{
    const fs::path dir = gw::test::scratchFolder("huge");
    const fs::path hand = fs::path(GW_RESOURCES) / "hands/trident/trident.gwhand.xml";
    Database::create(dir / "db", hand, "trident", {}).save();
    // A sparse index of 16 GiB: refused by its size, before a byte is read.
    ASSERT_EQ(::truncate((dir / "db/index.xml").c_str(), off_t(16) << 30), 0);
    EXPECT_EQ(errorOf([&] { Database::open(dir / "db"); }),
        (dir / "db/index.xml").string()
            + ": is 16 GiB, more than the 512 MiB a file may have (docs/file-formats.md, Limits)");
    fs::remove(dir / "db/index.xml");
    fs::create_symlink("/dev/zero", dir / "db/index.xml");
    EXPECT_EQ(
        errorOf([&] { Database::open(dir / "db"); }), (dir / "db/index.xml").string() + ": is a device, not a file");
}

TEST(BoundedInputs, MeshesWithoutAreaOrWithNaNAreRefused)
{
    const fs::path dir = gw::test::scratchFolder("meshes");
    write(dir / "nan.obj", "v 0 0 0\nv 0.1 0 0\nv nan 0.1 0\nv 0 0 0.1\nf 1 2 3\nf 1 3 4\nf 1 4 2\nf 2 4 3\n");
    EXPECT_EQ(errorOf([&] { loadMesh(dir / "nan.obj"); }),
        (dir / "nan.obj").string() + ": vertex 3 of the mesh is not finite");
    write(dir / "flat.obj", "v 0 0 0\nv 0.1 0 0\nv 0.2 0 0\nf 1 2 3\nf 3 2 1\n");
    EXPECT_EQ(errorOf([&] { loadMesh(dir / "flat.obj"); }),
        (dir / "flat.obj").string() + ": the mesh's triangles have no area (every one is degenerate)");
    write(dir / "sheet.obj", "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nf 1 2 3\n");
    EXPECT_NO_THROW(loadMesh(dir / "sheet.obj")); // a sheet is a mesh, a finger's pad may be one
    EXPECT_EQ(errorOf([&] { loadObject(dir / "sheet.obj"); }),
        (dir / "sheet.obj").string()
            + ": the object encloses no volume (an open surface, not a solid): an object needs a closed mesh or "
              "primitive shapes");
}

namespace {

/// Every file of a folder, by its path relative to it, with its bytes.
std::map<std::string, std::string> filesOf(const fs::path &dir)
{
    std::map<std::string, std::string> out;
    for (const fs::directory_entry &e : fs::recursive_directory_iterator(dir))
        if (e.is_regular_file()) {
            std::ifstream in(e.path(), std::ios::binary);
            out[fs::relative(e.path(), dir).string()] = { std::istreambuf_iterator<char>(in), {} };
        }
    return out;
}

/// A saved folder database of `entries` generated entries, its subtrees in files of their own.
Database splitDatabase(const fs::path &dir, std::size_t entries)
{
    const fs::path hand = fs::path(GW_RESOURCES) / "hands/trident/trident.gwhand.xml";
    DatabaseOptions o;
    o.splitEntries = 100;
    o.leafCapacity = 8;
    o.nodeCapacity = 4;
    Database db = Database::create(dir, hand, "trident", o);
    GenerateOptions g;
    g.entries = entries;
    g.computedShapes = entries / 10;
    generateEntries(db, loadHand(hand), g);
    db.save();
    return db;
}

} // namespace

TEST(BoundedInputs, ASaveThatCannotWriteEverythingWritesNothing)
{
    const fs::path dir = gw::test::scratchFolder("staged") / "db";
    Database db = splitDatabase(dir, 400);
    const std::map<std::string, std::string> before = filesOf(dir);
    ASSERT_GT(before.size(), 3u) << "subtree files of their own";

    // An edit that rewrites a subtree file and the index, whose temporary file cannot be made (a
    // folder stands where it goes: as refusing as a read-only folder, also to root).
    QueryOptions one;
    one.k = 1;
    DatabaseEntry e = db.query(std::vector<float>(std::size_t(db.dimensions()), 0.5f), one).hits.at(0).entry;
    e.name = "sphere-copy";
    db.add(e);
    const fs::path blocker = dir / ("index.xml.tmp-" + std::to_string(::getpid()));
    fs::create_directories(blocker / "inside");
    EXPECT_EQ(errorOf([&] {
        db.save();
    }).rfind((dir / "index.xml").string() + ": cannot create a temporary file beside it", 0),
        0u);
    fs::remove_all(blocker);
    EXPECT_EQ(filesOf(dir), before); // no subtree file replaced, no temporary file left
    EXPECT_EQ(Database::open(dir).size(), 400u);
    EXPECT_TRUE(db.isDirty());
    db.save(); // the folder writable again: the same edit goes in
    EXPECT_EQ(Database::open(dir).size(), 401u);
    EXPECT_TRUE(Database::open(dir).check().empty());
}

TEST(BoundedInputs, DbCheckReportsWhatTheFolderHoldsBesideTheTree)
{
    const fs::path root = gw::test::scratchFolder("audit");
    const fs::path dir = root / "db";
    Database db = splitDatabase(dir, 300);
    ASSERT_EQ(Database::open(dir).check(), std::vector<std::string>{});
    std::vector<fs::path> subtrees;
    for (const fs::directory_entry &e : fs::directory_iterator(dir / "nodes"))
        subtrees.push_back(e.path());
    std::sort(subtrees.begin(), subtrees.end());
    ASSERT_GE(subtrees.size(), 2u);

    // An orphan (a subtree file no branch names), a stray temporary file, a link out of the folder.
    fs::copy_file(subtrees[0], dir / "nodes/999999.gwdb.xml");
    fs::copy_file(subtrees[0], dir / "nodes/000001.gwdb.xml.tmp-4242");
    fs::copy_file(subtrees[1], root / "elsewhere.gwdb.xml");
    fs::remove(subtrees[1]);
    fs::create_symlink(root / "elsewhere.gwdb.xml", subtrees[1]);
    const std::vector<std::string> problems = Database::open(dir).check();
    const auto has = [&](const std::string &text) {
        return std::any_of(problems.begin(), problems.end(), [&](const std::string &p) { return p == text; });
    };
    EXPECT_TRUE(has((dir / "nodes/999999.gwdb.xml").string()
        + ": an orphaned subtree file: no branch of the database names it, so its entries are not in the database."));
    EXPECT_TRUE(has((dir / "nodes/000001.gwdb.xml.tmp-4242").string()
        + ": a temporary file a save left when it was stopped; the database does not use it: delete it."));
    const std::string link = subtrees[1].string() + ": a symbolic link out of the database's folder (to "
        + (root / "elsewhere.gwdb.xml").string();
    EXPECT_TRUE(has(link + "); a database's files are its own."));
    EXPECT_TRUE(has(link + "): a database reads only its own files.")); // and it is not read
    EXPECT_EQ(problems.size(), 4u) << ::testing::PrintToString(problems);
}

TEST(BoundedInputs, DbCheckReadsANamesFileThatNothingElseReads)
{
    const fs::path dir = gw::test::scratchFolder("names") / "db";
    Database::create(dir, fs::path(GW_RESOURCES) / "hands/trident/trident.gwhand.xml", "trident", {}).save();
    EXPECT_TRUE(Database::open(dir).check().empty());
    write(dir / "names.xml", "<?xml version=\"1.0\"?>\n<names xmlns=\"http://graspwright.org/xml/1\" vers");
    const std::vector<std::string> problems = Database::open(dir).check();
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].rfind((dir / "names.xml").string() + ":2:", 0), 0u) << problems[0];
}
