#include "database_impl.h"

#include "model/atomic_file.h"
#include "model/descriptor.h"
#include "model/errors.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numeric>
#include <queue>
#include <stdexcept>

namespace gw::model {

namespace fs = std::filesystem;

float coveringRadius(double r)
{
    float f = static_cast<float>(r);
    if (double(f) < r)
        f = std::nextafter(f, std::numeric_limits<float>::infinity());
    return f;
}

double Database::Impl::distance(const float *a, const float *b) const
{
    const float *w = header.weights.data();
    double sum = 0;
    for (int i = 0; i < dims; ++i) {
        const double d = double(a[i]) - double(b[i]);
        sum += w[i] * d * d;
    }
    return std::sqrt(sum);
}

void Database::Impl::prepare(Kids &k, const std::vector<float> &centre, bool leaf) const
{
    k.keys.clear();
    k.centreDistances.clear();
    if (leaf) {
        k.keys.reserve(k.entries.size() * std::size_t(dims));
        for (const DatabaseEntry &e : k.entries) {
            k.keys.insert(k.keys.end(), e.descriptor.begin(), e.descriptor.end());
            k.centreDistances.push_back(distance(centre.data(), e.descriptor.data()));
        }
        return;
    }
    for (const auto &c : k.children) {
        k.centreDistances.push_back(distance(centre.data(), c->centre.data()));
        if (c->kids && c->href.empty())
            prepare(*c->kids, c->centre, c->isLeaf());
    }
}

void Database::Impl::prepare(DbNode &n) const
{
    if (n.kids)
        prepare(*n.kids, n.centre, n.isLeaf());
}

void Database::Impl::reindex(DbNode &n) const
{
    Kids &k = *n.kids;
    k.keys.clear();
    k.centreDistances.clear();
    if (n.isLeaf()) {
        k.keys.reserve(k.entries.size() * std::size_t(dims));
        for (const DatabaseEntry &e : k.entries) {
            k.keys.insert(k.keys.end(), e.descriptor.begin(), e.descriptor.end());
            k.centreDistances.push_back(distance(n.centre.data(), e.descriptor.data()));
        }
    } else {
        for (const auto &c : k.children)
            k.centreDistances.push_back(distance(n.centre.data(), c->centre.data()));
    }
}

// ---- the cache ----------------------------------------------------------------------------------

std::shared_ptr<Kids> Database::Impl::kids(DbNode &n, QueryStats *stats) const
{
    if (n.href.empty())
        return n.kids;
    auto touch = [&] {
        if (n.inLru)
            lru.splice(lru.begin(), lru, n.lru);
    };
    {
        std::lock_guard lock(cacheMutex);
        if (n.kids) {
            touch();
            return n.kids;
        }
    }
    std::lock_guard load(loadMutex);
    {
        std::lock_guard lock(cacheMutex);
        if (n.kids) {
            touch();
            return n.kids;
        }
    }
    const fs::path file = folderPath / n.href;
    ParsedFile parsed = readDatabaseFile(file, folderPath, dims, header.options.fileHeight, nullptr);
    if (parsed.count != n.count)
        throw LoadError(file.string(), "the subtree holds " + std::to_string(parsed.count)
                + " entries, but the branch that names it says " + std::to_string(n.count) + ".");
    if (parsed.height != n.height)
        throw LoadError(file.string(), "the subtree's nodes are at height " + std::to_string(parsed.height - 1)
                + "; a subtree file holds the children of a node at height " + std::to_string(n.height) + ".");
    prepare(*parsed.kids, n.centre, false);
    const std::size_t bytes = estimateBytes(*parsed.kids);
    std::lock_guard lock(cacheMutex);
    n.kids = std::move(parsed.kids);
    n.bytes = bytes;
    bytesUsed += bytes;
    ++filesLoaded;
    if (stats)
        ++stats->loadedFiles;
    if (!n.dirty) {
        lru.push_front(&n);
        n.lru = lru.begin();
        n.inLru = true;
    }
    std::shared_ptr<Kids> out = n.kids;
    evictOverBudget(&n);
    return out;
}

void Database::Impl::forgetLoaded(Kids &k) const
{
    for (auto &c : k.children) {
        if (!c->kids)
            continue;
        if (!c->href.empty()) {
            if (c->inLru) {
                lru.erase(c->lru);
                c->inLru = false;
            }
            bytesUsed -= c->bytes;
            c->bytes = 0;
        }
        forgetLoaded(*c->kids);
        if (!c->href.empty())
            c->kids.reset();
    }
}

void Database::Impl::evictOverBudget(const DbNode *keep) const
{
    if (noEvict)
        return;
    while (bytesUsed > budget && !lru.empty() && lru.back() != keep) {
        DbNode *victim = lru.back();
        lru.pop_back();
        victim->inLru = false;
        forgetLoaded(*victim->kids);
        bytesUsed -= victim->bytes;
        victim->bytes = 0;
        victim->kids.reset(); // readers still holding it keep it alive until they finish
        ++evictions;
    }
}

void Database::Impl::markDirty(const std::vector<DbNode *> &chain)
{
    rootDirty = true;
    std::lock_guard lock(cacheMutex);
    for (DbNode *n : chain)
        if (!n->href.empty() && !n->dirty) {
            n->dirty = true;
            if (n->inLru) {
                lru.erase(n->lru);
                n->inLru = false;
            }
        }
}

// ---- the tree -----------------------------------------------------------------------------------

namespace {

/// One item of a node being split: a child node or an entry, with its key.
struct SplitItem {
    const float *key;
    double radius;
    std::size_t count;
};

} // namespace

void Database::Impl::refit(DbNode &n) const
{
    Kids &k = *n.kids;
    std::vector<double> sum(dims, 0.0);
    std::size_t count = 0;
    if (n.isLeaf()) {
        for (const DatabaseEntry &e : k.entries)
            for (int i = 0; i < dims; ++i)
                sum[i] += e.descriptor[i];
        count = k.entries.size();
        for (double &s : sum)
            s /= double(std::max<std::size_t>(count, 1));
    } else {
        for (const auto &c : k.children) {
            for (int i = 0; i < dims; ++i)
                sum[i] += double(c->centre[i]) * double(c->count);
            count += c->count;
        }
        for (double &s : sum)
            s /= double(std::max<std::size_t>(count, 1));
    }
    n.centre.assign(sum.begin(), sum.end());
    double r = 0;
    if (n.isLeaf())
        for (const DatabaseEntry &e : k.entries)
            r = std::max(r, distance(n.centre.data(), e.descriptor.data()));
    else
        for (const auto &c : k.children)
            r = std::max(r, distance(n.centre.data(), c->centre.data()) + c->radius);
    n.radius = coveringRadius(r);
    n.count = count;
    reindex(n);
}

void Database::Impl::split(std::vector<DbNode *> &chain, std::size_t level)
{
    DbNode &n = *chain[level];
    Kids &k = *n.kids;
    const bool leaf = n.isLeaf();
    const std::size_t size = leaf ? k.entries.size() : k.children.size();
    auto key = [&](std::size_t i) { return leaf ? k.entries[i].descriptor.data() : k.children[i]->centre.data(); };
    // Two far-apart seeds, then the items ordered by which seed is nearer, cut at the middle so both
    // halves are equally full (which keeps the tree balanced and its depth at log N).
    auto farthest = [&](std::size_t from) {
        std::size_t best = 0;
        double bestD = -1;
        for (std::size_t i = 0; i < size; ++i) {
            const double d = distance(key(from), key(i));
            if (d > bestD) {
                bestD = d;
                best = i;
            }
        }
        return best;
    };
    const std::size_t a = farthest(0), b = farthest(a);
    std::vector<std::pair<double, std::size_t>> order;
    for (std::size_t i = 0; i < size; ++i)
        order.emplace_back(distance(key(i), key(a)) - distance(key(i), key(b)), i);
    std::stable_sort(order.begin(), order.end(), [](const auto &x, const auto &y) { return x.first < y.first; });

    auto sibling = std::make_unique<DbNode>();
    sibling->height = n.height;
    sibling->kids = std::make_shared<Kids>();
    sibling->family = n.family;
    sibling->shape = n.shape;
    auto first = std::make_shared<Kids>();
    for (std::size_t j = 0; j < size; ++j) {
        Kids &to = j < size / 2 ? *first : *sibling->kids;
        const std::size_t i = order[j].second;
        if (leaf)
            to.entries.push_back(std::move(k.entries[i]));
        else
            to.children.push_back(std::move(k.children[i]));
    }
    {
        std::lock_guard lock(cacheMutex);
        n.kids = first;
        if (!n.href.empty()) { // its bytes are re-estimated at save; keep the count honest meanwhile
            const std::size_t b2 = estimateBytes(*first);
            bytesUsed = bytesUsed - n.bytes + b2;
            n.bytes = b2;
        }
    }
    refit(n);
    refit(*sibling);

    if (level == 0) { // the root splits: the tree grows a level at the top
        auto newRoot = std::make_unique<DbNode>();
        newRoot->height = n.height + 1;
        newRoot->kids = std::make_shared<Kids>();
        newRoot->kids->children.push_back(std::move(root));
        newRoot->kids->children.push_back(std::move(sibling));
        root = std::move(newRoot);
        refit(*root);
        return;
    }
    DbNode &parent = *chain[level - 1];
    auto &siblings = parent.kids->children;
    auto it = std::find_if(siblings.begin(), siblings.end(), [&](const auto &c) { return c.get() == &n; });
    siblings.insert(it + 1, std::move(sibling));
    reindex(parent);
    if (int(siblings.size()) > header.options.nodeCapacity)
        split(chain, level - 1);
}

void Database::Impl::insertInto(std::vector<DbNode *> chain, DatabaseEntry entry)
{
    for (DbNode *n : chain) {
        n->count += 1;
        n->radius = std::max(n->radius, coveringRadius(distance(n->centre.data(), entry.descriptor.data())));
    }
    DbNode &leaf = *chain.back();
    leaf.kids->keys.insert(leaf.kids->keys.end(), entry.descriptor.begin(), entry.descriptor.end());
    leaf.kids->centreDistances.push_back(distance(leaf.centre.data(), entry.descriptor.data()));
    leaf.kids->entries.push_back(std::move(entry));
    if (int(leaf.kids->entries.size()) > header.options.leafCapacity)
        split(chain, chain.size() - 1);
}

void Database::Impl::insert(DatabaseEntry entry)
{
    if (namesComplete)
        names.insert(entry.name);
    if (!root) {
        root = std::make_unique<DbNode>();
        root->kids = std::make_shared<Kids>();
        root->centre = entry.descriptor;
        root->kids->entries.push_back(std::move(entry));
        root->count = 1;
        reindex(*root);
        rootDirty = true;
        return;
    }
    // Descend to the child that covers the entry at the least distance, else the one whose radius
    // must grow least (the M-tree's rule).
    std::vector<DbNode *> chain{ root.get() };
    noEvict = true;
    while (!chain.back()->isLeaf()) {
        markDirty({ chain.back() });
        const Kids &k = *kids(*chain.back());
        DbNode *best = nullptr;
        double bestCover = INFINITY, bestGrow = INFINITY;
        for (const auto &c : k.children) {
            const double d = distance(c->centre.data(), entry.descriptor.data());
            if (d <= c->radius) {
                if (d < bestCover) {
                    bestCover = d;
                    best = c.get();
                }
            } else if (bestCover == INFINITY && d - c->radius < bestGrow) {
                bestGrow = d - c->radius;
                best = c.get();
            }
        }
        chain.push_back(best);
    }
    markDirty(chain);
    kids(*chain.back());
    insertInto(std::move(chain), std::move(entry));
}

std::optional<EntryLocation> Database::Impl::locate(const std::string &name)
{
    if (!root)
        return std::nullopt;
    EntryLocation where;
    std::function<bool(DbNode &)> walk = [&](DbNode &n) {
        where.chain.push_back(&n);
        const Kids &k = *kids(n);
        if (n.isLeaf()) {
            for (std::size_t i = 0; i < k.entries.size(); ++i)
                if (k.entries[i].name == name) {
                    where.index = i;
                    return true;
                }
        } else {
            for (std::size_t i = 0; i < k.children.size(); ++i) {
                where.path.push_back(int(i));
                if (walk(*k.children[i]))
                    return true;
                where.path.pop_back();
            }
        }
        where.chain.pop_back();
        return false;
    };
    noEvict = true;
    if (walk(*root))
        return where;
    return std::nullopt;
}

void Database::Impl::loadNames()
{
    if (namesComplete)
        return;
    names.clear();
    noEvict = true;
    std::function<void(DbNode &)> walk = [&](DbNode &n) {
        const Kids &k = *kids(n);
        for (const DatabaseEntry &e : k.entries)
            names.insert(e.name);
        for (const auto &c : k.children)
            walk(*c);
    };
    if (root)
        walk(*root);
    namesComplete = true;
}

void Database::Impl::removeAt(EntryLocation &where)
{
    markDirty(where.chain);
    DbNode &leaf = *where.chain.back();
    names.erase(leaf.kids->entries[where.index].name);
    leaf.kids->entries.erase(leaf.kids->entries.begin() + std::ptrdiff_t(where.index));
    reindex(leaf);
    for (DbNode *n : where.chain)
        n->count -= 1;
    // Empty nodes go, from the leaf up; covering radii stay valid (they only over-cover).
    for (std::size_t level = where.chain.size(); level-- > 1;) {
        DbNode *n = where.chain[level];
        if (n->count > 0)
            break;
        if (!n->href.empty())
            orphanFiles.push_back(n->href);
        auto &siblings = where.chain[level - 1]->kids->children;
        std::lock_guard lock(cacheMutex);
        if (n->kids)
            forgetLoaded(*n->kids);
        if (n->inLru)
            lru.erase(n->lru);
        bytesUsed -= n->bytes;
        siblings.erase(std::find_if(siblings.begin(), siblings.end(), [&](const auto &c) { return c.get() == n; }));
        reindex(*where.chain[level - 1]);
    }
    if (root && root->count == 0)
        root.reset();
}

NodeInfo Database::Impl::info(const DbNode &n, NodePath path) const
{
    NodeInfo i;
    i.path = std::move(path);
    i.leaf = n.isLeaf();
    i.external = !n.href.empty();
    {
        std::lock_guard lock(cacheMutex);
        i.loaded = n.kids != nullptr;
    }
    i.file = n.href;
    i.centre = n.centre;
    i.radius = n.radius;
    i.entries = n.count;
    i.height = n.height;
    i.family = n.family;
    i.shape = n.shape;
    i.minSize = n.minSize;
    i.maxSize = n.maxSize;
    return i;
}

// ---- the public API -----------------------------------------------------------------------------

Database::Database(std::unique_ptr<Impl> impl)
    : m_impl(std::move(impl))
{
}
Database::Database(Database &&) noexcept = default;
Database &Database::operator=(Database &&) noexcept = default;
Database::~Database() = default;

static fs::path rootFileOf(const fs::path &path, bool *folder)
{
    const std::string s = path.string();
    *folder = !(s.ends_with(".xml"));
    return *folder ? path / "index.xml" : path;
}

Database Database::create(const fs::path &path, const fs::path &handFile, const std::string &handName, DatabaseOptions options)
{
    if (options.leafCapacity < 2 || options.nodeCapacity < 2)
        throw std::invalid_argument("leaf and node capacities must be at least 2");
    if (options.fileHeight < 1)
        throw std::invalid_argument("fileHeight must be at least 1");
    const DescriptorMethod &method = descriptorMethod(options.descriptor);
    if (options.weights.empty())
        options.weights = method.defaultWeights();
    if (int(options.weights.size()) != method.dimensions())
        throw std::invalid_argument("metric weights: expected " + std::to_string(method.dimensions()) + ", got "
            + std::to_string(options.weights.size()));
    auto impl = std::make_unique<Impl>();
    impl->rootFile = fs::absolute(rootFileOf(path, &impl->folder)).lexically_normal();
    impl->folderPath = impl->rootFile.parent_path();
    impl->dims = method.dimensions();
    DbHeader &h = impl->header;
    h.name = options.name;
    h.handName = handName;
    h.hand = fs::absolute(handFile).lexically_normal().lexically_relative(impl->folderPath).generic_string();
    h.descriptor = method.name();
    for (double w : options.weights) {
        if (!(w >= 0) || !std::isfinite(w))
            throw std::invalid_argument("metric weights must be finite and not negative");
        h.weights.push_back(float(w));
    }
    h.options = options;
    impl->rootDirty = true;
    impl->namesComplete = true;
    return Database(std::move(impl));
}

Database Database::open(const fs::path &path, std::size_t budget)
{
    auto impl = std::make_unique<Impl>();
    std::error_code ec;
    const bool isDir = fs::is_directory(path, ec);
    impl->folder = isDir;
    impl->rootFile = fs::absolute(isDir ? path / "index.xml" : path).lexically_normal();
    impl->folderPath = impl->rootFile.parent_path();
    impl->budget = budget;
    ParsedFile parsed = readDatabaseFile(impl->rootFile, impl->folderPath, 0, 1, &impl->header);
    const DbHeader &h = impl->header;
    try {
        const DescriptorMethod &method = descriptorMethod(h.descriptor);
        if (int(h.weights.size()) != method.dimensions())
            throw LoadError(impl->rootFile.string(), 1, 1, "the metric has " + std::to_string(h.weights.size())
                    + " weights; descriptor '" + h.descriptor + "' has " + std::to_string(method.dimensions()) + " values.");
    } catch (const std::invalid_argument &e) {
        throw LoadError(impl->rootFile.string(), e.what());
    }
    impl->dims = int(h.weights.size());
    impl->root = std::move(parsed.root);
    if (impl->root)
        impl->prepare(*impl->root);
    impl->rootSaved = true;
    // New subtree files are numbered after the highest one in the folder.
    if (fs::is_directory(impl->folderPath / "nodes", ec))
        for (const auto &f : fs::directory_iterator(impl->folderPath / "nodes", ec)) {
            const std::string stem = f.path().filename().string();
            impl->nextFile = std::max(impl->nextFile, std::atoi(stem.c_str()) + 1);
        }
    return Database(std::move(impl));
}

const fs::path &Database::rootFile() const { return m_impl->rootFile; }
fs::path Database::folder() const { return m_impl->folderPath; }
bool Database::isFolder() const { return m_impl->folder; }
const std::string &Database::name() const { return m_impl->header.name; }
fs::path Database::handFile() const { return (m_impl->folderPath / m_impl->header.hand).lexically_normal(); }
const std::string &Database::handName() const { return m_impl->header.handName; }
const DatabaseOptions &Database::options() const { return m_impl->header.options; }
const std::vector<float> &Database::weights() const { return m_impl->header.weights; }
int Database::dimensions() const { return m_impl->dims; }

std::vector<std::pair<std::string, std::string>> Database::metadata() const
{
    ReadLock lock(*m_impl);
    return m_impl->header.metadata;
}

void Database::setMetadata(const std::string &key, const std::string &value)
{
    WriteLock lock(*m_impl);
    auto &m = m_impl->header.metadata;
    auto it = std::find_if(m.begin(), m.end(), [&](const auto &p) { return p.first == key; });
    if (it == m.end())
        m.emplace_back(key, value);
    else
        it->second = value;
    std::sort(m.begin(), m.end());
    m_impl->rootDirty = true;
}

std::size_t Database::size() const
{
    ReadLock lock(*m_impl);
    return m_impl->root ? m_impl->root->count : 0;
}

std::optional<NodeInfo> Database::root() const
{
    ReadLock lock(*m_impl);
    if (!m_impl->root)
        return std::nullopt;
    return m_impl->info(*m_impl->root, {});
}

/// The node at `path` and the kids that own it (kept alive while the caller uses it).
static std::pair<DbNode *, std::shared_ptr<Kids>> nodeAt(const Database::Impl &impl, const NodePath &path)
{
    if (!impl.root)
        throw std::out_of_range("the database is empty");
    DbNode *n = impl.root.get();
    std::shared_ptr<Kids> owner;
    for (int i : path) {
        if (n->isLeaf())
            throw std::out_of_range("the path goes below a leaf");
        owner = impl.kids(*n);
        if (i < 0 || std::size_t(i) >= owner->children.size())
            throw std::out_of_range("no child " + std::to_string(i));
        n = owner->children[std::size_t(i)].get();
    }
    return { n, owner };
}

std::vector<NodeInfo> Database::children(const NodePath &branch) const
{
    ReadLock lock(*m_impl);
    auto [n, owner] = nodeAt(*m_impl, branch);
    if (n->isLeaf())
        throw std::out_of_range("a leaf has entries, not children");
    const std::shared_ptr<Kids> k = m_impl->kids(*n);
    std::vector<NodeInfo> out;
    for (std::size_t i = 0; i < k->children.size(); ++i) {
        NodePath p = branch;
        p.push_back(int(i));
        out.push_back(m_impl->info(*k->children[i], std::move(p)));
    }
    return out;
}

std::vector<DatabaseEntry> Database::entries(const NodePath &leaf) const
{
    ReadLock lock(*m_impl);
    auto [n, owner] = nodeAt(*m_impl, leaf);
    if (!n->isLeaf())
        throw std::out_of_range("a branch has children, not entries");
    return m_impl->kids(*n)->entries;
}

std::optional<DatabaseEntry> Database::find(const std::string &entryName) const
{
    ReadLock lock(*m_impl);
    if (!m_impl->root)
        return std::nullopt;
    std::function<std::optional<DatabaseEntry>(DbNode &)> walk = [&](DbNode &n) -> std::optional<DatabaseEntry> {
        const std::shared_ptr<Kids> k = m_impl->kids(n);
        for (const DatabaseEntry &e : k->entries)
            if (e.name == entryName)
                return e;
        for (const auto &c : k->children)
            if (auto e = walk(*c))
                return e;
        return std::nullopt;
    };
    return walk(*m_impl->root);
}

static bool hasType(const DatabaseEntry &e, const std::string &type)
{
    if (type.empty())
        return true;
    return std::any_of(e.grasps.begin(), e.grasps.end(), [&](const Grasp &g) { return g.type == type; });
}

namespace {

/// A node reached by a search: its parent's index in the arena and its index among the siblings.
struct Step {
    int parent;
    int child;
};

struct Candidate {
    double distance;
    const DatabaseEntry *entry;
    int step; ///< the leaf, in the arena
};

/// Nearer first; equal distances by name, so the tree and the scan agree on ties.
bool nearer(const Candidate &a, const Candidate &b)
{
    return a.distance < b.distance || (a.distance == b.distance && a.entry->name < b.entry->name);
}

/// The k best seen so far: a max-heap by nearer(), the k-th best on top.
struct Best {
    std::size_t k;
    std::vector<Candidate> heap;

    double worst() const { return heap.size() < k ? INFINITY : heap.front().distance; }
    void offer(const Candidate &c)
    {
        if (heap.size() < k) {
            heap.push_back(c);
            std::push_heap(heap.begin(), heap.end(), nearer);
        } else if (nearer(c, heap.front())) {
            std::pop_heap(heap.begin(), heap.end(), nearer);
            heap.back() = c;
            std::push_heap(heap.begin(), heap.end(), nearer);
        }
    }
};

QueryResult finish(Best best, const std::vector<Step> &arena, QueryStats stats)
{
    std::sort(best.heap.begin(), best.heap.end(), nearer);
    QueryResult r;
    r.stats = stats;
    for (const Candidate &c : best.heap) {
        NodePath path;
        for (int s = c.step; s > 0; s = arena[std::size_t(s)].parent)
            path.push_back(arena[std::size_t(s)].child);
        std::reverse(path.begin(), path.end());
        r.hits.push_back({ *c.entry, c.distance, std::move(path) });
    }
    return r;
}

} // namespace

static void checkQuery(const Database::Impl &impl, const std::vector<float> &d, const QueryOptions &o)
{
    if (int(d.size()) != impl.dims)
        throw std::invalid_argument("query descriptor: expected " + std::to_string(impl.dims) + " values, got "
            + std::to_string(d.size()));
    if (o.k < 1)
        throw std::invalid_argument("k must be at least 1");
}

QueryResult Database::query(const std::vector<float> &q, const QueryOptions &options) const
{
    checkQuery(*m_impl, q, options);
    ReadLock lock(*m_impl);
    const Impl &impl = *m_impl;
    QueryStats stats;
    if (!impl.root)
        return {};
    Best best{ std::size_t(options.k), {} };
    std::vector<Step> arena{ { -1, -1 } };
    std::vector<std::shared_ptr<Kids>> held; // what was visited stays alive while the answer points into it
    struct Item {
        double bound;
        double centreDistance; ///< from the query to the node's centre
        DbNode *node;
        int step;
        bool operator<(const Item &o) const { return bound > o.bound; } // a min-heap
    };
    std::priority_queue<Item> frontier;
    ++stats.distances;
    const double d0 = impl.distance(q.data(), impl.root->centre.data());
    frontier.push({ std::max(0.0, d0 - impl.root->radius), d0, impl.root.get(), 0 });
    while (!frontier.empty()) {
        const Item item = frontier.top();
        frontier.pop();
        if (item.bound > best.worst())
            break; // nothing left can beat the k-th best
        std::shared_ptr<Kids> kids = impl.kids(*item.node, &stats);
        const Kids &k = *kids;
        held.push_back(std::move(kids));
        ++stats.visitedNodes;
        const double dq = item.centreDistance;
        if (item.node->isLeaf()) {
            const float *key = k.keys.data();
            for (std::size_t i = 0; i < k.entries.size(); ++i, key += impl.dims) {
                // |d(q,c) - d(e,c)| <= d(q,e): skip what cannot beat the k-th best
                if (std::abs(dq - k.centreDistances[i]) > best.worst())
                    continue;
                const DatabaseEntry &e = k.entries[i];
                if (!hasType(e, options.type))
                    continue;
                ++stats.distances;
                best.offer({ impl.distance(q.data(), key), &e, item.step });
            }
        } else {
            for (std::size_t i = 0; i < k.children.size(); ++i) {
                DbNode *c = k.children[i].get();
                if (std::abs(dq - k.centreDistances[i]) - c->radius > best.worst())
                    continue;
                ++stats.distances;
                const double d = impl.distance(q.data(), c->centre.data());
                const double bound = std::max(0.0, d - c->radius);
                if (bound <= best.worst()) {
                    arena.push_back({ item.step, int(i) });
                    frontier.push({ bound, d, c, int(arena.size()) - 1 });
                }
            }
        }
    }
    return finish(std::move(best), arena, stats);
}

QueryResult Database::queryLinear(const std::vector<float> &q, const QueryOptions &options) const
{
    checkQuery(*m_impl, q, options);
    ReadLock lock(*m_impl);
    const Impl &impl = *m_impl;
    QueryStats stats;
    Best best{ std::size_t(options.k), {} };
    std::vector<Step> arena{ { -1, -1 } };
    std::vector<std::shared_ptr<Kids>> held;
    std::function<void(DbNode &, int)> walk = [&](DbNode &n, int step) {
        std::shared_ptr<Kids> kids = impl.kids(n, &stats);
        const Kids &k = *kids;
        held.push_back(std::move(kids));
        ++stats.visitedNodes;
        const float *key = k.keys.data();
        for (std::size_t i = 0; i < k.entries.size(); ++i, key += impl.dims)
            if (hasType(k.entries[i], options.type)) {
                ++stats.distances;
                best.offer({ impl.distance(q.data(), key), &k.entries[i], step });
            }
        for (std::size_t i = 0; i < k.children.size(); ++i) {
            arena.push_back({ step, int(i) });
            walk(*k.children[i], int(arena.size()) - 1);
        }
    };
    if (impl.root)
        walk(*impl.root, 0);
    return finish(std::move(best), arena, stats);
}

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

static void checkEntry(const Database::Impl &impl, const DatabaseEntry &e)
{
    if (e.name.empty())
        throw std::invalid_argument("an entry needs a name");
    if (int(e.descriptor.size()) != impl.dims)
        throw std::invalid_argument("entry '" + e.name + "': descriptor: expected " + std::to_string(impl.dims)
            + " values, got " + std::to_string(e.descriptor.size()));
    for (float v : e.descriptor)
        if (!std::isfinite(v))
            throw std::invalid_argument("entry '" + e.name + "': the descriptor has a value that is not finite");
    if (e.href.empty() && !e.shape)
        throw std::invalid_argument("entry '" + e.name + "' needs an object file or a shape");
}

void Database::add(DatabaseEntry entry)
{
    checkEntry(*m_impl, entry);
    WriteLock lock(*m_impl);
    EditScope scope{ *m_impl };
    m_impl->loadNames();
    if (m_impl->names.count(entry.name))
        throw std::invalid_argument("the database has an entry '" + entry.name + "' already");
    m_impl->insert(std::move(entry));
}

static EntryLocation located(Database::Impl &impl, const std::string &name)
{
    auto where = impl.locate(name);
    if (!where)
        throw std::invalid_argument("the database has no entry '" + name + "'");
    return *where;
}

void Database::addGrasp(const std::string &entryName, Grasp grasp)
{
    WriteLock lock(*m_impl);
    EditScope scope{ *m_impl };
    EntryLocation where = located(*m_impl, entryName);
    m_impl->markDirty(where.chain);
    where.chain.back()->kids->entries[where.index].grasps.push_back(std::move(grasp));
}

void Database::rename(const std::string &from, const std::string &to)
{
    if (to.empty())
        throw std::invalid_argument("an entry needs a name");
    WriteLock lock(*m_impl);
    EditScope scope{ *m_impl };
    m_impl->loadNames();
    if (from != to && m_impl->names.count(to))
        throw std::invalid_argument("the database has an entry '" + to + "' already");
    EntryLocation where = located(*m_impl, from);
    m_impl->markDirty(where.chain);
    where.chain.back()->kids->entries[where.index].name = to;
    m_impl->names.erase(from);
    m_impl->names.insert(to);
}

void Database::remove(const std::string &entryName)
{
    WriteLock lock(*m_impl);
    EditScope scope{ *m_impl };
    EntryLocation where = located(*m_impl, entryName);
    m_impl->removeAt(where);
}

void Database::move(const std::string &entryName, const NodePath &leaf)
{
    WriteLock lock(*m_impl);
    EditScope scope{ *m_impl };
    m_impl->noEvict = true;
    std::vector<DbNode *> target{ m_impl->root.get() };
    if (!m_impl->root)
        throw std::invalid_argument("the database has no entry '" + entryName + "'");
    for (int i : leaf) {
        const auto &k = *m_impl->kids(*target.back());
        if (target.back()->isLeaf() || i < 0 || std::size_t(i) >= k.children.size())
            throw std::out_of_range("no such leaf");
        target.push_back(k.children[std::size_t(i)].get());
    }
    if (!target.back()->isLeaf())
        throw std::out_of_range("the path names a branch, not a leaf");
    m_impl->kids(*target.back());
    EntryLocation where = located(*m_impl, entryName);
    if (where.chain.back() == target.back())
        return;
    DatabaseEntry entry = where.chain.back()->kids->entries[where.index];
    m_impl->removeAt(where);
    m_impl->names.insert(entry.name);
    m_impl->markDirty(target);
    m_impl->insertInto(std::move(target), std::move(entry));
}

bool Database::isDirty() const
{
    ReadLock lock(*m_impl);
    return m_impl->rootDirty || !m_impl->orphanFiles.empty();
}

void Database::save()
{
    WriteLock lock(*m_impl);
    Impl &impl = *m_impl;
    EditScope scope{ impl };
    impl.noEvict = true;
    const bool split = impl.folder && impl.root && impl.root->count > impl.header.options.splitEntries;
    const int fileHeight = impl.header.options.fileHeight;
    std::vector<DbNode *> written;
    // New nodes at fileHeight get files of their own; then every dirty subtree file is written, the
    // subtrees before the index that names them.
    std::function<void(DbNode &, bool)> walk = [&](DbNode &n, bool isRoot) {
        std::shared_ptr<Kids> k;
        {
            std::lock_guard l(impl.cacheMutex);
            k = n.kids;
        }
        if (!k)
            return; // not loaded: not changed
        if (split && !isRoot && n.href.empty() && n.height == fileHeight) {
            char name[32];
            std::snprintf(name, sizeof name, "nodes/%06d.gwdb.xml", impl.nextFile++);
            n.href = name;
            n.dirty = true;
            impl.rootDirty = true; // its parent changes; parents of fileHeight nodes are in the index
            n.bytes = 0;
        }
        for (const auto &c : k->children)
            walk(*c, false);
        if (!n.href.empty() && n.dirty) {
            fs::create_directories((impl.folderPath / n.href).parent_path());
            std::string text;
            try {
                text = writeSubtree(n);
            } catch (const std::invalid_argument &e) {
                throw SaveError((impl.folderPath / n.href).string() + ": " + e.what());
            }
            writeFileAtomically(impl.folderPath / n.href, text);
            written.push_back(&n);
        }
    };
    if (impl.root)
        walk(*impl.root, true);
    if (impl.rootDirty || !impl.rootSaved) {
        std::string text;
        try {
            text = writeDatabaseRoot(impl.header, impl.root.get());
        } catch (const std::invalid_argument &e) {
            throw SaveError(impl.rootFile.string() + ": " + e.what());
        }
        fs::create_directories(impl.rootFile.parent_path());
        writeFileAtomically(impl.rootFile, text);
        impl.rootDirty = false;
        impl.rootSaved = true;
    }
    for (const std::string &f : impl.orphanFiles) {
        std::error_code ec;
        fs::remove(impl.folderPath / f, ec);
    }
    impl.orphanFiles.clear();
    // Saved subtrees are clean again: the cache may evict them.
    std::lock_guard l(impl.cacheMutex);
    for (DbNode *n : written) {
        n->dirty = false;
        const std::size_t b = estimateBytes(*n->kids);
        impl.bytesUsed = impl.bytesUsed - n->bytes + b;
        n->bytes = b;
        if (!n->inLru) {
            impl.lru.push_front(n);
            n->lru = impl.lru.begin();
            n->inLru = true;
        }
    }
}

CacheStats Database::cacheStats() const
{
    ReadLock lock(*m_impl);
    std::lock_guard l(m_impl->cacheMutex);
    CacheStats s;
    s.bytesUsed = m_impl->bytesUsed;
    s.budget = m_impl->budget;
    s.loadedSubtrees = 0;
    s.evictions = m_impl->evictions;
    s.filesLoaded = m_impl->filesLoaded;
    std::function<void(const DbNode &)> walk = [&](const DbNode &n) {
        if (!n.kids)
            return;
        if (!n.href.empty()) {
            ++s.loadedSubtrees;
            s.dirtySubtrees += n.dirty;
        }
        for (const auto &c : n.kids->children)
            walk(*c);
    };
    if (m_impl->root)
        walk(*m_impl->root);
    return s;
}

void Database::setCacheBudget(std::size_t bytes)
{
    WriteLock lock(*m_impl);
    std::lock_guard l(m_impl->cacheMutex);
    m_impl->budget = bytes;
    m_impl->evictOverBudget(nullptr);
}

DatabaseStats Database::stats() const
{
    ReadLock lock(*m_impl);
    const Impl &impl = *m_impl;
    DatabaseStats s;
    std::error_code ec;
    s.files = 1;
    s.bytes = fs::file_size(impl.rootFile, ec);
    if (ec)
        s.bytes = 0;
    std::function<void(DbNode &, int)> walk = [&](DbNode &n, int depth) {
        s.depth = std::max(s.depth, depth);
        if (!n.href.empty()) {
            ++s.files;
            const auto b = fs::file_size(impl.folderPath / n.href, ec);
            s.bytes += ec ? 0 : b;
        }
        const std::shared_ptr<Kids> k = impl.kids(n);
        if (n.isLeaf()) {
            ++s.leaves;
            s.entries += k->entries.size();
            for (const DatabaseEntry &e : k->entries)
                s.grasps += e.grasps.size();
        } else {
            ++s.branches;
            for (const auto &c : k->children)
                walk(*c, depth + 1);
        }
    };
    if (impl.root)
        walk(*impl.root, 1);
    return s;
}

std::vector<std::string> Database::check() const
{
    ReadLock lock(*m_impl);
    const Impl &impl = *m_impl;
    std::vector<std::string> problems;
    std::unordered_set<std::string> seen;
    struct Bound {
        const float *centre;
        float radius;
        std::string where;
    };
    std::vector<Bound> bounds;
    auto at = [](const std::string &file, const DbNode &n) {
        return file + ":" + std::to_string(n.line) + ":" + std::to_string(n.column) + ": ";
    };
    std::function<void(DbNode &, const std::string &)> walk = [&](DbNode &n, const std::string &file) {
        std::shared_ptr<Kids> k;
        try {
            k = impl.kids(n);
        } catch (const LoadError &e) {
            problems.push_back(e.what());
            return;
        }
        const std::string inner = n.href.empty() ? file : (impl.folderPath / n.href).string();
        bounds.push_back({ n.centre.data(), n.radius, at(file, n) });
        for (const DatabaseEntry &e : k->entries) {
            if (!seen.insert(e.name).second)
                problems.push_back(at(inner, n) + "entry '" + e.name + "' appears twice in the database.");
            for (const Bound &b : bounds) {
                const double d = impl.distance(b.centre, e.descriptor.data());
                if (d > double(b.radius) * (1 + 1e-6) + 1e-6) {
                    problems.push_back(b.where + "entry '" + e.name + "' lies " + std::to_string(d)
                        + " from the centre, outside the covering radius " + std::to_string(b.radius) + ".");
                    break;
                }
            }
        }
        for (const auto &c : k->children)
            walk(*c, inner);
        bounds.pop_back();
    };
    if (impl.root)
        walk(*impl.root, impl.rootFile.string());
    return problems;
}

} // namespace gw::model
