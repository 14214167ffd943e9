#include "quality/epsilon.h"

#include "quality/convex_hull.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>

namespace gw::sim {

std::vector<Vector6> startDirections()
{
    std::vector<Vector6> d;
    for (int i = 0; i < 6; ++i)
        for (double s : { 1.0, -1.0 })
            d.push_back(s * Vector6::Unit(i));
    return d;
}

namespace {

/// A point of the inner hull and the direction whose support found it.
struct Found {
    Vector6 point;
    Vector6 direction;
};

bool contains(const std::vector<Found> &found, const Vector6 &p)
{
    return std::any_of(found.begin(), found.end(), [&](const Found &f) { return f.point == p; });
}

/// One search with a hull that merges facets or not (see IncrementalHull).
FacetSearch search(const SupportFunction &support, const std::vector<Vector6> &start, double tolerance, bool merge)
{
    FacetSearch result;
    std::vector<Found> found;
    double upper = std::numeric_limits<double>::infinity(); // smallest support value seen
    Vector6 p;
    const auto probe = [&](const Vector6 &u) {
        const Vector6 unit = u.normalized();
        const double h = support(unit, p);
        if (h < upper) {
            upper = h;
            result.normal = unit;
        }
        if (!contains(found, p))
            found.push_back({ p, unit });
    };
    for (const Vector6 &u : start)
        probe(u);
    for (const Vector6 &u : startDirections())
        probe(u);
    IncrementalHull hull(merge);
    // When those points do not span 6-D, the diagonals between two axes bring more.
    for (int round = 0; upper > 0.0; ++round) {
        std::vector<Vector6> points;
        for (const Found &f : found)
            points.push_back(f.point);
        if (hull.build(points))
            break;
        if (round == 1)
            return result;
        for (int i = 0; i < 6; ++i)
            for (int j = i + 1; j < 6; ++j)
                for (double s : { 1.0, -1.0 })
                    for (double t : { 1.0, -1.0 })
                        probe(s * Vector6::Unit(i) + t * Vector6::Unit(j));
    }
    if (upper <= 0.0) { // a direction along which no point passes the origin: it is not inside
        result.exact = true;
        return result;
    }
    double scale = 0.0;
    for (const Found &f : found)
        scale = std::max(scale, f.point.norm());
    const int limit = 4000; // far beyond what any grasp needs; a guard against a stalled hull
    for (int step = 0; step < limit; ++step) {
        // Once many points were needed (symmetric sets, L-infinity), more facets are cut at once:
        // finding the nearest facets is a pass over all of them.
        const std::size_t batch = 1 + static_cast<std::size_t>(result.added) / 8;
        const std::vector<IncrementalHull::Facet> nearest = batch == 1
            ? std::vector<IncrementalHull::Facet>{ hull.nearest() }
            : hull.nearestFacets(std::numeric_limits<double>::infinity(), batch);
        const IncrementalHull::Facet &facet = nearest.front();
        const double h = support(facet.normal, p);
        if (h < upper) {
            upper = h;
            result.normal = facet.normal;
        }
        const bool bounds = h <= facet.offset + tolerance * std::max(facet.offset, 0.0) + 1e-15 * scale;
        if (!bounds && upper > 0.0 && contains(found, p))
            return result; // qhull holds the point inside: its facets are not as exact as asked
        if (upper <= 0.0 || bounds) {
            result.exact = true;
            result.epsilon = std::max(0.0, upper);
            result.hullPoints = static_cast<int>(found.size());
            for (const Found &f : found)
                result.directions.push_back(f.direction);
            if (found.size() <= 64)
                result.facets = hull.facets();
            return result;
        }
        if (!hull.add(p, facet))
            return result;
        found.push_back({ p, facet.normal });
        ++result.added;
        for (std::size_t f = 1; f < nearest.size(); ++f) { // their handles are stale now
            const double g = support(nearest[f].normal, p);
            if (g < upper) {
                upper = g;
                result.normal = nearest[f].normal;
            }
            if (g <= nearest[f].offset + tolerance * std::max(nearest[f].offset, 0.0) + 1e-15 * scale
                || contains(found, p))
                continue;
            if (!hull.add(p))
                return result;
            found.push_back({ p, nearest[f].normal });
            ++result.added;
        }
    }
    return result;
}

/// The warm start's shortcut: the hull of the support points along `start` taken to have the
/// facets `facets` (from the hull of a nearby space), checked, without qhull. Exact when every
/// facet is a simplex that bounds all the points (then they are all of that hull's facets: each
/// ridge of one is a ridge of another) and the nearest also bounds the space.
FacetSearch reuseFacets(const SupportFunction &support, const std::vector<Vector6> &start,
    const std::vector<std::array<int, 6>> &facets, double tolerance)
{
    FacetSearch result;
    std::vector<Vector6> points(start.size());
    double upper = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < start.size(); ++i) {
        const double h = support(start[i].normalized(), points[i]);
        if (h < upper) {
            upper = h;
            result.normal = start[i].normalized();
        }
    }
    Vector6 centroid = Vector6::Zero();
    double scale = 0.0;
    for (const Vector6 &p : points) {
        centroid += p;
        scale = std::max(scale, p.norm());
    }
    centroid /= double(points.size());
    const double slack = 1e-13 * scale;
    double nearest = std::numeric_limits<double>::infinity();
    Vector6 normal;
    for (const std::array<int, 6> &f : facets) {
        // The facet's plane n . x = 1 through its 6 vertices; the origin inside puts it at 1 / |n|.
        Eigen::Matrix<double, 6, 6> vertices;
        for (int k = 0; k < 6; ++k) {
            if (f[k] < 0 || f[k] >= static_cast<int>(points.size()))
                return result;
            vertices.row(k) = points[f[k]].transpose();
        }
        const Eigen::PartialPivLU<Eigen::Matrix<double, 6, 6>> lu(vertices);
        const Vector6 n = lu.solve(Vector6::Ones());
        const double offset = 1.0 / n.norm();
        if (!n.allFinite() || !(n.dot(centroid) < 1.0) || !(offset > 1e-9 * scale))
            return result; // degenerate, or the origin is not inside
        const Vector6 unit = n * offset;
        for (const Vector6 &p : points)
            if (unit.dot(p) > offset + slack)
                return result; // not a facet any more: the hull changed its shape
        if (offset < nearest) {
            nearest = offset;
            normal = unit;
        }
    }
    if (!(nearest > 0.0))
        return result;
    Vector6 p;
    const double h = support(normal, p);
    upper = std::min(upper, h);
    if (h <= nearest + tolerance * nearest + 1e-15 * scale) {
        result.exact = true;
        result.epsilon = upper;
        result.normal = normal;
        result.hullPoints = static_cast<int>(points.size());
        result.directions = start;
        result.facets = facets;
    }
    return result;
}

} // namespace

FacetSearch searchNearestFacet(const SupportFunction &support, const std::vector<Vector6> &start,
    const std::vector<std::array<int, 6>> &startFacets, double tolerance)
{
    // When the last hull's shape has changed, its directions would only make the new one larger.
    const std::vector<Vector6> none;
    const std::vector<Vector6> *from = &start;
    if (!startFacets.empty()) {
        FacetSearch s = reuseFacets(support, start, startFacets, tolerance);
        if (s.exact)
            return s;
        from = &none;
    }
    FacetSearch s = search(support, *from, tolerance, false);
    return s.exact ? s : search(support, *from, tolerance, true);
}

SupportFunction supportL1(const Eigen::Matrix<double, 6, Eigen::Dynamic> &w)
{
    return [&w](const Vector6 &u, Vector6 &point) {
        Eigen::Index best = 0;
        const double h = (u.transpose() * w).maxCoeff(&best);
        point = w.col(best);
        return h;
    };
}

SupportFunction supportLinf(const Eigen::Matrix<double, 6, Eigen::Dynamic> &w, int k)
{
    return [&w, k](const Vector6 &u, Vector6 &point) {
        const Eigen::RowVectorXd along = u.transpose() * w;
        double h = 0.0;
        point.setZero();
        for (Eigen::Index i = 0; i < w.cols() / k; ++i) {
            Eigen::Index best = 0;
            const double most = along.segment(i * k, k).maxCoeff(&best);
            if (most > 0.0) { // else this contact's furthest point is 0: it pushes not at all
                h += most;
                point += w.col(i * k + best);
            }
        }
        return h;
    };
}

double epsilonLinfExplicit(const Eigen::Matrix<double, 6, Eigen::Dynamic> &w, int k)
{
    Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(6, 1);
    for (Eigen::Index i = 0; i < w.cols() / k; ++i) {
        Eigen::MatrixXd next(6, sum.cols() * (k + 1)); // each contact: 0 or one of its edges
        for (Eigen::Index s = 0; s < sum.cols(); ++s) {
            next.col(s * (k + 1)) = sum.col(s);
            for (int j = 0; j < k; ++j)
                next.col(s * (k + 1) + j + 1) = sum.col(s) + w.col(i * k + j);
        }
        if (next.cols() > 64) {
            const Hull h = convexHull(next, true);
            if (h.valid) {
                Eigen::MatrixXd kept(6, static_cast<Eigen::Index>(h.vertices.size()));
                for (std::size_t v = 0; v < h.vertices.size(); ++v)
                    kept.col(static_cast<Eigen::Index>(v)) = next.col(h.vertices[v]);
                next = std::move(kept);
            }
        }
        sum = std::move(next);
    }
    const Hull h = convexHull(sum);
    return h.valid ? std::max(0.0, h.minOffset) : 0.0;
}

} // namespace gw::sim
