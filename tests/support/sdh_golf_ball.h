#pragma once

// The paper's hand over a real object, from the shared data beside the project: the Schunk SDH and
// the YCB golf ball, with the supervised fingertip grasp that refinement tests and benchmarks start
// from (the ball 21 cm above the palm's base, the fingers spread 60 degrees, closing their distal
// joints and a little of the proximal ones from straight).

#include "model/bodies/hand.h"
#include "model/bodies/object.h"

#include <filesystem>
#include <optional>

namespace gw::test {

inline const std::filesystem::path kSdh
    = std::filesystem::path(GW_SHARED_DATA) / "hands/schunk_sdh/schunk_description/urdf/sdh/sdh_expanded.urdf";
inline const std::filesystem::path kGolfBall
    = std::filesystem::path(GW_SHARED_DATA) / "objects/golf_ball_ycb058/model.urdf";

struct SdhGolfBall {
    model::Hand hand;
    model::GraspObject ball;
    Eigen::VectorXd open, closed;
    Eigen::Isometry3d objectPose = Eigen::Isometry3d::Identity();
};

/// nullopt when the shared data is not there.
inline std::optional<SdhGolfBall> loadSdhGolfBall()
{
    if (!std::filesystem::exists(kSdh) || !std::filesystem::exists(kGolfBall))
        return std::nullopt;
    SdhGolfBall s{ model::loadHand(kSdh), model::loadObject(kGolfBall), {}, {} };
    const model::KinematicModel &m = *s.hand.model;
    s.open = Eigen::VectorXd::Zero(m.nq());
    s.closed = s.open;
    for (int j : m.actuatedJoints()) {
        const model::Joint &joint = m.joints()[j];
        if (joint.name == "sdh_knuckle_joint")
            s.open[joint.qIndex] = s.closed[joint.qIndex] = 1.047;
        else
            s.closed[joint.qIndex] = joint.name.ends_with("2_joint") ? 0.25 : 1.2;
    }
    s.objectPose.translation() = Eigen::Vector3d(0, 0, 0.21);
    return s;
}

} // namespace gw::test
