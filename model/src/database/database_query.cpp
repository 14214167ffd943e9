// k-nearest-neighbour search of a database: best-first branch and bound over the metric tree, and
// the linear scan it is compared with.
#include "database/database_impl.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <functional>
#include <queue>
#include <span>
#include <stdexcept>

namespace gw::model {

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

/// The sum over components of max(0, x_c - share r_c): what each component lies past that share of
/// its radius.
double beyond(std::span<const double> x, const float *radii, double share)
{
    double sum = 0;
    for (std::size_t c = 0; c < x.size(); ++c)
        sum += std::max(0.0, x[c] - share * double(radii[c]));
    return sum;
}

QueryResult finish(
    const Database::Impl &impl, const float *query, Best best, const std::vector<Step> &arena, QueryStats stats)
{
    std::sort(best.heap.begin(), best.heap.end(), nearer);
    QueryResult r;
    r.stats = stats;
    for (const Candidate &c : best.heap) {
        NodePath path;
        for (int s = c.step; s > 0; s = arena[std::size_t(s)].parent)
            path.push_back(arena[std::size_t(s)].child);
        std::reverse(path.begin(), path.end());
        const std::span<const float> q(query, std::size_t(impl.dims));
        r.hits.push_back({ *c.entry, c.distance,
            componentDistances(q, c.entry->descriptor, impl.header.weights, impl.components), std::move(path) });
    }
    return r;
}

} // namespace

static void checkQuery(const Database::Impl &impl, const std::vector<float> &d, const QueryOptions &o)
{
    if (int(d.size()) != impl.dims)
        throw std::invalid_argument(
            "query descriptor: expected " + std::to_string(impl.dims) + " values, got " + std::to_string(d.size()));
    if (o.k < 1)
        throw std::invalid_argument("k must be at least 1");
    if (!(o.epsilon >= 0) || !std::isfinite(o.epsilon))
        throw std::invalid_argument("epsilon must be a number not below 0");
    if (o.maxLeaves < 0)
        throw std::invalid_argument("maxLeaves must not be negative");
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
    // Nodes are taken in order of d - r / 2 (d from the query to the centre, r the radius), not of
    // the lower bound d - r that prunes them: the bound is 0 for every ball that holds the query,
    // and among those the neighbours are in the balls whose centres are near. The answer is the
    // same; a budget of leaves finds more of it (docs/architecture.md: recall@5 of 16 leaves at 1e6
    // entries 0.92, against 0.62 in order of d - r, before the per-component bounds). A leaf whose
    // radii per component are known is taken in order of the sum of max(0, d_c - r_c / 2): 16
    // leaves at 1e6 then find 0.959 rather than 0.945, 8 leaves 0.883 rather than 0.822.
    constexpr double kRadiusShare = 0.5;
    // The per-component bounds add up distances summed in float: they are held this far (relative
    // to the distances they come from) below what they bound, so rounding never prunes a winner.
    constexpr double kSlack = 1e-5;
    struct Item {
        double bound;
        double centreDistance; ///< from the query to the node's centre
        DbNode *node;
        const std::byte *block; ///< an inline node's, from its parent's row (null: through the node)
        int height;
        int step;
        std::size_t shares; ///< where the query's distances to its centre per component are in `seen`
        double priority;    ///< d - kRadiusShare r, or its sum over the components
        bool operator<(const Item &o) const { return priority > o.priority; } // a min-heap
    };
    std::priority_queue<Item> frontier;
    // Approximate: bounds count 1 + epsilon times as far, so branches that could improve the answer
    // by less than that factor are left out.
    const double stretch = 1.0 + options.epsilon;
    int leaves = 0; ///< searched so far, for the budget
    const std::size_t parts = impl.components.size();
    std::vector<double> share(parts); ///< a child's distance per component
    std::vector<double> here(parts);  ///< the node's, while its children are looked at
    std::vector<double> gap(parts);   ///< |d_c(q, centre) - d_c(child, centre)| of a child
    std::vector<double> seen;         ///< the shares of the nodes in the frontier, a row each
    ++stats.distances;
    const double d0 = impl.distance(q.data(), impl.root->centre.data(), share);
    seen.insert(seen.end(), share.begin(), share.end());
    frontier.push(
        { std::max(0.0, d0 - impl.root->radius), d0, impl.root.get(), nullptr, impl.root->height, 0, 0, 0.0 });
    while (!frontier.empty()) {
        const Item item = frontier.top();
        frontier.pop();
        if (item.bound * stretch > best.worst())
            continue; // it cannot beat the k-th best (by more than the factor); others may
        if (options.maxLeaves > 0 && leaves >= options.maxLeaves && best.heap.size() == best.k)
            break; // the budget is spent
        // An inline node's block belongs to its file's, which a search reaches (and holds) first:
        // only an external node's kids need holding against eviction. An inline node's block comes
        // from its parent's row, so neither its node nor its kids is read: one cache miss a node
        // less (docs/architecture.md, 20 December 2026; prefetching the next node's block, a queued
        // child's, or a leaf's keys before their distances, gave 0-3 % and was left out).
        assert(!item.block || item.block == item.node->kids->search.data());
        const std::byte *block = item.block;
        if (!block) {
            const Kids *inMemory = item.node->href.empty() ? item.node->kids.get() : nullptr;
            if (!inMemory) {
                held.push_back(impl.kids(*item.node, &stats));
                inMemory = held.back().get();
            }
            block = inMemory->search.data();
        }
        const BlockView b(block, std::size_t(impl.dims), parts);
        ++stats.visitedNodes;
        const double dq = item.centreDistance;
        if (item.height == 0) {
            ++leaves;
            const float *key = b.keys();
            const double *mine = seen.data() + item.shares;
            const float *theirs = b.shares();
            for (std::size_t i = 0; i < b.items(); ++i, key += impl.dims, theirs += parts) {
                // |d(q,c) - d(e,c)| <= d(q,e): skip what cannot beat the k-th best
                if (std::abs(dq - b.centreDistances()[i]) * stretch > best.worst())
                    continue;
                // the same per component, summed, less what float sums may be off by
                double low = 0;
                for (std::size_t c = 0; c < parts; ++c)
                    low += std::abs(mine[c] - double(theirs[c]));
                if ((low - kSlack * (dq + b.centreDistances()[i])) * stretch > best.worst())
                    continue;
                const DatabaseEntry &e = b.header().entries[i];
                if (!hasType(e, options.type))
                    continue;
                ++stats.distances;
                best.offer({ impl.distance(q.data(), key, best.worst()), &e, item.step });
            }
        } else {
            // the query's distances to this node's centre per component (`seen` grows below)
            std::copy_n(seen.begin() + std::ptrdiff_t(item.shares), parts, here.begin());
            const float *centre = b.keys();
            const float *theirs = b.shares();
            for (std::size_t i = 0; i < b.items(); ++i, centre += impl.dims, theirs += parts) {
                const double radius = b.radii()[i];
                if ((std::abs(dq - b.centreDistances()[i]) - radius) * stretch > best.worst())
                    continue;
                // the same per component, from the child's centre's distances to this one's: less the
                // radius, or less each component's radius, it bounds every entry of the child before
                // the child's distance is computed
                const float *row = b.componentRadii() + i * parts;
                const bool rows = row[0] >= 0;
                double low = 0;
                for (std::size_t c = 0; c < parts; ++c)
                    low += gap[c] = std::abs(here[c] - double(theirs[c]));
                const double pivot = std::max(low - radius, rows ? beyond(gap, row, 1.0) : 0.0)
                    - kSlack * (dq + b.centreDistances()[i] + radius);
                if (pivot * stretch > best.worst())
                    continue;
                ++stats.distances;
                // past worst / stretch + radius the child is pruned, so the sum may stop there
                const double d = impl.distance(q.data(), centre, share, best.worst() / stretch + radius);
                double bound = std::max(0.0, d - radius);
                if (rows && bound * stretch <= best.worst())
                    bound = std::max(bound, beyond(share, row, 1.0) - kSlack * (d + radius));
                if (bound * stretch <= best.worst()) {
                    // with its radii per component, the same share of each, summed
                    const double priority = rows ? beyond(share, row, kRadiusShare) : d - kRadiusShare * radius;
                    arena.push_back({ item.step, int(i) });
                    const std::size_t at = seen.size();
                    seen.insert(seen.end(), share.begin(), share.end());
                    frontier.push({ bound, d, b.nodes()[i], b.children()[i], item.height - 1, int(arena.size()) - 1, at,
                        priority });
                }
            }
        }
    }
    return finish(impl, q.data(), std::move(best), arena, stats);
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
        const float *key = k.search.keys();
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
    return finish(impl, q.data(), std::move(best), arena, stats);
}

} // namespace gw::model
