#pragma once

#include "model/bodies/object.h"
#include "model/bodies/parametric_shape.h"
#include "model/grasp/grasp.h"
#include "model/matching/descriptor.h"

#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace gw::model {

/// One object of a database with its grasps: what a leaf holds.
struct DatabaseEntry {
    std::string name;                     ///< unique in the database
    std::string family;                   ///< "pen", "ball", ...; empty when not named
    std::vector<float> descriptor;        ///< by the database's descriptor method
    std::string href;                     ///< the object's file relative to the database's folder; empty with a shape
    std::optional<ParametricShape> shape; ///< a parametric shape instead of a file
    SurfaceProperties surface;
    std::optional<double> mass; ///< kilograms, when known
    std::vector<Grasp> grasps;

    bool operator==(const DatabaseEntry &) const = default;
};

/// How a new database's tree is shaped and stored.
struct DatabaseOptions {
    std::string name;
    int leafCapacity = 64;           ///< entries per leaf before it splits
    int nodeCapacity = 16;           ///< children per branch before it splits
    std::size_t splitEntries = 2000; ///< past this many entries a folder database keeps subtrees in files of their own
    int fileHeight = 1;              ///< the height (leaves are 0) of the nodes that get files of their own
    std::vector<double> weights;     ///< the metric's weights; empty: the descriptor method's defaults
    std::string descriptor = "shape-distributions"; ///< a registered DescriptorMethod
};

/// A node's place in the tree: child indices from the root (the root is {}). Valid until the next
/// edit of the tree's shape (add, remove, move).
using NodePath = std::vector<int>;

/// What the browser shows of a node without loading below it.
struct NodeInfo {
    NodePath path;
    bool leaf = false;
    bool external = false;     ///< its children live in a file of their own
    bool loaded = true;        ///< false for an external node whose file is not in memory
    std::string file;          ///< for an external node, relative to the database's folder
    std::vector<float> centre; ///< the key: every descriptor below lies within radius of it
    double radius = 0.0;
    std::size_t entries = 0;                ///< below this node
    int height = 0;                         ///< leaves are 0
    std::string family, shape;              ///< optional labels of a branch
    std::optional<double> minSize, maxSize; ///< optional size range of a branch, metres
};

struct QueryOptions {
    int k = 5;
    std::string type; ///< "fingertip" or "whole-hand": only entries with a grasp of that type; empty: any
    /// Approximate search: a branch is left out once its bound is within a factor 1 + epsilon of
    /// the k-th best so far, so every hit is at most 1 + epsilon times as far as the exact k-th
    /// nearest. 0 (the default) is exact.
    double epsilon = 0.0;
    /// Approximate search with a budget: stop once this many leaves have been searched and k
    /// entries found (best-first, so the leaves searched are the most promising). 0: no budget.
    int maxLeaves = 0;
};

struct QueryHit {
    DatabaseEntry entry;
    double distance = 0.0;          ///< in the database's metric
    std::vector<double> components; ///< the distance per descriptor component (Database::components()); they sum to it
    NodePath leaf;                  ///< where it was found
};

/// What a query cost.
struct QueryStats {
    std::size_t visitedNodes = 0; ///< nodes whose children or entries were examined
    std::size_t loadedFiles = 0;  ///< subtree files parsed for this query
    std::size_t distances = 0;    ///< descriptor distances computed
};

struct QueryResult {
    std::vector<QueryHit> hits; ///< nearest first (ties by name)
    QueryStats stats;
};

/// The subtree cache: bytes are estimates of the memory of loaded external subtrees.
struct CacheStats {
    std::size_t bytesUsed = 0;
    std::size_t budget = 0;
    std::size_t loadedSubtrees = 0;
    std::size_t dirtySubtrees = 0; ///< pinned until saved
    std::size_t evictions = 0;
    std::size_t filesLoaded = 0; ///< since the database was opened
};

/// Counts over the whole tree (loads every subtree).
struct DatabaseStats {
    std::size_t entries = 0, grasps = 0, branches = 0, leaves = 0, files = 0, bytes = 0;
    int depth = 0; ///< levels of nodes, the root's included; 0 when empty
};

struct DatabaseUndoState;

/// What one edit of a Database changed, kept so that Database::undo() puts the tree back exactly as
/// it was before the edit: the same nodes with the same centres and radii, the entries in the same
/// order in the same leaves, so that a save writes the same bytes. Opaque and move only; empty until
/// an edit fills it.
class DatabaseUndo {
public:
    DatabaseUndo();
    ~DatabaseUndo();
    DatabaseUndo(DatabaseUndo &&) noexcept;
    DatabaseUndo &operator=(DatabaseUndo &&) noexcept;
    explicit operator bool() const { return d != nullptr; }

private:
    friend class Database;
    std::unique_ptr<DatabaseUndoState> d;
};

/// A grasp database for one hand (paper §II): a metric tree over object descriptors whose branches
/// store a centre and a covering radius, so a k-nearest-neighbour search prunes whole subtrees and
/// costs about log N. A database is one `.gwdb.xml` file, or a folder with `index.xml` whose
/// branches name subtree files (`nodes/*.gwdb.xml`) that are parsed only when a search or the
/// browser enters them; a byte-budgeted LRU cache evicts clean subtrees, never changed ones.
///
/// Thread safety: const members (queries, browsing) may run on many threads at once; edits and
/// save() take the tree exclusively, so readers always see a consistent tree.
class Database {
public:
    /// A new, empty database for the hand at `handFile` (not written until save()). `path` is a
    /// folder (its root file becomes `path/index.xml`) or a `.gwdb.xml` file. Throws
    /// std::invalid_argument for bad options.
    static Database create(const std::filesystem::path &path, const std::filesystem::path &handFile,
        const std::string &handName, DatabaseOptions options = {});
    /// Opens a database (a folder with index.xml, or a .gwdb.xml file), reading only its root file.
    /// Throws LoadError "FILE:LINE:COLUMN: sentence".
    static Database open(const std::filesystem::path &path, std::size_t cacheBudgetBytes = std::size_t(256) << 20);

    Database(Database &&) noexcept;
    Database &operator=(Database &&) noexcept;
    ~Database();

    const std::filesystem::path &rootFile() const;
    /// The folder hrefs are relative to.
    std::filesystem::path folder() const;
    bool isFolder() const;
    const std::string &name() const;
    std::filesystem::path handFile() const; ///< absolute
    const std::string &handName() const;
    const DatabaseOptions &options() const;
    const std::vector<float> &weights() const;
    int dimensions() const;
    /// The descriptor's components: the metric is the sum of their weighted Euclidean distances.
    const std::vector<DescriptorComponent> &components() const;
    /// Metadata (name -> value), written as <meta> elements.
    std::vector<std::pair<std::string, std::string>> metadata() const;
    void setMetadata(const std::string &key, const std::string &value);

    std::size_t size() const; ///< entries
    /// The root node; nullopt for an empty database.
    std::optional<NodeInfo> root() const;
    /// The children of a branch, loading its file when it is external. Throws std::out_of_range for
    /// a path that names no branch, LoadError for a subtree file that does not load.
    std::vector<NodeInfo> children(const NodePath &branch) const;
    /// The entries of a leaf (copies).
    std::vector<DatabaseEntry> entries(const NodePath &leaf) const;
    /// The entry of that name, loading subtrees until it is found; nullopt when there is none.
    std::optional<DatabaseEntry> find(const std::string &entryName) const;

    /// The k entries nearest to `descriptor` by branch and bound: only branches whose bound can still
    /// beat the k-th best are entered. Throws std::invalid_argument for a descriptor of the wrong size.
    QueryResult query(const std::vector<float> &descriptor, const QueryOptions &options = {}) const;
    /// The same answer by a scan of every entry (loads every subtree), to compare with query().
    QueryResult queryLinear(const std::vector<float> &descriptor, const QueryOptions &options = {}) const;

    /// Inserts an entry; a full leaf or branch splits in two (the root too, so the tree grows at the
    /// top and stays balanced). Throws std::invalid_argument for a descriptor of the wrong size, a
    /// name in use or empty, or values that are not finite. Names are checked, and edits by name
    /// (addGrasp, rename, remove, move) find their entry, through the name filters of a folder
    /// database (names.xml), which read only the subtree files that may hold the name; without
    /// usable filters the first such edit reads every subtree file once.
    void add(DatabaseEntry entry, DatabaseUndo *undo = nullptr);
    /// Appends a grasp to an entry. Throws std::invalid_argument when there is no such entry.
    void addGrasp(const std::string &entryName, Grasp grasp, DatabaseUndo *undo = nullptr);
    /// Replaces an entry's grasps (a batch refinement writes its results back this way; the tree
    /// keeps its shape). Throws std::invalid_argument when there is no such entry.
    void setGrasps(const std::string &entryName, std::vector<Grasp> grasps, DatabaseUndo *undo = nullptr);
    void rename(const std::string &from, const std::string &to, DatabaseUndo *undo = nullptr);
    /// Removes an entry; empty nodes go too. Throws std::invalid_argument when there is none.
    void remove(const std::string &entryName, DatabaseUndo *undo = nullptr);
    /// Moves an entry into another leaf; covering radii on the way grow so searches stay exact.
    void move(const std::string &entryName, const NodePath &leaf, DatabaseUndo *undo = nullptr);
    /// Each edit above given an `undo` fills it with what it changed (and leaves it empty when it
    /// throws: a refused edit changes nothing). undo() puts the tree back as it was before that
    /// edit; the edits after it must have been undone first. Throws std::logic_error, changing
    /// nothing, when `edit` is not the last edit of the tree as it now is.
    void undo(DatabaseUndo &&edit);
    /// Whether `edit` kept this database's tree (not another's, such as the one a copy was made from).
    bool owns(const DatabaseUndo &edit) const;

    /// Writes every changed file atomically (temporary file, fsync, rename), and nothing else; a
    /// folder database past splitEntries gives new nodes at fileHeight files of their own. Throws
    /// SaveError naming the file.
    void save();
    bool isDirty() const;

    CacheStats cacheStats() const;
    void setCacheBudget(std::size_t bytes);
    /// Loads every subtree and counts (files and bytes on disk included).
    DatabaseStats stats() const;
    /// Consistency beyond the schema: counts, covering radii, descriptor sizes, unique names, every
    /// subtree file loading. Each problem as "FILE:LINE:COLUMN: sentence" or "FILE: sentence".
    std::vector<std::string> check() const;

    struct Impl;
    /// The tree itself, for the model library's own bulk builders (database_generator.h).
    Impl &implementation() { return *m_impl; }

private:
    explicit Database(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> m_impl;
};

} // namespace gw::model

namespace gw::model {

/// The name `db add` gives an object's entry when it is given none: meaningfulObjectName() of the
/// object's name and file; then, when the database has an entry of that name already, the first
/// of "NAME-2", "NAME-3", ... that is free.
std::string defaultEntryName(
    const Database &database, const std::string &objectName, const std::filesystem::path &file);

} // namespace gw::model
