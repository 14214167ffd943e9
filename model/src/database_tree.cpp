// The metric tree inside a database: the subtree cache (lazy loads, LRU eviction, dirty pins),
// insertion with splits, removal, and the search aids kept with each node.
#include "database_impl.h"

#include "model/errors.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace gw::model {

namespace fs = std::filesystem;

void Database::Impl::appendShares(Kids &k, const float *centre, const float *key, std::span<double> share) const
{
    distance(centre, key, share);
    for (double s : share)
        k.shares.push_back(float(s));
}

/// Widens a row of per-component radii to cover `key`, seen from `centre`.
static void growComponentRadii(
    const Database::Impl &impl, const float *centre, const float *key, float *row, std::span<double> share)
{
    impl.distance(centre, key, share);
    for (std::size_t c = 0; c < share.size(); ++c)
        row[c] = std::max(row[c], coveringRadius(share[c]));
}

/// The search aids of one node's kids (not below).
static void index(const Database::Impl &impl, Kids &k, const std::vector<float> &centre, bool leaf)
{
    k.keys.clear();
    k.radii.clear();
    k.centreDistances.clear();
    k.componentRadii.clear();
    k.shares.clear();
    const std::size_t dims = std::size_t(impl.dims), parts = impl.components.size();
    std::vector<double> share(parts);
    if (leaf) {
        k.keys.reserve(k.entries.size() * dims);
        for (const DatabaseEntry &e : k.entries) {
            k.keys.insert(k.keys.end(), e.descriptor.begin(), e.descriptor.end());
            k.centreDistances.push_back(impl.distance(centre.data(), e.descriptor.data()));
            impl.appendShares(k, centre.data(), e.descriptor.data(), share);
        }
        return;
    }
    k.keys.reserve(k.children.size() * dims);
    for (const auto &c : k.children) {
        k.keys.insert(k.keys.end(), c->centre.begin(), c->centre.end());
        k.radii.push_back(c->radius);
        k.centreDistances.push_back(impl.distance(centre.data(), c->centre.data()));
        impl.appendShares(k, centre.data(), c->centre.data(), share);
        const std::size_t row = k.componentRadii.size();
        k.componentRadii.resize(row + parts, -1.0f);
        if (!c->isLeaf() || !c->kids || c->kids->entries.empty())
            continue; // a branch, or a leaf not loaded: not known
        float *mine = k.componentRadii.data() + row;
        std::fill(mine, mine + parts, 0.0f);
        for (const DatabaseEntry &e : c->kids->entries)
            growComponentRadii(impl, c->centre.data(), e.descriptor.data(), mine, share);
    }
}

void Database::Impl::prepare(Kids &k, const std::vector<float> &centre, bool leaf) const
{
    index(*this, k, centre, leaf);
    if (!leaf)
        for (const auto &c : k.children)
            if (c->kids && c->href.empty())
                prepare(*c->kids, c->centre, c->isLeaf());
}

void Database::Impl::prepare(DbNode &n) const
{
    if (n.kids)
        prepare(*n.kids, n.centre, n.isLeaf());
}

void Database::Impl::reindex(DbNode &n) const
{
    index(*this, *n.kids, n.centre, n.isLeaf());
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
        throw LoadError(file.string(),
            "the subtree holds " + std::to_string(parsed.count) + " entries, but the branch that names it says "
                + std::to_string(n.count) + ".");
    if (parsed.height != n.height)
        throw LoadError(file.string(),
            "the subtree's nodes are at height " + std::to_string(parsed.height - 1)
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
    loadNameFilters(); // before the edit changes the counts they are checked against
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
    noteName(chain, entry.name);
    const std::size_t parts = components.size();
    std::vector<double> share(parts);
    for (std::size_t level = 0; level < chain.size(); ++level) {
        DbNode *n = chain[level];
        n->count += 1;
        n->radius = std::max(n->radius, coveringRadius(distance(n->centre.data(), entry.descriptor.data())));
        if (level == 0)
            continue;
        // the parent's copy of the radius, and of a leaf's per component
        Kids &up = *chain[level - 1]->kids;
        const std::size_t i = std::size_t(std::find_if(up.children.begin(), up.children.end(), [&](const auto &c) {
            return c.get() == n;
        }) - up.children.begin());
        up.radii[i] = n->radius;
        if (float *row = up.componentRadii.data() + i * parts; n->isLeaf() && row[0] >= 0)
            growComponentRadii(*this, n->centre.data(), entry.descriptor.data(), row, share);
    }
    DbNode &leaf = *chain.back();
    leaf.kids->keys.insert(leaf.kids->keys.end(), entry.descriptor.begin(), entry.descriptor.end());
    leaf.kids->centreDistances.push_back(distance(leaf.centre.data(), entry.descriptor.data()));
    appendShares(*leaf.kids, leaf.centre.data(), entry.descriptor.data(), share);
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
                if (!mayHold(*k.children[i], name))
                    continue; // its file does not have the name: not read
                where.path.push_back(int(i));
                if (walk(*k.children[i]))
                    return true;
                where.path.pop_back();
            }
        }
        where.chain.pop_back();
        return false;
    };
    loadNameFilters();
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
    namesDirty = true;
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

} // namespace gw::model
