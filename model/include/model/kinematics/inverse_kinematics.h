#pragma once

#include "model/kinematics/kinematic_model.h"

#include <Eigen/Core>

#include <optional>
#include <span>
#include <vector>

namespace gw::model {

/// Where one point of a link should be: a fingertip's contact point at a target position, and
/// optionally a direction of the link (a contact normal) along a target direction.
struct IkTarget {
    int link = -1;
    Eigen::Vector3d pointInLink = Eigen::Vector3d::Zero();   ///< metres, link frame
    Eigen::Vector3d position = Eigen::Vector3d::Zero();      ///< metres, model root frame
    std::optional<Eigen::Vector3d> normal;                   ///< unit vector, root frame
    Eigen::Vector3d normalInLink = Eigen::Vector3d::UnitZ(); ///< unit vector, link frame
};

struct IkOptions {
    int maxIterations = 60;        ///< per attempt
    double tolerance = 1e-5;       ///< metres: every target's position residual at most this
    double normalTolerance = 1e-3; ///< radians, for targets with a normal
    double normalWeight = 0.02;    ///< metres of position error worth one radian of normal error
    double damping = 1e-4;         ///< initial damping of the least squares, m^2
    int restarts = 16;             ///< further attempts from random configurations after a failure
    unsigned seed = 1;             ///< of the restarts' random configurations (reproducible)
};

struct IkResult {
    Eigen::VectorXd q;                ///< the best configuration found, within the joint limits
    bool success = false;             ///< every residual within tolerance
    std::vector<double> residuals;    ///< per target: position error in metres
    std::vector<double> normalErrors; ///< per target: angle in radians (0 without a normal)
    int iterations = 0;               ///< over all attempts
    int attempts = 0;
};

/// Solves for joint values that put every target's point at its position (and normal), by damped least
/// squares (Levenberg-Marquardt) on the stacked fingertip Jacobians, with joint limits enforced and mimic
/// joints coupled. Starts from `start`, then from random configurations within the limits when that
/// fails. Several fingertips are solved at once, so joints they share (a knuckle) stay consistent.
/// Throws std::invalid_argument "expected N, got M" on a start of the wrong size or a bad link.
IkResult solveIk(const KinematicModel &model, const Eigen::VectorXd &start, std::span<const IkTarget> targets,
    const IkOptions &options = {});

} // namespace gw::model
