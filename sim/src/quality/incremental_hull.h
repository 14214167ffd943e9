#pragma once

#include <Eigen/Core>

#include <array>
#include <deque>
#include <memory>
#include <vector>

namespace gw::sim {

using Vector6 = Eigen::Matrix<double, 6, 1>;

/// A convex hull in 6-D that grows one point at a time (qhull's reentrant library: qh_new_qhull,
/// then qh_addpoint). Points are copied and kept for the hull's life, as qhull wants.
class IncrementalHull {
public:
    /// A facet's outward unit normal and its signed distance from the origin (positive when the
    /// origin is on its inner side).
    struct Facet {
        Vector6 normal = Vector6::Zero();
        double offset = 0.0;
        void *handle = nullptr; ///< qhull's facet, valid until the next add()
    };

    /// With `merge`, qhull merges facets that are not clearly convex (its default); without, it
    /// keeps every facet simplicial ("Q0"), about 1.5 times as fast, and fails on some degenerate
    /// sets instead.
    explicit IncrementalHull(bool merge);
    ~IncrementalHull();
    IncrementalHull(const IncrementalHull &) = delete;
    IncrementalHull &operator=(const IncrementalHull &) = delete;

    /// Builds the hull of the given points, dropping any earlier one; false when they do not span
    /// 6-D or qhull fails.
    bool build(const std::vector<Vector6> &points);
    /// Drops the hull.
    void reset();
    /// Adds a point beyond facet `beyond` (from nearest()); false when qhull fails, after which
    /// the hull is unusable.
    bool add(const Vector6 &point, const Facet &beyond);
    /// Adds a point when it lies outside the hull.
    bool add(const Vector6 &point);
    /// The facet nearest the origin (smallest signed offset).
    Facet nearest() const;
    /// The facets whose offsets are below `limit`, nearest first, at most `count` of them.
    std::vector<Facet> nearestFacets(double limit, std::size_t count) const;
    /// Vertices of a facet from nearest() or nearestFacets().
    std::vector<Vector6> vertices(const Facet &facet) const;
    /// Every facet as the indices of its 6 vertices, in the order points were given to build()
    /// and add(); empty when a facet is not a simplex.
    std::vector<std::array<int, 6>> facets() const;
    int facetCount() const;

private:
    struct Context;
    std::unique_ptr<Context> m_qh;
    std::vector<double> m_initial;             // the points given to build(), one after another
    std::deque<std::array<double, 6>> m_added; // the points given to add(); never moved
    std::vector<const double *> m_order;       // where each point is, by the order it came in
    bool m_merge = true;
    bool m_valid = false;
};

} // namespace gw::sim
