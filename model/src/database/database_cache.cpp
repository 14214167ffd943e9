// The cache of loaded subtrees: a node's kids loaded from its file when a search or the browser
// enters it, an LRU list of the clean ones within a byte budget, and the dirty ones pinned until saved.
#include "database/database_impl.h"

#include "model/core/errors.h"

namespace gw::model {

namespace fs = std::filesystem;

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
    prepare(*parsed.kids, n.centre, false, file);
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

} // namespace gw::model
