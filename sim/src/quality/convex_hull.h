#pragma once

#include <Eigen/Core>

#include <vector>

namespace gw::sim {

/// What qhull (reentrant libqhull_r) reports of the convex hull of points given as matrix columns.
struct Hull {
    bool valid = false; ///< false when the points do not span the full dimension
    double volume = 0.0;
    double minOffset = 0.0;    ///< smallest distance from the origin to a facet plane (negative: outside)
    std::vector<int> vertices; ///< columns that are hull vertices, when asked for
};

Hull convexHull(const Eigen::MatrixXd &points, bool wantVertices = false);

} // namespace gw::sim
