#pragma once

#include "database/database_tree.h"

#include <unordered_set>

namespace gw::model {

/// A folder database's save in progress past its commit point (StagedFiles::commit), in its folder.
inline constexpr const char *kCommitLog = "commit.log";

/// Where an entry is: the nodes from the root to its leaf, their child indices, and its index.
struct EntryLocation {
    std::vector<DbNode *> chain;
    NodePath path;
    std::size_t index = 0;
};

/// What an edit changed (DatabaseUndo's state): every node on the paths it touched as it was
/// before, and the nodes it took out of the tree, kept alive so that undo puts the same ones back.
struct DatabaseUndoState {
    const void *owner = nullptr;         ///< the Database::Impl whose tree it kept
    std::uint64_t before = 0, after = 0; ///< Impl::edits before and after the edit
    DbNode *root = nullptr;              ///< the root before the edit
    struct Saved {
        DbNode *node = nullptr;
        std::vector<float> centre, componentRadii;
        float radius = 0.0f;
        std::size_t count = 0;
        std::string family, shape;
        std::optional<double> minSize, maxSize;
        std::vector<DatabaseEntry> entries; ///< a leaf's
        std::vector<DbNode *> children;     ///< a branch's, in order
    };
    std::vector<Saved> nodes;
    std::vector<std::unique_ptr<DbNode>> detached;
};

struct Database::Impl {
    std::filesystem::path rootFile, folderPath;
    bool folder = false;
    DbHeader header;
    int dims = 0;
    std::vector<DescriptorComponent> components; ///< the method's; one covering every value when it is unknown
    std::unique_ptr<DbNode> root;
    bool rootDirty = false;
    bool rootSaved = false; ///< the root file exists on disk
    std::vector<std::string> orphanFiles;
    int nextFile = 1;
    std::unordered_set<std::string> names; ///< complete when namesComplete
    bool namesComplete = false;
    /// names.xml has been read (or found missing or out of date) once; filtersUsable: every external
    /// node has its filter, so a name absent from a filter is absent from that file.
    mutable std::mutex filterMutex;
    mutable bool filtersTried = false, filtersUsable = false;
    mutable std::string filtersProblem; ///< why a names.xml that is there is not used ("" when it is)
    bool namesDirty = false;            ///< names were added, renamed or removed since names.xml was written

    mutable std::shared_mutex treeMutex;
    /// A writer holds this while it waits for and holds treeMutex; readers pass through it first, so
    /// a stream of queries cannot starve an edit (glibc's shared_mutex prefers readers).
    mutable std::mutex turnstile;
    mutable std::mutex cacheMutex;   ///< LRU, byte counts, the kids of external nodes
    mutable std::mutex loadMutex;    ///< one subtree load at a time
    mutable std::list<DbNode *> lru; ///< clean loaded external nodes, most recent first
    mutable std::size_t bytesUsed = 0, budget = std::size_t(256) << 20, evictions = 0, filesLoaded = 0;
    bool noEvict = false;    ///< set by an edit while it holds raw pointers into the tree
    std::uint64_t edits = 0; ///< edits made, less those undone: which DatabaseUndo is the last

    /// A node's kids, loading its file when it is external and not in memory (thread safe under a
    /// shared lock of treeMutex).
    std::shared_ptr<Kids> kids(DbNode &node, QueryStats *stats = nullptr) const;
    void evictOverBudget(const DbNode *keep) const; ///< with cacheMutex held
    void forgetLoaded(Kids &kids) const;            ///< with cacheMutex held: nested external nodes leave the LRU
    /// An edit changes `chain`: every external node on it becomes dirty (and pinned), the root file too.
    void markDirty(const std::vector<DbNode *> &chain);

    /// The metric; past `limit` it may stop early and return a value above `limit`.
    double distance(const float *a, const float *b, double limit = INFINITY) const;
    /// The same, with each component's share in `parts` (one per component; unset past an early stop).
    double distance(const float *a, const float *b, std::span<double> parts, double limit = INFINITY) const;
    /// Inserts without checking the name (the caller knows it is new); the nodes on its way kept in
    /// `undo` first, when given.
    void insert(DatabaseEntry entry, DatabaseUndoState *undo = nullptr);
    void split(std::vector<DbNode *> &chain, std::size_t level);
    /// Builds the tree of an empty database from all of its entries at once (database_bulk.cpp).
    void bulkLoad(std::vector<DatabaseEntry> entries);
    /// Rebuilds a node's search aids (keys, distances to its centre) after its kids changed.
    void reindex(DbNode &node) const;
    /// reindex() of chain[level], and its parent's row pointed at the new block (a search reaches an
    /// inline child's block through that row): how an edit reindexes a node below the root.
    void reindex(const std::vector<DbNode *> &chain, std::size_t level) const;
    /// reindex() over every inline node below, for `file` just read, with the radii per component it
    /// did not have fitted (LoadError where it has the wrong number of them).
    void prepare(DbNode &node, const std::filesystem::path &file) const;
    void prepare(Kids &kids, const std::vector<float> &centre, bool leaf, const std::filesystem::path &file) const;
    /// A node's componentRadii from its kids: a leaf's from its entries, a branch's from its
    /// children's (cleared when one of them has none).
    void fitComponentRadii(DbNode &node) const;
    /// Recomputes a node's centre, radius and count from its kids.
    void refit(DbNode &node) const;
    std::optional<EntryLocation> locate(const std::string &name);
    void loadNames();
    /// Reads names.xml the first time a name is looked up (thread safe); ignores a file that does not
    /// load or does not match the tree.
    void loadNameFilters() const;
    /// Whether an external node may hold `name`: false only when its filter says it cannot.
    bool mayHold(const DbNode &node, const std::string &name) const;
    /// Whether some entry has this name: through the filters when they are usable, else by reading
    /// every name once.
    bool nameInUse(const std::string &name);
    /// The filters' names to every external node on `chain`, after an edit put `name` below them.
    void noteName(const std::vector<DbNode *> &chain, const std::string &name);
    /// An external node's filter anew from the names in memory below it, when it has one (an undo
    /// may put back names that a save left out of it).
    void refreshNameFilter(DbNode &node);
    /// The text of names.xml for the tree as it is; nullopt when some subtree's names are not
    /// known (then there is no names.xml). Call nameFiltersSaved() once it is on disk (or gone).
    std::optional<std::string> nameFilters();
    void nameFiltersSaved(bool written);
    /// Removes the entry at `where`; nodes left empty go too, into `undo` when it is given.
    void removeAt(EntryLocation &where, DatabaseUndoState *undo = nullptr);
    void insertInto(std::vector<DbNode *> chain, DatabaseEntry entry);
    /// The nodes from the root to the leaf an insertion of `descriptor` goes to (the M-tree's
    /// rule); empty when the tree is.
    std::vector<DbNode *> insertionChain(const std::vector<float> &descriptor);
    /// Keeps each node of `chain` as it is now in `undo` (once per node; nothing without `undo`).
    void remember(DatabaseUndoState *undo, const std::vector<DbNode *> &chain);
    /// Puts back what `undo` kept (database_edits.cpp).
    void restore(DatabaseUndoState &undo);
    NodeInfo info(const DbNode &node, NodePath path) const;
};

/// Ends an edit: eviction may run again.
struct EditScope {
    Database::Impl &impl;
    ~EditScope()
    {
        impl.noEvict = false;
        std::lock_guard lock(impl.cacheMutex);
        impl.evictOverBudget(nullptr);
    }
};

/// Shared access to the tree for a reader.
class ReadLock {
public:
    explicit ReadLock(const Database::Impl &impl)
    {
        {
            std::lock_guard gate(impl.turnstile);
        }
        m_lock = std::shared_lock(impl.treeMutex);
    }

private:
    std::shared_lock<std::shared_mutex> m_lock;
};

/// Exclusive access to the tree for an edit.
class WriteLock {
public:
    explicit WriteLock(const Database::Impl &impl)
        : m_gate(impl.turnstile)
        , m_lock(impl.treeMutex)
    {
    }

private:
    std::unique_lock<std::mutex> m_gate;
    std::unique_lock<std::shared_mutex> m_lock;
};

/// A float radius that covers `r` computed in double.
float coveringRadius(double r);

} // namespace gw::model
