// The database's search: the tree's depth, exact k-NN against a linear scan (built in one go and by
// insertion, after edits and reloads), the approximate modes, and reproducible generation.
#include "database_test_support.h"

#include "model/core/errors.h"
#include "model/io/xml_document.h"

#include <cmath>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>

using namespace gw::model;
using namespace gw::model::dbtest;

namespace {

TEST(Database, DepthGrowsAsLogN)
{
    TempDir dir;
    DatabaseOptions o;
    o.leafCapacity = 8;
    o.nodeCapacity = 8;
    Database inserted = generated(dir.path / "i.gwdb.xml", 5000, o, 7, false);
    const DatabaseStats s = inserted.stats();
    EXPECT_EQ(s.entries, 5000u);
    // Every node is at least half full after a split: depth <= 1 + log_4(N / 4).
    EXPECT_LE(s.depth, 1 + int(std::ceil(std::log(5000.0 / 4) / std::log(4.0))));
    EXPECT_GE(s.depth, 1 + int(std::floor(std::log(5000.0 / 8) / std::log(8.0))));
    EXPECT_TRUE(inserted.check().empty());
    // Built in one go, the tree is as shallow as full nodes allow: 8 * 8^4 >= 5000 > 8 * 8^3.
    Database bulk = generated(dir.path / "b.gwdb.xml", 5000, o);
    EXPECT_EQ(bulk.stats().entries, 5000u);
    EXPECT_EQ(bulk.stats().depth, 5);
    EXPECT_TRUE(bulk.check().empty());
}

// Both builds answer exactly as a linear scan does; the one built in one go has fuller leaves, fewer visits.
TEST(Database, NearestNeighboursMatchALinearScanAndPrune)
{
    TempDir dir;
    std::size_t computed[2] = { 0, 0 }, visited[2] = { 0, 0 }, leaves[2] = { 0, 0 }, scanned = 0;
    for (const bool bulk : { false, true }) {
        Database db = generated(dir.path / (bulk ? "b.gwdb.xml" : "i.gwdb.xml"), 4000, {}, 7, bulk);
        leaves[bulk] = db.stats().leaves;
        std::mt19937 rng(11);
        for (int i = 0; i < 50; ++i) {
            const auto q = randomQuery(rng);
            QueryOptions o;
            o.k = 1 + i % 7;
            o.type = i % 3 == 0 ? "whole-hand" : "";
            const QueryResult tree = db.query(q, o), linear = db.queryLinear(q, o);
            ASSERT_TRUE(sameAsScan(tree, linear)) << "query " << i << (bulk ? " (bulk)" : " (inserted)");
            computed[bulk] += tree.stats.distances;
            visited[bulk] += tree.stats.visitedNodes;
            scanned += bulk ? linear.stats.distances : 0;
        }
    }
    EXPECT_LT(computed[0] * 4, scanned) << "the tree should compute far fewer distances than the scan";
    EXPECT_LT(visited[1] * 4, visited[0] * 3) << "the bulk-loaded tree should visit fewer nodes";
    EXPECT_LT(computed[1], computed[0]); // measured: 481 nodes, 5,460 distances against 802 and 6,261
    EXPECT_EQ(leaves[1], 64u);           // 4000 entries in full leaves of 64: 62.5, cut evenly at each level
    EXPECT_GT(leaves[0], 75u);           // splits leave leaves between half and completely full (measured: 90)
}

// The search aids (children's centres, radii and per-component radii kept in their parent, each
// entry's per-component distances from its leaf's centre) follow every edit and every reload: the
// tree answers as the scan does after removals, moves, insertions, a save and a reopen under a
// budget that evicts (the scans read every file).
TEST(Database, SearchAidsFollowEditsAndReloads)
{
    TempDir dir;
    DatabaseOptions o;
    o.splitEntries = 400;
    o.leafCapacity = 16;
    o.nodeCapacity = 8;
    auto agree = [](const Database &db, unsigned seed, const char *when) {
        std::mt19937 rng(seed);
        for (int i = 0; i < 12; ++i) {
            const auto q = randomQuery(rng);
            const QueryOptions k{ 1 + i % 6, "" };
            const QueryResult tree = db.query(q, k), linear = db.queryLinear(q, k);
            ASSERT_TRUE(sameAsScan(tree, linear)) << when << ", query " << i;
        }
    };
    {
        Database db = generated(dir.path / "folder", 3000, o);
        db.save();
    }
    {
        Database db = Database::open(dir.path / "folder");
        agree(db, 21, "opened");
        std::mt19937 rng(3);
        for (int i = 0; i < 60; ++i) { // remove the nearest entries of random queries
            const QueryResult r = db.query(randomQuery(rng), { 1, "" });
            db.remove(r.hits[0].entry.name);
        }
        for (int i = 0; i < 10; ++i) { // move an entry to the leaf of another, far off
            const QueryResult from = db.query(randomQuery(rng), { 1, "" }), to = db.query(randomQuery(rng), { 1, "" });
            if (from.hits[0].leaf != to.hits[0].leaf)
                db.move(from.hits[0].entry.name, to.hits[0].leaf);
        }
        GenerateOptions more;
        more.entries = 300;
        more.seed = 99;
        more.computedShapes = 100;
        generateEntries(db, trident(), more); // a database with entries takes these by insertion
        EXPECT_EQ(db.size(), 3000u - 60u + 300u);
        agree(db, 22, "edited");
        db.save();
    }
    Database db = Database::open(dir.path / "folder", 1500000); // about a third of the database
    agree(db, 23, "reopened");
    EXPECT_GT(db.cacheStats().evictions, 0u);
}

// The approximate mode: every hit within 1 + epsilon of the exact answer's, fewer distances
// computed, and epsilon 0 exact.
TEST(Database, ApproximateSearchStaysWithinItsFactor)
{
    TempDir dir;
    Database db = generated(dir.path / "a.gwdb.xml", 4000);
    std::mt19937 rng(12);
    std::size_t exactDistances = 0, approximateDistances = 0;
    for (int i = 0; i < 40; ++i) {
        const auto q = randomQuery(rng);
        QueryOptions o;
        const QueryResult exact = db.query(q, o);
        o.epsilon = 0.5;
        const QueryResult approximate = db.query(q, o);
        ASSERT_EQ(approximate.hits.size(), exact.hits.size());
        for (std::size_t h = 0; h < exact.hits.size(); ++h)
            EXPECT_LE(approximate.hits[h].distance, 1.5 * exact.hits[h].distance + 1e-12) << "query " << i;
        exactDistances += exact.stats.distances;
        approximateDistances += approximate.stats.distances;
    }
    EXPECT_LT(approximateDistances, exactDistances);
    // A budget of leaves: k hits still, each at its true distance, fewer distances than exact.
    std::size_t budgetDistances = 0;
    for (int i = 0; i < 40; ++i) {
        const auto q = randomQuery(rng);
        QueryOptions o;
        o.maxLeaves = 2;
        const QueryResult r = db.query(q, o);
        ASSERT_EQ(r.hits.size(), 5u);
        for (const QueryHit &h : r.hits)
            EXPECT_EQ(h.distance, componentDistance(q, h.entry.descriptor, db.weights(), db.components()));
        budgetDistances += r.stats.distances;
    }
    EXPECT_LT(budgetDistances, exactDistances);
    QueryOptions bad;
    bad.epsilon = -0.1;
    try {
        db.query(randomQuery(rng), bad);
        FAIL() << "no error for a negative epsilon";
    } catch (const std::invalid_argument &e) {
        EXPECT_STREQ(e.what(), "epsilon must be a number not below 0");
    }
}

// Every node's radius per descriptor component is in the files, and the search prunes by them:
// files without them (as before 20 December 2026) answer the same, visiting more nodes; a wrong
// number of them is an error naming the file, line and column.
TEST(Database, RadiiPerComponentAreKeptInTheFilesAndPrune)
{
    TempDir dir;
    const fs::path folder = dir.path / "db", index = folder / "index.xml";
    DatabaseOptions o; // small nodes: a deep tree, most of its branches in the index
    o.leafCapacity = 8;
    o.nodeCapacity = 4;
    o.splitEntries = 400;
    generated(folder, 3000, o).save();
    const std::string text = readAll(index);
    const std::regex node("<(branch|leaf) [^>]*>"), radii(" radii=\"([^\"]*)\"");
    std::size_t nodes = 0;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), node); it != std::sregex_iterator(); ++it, ++nodes) {
        std::smatch m;
        const std::string tag = it->str();
        ASSERT_TRUE(std::regex_search(tag, m, radii)) << tag;
        std::istringstream values(m[1].str());
        EXPECT_EQ(std::distance(std::istream_iterator<float>(values), std::istream_iterator<float>()), 7) << tag;
    }
    EXPECT_GT(nodes, 100u);

    std::mt19937 rng(5);
    std::vector<std::vector<float>> queries;
    for (int i = 0; i < 30; ++i)
        queries.push_back(randomQuery(rng));
    std::vector<QueryResult> kept;
    std::size_t visitedWith = 0, visitedWithout = 0;
    {
        Database db = Database::open(folder);
        for (const auto &q : queries) {
            kept.push_back(db.query(q, {}));
            visitedWith += kept.back().stats.visitedNodes;
        }
    }
    for (const auto &f : fs::recursive_directory_iterator(folder))
        if (f.path().extension() == ".xml") {
            const std::string without = std::regex_replace(readAll(f.path()), radii, "");
            std::ofstream(f.path(), std::ios::binary) << without;
        }
    {
        Database db = Database::open(folder);
        for (std::size_t i = 0; i < queries.size(); ++i) {
            const QueryResult r = db.query(queries[i], {});
            ASSERT_TRUE(sameAsScan(r, kept[i])) << "query " << i;
            visitedWithout += r.stats.visitedNodes;
        }
    }
    // Without the radii of the subtrees in the index, the branches above prune by radius alone
    // (measured: 807 nodes visited with them, 894 without).
    EXPECT_LT(visitedWith * 20, visitedWithout * 19)
        << visitedWith << " nodes with radii, " << visitedWithout << " without";

    std::string wrong = text;
    std::smatch first;
    ASSERT_TRUE(std::regex_search(wrong, first, radii));
    const std::size_t at = std::size_t(first.position(0));
    wrong.replace(at, std::size_t(first.length(0)), " radii=\"1 2\"");
    std::ofstream(index, std::ios::binary) << wrong;
    // the node's position is where its start tag ends
    const std::size_t gt = wrong.find('>', at);
    const auto line = 1 + std::count(wrong.begin(), wrong.begin() + std::ptrdiff_t(gt), '\n');
    const std::size_t column = gt - wrong.rfind('\n', gt) + 1;
    try {
        Database::open(folder);
        FAIL() << "a node with two radii for seven components opened";
    } catch (const LoadError &e) {
        EXPECT_EQ(std::string(e.what()),
            index.string() + ":" + std::to_string(line) + ":" + std::to_string(column)
                + ": the radii have 2 values; the descriptor has 7 components.");
    }
}

TEST(Database, GenerationIsReproducible)
{
    TempDir dir;
    generated(dir.path / "a.gwdb.xml", 300, {}, 42).save();
    generated(dir.path / "b.gwdb.xml", 300, {}, 42).save();
    generated(dir.path / "c.gwdb.xml", 300, {}, 43).save();
    EXPECT_EQ(readAll(dir.path / "a.gwdb.xml"), readAll(dir.path / "b.gwdb.xml"));
    // The descriptors are computed on threads; how many does not change a byte, copies included.
    generated(dir.path / "one.gwdb.xml", 400, {}, 42, true, 1).save();
    generated(dir.path / "three.gwdb.xml", 400, {}, 42, true, 3).save();
    EXPECT_EQ(readAll(dir.path / "one.gwdb.xml"), readAll(dir.path / "three.gwdb.xml"));
    EXPECT_NE(readAll(dir.path / "a.gwdb.xml"), readAll(dir.path / "c.gwdb.xml"));
    EXPECT_TRUE(validateXml(readAll(dir.path / "a.gwdb.xml"), "a").empty());
}

} // namespace
