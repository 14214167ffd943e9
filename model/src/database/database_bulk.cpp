// Bulk loading: the metric tree built top-down from all of its entries at once, instead of one
// insertion at a time. Insertion splits full nodes in half, so an inserted tree runs half full and
// its balls overlap; here every node is cut from the entries below it by balanced 2-means
// bisections, leaves are full, and each radius is the exact covering radius of its entries.
#include "database/database_impl.h"

#include <algorithm>
#include <cstdint>
#include <span>

namespace gw::model {

namespace {

class BulkBuilder {
public:
    BulkBuilder(Database::Impl &impl, std::vector<DatabaseEntry> &entries)
        : m_impl(impl)
        , m_entries(entries)
        , m_dims(std::size_t(impl.dims))
    {
    }

    std::unique_ptr<DbNode> build(std::span<std::uint32_t> items, int height)
    {
        auto node = std::make_unique<DbNode>();
        node->height = height;
        node->kids = std::make_shared<Kids>();
        if (height == 0) {
            for (std::uint32_t i : items)
                node->kids->entries.push_back(std::move(m_entries[i]));
            m_impl.refit(*node);
            return node;
        }
        const std::size_t capacity = subtreeCapacity(height - 1);
        const std::size_t parts = (items.size() + capacity - 1) / capacity;
        std::vector<std::span<std::uint32_t>> groups;
        partition(items, parts, groups);
        for (std::span<std::uint32_t> g : groups)
            node->kids->children.push_back(build(g, height - 1));
        m_impl.refit(*node);
        // refit bounds the radius through the children's balls; the entries themselves give a
        // tighter one (their descriptors are moved into the leaves, but stay readable there).
        double r = 0;
        forEachEntry(*node, [&](const DatabaseEntry &e) {
            r = std::max(r, m_impl.distance(node->centre.data(), e.descriptor.data()));
        });
        node->radius = std::min(node->radius, coveringRadius(r));
        return node;
    }

    /// The entries a full subtree of this height holds.
    std::size_t subtreeCapacity(int height) const
    {
        std::size_t c = std::size_t(m_impl.header.options.leafCapacity);
        for (int h = 0; h < height; ++h)
            c *= std::size_t(m_impl.header.options.nodeCapacity);
        return c;
    }

private:
    const float *key(std::uint32_t i) const { return m_entries[i].descriptor.data(); }

    template <typename F> static void forEachEntry(const DbNode &n, F &&f)
    {
        if (n.isLeaf())
            for (const DatabaseEntry &e : n.kids->entries)
                f(e);
        else
            for (const auto &c : n.kids->children)
                forEachEntry(*c, f);
    }

    std::vector<float> centroid(std::span<const std::uint32_t> items) const
    {
        std::vector<double> sum(m_dims, 0.0);
        for (std::uint32_t i : items)
            for (std::size_t d = 0; d < m_dims; ++d)
                sum[d] += key(i)[d];
        std::vector<float> c(m_dims);
        for (std::size_t d = 0; d < m_dims; ++d)
            c[d] = float(sum[d] / double(std::max<std::size_t>(items.size(), 1)));
        return c;
    }

    std::uint32_t farthest(std::span<const std::uint32_t> items, const float *from) const
    {
        std::uint32_t best = items[0];
        double bestD = -1;
        for (std::uint32_t i : items) {
            const double d = m_impl.distance(from, key(i));
            if (d > bestD) {
                bestD = d;
                best = i;
            }
        }
        return best;
    }

    /// Reorders items so the first `left` are the side nearer seed a and the rest nearer b, by the
    /// difference of their distances, cut where the counts say; the seeds are then moved to the two
    /// sides' centroids and the cut is made again (balanced 2-means).
    void bisect(std::span<std::uint32_t> items, std::size_t left)
    {
        const std::uint32_t far1 = farthest(items, centroid(items).data());
        const std::uint32_t far2 = farthest(items, key(far1));
        std::vector<float> a(key(far1), key(far1) + m_dims), b(key(far2), key(far2) + m_dims);
        std::vector<std::pair<double, std::uint32_t>> order(items.size());
        for (int round = 0; round < 3; ++round) {
            for (std::size_t j = 0; j < items.size(); ++j)
                order[j]
                    = { m_impl.distance(key(items[j]), a.data()) - m_impl.distance(key(items[j]), b.data()), items[j] };
            // pairs compare by index on ties, so the cut is the same on every machine
            std::nth_element(order.begin(), order.begin() + std::ptrdiff_t(left), order.end());
            for (std::size_t j = 0; j < items.size(); ++j)
                items[j] = order[j].second;
            if (round < 2) {
                a = centroid(items.first(left));
                b = centroid(items.subspan(left));
            }
        }
    }

    void partition(std::span<std::uint32_t> items, std::size_t parts, std::vector<std::span<std::uint32_t>> &out)
    {
        if (parts <= 1 || items.size() < 2) {
            out.push_back(items);
            return;
        }
        const std::size_t leftParts = parts / 2;
        const std::size_t left = items.size() * leftParts / parts;
        bisect(items, left);
        partition(items.first(left), leftParts, out);
        partition(items.subspan(left), parts - leftParts, out);
    }

    Database::Impl &m_impl;
    std::vector<DatabaseEntry> &m_entries;
    std::size_t m_dims;
};

} // namespace

void Database::Impl::bulkLoad(std::vector<DatabaseEntry> entries)
{
    if (root)
        throw std::logic_error("bulkLoad needs an empty database");
    if (entries.empty())
        return;
    BulkBuilder builder(*this, entries);
    int height = 0;
    while (builder.subtreeCapacity(height) < entries.size())
        ++height;
    std::vector<std::uint32_t> items(entries.size());
    for (std::uint32_t i = 0; i < items.size(); ++i)
        items[i] = i;
    for (const DatabaseEntry &e : entries)
        names.insert(e.name);
    root = builder.build(items, height);
    rootDirty = true;
    namesDirty = true;
}

} // namespace gw::model
