#include "incremental_hull.h"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <algorithm>
#include <csetjmp>
#include <cstdio>
#include <limits>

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

IncrementalHull::IncrementalHull()
    : m_qh(std::make_unique<Context>())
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
}

bool IncrementalHull::build(const std::vector<Vector6> &points)
{
    reset();
    if (points.size() < 7)
        return false;
    m_initial.resize(6 * points.size());
    for (std::size_t p = 0; p < points.size(); ++p)
        std::copy(points[p].data(), points[p].data() + 6, m_initial.begin() + 6 * p);
    // qhull reports degenerate inputs on its error stream; they are an answer here, not noise.
    if (!m_qh->quiet)
        m_qh->quiet = std::fopen("/dev/null", "w");
    qhT *qh = &m_qh->qh;
    qh_zero(qh, m_qh->quiet);
    m_qh->started = true;
    char options[] = "qhull";
    m_valid = qh_new_qhull(qh, 6, static_cast<int>(points.size()), m_initial.data(), False,
                           options, nullptr, m_qh->quiet)
        == 0;
    return m_valid;
}

bool IncrementalHull::add(const Vector6 &point, const Facet &beyond)
{
    if (!m_valid)
        return false;
    std::array<double, 6> &stored = m_added.emplace_back();
    std::copy(point.data(), point.data() + 6, stored.begin());
    m_valid = addPoint(&m_qh->qh, stored.data(), static_cast<facetT *>(beyond.handle));
    return m_valid;
}

IncrementalHull::Facet IncrementalHull::nearest() const
{
    qhT *qh = &m_qh->qh;
    facetT *best = nullptr;
    facetT *facet;
    FORALLfacets {
        if (!facet->visible && (!best || facet->offset > best->offset))
            best = facet;
    }
    return best ? facetOf(best) : Facet{};
}

std::vector<IncrementalHull::Facet> IncrementalHull::nearestFacets(double limit,
                                                                   std::size_t count) const
{
    qhT *qh = &m_qh->qh;
    std::vector<Facet> found;
    facetT *facet;
    FORALLfacets {
        if (!facet->visible && -facet->offset < limit)
            found.push_back(facetOf(facet));
    }
    const auto byOffset = [](const Facet &a, const Facet &b) { return a.offset < b.offset; };
    if (found.size() > count) {
        std::nth_element(found.begin(), found.begin() + static_cast<std::ptrdiff_t>(count),
                         found.end(), byOffset);
        found.resize(count);
    }
    std::sort(found.begin(), found.end(), byOffset);
    return found;
}

std::vector<Vector6> IncrementalHull::vertices(const Facet &facet) const
{
    std::vector<Vector6> out;
    vertexT *vertex, **vertexp;
    FOREACHvertex_(static_cast<facetT *>(facet.handle)->vertices) {
        out.push_back(Eigen::Map<const Vector6>(vertex->point));
    }
    return out;
}

int IncrementalHull::facetCount() const
{
    return m_valid ? m_qh->qh.num_facets : 0;
}

} // namespace gw::sim
