#include "refinement/grasp_refinement.h"

#include "model/kinematics/kinematics.h"

namespace gw::app {

namespace {

/// `q` with the joints given by name set, clamped to the hand's limits.
Eigen::VectorXd applyJoints(const model::Hand &hand, Eigen::VectorXd q, const model::JointValues &joints)
{
    for (const auto &[name, value] : joints) {
        const int j = hand.model->jointIndex(name);
        if (j < 0 || hand.model->joints()[j].qIndex < 0)
            throw GraspInputError("the hand has no actuated joint '" + name + "'");
        q[hand.model->joints()[j].qIndex] = value;
    }
    return model::clampToLimits(*hand.model, q);
}

} // namespace

RefinementInputs refinementInputs(const model::Hand &hand, const model::GraspObject &object, const model::Grasp &grasp)
{
    RefinementInputs in;
    in.handBase = grasp.wrist;
    in.start = hand.model->neutralConfiguration();
    bool named = false;
    if (!grasp.preshape.empty()) {
        in.start = hand.preshape(grasp.preshape);
        named = true;
    }
    in.closed = in.start;
    bool closeGiven = false;
    for (const model::GraspWaypoint &w : grasp.path) {
        if (w.phase == "preshape") {
            in.start = applyJoints(hand, in.start, w.joints);
            named = true;
        } else if (w.phase == "close") {
            in.closed = applyJoints(hand, in.start, w.joints);
            closeGiven = true;
        }
    }
    if (!named)
        in.start = applyJoints(hand, in.start, grasp.joints);
    if (!closeGiven) {
        Eigen::VectorXd fully = hand.model->upperLimits().cwiseMin(1e3);
        try {
            fully = hand.preshape("closed");
        } catch (const std::invalid_argument &) {
        }
        in.closed = sim::closingTarget(hand, in.handBase, in.start, fully, object.measures.centroid);
    }
    return in;
}

RefinedGrasp refineStoredGrasp(const model::Hand &hand, const model::GraspObject &object, model::Grasp &grasp,
    const sim::RefinementOptions &options, const sim::RefinementProgress &progress)
{
    const Eigen::Isometry3d objectPose = Eigen::Isometry3d::Identity(); // the grasp is in the object frame
    const RefinementInputs in = refinementInputs(hand, object, grasp);
    sim::RefinementOptions o = options;
    o.wholeHand = grasp.type == "whole-hand";
    const sim::GraspGeometry geometry(hand, object);
    RefinedGrasp out;
    out.result = sim::refineGrasp(geometry, in.handBase, in.start, in.closed, objectPose, o, progress);
    out.friction = o.friction.value_or(object.surface.friction);
    if (out.result.cancelled)
        return out;
    sim::storeRefinement(out.result, hand, objectPose, o, out.friction, grasp);
    if (grasp.hand.empty())
        grasp.hand = hand.name;
    return out;
}

} // namespace gw::app
