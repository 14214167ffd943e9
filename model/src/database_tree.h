#pragma once

#include "model/database.h"

#include <atomic>
#include <cstdint>
#include <list>
#include <mutex>
#include <shared_mutex>
#include <string_view>

namespace gw::model {

struct Kids;

/// A Bloom filter of entry names: no false negatives, false positives about 1 in 2,000 at
/// kBitsPerName bits a name. The hashes are FNV-1a and its mix, so files read the same everywhere.
struct NameFilter {
    static constexpr int kBitsPerName = 16;
    static constexpr int kHashes = 11;
    std::vector<std::uint64_t> words;
    int hashes = kHashes;
    std::size_t entries = 0; ///< names it was built from (adds included)

    /// An empty filter sized for `names` names.
    static NameFilter sizedFor(std::size_t names);
    void add(std::string_view name);
    bool mayContain(std::string_view name) const;
};

/// A node of the metric tree. Its children (a branch) or entries (a leaf) are in `kids`, which an
/// external node (one with `href`) may not have loaded yet.
struct DbNode {
    std::vector<float> centre;
    float radius = 0.0f; ///< rounded up, so it covers in float as it did in double
    std::size_t count = 0;
    int height = 0;
    std::string family, shape;
    std::optional<double> minSize, maxSize;
    std::string href;      ///< relative to the database folder; empty: inline in its parent's file
    bool dirty = false;    ///< external: its file must be written
    std::size_t bytes = 0; ///< external and loaded: estimated memory of kids
    int line = 0, column = 0;
    std::shared_ptr<Kids> kids;
    /// External: the names in its file (with names added since); null when not known.
    std::shared_ptr<NameFilter> names;
    std::list<DbNode *>::iterator lru; ///< valid while loaded, external and clean
    bool inLru = false;

    bool isLeaf() const { return height == 0; }
};

struct Kids {
    std::vector<std::unique_ptr<DbNode>> children; ///< a branch's
    std::vector<DatabaseEntry> entries;            ///< a leaf's
    /// A leaf's descriptors, or a branch's children's centres, one after another, with a branch's
    /// children's radii beside them: a search reads one block, not every child's node.
    std::vector<float> keys;
    std::vector<float> radii;
    /// A branch's: for each child that is a leaf whose entries were here when it was indexed, its
    /// covering radius in each component (a row of -1 otherwise). The sum over components of
    /// max(0, d_c - r_c) bounds an entry's distance too, and is tighter when the query is inside
    /// the ball in some components and far outside in others.
    std::vector<float> componentRadii;
    /// Each entry's (a leaf) or child's centre's (a branch) distance from the owning node's centre in
    /// each component, one row an item. With the query's, the sum of |d_c(q, centre) - d_c(e, centre)|
    /// bounds d(q, e) from below, tighter than the difference of the sums; for a child, less its
    /// radius (or, per component, its radii) it bounds every entry below before its distance is
    /// computed.
    std::vector<float> shares;
    /// Distances from the owning node's centre to each entry (a leaf) or child centre (a branch):
    /// with the triangle inequality a search skips items without computing their distance.
    std::vector<double> centreDistances;
};

/// The contents of one file: the root node (index) or the children of an external node (subtree).
struct ParsedFile {
    std::unique_ptr<DbNode> root; ///< the database's root, may be null
    std::shared_ptr<Kids> kids;   ///< a subtree file's children
    int height = -1;
    std::size_t count = 0;
};

/// The header of a database file (what the root element says).
struct DbHeader {
    std::string name, hand, handName, descriptor;
    std::vector<float> weights;
    std::vector<std::pair<std::string, std::string>> metadata;
    DatabaseOptions options;
};

/// Reads a database root file or a subtree file (streaming SAX2, validated). Throws LoadError.
ParsedFile readDatabaseFile(
    const std::filesystem::path &file, const std::filesystem::path &folder, int dims, int fileHeight, DbHeader *header);
/// The text of a database's root file / of an external node's file.
std::string writeDatabaseRoot(const DbHeader &header, const DbNode *root);
std::string writeSubtree(const DbNode &node);
/// Estimated memory of a node's children and entries, recursively over loaded kids.
std::size_t estimateBytes(const Kids &kids);
/// Writes a float in its shortest form that reads back to the same float.
std::string floatText(float value);

} // namespace gw::model
