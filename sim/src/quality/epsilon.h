#pragma once

#include "quality/incremental_hull.h"

#include <array>
#include <functional>
#include <vector>

namespace gw::sim {

/// The support function of a wrench space: the largest u . w over its points w for a unit u,
/// with the point that reaches it written to `point`.
using SupportFunction = std::function<double(const Vector6 &u, Vector6 &point)>;

/// What the nearest-facet search found.
struct FacetSearch {
    bool exact = false;               ///< false when qhull failed: the caller falls back to a full hull
    double epsilon = 0.0;             ///< distance from the origin to the boundary; 0 when not inside
    Vector6 normal = Vector6::Zero(); ///< outward normal of the nearest facet
    int added = 0;                    ///< points added to the starting hull
    int hullPoints = 0;               ///< points of the last inner hull
    /// For a warm start: the directions whose support points made the last inner hull, in order,
    /// and its facets as indices into them (empty when it had more than 64 points).
    std::vector<Vector6> directions;
    std::vector<std::array<int, 6>> facets;
};

/// Epsilon = min over unit u of support(u), exactly: an inner hull of the support points along
/// `start` and the 12 half-axes grows by the support point along its nearest facet's normal until
/// that facet also bounds the whole space (support equals its offset within `tolerance`,
/// relative). Lower bound: the inner hull's nearest offset; upper bound: the smallest support
/// value seen; they meet at the end. Unmerged hulls first, merging ones when qhull fails on those.
/// Given `startFacets` from a search of a nearby space (a warm start), the hull of the support
/// points along `start` is first tried with those facets: when every one still bounds all of the
/// points it is that hull, and when its nearest facet also bounds the space no qhull call is made;
/// otherwise the search starts from the half-axes alone.
FacetSearch searchNearestFacet(const SupportFunction &support, const std::vector<Vector6> &start,
    const std::vector<std::array<int, 6>> &startFacets = {}, double tolerance = 1e-12);

/// The 12 coordinate half-axes.
std::vector<Vector6> startDirections();

/// The support function of the L1 wrench space, the hull of the columns of `w` (which must outlive
/// the function, as for supportLinf).
SupportFunction supportL1(const Eigen::Matrix<double, 6, Eigen::Dynamic> &w);

/// The support function of the L-infinity wrench space: the Minkowski sum over contacts of the hull
/// of 0 and each contact's `k` consecutive columns of `w`, h(u) = sum_i max(0, max_j u . w_ij).
SupportFunction supportLinf(const Eigen::Matrix<double, 6, Eigen::Dynamic> &w, int k);

/// Epsilon over the L-infinity space by one hull of its explicit Minkowski sum (pruned to hull
/// vertices after each contact): the fallback when the search fails, (k+1)^m points at worst.
double epsilonLinfExplicit(const Eigen::Matrix<double, 6, Eigen::Dynamic> &w, int k);

} // namespace gw::sim
