#pragma once

#include "model/database/database.h"

#include <atomic>
#include <cstddef>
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
    /// Each component's covering radius around `centre` (rounded up likewise): every entry below is
    /// within componentRadii[c] of the centre in component c. A leaf's are its entries' own, a
    /// branch's bound through its children's; empty when not known (a file written without them).
    std::vector<float> componentRadii;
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

/// The first bytes of every search block.
struct BlockHeader {
    std::uint32_t items = 0;
    std::uint32_t branch = 0;
    const DatabaseEntry *entries = nullptr; ///< a leaf's, a row each
};

/// Where each array of a search block starts, in bytes: a function of its header and the
/// database's dimensions alone, so a search reads a child's block from its first byte.
struct BlockLayout {
    std::size_t centreDistances = 0, children = 0, nodes = 0, radii = 0, componentRadii = 0, shares = 0, keys = 0,
                bytes = 0;
    BlockLayout() = default;
    BlockLayout(std::size_t items, std::size_t dims, std::size_t parts, bool branch);
};

/// What a search reads of one node's kids, in one allocation: a search reads one block, not five
/// arrays spread over the heap, nor every child's node (docs/architecture.md, 20 December 2026).
/// One row an item: an entry of a leaf, a child of a branch. A view reads a block it does not own.
class BlockView {
public:
    BlockView() = default;
    BlockView(const std::byte *data, std::size_t dims, std::size_t parts)
        : m_data(const_cast<std::byte *>(data))
        , m_layout(header().items, dims, parts, header().branch != 0)
    {
    }
    const BlockHeader &header() const { return *at<BlockHeader>(0); }
    std::size_t items() const { return header().items; }
    /// Distances from the owning node's centre to each entry (a leaf) or child centre (a branch):
    /// with the triangle inequality a search skips items without computing their distance.
    const double *centreDistances() const { return at<double>(m_layout.centreDistances); }
    /// A branch's: each inline child's block (null for a child at the file height, which a save may
    /// make external, and for an external one), so a search reaches it without reading the child's
    /// node or kids. A child's block is rebuilt only under the write lock, which then points its
    /// parent's row at the new one (Database::Impl::reindex of a chain); it is freed only with its
    /// parent's.
    const std::byte *const *children() const { return at<const std::byte *>(m_layout.children); }
    /// A branch's children.
    DbNode *const *nodes() const { return at<DbNode *>(m_layout.nodes); }
    /// A branch's children's radii.
    const float *radii() const { return at<float>(m_layout.radii); }
    /// A branch's: each child's componentRadii, a row each (a row of -1 when not known). The sum
    /// over components of max(0, d_c - r_c) bounds an entry's distance too, and is tighter when the
    /// query is inside the ball in some components and far outside in others.
    const float *componentRadii() const { return at<float>(m_layout.componentRadii); }
    /// Each entry's (a leaf) or child's centre's (a branch) distance from the owning node's centre in
    /// each component, a row each. With the query's, the sum of |d_c(q, centre) - d_c(e, centre)|
    /// bounds d(q, e) from below, tighter than the difference of the sums; for a child, less its
    /// radius (or, per component, its radii) it bounds every entry below before its distance is
    /// computed.
    const float *shares() const { return at<float>(m_layout.shares); }
    /// A leaf's descriptors, or a branch's children's centres, a row each.
    const float *keys() const { return at<float>(m_layout.keys); }

protected:
    template <class T> T *at(std::size_t offset) const { return reinterpret_cast<T *>(m_data + offset); }
    std::byte *m_data = nullptr;
    BlockLayout m_layout;
};

/// A node's search block, owned by its kids.
class SearchBlock : public BlockView {
public:
    /// Room for `items` rows (their values not set but for the header's counts).
    void reset(std::size_t items, std::size_t dims, std::size_t parts, bool branch);
    std::size_t bytes() const { return m_layout.bytes; }
    /// Its first byte; a block not yet reset reads as one of no rows.
    const std::byte *data() const { return m_data ? m_data : reinterpret_cast<const std::byte *>(&kNoRows); }
    using BlockView::centreDistances, BlockView::children, BlockView::nodes, BlockView::radii,
        BlockView::componentRadii, BlockView::shares, BlockView::keys, BlockView::header;
    BlockHeader &header() { return *at<BlockHeader>(0); }
    double *centreDistances() { return at<double>(m_layout.centreDistances); }
    const std::byte **children() { return at<const std::byte *>(m_layout.children); }
    DbNode **nodes() { return at<DbNode *>(m_layout.nodes); }
    float *radii() { return at<float>(m_layout.radii); }
    float *componentRadii() { return at<float>(m_layout.componentRadii); }
    float *shares() { return at<float>(m_layout.shares); }
    float *keys() { return at<float>(m_layout.keys); }

private:
    static constexpr BlockHeader kNoRows{};
    std::unique_ptr<std::byte[]> m_storage;
};

struct Kids {
    std::vector<std::unique_ptr<DbNode>> children; ///< a branch's
    std::vector<DatabaseEntry> entries;            ///< a leaf's
    SearchBlock search;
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

/// Whether `file`, after its symbolic links, lies inside `folder`.
bool insideFolder(const std::filesystem::path &file, const std::filesystem::path &folder);

/// Reads a database root file or a subtree file (streaming SAX2, validated); a subtree file (no
/// `header`) must lie inside `folder`, after its symbolic links. Throws LoadError.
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
