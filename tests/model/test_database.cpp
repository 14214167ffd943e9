// The grasp database: round trips, lazy folder databases (files touched by a search, only changed
// files written), the byte-budgeted cache (no edit lost under eviction), concurrent readers during
// edits, and hostile files. The search itself is in test_database_search.cpp.
#include "database_test_support.h"

#include "model/core/errors.h"
#include "model/grasp/grasp_template.h"
#include "model/io/xml_document.h"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <thread>

using namespace gw::model;
using namespace gw::model::dbtest;
namespace fs = std::filesystem;

namespace {

TEST(Database, RoundTripOfEveryElementAndAttribute)
{
    TempDir dir;
    DatabaseOptions o;
    o.name = "round trip";
    o.leafCapacity = 4;
    o.nodeCapacity = 3;
    Database db = generated(dir.path / "small.gwdb.xml", 40, o);
    db.setMetadata("author", "tests & <friends>");
    DatabaseEntry file;
    file.name = "pen";
    file.family = "pen";
    file.href = "../objects/pen/pen.gwobject.xml";
    file.descriptor.assign(std::size_t(db.dimensions()), 0.25f);
    file.surface = { 0.9, true, 20000, true };
    file.mass = 0.015;
    Grasp g;
    g.name = "pinch";
    g.parameters["offset"] = "0.003";
    g.contacts.push_back({ "thumb", "thumb_tip", { 0, 0, 0.01 }, { 0, 0, -1 }, 3.0, false, Eigen::Vector3d(0, 0, 1) });
    g.quality = GraspQualityRecord{};
    g.validation = ValidationRecord{};
    file.grasps = { g, Grasp{} };
    db.add(file);
    db.save();
    const std::string text = readAll(db.rootFile());

    Database back = Database::open(dir.path / "small.gwdb.xml");
    EXPECT_EQ(back.size(), 41u);
    EXPECT_EQ(back.name(), "round trip");
    EXPECT_EQ(back.options().leafCapacity, 4);
    EXPECT_EQ(back.options().nodeCapacity, 3);
    EXPECT_EQ(back.metadata(), db.metadata());
    EXPECT_EQ(back.handFile(), fs::absolute(kHand).lexically_normal());
    ASSERT_TRUE(back.find("pen"));
    EXPECT_TRUE(*back.find("pen") == file);
    const auto gen = db.find("box-0000003") ? "box-0000003" : db.query(file.descriptor).hits[0].entry.name;
    EXPECT_TRUE(*back.find(gen) == *db.find(gen));
    // Saving what was read writes the same bytes.
    fs::copy_file(db.rootFile(), dir.path / "copy.gwdb.xml");
    Database again = Database::open(dir.path / "copy.gwdb.xml");
    again.setMetadata("author", "tests & <friends>"); // marks it changed without changing it
    again.save();
    EXPECT_EQ(readAll(dir.path / "copy.gwdb.xml"), text);
    EXPECT_TRUE(back.check().empty());
}

TEST(Database, FolderDatabaseLoadsOnlyTheFilesASearchNeeds)
{
    TempDir dir;
    DatabaseOptions o;
    o.splitEntries = 500;
    o.leafCapacity = 16;
    o.nodeCapacity = 8;
    {
        Database db = generated(dir.path / "folder", 6000, o);
        db.save();
    }
    std::size_t subtreeFiles = 0;
    for (const auto &f : fs::directory_iterator(dir.path / "folder/nodes")) {
        EXPECT_EQ(f.path().string().substr(f.path().string().size() - 9), ".gwdb.xml");
        ++subtreeFiles;
    }
    ASSERT_GT(subtreeFiles, 20u);

    Database db = Database::open(dir.path / "folder");
    EXPECT_EQ(db.cacheStats().filesLoaded, 0u); // opening reads index.xml only
    ASSERT_TRUE(db.root());
    EXPECT_EQ(db.root()->entries, 6000u);
    std::mt19937 rng(5);
    const QueryResult r = db.query(randomQuery(rng), { 5, "" });
    EXPECT_EQ(r.hits.size(), 5u);
    EXPECT_GE(r.stats.loadedFiles, 1u);
    EXPECT_LT(r.stats.loadedFiles * 4, subtreeFiles) << r.stats.loadedFiles << " of " << subtreeFiles;
    EXPECT_EQ(db.cacheStats().filesLoaded, r.stats.loadedFiles);
    // The same query again is answered from the cache.
    EXPECT_EQ(db.query(randomQuery(rng = std::mt19937(5)), { 5, "" }).stats.loadedFiles, 0u);
    // The browser: children of the root without loading below them.
    const auto children = db.children({});
    ASSERT_FALSE(children.empty());
    std::size_t sum = 0;
    for (const NodeInfo &c : children)
        sum += c.entries;
    EXPECT_EQ(sum, 6000u);
    EXPECT_TRUE(db.check().empty());
    EXPECT_EQ(db.stats().files, subtreeFiles + 1);
}

ino_t inode(const fs::path &f)
{
    struct stat st { };
    ::stat(f.c_str(), &st);
    return st.st_ino;
}

/// Every file below a folder with its inode: a file written anew (atomically) gets another.
std::map<fs::path, ino_t> inodesBelow(const fs::path &folder)
{
    std::map<fs::path, ino_t> out;
    for (const auto &f : fs::recursive_directory_iterator(folder))
        if (f.is_regular_file())
            out[f.path()] = inode(f.path());
    return out;
}

TEST(Database, SaveWritesOnlyChangedFiles)
{
    TempDir dir;
    savedFolder(dir.path / "folder", 3000, 200);
    const std::map<fs::path, ino_t> before = inodesBelow(dir.path / "folder");
    Database db = Database::open(dir.path / "folder");
    db.save(); // nothing changed: nothing written
    for (const auto &[f, ino] : before)
        EXPECT_EQ(inode(f), ino) << f;
    const DatabaseEntry first = db.query(randomQuery(*std::make_unique<std::mt19937>(3)), { 1, "" }).hits[0].entry;
    db.addGrasp(first.name, Grasp{});
    db.save();
    int rewritten = 0;
    for (const auto &[f, ino] : before)
        rewritten += inode(f) != ino;
    EXPECT_EQ(rewritten, 2); // the subtree holding the entry, and the index (its counts)
    EXPECT_NE(inode(dir.path / "folder/index.xml"), before.at(dir.path / "folder/index.xml"));
    EXPECT_EQ(Database::open(dir.path / "folder").find(first.name)->grasps.size(), 2u);
}

TEST(Database, SetGraspsReplacesAnEntrysGraspsInPlace)
{
    TempDir dir;
    savedFolder(dir.path / "folder", 3000, 200);
    const std::map<fs::path, ino_t> before = inodesBelow(dir.path / "folder");
    Database db = Database::open(dir.path / "folder");
    const DatabaseEntry first = db.query(randomQuery(*std::make_unique<std::mt19937>(3)), { 1, "" }).hits[0].entry;
    Grasp a, b;
    a.name = "refined 1";
    a.provenance.method = "refined";
    b.name = "refined 2";
    db.setGrasps(first.name, { a, b });
    EXPECT_TRUE(db.isDirty());
    db.save();
    int rewritten = 0;
    for (const auto &[f, ino] : before)
        rewritten += inode(f) != ino;
    EXPECT_EQ(rewritten, 2); // the subtree holding the entry, and the index
    const Database back = Database::open(dir.path / "folder");
    const DatabaseEntry now = *back.find(first.name);
    ASSERT_EQ(now.grasps.size(), 2u);
    EXPECT_EQ(now.grasps[0].name, "refined 1");
    EXPECT_EQ(now.grasps[0].provenance.method, "refined");
    EXPECT_EQ(now.grasps[1].name, "refined 2");
    EXPECT_EQ(now.descriptor, first.descriptor);
    EXPECT_EQ(back.size(), 3000u);
    try {
        db.setGrasps("nope", {});
        FAIL() << "no such entry";
    } catch (const std::invalid_argument &e) {
        EXPECT_STREQ(e.what(), "the database has no entry 'nope'");
    }
}

/// A folder database of 3,000 generated entries in many subtree files, saved, and the names of
/// some of its entries.
struct FolderWithFilters {
    TempDir dir;
    fs::path folder = dir.path / "folder";
    std::vector<std::string> some;
    FolderWithFilters()
    {
        DatabaseOptions o;
        o.splitEntries = 200;
        o.leafCapacity = 32;
        o.nodeCapacity = 8; // 94 full leaves in 12 files
        Database db = generated(folder, 3000, o);
        db.save();
        std::mt19937 rng(5);
        for (int i = 0; i < 5; ++i)
            some.push_back(db.query(randomQuery(rng), { 1, "" }).hits[0].entry.name);
    }
    std::size_t subtreeFiles() const
    {
        std::size_t n = 0;
        for (const auto &f : fs::directory_iterator(folder / "nodes"))
            n += f.is_regular_file();
        return n;
    }
};

TEST(DatabaseNames, FindingByNameReadsOnlyTheFileThatHoldsIt)
{
    FolderWithFilters f;
    ASSERT_GE(f.subtreeFiles(), 10u);
    ASSERT_TRUE(fs::exists(f.folder / "names.xml"));
    Database db = Database::open(f.folder);
    for (const std::string &name : f.some) {
        const std::size_t before = db.cacheStats().filesLoaded;
        ASSERT_TRUE(db.find(name)) << name;
        // Its own file, and at most one more the filters could not rule out (1 in 2,000 a file).
        EXPECT_LE(db.cacheStats().filesLoaded - before, 2u) << name;
    }
    const std::size_t before = db.cacheStats().filesLoaded;
    EXPECT_FALSE(db.find("no-such-entry"));
    EXPECT_LE(db.cacheStats().filesLoaded - before, 1u);
}

TEST(DatabaseNames, EditsByNameCheckNamesWithoutReadingEveryFile)
{
    FolderWithFilters f;
    {
        Database db = Database::open(f.folder);
        db.rename(f.some[0], "renamed");
        try {
            db.rename(f.some[1], f.some[2]);
            ADD_FAILURE() << "a rename onto an existing name went through";
        } catch (const std::invalid_argument &e) {
            EXPECT_EQ(std::string(e.what()), "the database has an entry '" + f.some[2] + "' already");
        }
        db.remove(f.some[3]);
        EXPECT_LE(db.cacheStats().filesLoaded, 8u); // of more than ten: the files of four names, and spares
        db.save();
    }
    Database db = Database::open(f.folder);
    EXPECT_TRUE(db.find("renamed"));
    EXPECT_FALSE(db.find(f.some[0]));
    EXPECT_FALSE(db.find(f.some[3]));
    EXPECT_TRUE(db.find(f.some[1]));
    EXPECT_LE(db.cacheStats().filesLoaded, 6u);
    EXPECT_EQ(db.stats().entries, 2999u);
}

TEST(DatabaseNames, FiltersOfAnotherStateOrABrokenFileAreNotTrusted)
{
    FolderWithFilters f;
    auto read = [](const fs::path &p) {
        std::ifstream in(p, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    const std::string old = read(f.folder / "names.xml");
    {
        Database db = Database::open(f.folder);
        db.remove(f.some[1]);
        db.save();
    }
    ASSERT_NE(read(f.folder / "names.xml"), old);
    fs::copy_file(f.folder / "names.xml", f.folder / "names.xml.before");
    // names.xml from before the removal (a crash between saves, a copy by hand): its counts disagree
    // with the tree, so it is not used and a lookup reads every file.
    std::ofstream(f.folder / "names.xml", std::ios::binary | std::ios::trunc) << old;
    const std::string unused = " It is not used: lookups by name read every subtree file; delete it, and the next "
                               "save that adds, renames or removes an entry writes it anew.";
    {
        Database db = Database::open(f.folder);
        EXPECT_FALSE(db.find(f.some[1]));
        EXPECT_EQ(db.cacheStats().filesLoaded, f.subtreeFiles());
        EXPECT_TRUE(db.find(f.some[2]));
        EXPECT_EQ(db.check(),
            std::vector<std::string>{
                (f.folder / "names.xml").string() + ": its counts are not the database's." + unused });
    }
    // names.xml from before a rename has the right counts and the wrong names: only a full check can
    // tell, and says how to recover.
    {
        Database db = Database::open(f.folder);
        db.rename(f.some[2], "renamed");
        db.save();
    }
    std::ofstream(f.folder / "names.xml", std::ios::binary | std::ios::trunc) << read(f.folder / "names.xml.before");
    {
        const std::vector<std::string> problems = Database::open(f.folder).check();
        ASSERT_EQ(problems.size(), 1u);
        EXPECT_TRUE(
            problems[0].ends_with(" does not hold entry 'renamed': names.xml is out of date; delete it, and the "
                                  "next save that adds, renames or removes an entry writes it anew."))
            << problems[0];
        EXPECT_TRUE(problems[0].starts_with((f.folder / "names.xml").string() + ": the filter of nodes/"))
            << problems[0];
    }
    fs::remove(f.folder / "names.xml");
    {
        Database db = Database::open(f.folder, 1); // a one-byte budget: every clean subtree is evicted
        db.rename("renamed", f.some[2]);
        db.save(); // reads the files it no longer has for their names
    }
    ASSERT_TRUE(fs::exists(f.folder / "names.xml"));
    {
        Database db = Database::open(f.folder);
        EXPECT_TRUE(db.check().empty());
    }
    {
        Database db = Database::open(f.folder);
        EXPECT_TRUE(db.find(f.some[2]));
        EXPECT_LE(db.cacheStats().filesLoaded, 2u);
    }
    const std::pair<std::string, std::string> brokenFiles[] = {
        { "<nameFilters", ":1:13: unexpected end of input." },
        { "not xml at all", ":1:1: invalid document structure." },
        { "", ":1:1: invalid document structure." },
    };
    for (const auto &[broken, where] : brokenFiles) {
        std::ofstream(f.folder / "names.xml", std::ios::binary | std::ios::trunc) << broken;
        Database db = Database::open(f.folder);
        EXPECT_TRUE(db.find(f.some[2])) << broken;
        EXPECT_THROW(db.rename(f.some[2], f.some[4]), std::invalid_argument) << broken;
        EXPECT_EQ(db.check(), std::vector<std::string>{ (f.folder / "names.xml").string() + where + unused });
    }
}

TEST(Database, EvictionUnderATinyBudgetLosesNoEdit)
{
    TempDir dir;
    savedFolder(dir.path / "folder", 3000, 200);
    Database db = Database::open(dir.path / "folder", 1); // one byte: every clean subtree goes at once
    std::mt19937 rng(9);
    std::vector<std::string> edited;
    for (int i = 0; i < 30; ++i) {
        const auto q = randomQuery(rng);
        const std::string name = db.query(q, { 1, "" }).hits[0].entry.name;
        Grasp g;
        g.name = "edit " + std::to_string(i);
        db.addGrasp(name, g);
        DatabaseEntry e = *db.find(name);
        e.name = "added-" + std::to_string(i);
        e.grasps.clear();
        db.add(e);
        edited.push_back(name);
        db.query(randomQuery(rng), { 5, "" }); // loads other subtrees, which evicts clean ones
    }
    const CacheStats c = db.cacheStats();
    EXPECT_GT(c.evictions, 0u);
    EXPECT_GT(c.dirtySubtrees, 0u); // pinned: over the budget rather than lost
    db.save();
    EXPECT_EQ(db.cacheStats().dirtySubtrees, 0u);
    db.setCacheBudget(1);
    EXPECT_LE(db.cacheStats().loadedSubtrees, 1u);

    Database back = Database::open(dir.path / "folder", 1);
    EXPECT_EQ(back.size(), 3030u);
    for (int i = 0; i < 30; ++i) {
        const auto e = back.find(edited[std::size_t(i)]);
        ASSERT_TRUE(e);
        bool found = false;
        for (const Grasp &g : e->grasps)
            found |= g.name == "edit " + std::to_string(i);
        EXPECT_TRUE(found) << edited[std::size_t(i)];
        EXPECT_TRUE(back.find("added-" + std::to_string(i)));
    }
    EXPECT_TRUE(back.check().empty());
}

// Past the budget the subtree not used since goes, not the one in use: A and B are loaded, A is
// used again, and loading C evicts B.
TEST(Database, EvictionKeepsASubtreeInUse)
{
    TempDir dir;
    savedFolder(dir.path / "folder", 3000, 200);
    Database db = Database::open(dir.path / "folder");
    std::vector<NodePath> external; // three of the root's children, each in a file of its own
    for (const NodeInfo &c : db.children({}))
        if (c.external && external.size() < 3)
            external.push_back(c.path);
    ASSERT_EQ(external.size(), 3u) << "the root has three subtree files";
    db.setCacheBudget(1);
    ASSERT_EQ(db.cacheStats().loadedSubtrees, 0u);
    db.setCacheBudget(std::size_t(1) << 30);
    db.children(external[0]); // A
    db.children(external[1]); // B
    const std::size_t two = db.cacheStats().bytesUsed;
    db.setCacheBudget(two + two / 4);
    db.children(external[0]); // A is used again
    db.children(external[2]); // C: over the budget
    auto loaded = [&](const NodePath &p) { return db.children({})[std::size_t(p[0])].loaded; };
    EXPECT_TRUE(loaded(external[0]));
    EXPECT_FALSE(loaded(external[1]));
    EXPECT_TRUE(loaded(external[2]));
    EXPECT_EQ(db.cacheStats().evictions, 1u);
}

TEST(Database, ConcurrentReadersSeeAConsistentTreeWhileAWriterEdits)
{
    TempDir dir;
    DatabaseOptions o;
    o.splitEntries = 300;
    {
        Database db = generated(dir.path / "folder", 3000, o);
        db.save();
    }
    Database db = Database::open(dir.path / "folder", 256 << 10); // small: loads and evictions race too
    std::atomic<bool> done = false;
    std::atomic<int> problems = 0, queries = 0;
    std::vector<std::thread> readers;
    for (int t = 0; t < 3; ++t)
        readers.emplace_back([&, t] {
            std::mt19937 rng(100 + t);
            while (!done) {
                const auto q = randomQuery(rng);
                const QueryResult r = db.query(q, { 5, "" });
                // The answer is sorted, complete and each hit's distance is what its descriptor says.
                if (r.hits.size() != 5)
                    ++problems;
                for (std::size_t i = 0; i < r.hits.size(); ++i) {
                    const double d = componentDistance(q, r.hits[i].entry.descriptor, db.weights(), db.components());
                    if (std::abs(d - r.hits[i].distance) > 1e-9
                        || (i > 0 && r.hits[i].distance < r.hits[i - 1].distance))
                        ++problems;
                }
                const auto root = db.root();
                std::size_t sum = 0;
                for (const NodeInfo &c : db.children({}))
                    sum += c.entries;
                if (root && !root->leaf && sum < 3000)
                    ++problems;
                ++queries;
            }
        });
    std::mt19937 rng(1);
    for (int i = 0; i < 200; ++i) {
        DatabaseEntry e;
        e.name = "writer-" + std::to_string(i);
        e.descriptor = randomQuery(rng);
        e.shape = ParametricShape{ ParametricShape::Kind::Sphere, { 0.02 }, Eigen::Isometry3d::Identity() };
        db.add(e);
        if (i % 50 == 49)
            db.save();
    }
    done = true;
    for (std::thread &t : readers)
        t.join();
    EXPECT_EQ(problems, 0);
    EXPECT_GT(queries, 0);
    EXPECT_EQ(db.size(), 3200u);
    EXPECT_TRUE(db.check().empty());
}

TEST(Database, RenameMoveAndRemove)
{
    TempDir dir;
    DatabaseOptions o;
    o.leafCapacity = 4;
    o.nodeCapacity = 4;
    Database db = generated(dir.path / "e.gwdb.xml", 100, o);
    // The first leaf and the last one, walking the browser's way.
    NodePath first, last;
    while (!db.children(first).front().leaf)
        first.push_back(0);
    first.push_back(0);
    for (;;) {
        const auto c = db.children(last);
        last.push_back(int(c.size()) - 1);
        if (c.back().leaf)
            break;
    }
    const std::string a = db.entries(first).front().name, b = db.entries(first).back().name;
    db.rename(a, "renamed");
    EXPECT_FALSE(db.find(a));
    EXPECT_TRUE(db.find("renamed"));
    EXPECT_THROW(db.rename("renamed", b), std::invalid_argument);
    db.move(b, last);
    EXPECT_TRUE(db.find(b));
    EXPECT_THROW(db.remove("nobody"), std::invalid_argument);
    db.remove("renamed");
    EXPECT_FALSE(db.find("renamed"));
    EXPECT_EQ(db.size(), 99u);
    EXPECT_TRUE(db.check().empty());
    db.save();
    Database back = Database::open(dir.path / "e.gwdb.xml");
    EXPECT_EQ(back.size(), 99u);
    EXPECT_TRUE(back.check().empty());
    // Every entry can still be found by a search for its own descriptor (the radii still cover).
    const auto e = back.find(b);
    EXPECT_EQ(back.query(e->descriptor, { 1, "" }).hits[0].distance, 0.0);
}

void expectDatabaseError(const fs::path &file, const std::string &message, bool validateOnly = false)
{
    const auto start = std::chrono::steady_clock::now();
    try {
        Database db = Database::open(file);
        db.check();
        db.stats();
        FAIL() << "expected LoadError " << message;
    } catch (const LoadError &e) {
        EXPECT_EQ(std::string(e.what()), file.string() + ":" + message);
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, 1.0);
    (void)validateOnly;
}

const fs::path kHostile = fs::path(GW_TESTS_SOURCE) / "cli/db_hostile";

TEST(DatabaseHostile, ExternalEntityToALocalFile)
{
    expectDatabaseError(
        kHostile / "external_entity.gwdb.xml", "2:20: DOCTYPE declarations are not allowed in Graspwright files.");
}

TEST(DatabaseHostile, BillionLaughs)
{
    expectDatabaseError(
        kHostile / "billion_laughs.gwdb.xml", "2:20: DOCTYPE declarations are not allowed in Graspwright files.");
}

TEST(DatabaseHostile, TruncatedFile)
{
    expectDatabaseError(kHostile / "truncated.gwdb.xml",
        "7:1: input ended before all started tags were ended; last tag started is 'grasp'.");
}

TEST(DatabaseHostile, NotANumber)
{
    expectDatabaseError(kHostile / "nan.gwdb.xml", "6:53: 'NaN' is not a finite number.");
}

TEST(DatabaseHostile, NumberTooLarge)
{
    expectDatabaseError(kHostile / "huge_number.gwdb.xml", "4:83: '1e400' is not a finite number.");
}

TEST(DatabaseHostile, TenThousandDeepNesting)
{
    TempDir dir;
    const std::string centre = "centre=\"1 1 1 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\" radius=\"0\" entries=\"0\"";
    std::string text
        = "<?xml version=\"1.0\"?>\n<database xmlns=\"http://graspwright.org/xml/1\" version=\"1\" hand=\"h\">\n"
          "<metric descriptor=\"extents-d2\" weights=\"1 1 1 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4\"/>\n";
    for (int i = 0; i < 10000; ++i)
        text += "<branch " + centre + ">\n";
    for (int i = 0; i < 10000; ++i)
        text += "</branch>\n";
    text += "</database>\n";
    std::ofstream(dir.path / "deep.gwdb.xml") << text;
    expectDatabaseError(dir.path / "deep.gwdb.xml", "68:79: branches nest deeper than 64 levels.");
}

TEST(DatabaseHostile, SubtreeOutsideTheFolder)
{
    TempDir dir;
    std::ofstream(dir.path / "escape.gwdb.xml")
        << "<?xml version=\"1.0\"?>\n<database xmlns=\"http://graspwright.org/xml/1\" version=\"1\" hand=\"h\">\n"
           "<metric descriptor=\"extents-d2\" weights=\"1 1 1 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4\"/>\n"
           "<branch centre=\"1 1 1 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\" radius=\"0\" entries=\"1\" "
           "href=\"../../etc/passwd\"/>\n"
           "</database>\n";
    expectDatabaseError(
        dir.path / "escape.gwdb.xml", "4:104: href '../../etc/passwd' must name a file inside the database's folder.");
}

std::string tinyDatabase(const std::string &body)
{
    return "<?xml version=\"1.0\"?>\n<database xmlns=\"http://graspwright.org/xml/1\" version=\"1\" hand=\"h\">\n"
           "  <metric descriptor=\"extents-d2\" weights=\"1 1 1 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4\"/>\n"
        + body + "</database>\n";
}

void expectTinyError(const std::string &body, const std::string &message)
{
    TempDir dir;
    std::ofstream(dir.path / "t.gwdb.xml") << tinyDatabase(body);
    expectDatabaseError(dir.path / "t.gwdb.xml", message);
}

const std::string kKey = "centre=\"1 1 1 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\" radius=\"0\"";
const std::string kDescriptor = "descriptor=\"1 1 1 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\"";

TEST(DatabaseSchema, MissingMetric)
{
    TempDir dir;
    std::ofstream(dir.path / "t.gwdb.xml")
        << "<?xml version=\"1.0\"?>\n<database xmlns=\"http://graspwright.org/xml/1\" version=\"1\" "
           "hand=\"h\">\n</database>\n";
    expectDatabaseError(
        dir.path / "t.gwdb.xml", "3:12: empty content is not valid for content model '(metric,meta*,(branch|leaf))'.");
}

TEST(DatabaseSchema, DescriptorOfTheWrongLength)
{
    expectTinyError("  <leaf " + kKey
            + " entries=\"1\">\n    <object name=\"a\" descriptor=\"1 2 3\" href=\"a.urdf\"/>\n  </leaf>\n",
        "5:56: the descriptor has 3 values; the database's descriptor has 19.");
}

TEST(DatabaseSchema, CountThatDoesNotAdd)
{
    expectTinyError("  <leaf " + kKey + " entries=\"2\">\n    <object name=\"a\" " + kDescriptor
            + " href=\"a.urdf\"/>\n  </leaf>\n",
        "4:79: the node says it holds 2 entries but holds 1.");
}

TEST(DatabaseSchema, UnbalancedTree)
{
    const std::string leaf
        = "<leaf " + kKey + " entries=\"1\"><object name=\"a\" " + kDescriptor + " href=\"a.urdf\"/></leaf>\n";
    expectTinyError("  <branch " + kKey + " entries=\"2\">\n    " + leaf + "    <branch " + kKey + " entries=\"1\">"
            + "<leaf " + kKey + " entries=\"1\"><object name=\"b\" " + kDescriptor
            + " href=\"a.urdf\"/></leaf></branch>\n  </branch>\n",
        "6:83: the tree is not balanced: this node is at height 1 and its first sibling at 0.");
}

TEST(DatabaseSchema, ObjectWithoutGeometry)
{
    expectTinyError("  <leaf " + kKey + " entries=\"1\">\n    <object name=\"a\" " + kDescriptor + "/>\n  </leaf>\n",
        "5:74: object 'a' needs an href or a <shape>.");
}

TEST(DatabaseSchema, ObjectInABranch)
{
    expectTinyError(
        "  <branch " + kKey + " entries=\"1\">\n    <object name=\"a\" " + kDescriptor + " href=\"a\"/>\n  </branch>\n",
        "5:83: no declaration found for element 'object'.");
}

TEST(DatabaseSchema, CoveringRadiusTooSmallIsACheckProblem)
{
    TempDir dir;
    std::ofstream(dir.path / "t.gwdb.xml")
        << tinyDatabase("  <leaf " + kKey + " entries=\"1\">\n    <object name=\"a\" "
               + "descriptor=\"2 1 1 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\" href=\"a\"/>\n  </leaf>\n");
    Database db = Database::open(dir.path / "t.gwdb.xml");
    const auto problems = db.check();
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0],
        (dir.path / "t.gwdb.xml").string()
            + ":4:79: entry 'a' lies 1.000000 from the centre, outside the covering radius 0.000000.");
}

// The radii per component bound the search as the radius does: one too small is a problem too.
TEST(DatabaseSchema, RadiusPerComponentTooSmallIsACheckProblem)
{
    TempDir dir;
    std::ofstream(dir.path / "t.gwdb.xml")
        << tinyDatabase("  <leaf centre=\"1 1 1 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\" radius=\"2\" radii=\"0.5\" "
                        "entries=\"1\">\n    <object name=\"a\" descriptor=\"2 1 1 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\" "
                        "href=\"a\"/>\n  </leaf>\n");
    Database db = Database::open(dir.path / "t.gwdb.xml");
    const auto problems = db.check();
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0],
        (dir.path / "t.gwdb.xml").string()
            + ":4:91: entry 'a' lies 1.000000 from the centre in component 'extents-d2', outside its radius "
              "0.500000.");
}

} // namespace
