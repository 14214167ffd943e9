#pragma once
// What the database tests share: a temporary folder per test, the trident, generated databases,
// random queries, and the check that the tree answers as the linear scan does.
#include "model/bodies/hand.h"
#include "model/database/database.h"
#include "model/database/database_generator.h"
#include "model/kinematics/kinematics.h"
#include "model/matching/descriptor.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <string>

namespace gw::model::dbtest {

namespace fs = std::filesystem;

inline const fs::path kHand = fs::path(GW_RESOURCES) / "hands/trident/trident.gwhand.xml";

/// A fresh folder for one test (tests run in parallel).
struct TempDir {
    fs::path path;
    TempDir()
    {
        const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
        path = fs::temp_directory_path() / ("gw_db_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir() { fs::remove_all(path); }
};

inline const Hand &trident()
{
    static const Hand hand = loadHand(kHand);
    return hand;
}

/// A database of n generated entries, built in one go (bulk) or by insertion.
inline Database generated(const fs::path &path, std::size_t n, DatabaseOptions o = {}, unsigned seed = 7,
    bool bulk = true, unsigned threads = 0)
{
    Database db = Database::create(path, kHand, "trident", o);
    GenerateOptions g;
    g.entries = n;
    g.seed = seed;
    g.bulk = bulk;
    g.threads = threads;
    g.computedShapes = std::min<std::size_t>(n, 300);
    generateEntries(db, trident(), g);
    return db;
}

/// A folder database of n generated entries saved and closed, past `splitEntries` with subtree files.
inline void savedFolder(const fs::path &path, std::size_t n, std::size_t splitEntries)
{
    DatabaseOptions o;
    o.splitEntries = splitEntries;
    generated(path, n, o).save();
}

inline std::vector<float> randomQuery(std::mt19937 &rng)
{
    const auto model = shapeModel(randomShape(rng));
    KinematicState s(*model);
    forwardKinematics(*model, s, model->neutralConfiguration());
    return defaultDescriptorMethod().compute(*model, s);
}

inline std::vector<std::string> names(const QueryResult &r)
{
    std::vector<std::string> out;
    for (const QueryHit &h : r.hits)
        out.push_back(h.entry.name);
    return out;
}

inline std::string readAll(const fs::path &f)
{
    std::ifstream in(f, std::ios::binary);
    return { std::istreambuf_iterator<char>(in), {} };
}

/// Every file of a database with its bytes: a folder's by their paths relative to it, a one-file
/// database's by its name.
inline std::map<std::string, std::string> filesOf(const fs::path &path)
{
    std::map<std::string, std::string> out;
    if (fs::is_regular_file(path))
        out[path.filename().string()] = readAll(path);
    else
        for (const auto &e : fs::recursive_directory_iterator(path))
            if (e.is_regular_file())
                out[fs::relative(e.path(), path).generic_string()] = readAll(e.path());
    return out;
}

/// The first and the last leaf of the tree, walking down its first or last children.
inline NodePath firstLeaf(const Database &db)
{
    NodePath p;
    while (!db.children(p).front().leaf)
        p.push_back(0);
    p.push_back(0);
    return p;
}

inline NodePath lastLeaf(const Database &db)
{
    NodePath p;
    for (;;) {
        const auto c = db.children(p);
        p.push_back(int(c.size()) - 1);
        if (c.back().leaf)
            return p;
    }
}

/// The tree's answer is the linear scan's: the same names, at the same distances.
inline ::testing::AssertionResult sameAsScan(const QueryResult &tree, const QueryResult &linear)
{
    if (names(tree) != names(linear))
        return ::testing::AssertionFailure() << "the tree and the scan found other entries";
    for (std::size_t h = 0; h < tree.hits.size(); ++h)
        if (tree.hits[h].distance != linear.hits[h].distance)
            return ::testing::AssertionFailure()
                << "hit " << h << " at " << tree.hits[h].distance << ", not " << linear.hits[h].distance;
    return ::testing::AssertionSuccess();
}

} // namespace gw::model::dbtest
