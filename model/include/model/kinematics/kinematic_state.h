#pragma once

#include <Eigen/Geometry>

#include <vector>

namespace gw::model {

class KinematicModel;

/// The changing half of a Model/State split: a configuration and the link poses computed from it.
/// Built for one KinematicModel; forwardKinematics() fills it.
struct KinematicState {
    explicit KinematicState(const KinematicModel &model);

    Eigen::VectorXd q;                                      ///< configuration (radians, metres)
    std::vector<double> jointValues;                        ///< value of every 1-DOF joint, mimic joints included
    std::vector<Eigen::Isometry3d> linkPoses;               ///< each link's frame in the model's root frame
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity(); ///< the root frame in the world
};

} // namespace gw::model
