// The database's edits (add, add a grasp, set the grasps, rename, remove, move), each of which can
// keep what it changed in a DatabaseUndo, and the undo that puts it back exactly: the same node
// objects, in the same order, with the same centres, radii and entries.
#include "database/database_impl.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

namespace gw::model {

DatabaseUndo::DatabaseUndo() = default;
DatabaseUndo::~DatabaseUndo() = default;
DatabaseUndo::DatabaseUndo(DatabaseUndo &&) noexcept = default;
DatabaseUndo &DatabaseUndo::operator=(DatabaseUndo &&) noexcept = default;

namespace {

void checkEntry(const Database::Impl &impl, const DatabaseEntry &e)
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

EntryLocation located(Database::Impl &impl, const std::string &name)
{
    auto where = impl.locate(name);
    if (!where)
        throw std::invalid_argument("the database has no entry '" + name + "'");
    return *where;
}

/// One edit under the write lock: its undo state from the start, handed to `out` (with the edit
/// counts) only when the edit got to the end.
class Edit {
public:
    Edit(Database::Impl &impl, std::unique_ptr<DatabaseUndoState> *slot)
        : m_impl(impl)
        , m_slot(slot)
    {
        if (slot) {
            m_state = std::make_unique<DatabaseUndoState>();
            m_state->owner = &impl;
            m_state->root = impl.root.get();
            m_state->before = impl.edits;
        }
    }
    DatabaseUndoState *state() const { return m_state.get(); }
    void done()
    {
        ++m_impl.edits;
        if (m_state) {
            m_state->after = m_impl.edits;
            *m_slot = std::move(m_state);
        }
    }

private:
    Database::Impl &m_impl;
    std::unique_ptr<DatabaseUndoState> *m_slot;
    std::unique_ptr<DatabaseUndoState> m_state;
};

/// An edit of one entry's grasps in place (the tree keeps its shape).
void changeGrasps(Database::Impl &impl, const std::string &entryName, std::unique_ptr<DatabaseUndoState> *undo,
    const std::function<void(std::vector<Grasp> &)> &change)
{
    WriteLock lock(impl);
    EditScope scope{ impl };
    EntryLocation where = located(impl, entryName);
    Edit edit(impl, undo);
    impl.remember(edit.state(), where.chain);
    impl.markDirty(where.chain);
    change(where.chain.back()->kids->entries[where.index].grasps);
    edit.done();
}

} // namespace

void Database::add(DatabaseEntry entry, DatabaseUndo *undo)
{
    checkEntry(*m_impl, entry);
    WriteLock lock(*m_impl);
    EditScope scope{ *m_impl };
    if (m_impl->nameInUse(entry.name))
        throw std::invalid_argument("the database has an entry '" + entry.name + "' already");
    Edit edit(*m_impl, undo ? &undo->d : nullptr);
    m_impl->insert(std::move(entry), edit.state());
    edit.done();
}

void Database::addGrasp(const std::string &entryName, Grasp grasp, DatabaseUndo *undo)
{
    changeGrasps(*m_impl, entryName, undo ? &undo->d : nullptr,
        [&](std::vector<Grasp> &grasps) { grasps.push_back(std::move(grasp)); });
}

void Database::setGrasps(const std::string &entryName, std::vector<Grasp> grasps, DatabaseUndo *undo)
{
    changeGrasps(*m_impl, entryName, undo ? &undo->d : nullptr, [&](std::vector<Grasp> &g) { g = std::move(grasps); });
}

void Database::rename(const std::string &from, const std::string &to, DatabaseUndo *undo)
{
    if (to.empty())
        throw std::invalid_argument("an entry needs a name");
    WriteLock lock(*m_impl);
    EditScope scope{ *m_impl };
    if (from != to && m_impl->nameInUse(to))
        throw std::invalid_argument("the database has an entry '" + to + "' already");
    EntryLocation where = located(*m_impl, from);
    Edit edit(*m_impl, undo ? &undo->d : nullptr);
    m_impl->remember(edit.state(), where.chain);
    m_impl->markDirty(where.chain);
    where.chain.back()->kids->entries[where.index].name = to;
    m_impl->noteName(where.chain, to);
    if (m_impl->namesComplete) {
        m_impl->names.erase(from);
        m_impl->names.insert(to);
    }
    edit.done();
}

void Database::remove(const std::string &entryName, DatabaseUndo *undo)
{
    WriteLock lock(*m_impl);
    EditScope scope{ *m_impl };
    EntryLocation where = located(*m_impl, entryName);
    Edit edit(*m_impl, undo ? &undo->d : nullptr);
    m_impl->remember(edit.state(), where.chain);
    m_impl->removeAt(where, edit.state());
    edit.done();
}

void Database::move(const std::string &entryName, const NodePath &leaf, DatabaseUndo *undo)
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
    Edit edit(*m_impl, undo ? &undo->d : nullptr);
    if (where.chain.back() != target.back()) {
        m_impl->remember(edit.state(), where.chain);
        m_impl->remember(edit.state(), target);
        DatabaseEntry entry = where.chain.back()->kids->entries[where.index];
        m_impl->removeAt(where, edit.state());
        if (m_impl->namesComplete)
            m_impl->names.insert(entry.name);
        m_impl->markDirty(target);
        m_impl->insertInto(std::move(target), std::move(entry));
    }
    edit.done();
}

bool Database::owns(const DatabaseUndo &edit) const
{
    return edit.d && edit.d->owner == m_impl.get();
}

void Database::undo(DatabaseUndo &&edit)
{
    if (!edit.d)
        return;
    WriteLock lock(*m_impl);
    EditScope scope{ *m_impl };
    if (edit.d->owner != m_impl.get())
        throw std::logic_error("cannot undo an edit of another database");
    if (edit.d->after != m_impl->edits)
        throw std::logic_error("cannot undo an edit of the database that is not its last one");
    m_impl->restore(*edit.d);
    edit.d.reset();
}

// ---- keeping and putting back -------------------------------------------------------------------

std::vector<DbNode *> Database::Impl::insertionChain(const std::vector<float> &descriptor)
{
    if (!root)
        return {};
    // Descend to the child that covers the entry at the least distance, else the one whose radius
    // must grow least (the M-tree's rule).
    std::vector<DbNode *> chain{ root.get() };
    noEvict = true;
    while (!chain.back()->isLeaf()) {
        const Kids &k = *kids(*chain.back());
        DbNode *best = nullptr;
        double bestCover = INFINITY, bestGrow = INFINITY;
        for (const auto &c : k.children) {
            const double d = distance(c->centre.data(), descriptor.data());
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
    kids(*chain.back());
    return chain;
}

void Database::Impl::remember(DatabaseUndoState *undo, const std::vector<DbNode *> &chain)
{
    if (!undo)
        return;
    for (DbNode *n : chain) {
        if (std::any_of(undo->nodes.begin(), undo->nodes.end(), [n](const auto &s) { return s.node == n; }))
            continue;
        DatabaseUndoState::Saved s;
        s.node = n;
        s.centre = n->centre;
        s.componentRadii = n->componentRadii;
        s.radius = n->radius;
        s.count = n->count;
        s.family = n->family;
        s.shape = n->shape;
        s.minSize = n->minSize;
        s.maxSize = n->maxSize;
        const Kids &k = *kids(*n);
        if (n->isLeaf())
            s.entries = k.entries;
        else
            for (const auto &c : k.children)
                s.children.push_back(c.get());
        undo->nodes.push_back(std::move(s));
    }
}

namespace {

/// Database::Impl::restore in its steps.
class Restore {
public:
    Restore(Database::Impl &impl, DatabaseUndoState &undo)
        : m_impl(impl)
        , m_undo(undo)
    {
        for (const auto &s : undo.nodes) {
            m_touched.insert(s.node);
            m_original.insert(s.node);
            m_original.insert(s.children.begin(), s.children.end());
        }
        if (undo.root)
            m_original.insert(undo.root); // an edit that changed nothing touched no node, the root neither
        for (const auto &d : undo.detached)
            m_detached.insert(d.get());
    }

    /// Whether the edit may have moved the children of `n`: it touched it or made it (a split's
    /// sibling). The nodes it did not touch keep their children.
    bool opened(DbNode *n) const { return m_touched.count(n) || !m_original.count(n); }

    /// Without changing anything, that every node to put back is there to be put back: below the
    /// root or among the nodes the edit took out.
    void check() const
    {
        std::unordered_set<DbNode *> reach;
        std::vector<DbNode *> open;
        if (m_impl.root)
            open.push_back(m_impl.root.get());
        for (const auto &d : m_undo.detached)
            open.push_back(d.get());
        while (!open.empty()) {
            DbNode *n = open.back();
            open.pop_back();
            reach.insert(n);
            if (opened(n))
                for (const auto &c : m_impl.kids(*n)->children)
                    open.push_back(c.get());
        }
        bool whole = !m_undo.root || reach.count(m_undo.root);
        for (const auto &s : m_undo.nodes)
            for (DbNode *c : s.children)
                whole = whole && reach.count(c);
        if (!whole)
            throw std::logic_error("database undo: a node the edit touched is no longer in the tree");
    }

    /// Every node the edit may have moved, out of the tree into the pool: the root, what the edit
    /// took out, and the children of the nodes it opened.
    void takeOut()
    {
        std::vector<DbNode *> open;
        auto take = [&](std::unique_ptr<DbNode> n) {
            DbNode *p = n.get();
            if (!m_original.count(p))
                m_made.push_back(p);
            m_pool[p] = std::move(n);
            open.push_back(p);
        };
        if (m_impl.root)
            take(std::move(m_impl.root));
        for (auto &d : m_undo.detached)
            take(std::move(d));
        m_undo.detached.clear();
        while (!open.empty()) {
            DbNode *n = open.back();
            open.pop_back();
            if (!opened(n))
                continue;
            const std::shared_ptr<Kids> k = m_impl.kids(*n);
            if (m_impl.namesComplete)
                for (const DatabaseEntry &e : k->entries)
                    m_impl.names.erase(e.name);
            for (auto &c : k->children)
                take(std::move(c));
            k->children.clear();
        }
    }

    /// The touched nodes as they were, each with kids of its own again, and the root.
    void putBack()
    {
        for (auto &s : m_undo.nodes) {
            DbNode &n = *s.node;
            n.centre = std::move(s.centre);
            n.componentRadii = std::move(s.componentRadii);
            n.radius = s.radius;
            n.count = s.count;
            n.family = std::move(s.family);
            n.shape = std::move(s.shape);
            n.minSize = s.minSize;
            n.maxSize = s.maxSize;
            auto k = std::make_shared<Kids>();
            if (n.isLeaf()) {
                k->entries = std::move(s.entries);
                if (m_impl.namesComplete)
                    for (const DatabaseEntry &e : k->entries)
                        m_impl.names.insert(e.name);
            } else {
                for (DbNode *c : s.children)
                    k->children.push_back(fromPool(c));
            }
            std::lock_guard lock(m_impl.cacheMutex);
            if (!n.href.empty()) {
                const std::size_t now = estimateBytes(*k);
                const std::size_t counted = m_detached.count(&n) ? 0 : n.bytes; // removal uncounted it
                m_impl.bytesUsed = m_impl.bytesUsed - std::min(m_impl.bytesUsed, counted) + now;
                n.bytes = now;
                std::erase(m_impl.orphanFiles, n.href);
            }
            n.kids = std::move(k);
            m_restored.push_back(&n);
        }
        if (m_undo.root)
            m_impl.root = fromPool(m_undo.root);
    }

    /// What is left the edit made (a split's sibling, a new root): it goes, with its file if a
    /// save has given it one.
    void discardMade()
    {
        std::lock_guard lock(m_impl.cacheMutex);
        for (DbNode *n : m_made) {
            auto at = m_pool.find(n);
            if (at == m_pool.end())
                continue;
            if (!n->href.empty())
                m_impl.orphanFiles.push_back(n->href);
            if (n->inLru)
                m_impl.lru.erase(n->lru);
            m_impl.bytesUsed -= std::min(m_impl.bytesUsed, n->bytes);
            m_pool.erase(at);
        }
    }

    /// The nodes put back, from the leaves up.
    std::vector<DbNode *> restored() const
    {
        std::vector<DbNode *> out = m_restored;
        std::sort(out.begin(), out.end(), [](const DbNode *a, const DbNode *b) { return a->height < b->height; });
        return out;
    }

private:
    std::unique_ptr<DbNode> fromPool(DbNode *n)
    {
        auto at = m_pool.find(n);
        if (at == m_pool.end()) // check() made sure of it
            throw std::logic_error("database undo: a node the edit touched is missing");
        std::unique_ptr<DbNode> out = std::move(at->second);
        m_pool.erase(at);
        return out;
    }

    Database::Impl &m_impl;
    DatabaseUndoState &m_undo;
    std::unordered_set<DbNode *> m_touched, m_original, m_detached;
    std::unordered_map<DbNode *, std::unique_ptr<DbNode>> m_pool;
    std::vector<DbNode *> m_made, m_restored;
};

} // namespace

void Database::Impl::restore(DatabaseUndoState &undo)
{
    noEvict = true;
    Restore r(*this, undo);
    r.check();
    r.takeOut();
    r.putBack();
    r.discardMade();
    // Search blocks from the leaves up (a branch's rows point at its inline children's blocks),
    // and the name filters of the files that got their names back.
    const std::vector<DbNode *> chain = r.restored();
    for (DbNode *n : chain) {
        reindex(*n);
        refreshNameFilter(*n);
    }
    markDirty(chain);
    namesDirty = true;
    edits = undo.before;
}

} // namespace gw::model
