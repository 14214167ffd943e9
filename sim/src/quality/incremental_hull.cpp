#include "quality/incremental_hull.h"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <algorithm>
#include <csetjmp>
#include <cstdio>
#include <limits>
#include <unordered_map>

namespace gw::sim {

struct IncrementalHull::Context {
    qhT qh;
    FILE *quiet = nullptr;
    bool started = false;
};

namespace {

/// qh_addpoint reports errors by longjmp to qh->errexit; this frame holds nothing to destroy.
bool addPoint(qhT *qh, pointT *point, facetT *facet)
{
    if (setjmp(qh->errexit)) {
        qh->NOerrexit = True;
        return false;
    }
    qh->NOerrexit = False;
    const bool done = qh_addpoint(qh, point, facet, False);
    qh->NOerrexit = True;
    return done;
}

/// The same for a point anywhere: added when it lies outside the hull, else dropped.
bool addAnywhere(qhT *qh, pointT *point)
{
    if (setjmp(qh->errexit)) {
        qh->NOerrexit = True;
        return false;
    }
    qh->NOerrexit = False;
    realT distance = 0.0;
    boolT outside = False;
    facetT *facet = qh_findbestfacet(qh, point, !qh_ALL, &distance, &outside);
    const bool done = !outside || qh_addpoint(qh, point, facet, False);
    qh->NOerrexit = True;
    return done;
}

/// Seven of the points that span 6-D, each the furthest from the affine hull of those before it;
/// fewer when they do not span.
std::vector<std::size_t> simplex(const std::vector<Vector6> &points)
{
    std::vector<std::size_t> chosen{ 0 };
    Eigen::Matrix<double, 6, 6> basis; // orthonormal columns, the first chosen.size() - 1 of them
    double scale = 0.0;
    for (const Vector6 &p : points)
        scale = std::max(scale, (p - points[0]).norm());
    while (chosen.size() < 7) {
        const Eigen::Index d = static_cast<Eigen::Index>(chosen.size()) - 1;
        std::size_t best = 0;
        double bestNorm = 0.0;
        Vector6 bestResidual = Vector6::Zero();
        for (std::size_t i = 1; i < points.size(); ++i) {
            Vector6 r = points[i] - points[0];
            r -= basis.leftCols(d) * (basis.leftCols(d).transpose() * r);
            if (r.norm() > bestNorm) {
                bestNorm = r.norm();
                best = i;
                bestResidual = r;
            }
        }
        if (!(bestNorm > 1e-9 * scale))
            break;
        basis.col(d) = bestResidual / bestNorm;
        chosen.push_back(best);
    }
    return chosen;
}

IncrementalHull::Facet facetOf(facetT *facet)
{
    IncrementalHull::Facet f;
    for (int i = 0; i < 6; ++i)
        f.normal[i] = facet->normal[i];
    f.offset = -facet->offset;
    f.handle = facet;
    return f;
}

} // namespace

IncrementalHull::IncrementalHull(bool merge)
    : m_qh(std::make_unique<Context>())
    , m_merge(merge)
{
}

IncrementalHull::~IncrementalHull()
{
    reset();
    if (m_qh->quiet)
        std::fclose(m_qh->quiet);
}

void IncrementalHull::reset()
{
    if (m_qh->started) {
        qhT *qh = &m_qh->qh;
        qh_freeqhull(qh, !qh_ALL);
        int curlong = 0, totlong = 0;
        qh_memfreeshort(qh, &curlong, &totlong);
    }
    m_qh->started = false;
    m_valid = false;
    m_added.clear();
    m_order.clear();
}

bool IncrementalHull::build(const std::vector<Vector6> &points)
{
    reset();
    // qh_new_qhull on a simplex and qh_addpoint for the rest: on these small sets it is about
    // half the time of qh_new_qhull on all of them.
    const std::vector<std::size_t> first = simplex(points);
    if (first.size() < 7)
        return false;
    m_initial.resize(6 * first.size());
    m_order.assign(points.size(), nullptr);
    for (std::size_t p = 0; p < first.size(); ++p) {
        std::copy(points[first[p]].data(), points[first[p]].data() + 6, m_initial.begin() + 6 * p);
        m_order[first[p]] = m_initial.data() + 6 * p;
    }
    // qhull reports degenerate inputs on its error stream; they are an answer here, not noise.
    if (!m_qh->quiet)
        m_qh->quiet = std::fopen("/dev/null", "w");
    qhT *qh = &m_qh->qh;
    qh_zero(qh, m_qh->quiet);
    m_qh->started = true;
    char merging[] = "qhull", exact[] = "qhull Q0";
    m_valid = qh_new_qhull(qh, 6, static_cast<int>(first.size()), m_initial.data(), False, m_merge ? merging : exact,
                  nullptr, m_qh->quiet)
        == 0;
    for (std::size_t p = 0; p < points.size() && m_valid; ++p) {
        if (std::find(first.begin(), first.end(), p) != first.end())
            continue;
        std::array<double, 6> &stored = m_added.emplace_back();
        std::copy(points[p].data(), points[p].data() + 6, stored.begin());
        m_order[p] = stored.data();
        m_valid = addAnywhere(qh, stored.data());
    }
    return m_valid;
}

bool IncrementalHull::add(const Vector6 &point, const Facet &beyond)
{
    if (!m_valid)
        return false;
    std::array<double, 6> &stored = m_added.emplace_back();
    std::copy(point.data(), point.data() + 6, stored.begin());
    m_order.push_back(stored.data());
    m_valid = addPoint(&m_qh->qh, stored.data(), static_cast<facetT *>(beyond.handle));
    return m_valid;
}

bool IncrementalHull::add(const Vector6 &point)
{
    if (!m_valid)
        return false;
    std::array<double, 6> &stored = m_added.emplace_back();
    std::copy(point.data(), point.data() + 6, stored.begin());
    m_order.push_back(stored.data());
    m_valid = addAnywhere(&m_qh->qh, stored.data());
    return m_valid;
}

IncrementalHull::Facet IncrementalHull::nearest() const
{
    qhT *qh = &m_qh->qh;
    facetT *best = nullptr;
    facetT *facet;
    FORALLfacets
    {
        if (!facet->visible && (!best || facet->offset > best->offset))
            best = facet;
    }
    return best ? facetOf(best) : Facet{};
}

std::vector<IncrementalHull::Facet> IncrementalHull::nearestFacets(double limit, std::size_t count) const
{
    qhT *qh = &m_qh->qh;
    // A max-heap of the `count` smallest offsets -facet->offset seen so far.
    std::vector<facetT *> heap;
    const auto further = [](const facetT *a, const facetT *b) { return a->offset > b->offset; };
    facetT *facet;
    FORALLfacets
    {
        if (facet->visible || -facet->offset >= limit)
            continue;
        if (heap.size() < count) {
            heap.push_back(facet);
            std::push_heap(heap.begin(), heap.end(), further);
        } else if (facet->offset > heap.front()->offset) {
            std::pop_heap(heap.begin(), heap.end(), further);
            heap.back() = facet;
            std::push_heap(heap.begin(), heap.end(), further);
        }
    }
    std::sort_heap(heap.begin(), heap.end(), further);
    std::vector<Facet> found;
    for (facetT *f : heap)
        found.push_back(facetOf(f));
    return found;
}

std::vector<Vector6> IncrementalHull::vertices(const Facet &facet) const
{
    std::vector<Vector6> out;
    vertexT *vertex, **vertexp;
    FOREACHvertex_(static_cast<facetT *>(facet.handle)->vertices)
    {
        out.push_back(Eigen::Map<const Vector6>(vertex->point));
    }
    return out;
}

std::vector<std::array<int, 6>> IncrementalHull::facets() const
{
    std::unordered_map<const double *, int> index;
    for (std::size_t i = 0; i < m_order.size(); ++i)
        index[m_order[i]] = static_cast<int>(i);
    std::vector<std::array<int, 6>> out;
    qhT *qh = &m_qh->qh;
    facetT *facet;
    FORALLfacets
    {
        if (facet->visible)
            continue;
        if (!facet->simplicial || qh_setsize(qh, facet->vertices) != 6)
            return {};
        std::array<int, 6> &f = out.emplace_back();
        int k = 0;
        vertexT *vertex, **vertexp;
        FOREACHvertex_(facet->vertices)
        {
            const auto found = index.find(vertex->point);
            if (found == index.end())
                return {};
            f[k++] = found->second;
        }
    }
    return out;
}

int IncrementalHull::facetCount() const
{
    return m_valid ? m_qh->qh.num_facets : 0;
}

} // namespace gw::sim
