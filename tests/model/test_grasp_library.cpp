// The compact library file (db export-lib): every entry as the database holds it, the same answers
// to queries as the database's tree, and files that are cut short or are no library refused with
// their name.
#include "error_text.h"
#include "model/bodies/hand.h"
#include "model/core/errors.h"
#include "model/database/database.h"
#include "model/database/database_generator.h"
#include "model/database/grasp_library.h"
#include "scratch.h"

#include <gtest/gtest.h>

#include <fstream>
#include <random>

using namespace gw::model;
namespace fs = std::filesystem;
using gw::test::errorOf;

namespace {

const fs::path kSample = fs::path(GW_RESOURCES) / "databases/sample";
const fs::path kTrident = fs::path(GW_RESOURCES) / "hands/trident/trident.gwhand.xml";

std::vector<std::string> names(const QueryResult &r)
{
    std::vector<std::string> out;
    for (const QueryHit &h : r.hits)
        out.push_back(h.entry.name);
    return out;
}

} // namespace

TEST(GraspLibrary, HoldsEveryEntryOfTheSampleAsTheDatabaseDoes)
{
    const Database db = Database::open(kSample);
    const fs::path file = gw::test::scratchFolder("library") / "sample.gwlib";
    exportLibrary(db, file);
    const GraspLibrary lib = GraspLibrary::open(file);
    EXPECT_EQ(lib.name(), db.name());
    EXPECT_EQ(lib.handName(), "trident");
    EXPECT_EQ(lib.handFile(), fs::absolute(db.handFile()).lexically_normal());
    EXPECT_EQ(lib.descriptor(), "shape-distributions");
    ASSERT_EQ(lib.size(), db.size());
    for (const std::string name : { "pen", "golf_ball", "mug", "hinged_box", "scissors" }) {
        const std::optional<DatabaseEntry> a = db.find(name), b = lib.find(name);
        ASSERT_TRUE(a && b) << name;
        EXPECT_TRUE(*a == *b) << name; // every field, the descriptor and the grasps' included
    }
    EXPECT_FALSE(lib.find("no such entry"));
}

TEST(GraspLibrary, AnswersQueriesAsTheDatabaseTreeDoes)
{
    const fs::path dir = gw::test::scratchFolder("library-queries");
    Database db = Database::create(dir / "db", kTrident, "trident", {});
    GenerateOptions g;
    g.entries = 3000;
    g.computedShapes = 300;
    generateEntries(db, loadHand(kTrident), g);
    db.save();
    exportLibrary(db, dir / "db.gwlib");
    const GraspLibrary lib = GraspLibrary::open(dir / "db.gwlib");
    ASSERT_EQ(lib.size(), 3000u);
    std::mt19937 rng(7);
    std::size_t libraryDistances = 0;
    for (int i = 0; i < 60; ++i) {
        // A stored descriptor moved a little: near entries, and ties between copies.
        std::vector<float> q(std::size_t(db.dimensions()));
        for (float &v : q)
            v = std::uniform_real_distribution<float>(0.0f, 1.0f)(rng);
        QueryOptions nearest;
        nearest.k = 1;
        q = db.query(q, nearest).hits.at(0).entry.descriptor;
        for (float &v : q)
            v += std::normal_distribution<float>(0.0f, 0.05f)(rng);
        for (const std::string type : { "", "fingertip" }) {
            QueryOptions o;
            o.k = 1 + i % 7;
            o.type = type;
            const QueryResult a = db.query(q, o), b = lib.query(q, o);
            ASSERT_EQ(names(a), names(b)) << "query " << i;
            for (std::size_t h = 0; h < a.hits.size(); ++h) {
                EXPECT_EQ(a.hits[h].distance, b.hits[h].distance);
                EXPECT_EQ(a.hits[h].components, b.hits[h].components);
                EXPECT_TRUE(a.hits[h].entry == b.hits[h].entry);
            }
            libraryDistances += b.stats.distances;
        }
    }
    // The tree prunes: far fewer distances than a scan of every entry.
    EXPECT_LT(libraryDistances, 120u * 3000u / 4u);
}

TEST(GraspLibrary, FilesThatAreNoLibraryOrCutShortAreRefused)
{
    const fs::path dir = gw::test::scratchFolder("library-bad");
    exportLibrary(Database::open(kSample), dir / "sample.gwlib");
    std::ifstream in(dir / "sample.gwlib", std::ios::binary);
    const std::string bytes{ std::istreambuf_iterator<char>(in), {} };
    std::ofstream(dir / "cut.gwlib", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
    EXPECT_EQ(errorOf([&] { GraspLibrary::open(dir / "cut.gwlib"); }),
        (dir / "cut.gwlib").string() + ": a block of the file lies outside it (cut short?)");
    std::ofstream(dir / "index.gwlib", std::ios::binary) << "<?xml version='1.0'?>";
    EXPECT_EQ(errorOf([&] { GraspLibrary::open(dir / "index.gwlib"); }),
        (dir / "index.gwlib").string() + ": is not a Graspwright library (graspwright db export-lib writes them)");
    EXPECT_EQ(errorOf([&] { GraspLibrary::open(dir); }), dir.string() + ": is not a regular file");
    // A record whose grasp count says more than it holds.
    std::string broken = bytes;
    const std::size_t pen = broken.find(std::string("\x03\x00\x00\x00pen", 7));
    ASSERT_NE(pen, std::string::npos);
    broken[pen + 4 + 3 + 3] = '\x7f'; // the family's length, its highest byte
    std::ofstream(dir / "broken.gwlib", std::ios::binary) << broken;
    const GraspLibrary lib = GraspLibrary::open(dir / "broken.gwlib");
    EXPECT_NE(errorOf([&] { lib.find("pen"); }).find(": an entry's record counts more items than it holds"),
        std::string::npos);
}

TEST(GraspLibrary, InputsTheFuzzerFoundAreRefused)
{
    // tests/fuzz/regressions/fuzz_library: each crashed (or tripped a sanitizer) once; now a sentence.
    const fs::path file = fs::path(GW_TESTS_SOURCE) / "fuzz/regressions/fuzz_library/component-offset-overflow.gwlib";
    EXPECT_EQ(errorOf([&] { GraspLibrary::open(file); }),
        file.string() + ": a descriptor component lies outside the descriptor"); // offset + size overflowed an int
    // A record's end offset near 2^64: its start plus the block's offset passed the end of 64 bits.
    const fs::path records = fs::path(GW_TESTS_SOURCE) / "fuzz/regressions/fuzz_library/record-offset-overflow.gwlib";
    EXPECT_EQ(errorOf([&] {
        const GraspLibrary lib = GraspLibrary::open(records);
        lib.find("pen");
    }),
        records.string() + ": a block of the file lies outside it (cut short?)");
}
