#pragma once
// What the exchange formats share: joint values as configurations, the waypoints a format takes
// from a grasp, numbers that read back to the same double.

#include "model/exchange/exchange.h"

#include <Eigen/Geometry>

#include <string>

namespace gw::model::exchange::detail {

/// The hand's neutral configuration with `joints` set (names that are no joint of the hand are
/// left out: postureJoints checks the names a file gives).
Eigen::VectorXd configuration(const Hand &hand, const JointValues &joints);

/// The pose of the end effector's parent link (the hand's root without an SRDF) in the hand's root
/// frame, at `joints`. Throws std::invalid_argument when the SRDF names a link the hand lacks.
Eigen::Isometry3d parentInRoot(const ExchangeHand &hand, const JointValues &joints);
/// The parent link's name: the SRDF's, or the hand's root link.
std::string parentLinkName(const ExchangeHand &hand);

/// The first waypoint of that phase, nullptr when the path has none.
const GraspWaypoint *waypoint(const Grasp &grasp, std::string_view phase);

/// The joints of the grasp's preshape: its "preshape" waypoint, or the hand's preshape it names,
/// or the hand's "open".
JointValues preshapeJoints(const Grasp &grasp, const Hand &hand);
/// The postures of the grasp as a robot executes it: its "grasp" and "squeeze" waypoints when it
/// has them (a refined grasp: where the fingers touched and where the squeeze settled), else its
/// "close" waypoint, else its closed joints at 2 s.
std::vector<GraspWaypoint> closingPostures(const Grasp &grasp);

/// The group state whose joints equal `joints` (each within 1e-9), empty when none does.
std::string matchingGroupState(const ExchangeHand &hand, const JointValues &joints);

/// The shortest text that reads back to the same double ("0.1", "1e-05"); integral values get
/// ".0" ("2.0"), as ROS prints them.
std::string number(double value);
/// The same for a float32 field of a message (desired_distance, max_contact_force): "0.08".
std::string number(float value);

/// `joints` restricted to the posture joints, in their order; missing ones from `fallback`.
std::vector<double> postureValues(
    const std::vector<std::string> &names, const JointValues &joints, const JointValues &fallback);

} // namespace gw::model::exchange::detail
