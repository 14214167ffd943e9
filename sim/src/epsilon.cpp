#include "epsilon.h"

#include "convex_hull.h"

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
FacetSearch search(
    const SupportFunction &support, const std::vector<Vector6> &start, double tolerance, bool merge)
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
        const bool bounds
            = h <= facet.offset + tolerance * std::max(facet.offset, 0.0) + 1e-15 * scale;
        if (!bounds && upper > 0.0 && contains(found, p))
            return result; // qhull holds the point inside: its facets are not as exact as asked
        if (upper <= 0.0 || bounds) {
            result.exact = true;
            result.epsilon = std::max(0.0, upper);
            result.hullPoints = static_cast<int>(found.size());
            // The vertices of the nearest facet are what a nearby grasp needs first.
            for (const Vector6 &v : hull.vertices(facet))
                for (const Found &f : found)
                    if (f.point == v)
                        result.directions.push_back(f.direction);
            result.directions.push_back(facet.normal);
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
            if (g <= nearest[f].offset + tolerance * std::max(nearest[f].offset, 0.0)
                        + 1e-15 * scale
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

} // namespace

FacetSearch searchNearestFacet(
    const SupportFunction &support, const std::vector<Vector6> &start, double tolerance)
{
    FacetSearch s = search(support, start, tolerance, false);
    return s.exact ? s : search(support, start, tolerance, true);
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
            h += along.segment(i * k, k).maxCoeff(&best);
            point += w.col(i * k + best);
        }
        return h;
    };
}

double epsilonLinfExplicit(const Eigen::Matrix<double, 6, Eigen::Dynamic> &w, int k)
{
    Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(6, 1);
    for (Eigen::Index i = 0; i < w.cols() / k; ++i) {
        Eigen::MatrixXd next(6, sum.cols() * k);
        for (Eigen::Index s = 0; s < sum.cols(); ++s)
            for (int j = 0; j < k; ++j)
                next.col(s * k + j) = sum.col(s) + w.col(i * k + j);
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
