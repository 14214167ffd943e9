// The metric tree inside a database: insertion with splits, removal, and the search aids kept
// with each node (the subtree cache is database_cache.cpp).
#include "database/database_impl.h"

#include "model/core/errors.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace gw::model {

namespace fs = std::filesystem;

BlockLayout::BlockLayout(std::size_t items, std::size_t dims, std::size_t parts, bool branch)
{
    // the header, the doubles and pointers, then the floats: every array is aligned for its type
    static_assert(sizeof(BlockHeader) % sizeof(double) == 0 && sizeof(const std::byte *) == sizeof(double));
    const std::size_t rows = branch ? items : 0;
    centreDistances = sizeof(BlockHeader);
    children = centreDistances + items * sizeof(double);
    nodes = children + rows * sizeof(const std::byte *);
    radii = nodes + rows * sizeof(DbNode *);
    componentRadii = radii + rows * sizeof(float);
    shares = componentRadii + rows * parts * sizeof(float);
    keys = shares + items * parts * sizeof(float);
    bytes = keys + items * dims * sizeof(float);
}

void SearchBlock::reset(std::size_t items, std::size_t dims, std::size_t parts, bool branch)
{
    m_layout = BlockLayout(items, dims, parts, branch);
    m_storage = std::make_unique_for_overwrite<std::byte[]>(m_layout.bytes);
    m_data = m_storage.get();
    header() = { std::uint32_t(items), branch ? 1u : 0u, nullptr };
}

/// Widens a row of per-component radii to cover `key`, seen from `centre`.
static void growComponentRadii(
    const Database::Impl &impl, const float *centre, const float *key, float *row, std::span<double> share)
{
    impl.distance(centre, key, share);
    for (std::size_t c = 0; c < share.size(); ++c)
        row[c] = std::max(row[c], coveringRadius(share[c]));
}

/// The block a parent's row points at for child `c`: an inline child's own, unless it is at the file
/// height (a save may give it a file of its own, and eviction may then free it).
static const std::byte *hintFor(const Database::Impl &impl, const DbNode &c)
{
    const bool mayLeave = c.height == impl.header.options.fileHeight;
    return c.href.empty() && !mayLeave && c.kids ? c.kids->search.data() : nullptr;
}

/// The search aids of one node's kids (not below).
static void index(const Database::Impl &impl, Kids &k, const std::vector<float> &centre, bool leaf)
{
    const std::size_t dims = std::size_t(impl.dims), parts = impl.components.size();
    const std::size_t items = leaf ? k.entries.size() : k.children.size();
    SearchBlock &b = k.search;
    b.reset(items, dims, parts, !leaf);
    if (leaf)
        b.header().entries = k.entries.data();
    std::vector<double> share(parts);
    for (std::size_t i = 0; i < items; ++i) {
        const float *key = leaf ? k.entries[i].descriptor.data() : k.children[i]->centre.data();
        std::copy_n(key, dims, b.keys() + i * dims);
        b.centreDistances()[i] = impl.distance(centre.data(), key, share);
        std::copy(share.begin(), share.end(), b.shares() + i * parts);
        if (leaf)
            continue;
        DbNode &c = *k.children[i];
        b.nodes()[i] = &c;
        b.children()[i] = hintFor(impl, c);
        b.radii()[i] = c.radius;
        float *row = b.componentRadii() + i * parts;
        if (c.componentRadii.size() == parts)
            std::copy(c.componentRadii.begin(), c.componentRadii.end(), row);
        else
            std::fill(row, row + parts, -1.0f);
    }
}

/// The row of `child` among its parent's children.
static std::size_t rowOf(const Kids &parent, const DbNode *child)
{
    const auto &c = parent.children;
    return std::size_t(std::find_if(c.begin(), c.end(), [&](const auto &x) { return x.get() == child; }) - c.begin());
}

void Database::Impl::reindex(const std::vector<DbNode *> &chain, std::size_t level) const
{
    reindex(*chain[level]);
    if (level == 0)
        return;
    Kids &up = *chain[level - 1]->kids;
    up.search.children()[rowOf(up, chain[level])] = hintFor(*this, *chain[level]);
}

void Database::Impl::fitComponentRadii(DbNode &n) const
{
    const std::size_t parts = components.size();
    std::vector<double> share(parts);
    std::vector<float> radii(parts, 0.0f);
    const Kids &k = *n.kids;
    if (n.isLeaf())
        for (const DatabaseEntry &e : k.entries)
            growComponentRadii(*this, n.centre.data(), e.descriptor.data(), radii.data(), share);
    else
        // each component's distance obeys the triangle inequality: a child's ball in it lies within
        // its centre's distance plus its radius
        for (const auto &c : k.children) {
            if (c->componentRadii.size() != parts) {
                n.componentRadii.clear();
                return;
            }
            distance(n.centre.data(), c->centre.data(), share);
            for (std::size_t i = 0; i < parts; ++i)
                radii[i] = std::max(radii[i], coveringRadius(share[i] + double(c->componentRadii[i])));
        }
    n.componentRadii = std::move(radii);
}

/// A node read from `file` has a radius per component of the descriptor, or none.
static void checkRadii(const DbNode &n, std::size_t parts, const fs::path &file)
{
    if (!n.componentRadii.empty() && n.componentRadii.size() != parts)
        throw LoadError(file.string(), n.line, n.column,
            "the radii have " + std::to_string(n.componentRadii.size()) + " values; the descriptor has "
                + std::to_string(parts) + " components.");
}

void Database::Impl::prepare(Kids &k, const std::vector<float> &centre, bool leaf, const fs::path &file) const
{
    // the children first: a branch's rows are its children's radii, fitted where a file had none
    if (!leaf)
        for (const auto &c : k.children) {
            checkRadii(*c, components.size(), file);
            if (!c->kids || !c->href.empty())
                continue;
            prepare(*c->kids, c->centre, c->isLeaf(), file);
            if (c->componentRadii.empty())
                fitComponentRadii(*c);
        }
    index(*this, k, centre, leaf);
}

void Database::Impl::prepare(DbNode &n, const fs::path &file) const
{
    checkRadii(n, components.size(), file);
    if (!n.kids)
        return;
    prepare(*n.kids, n.centre, n.isLeaf(), file);
    if (n.componentRadii.empty() && n.href.empty())
        fitComponentRadii(n);
}

void Database::Impl::reindex(DbNode &n) const
{
    index(*this, *n.kids, n.centre, n.isLeaf());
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
    fitComponentRadii(n);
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
    siblings.insert(siblings.begin() + std::ptrdiff_t(rowOf(*parent.kids, &n)) + 1, std::move(sibling));
    reindex(chain, level - 1);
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
        if (n->componentRadii.size() == parts)
            growComponentRadii(*this, n->centre.data(), entry.descriptor.data(), n->componentRadii.data(), share);
        if (level == 0)
            continue;
        // the parent's copies of the radius and the radii
        Kids &up = *chain[level - 1]->kids;
        const std::size_t i = rowOf(up, n);
        up.search.radii()[i] = n->radius;
        if (n->componentRadii.size() == parts)
            std::copy(n->componentRadii.begin(), n->componentRadii.end(), up.search.componentRadii() + i * parts);
    }
    DbNode &leaf = *chain.back();
    leaf.kids->entries.push_back(std::move(entry));
    reindex(chain, chain.size() - 1);
    if (int(leaf.kids->entries.size()) > header.options.leafCapacity)
        split(chain, chain.size() - 1);
}

void Database::Impl::insert(DatabaseEntry entry, DatabaseUndoState *undo)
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
    std::vector<DbNode *> chain = insertionChain(entry.descriptor);
    remember(undo, chain);
    markDirty(chain);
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

void Database::Impl::removeAt(EntryLocation &where, DatabaseUndoState *undo)
{
    markDirty(where.chain);
    namesDirty = true;
    DbNode &leaf = *where.chain.back();
    names.erase(leaf.kids->entries[where.index].name);
    leaf.kids->entries.erase(leaf.kids->entries.begin() + std::ptrdiff_t(where.index));
    reindex(where.chain, where.chain.size() - 1);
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
        const auto at = siblings.begin() + std::ptrdiff_t(rowOf(*where.chain[level - 1]->kids, n));
        if (undo)
            undo->detached.push_back(std::move(*at));
        siblings.erase(at);
        reindex(where.chain, level - 1);
    }
    if (root && root->count == 0) {
        if (undo)
            undo->detached.push_back(std::move(root));
        root.reset();
    }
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
