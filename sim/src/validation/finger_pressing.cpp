#include "validation/finger_pressing.h"

#include <cmath>

namespace gw::sim::detail {

FingerTorques fingerTorques(const model::Hand &hand, const Eigen::Isometry3d &handBase, model::KinematicState &state,
    const std::vector<FoundContact> &contacts, const std::vector<Eigen::Vector3d> &forces, const ValidationOptions &o)
{
    const model::KinematicModel &m = *hand.model;
    FingerTorques t;
    t.commanded.resize(contacts.size());
    for (std::size_t i = 0; i < contacts.size(); ++i)
        t.commanded[i] = contacts[i].finger < 0 || i >= forces.size() ? 0.0 : forces[i].dot(contacts[i].normal);
    t.squeezing = t.stiffness = Eigen::VectorXd::Zero(m.nq());
    t.pushing.assign(static_cast<std::size_t>(m.nq()), false);
    for (std::size_t i = 0; i < contacts.size(); ++i) {
        const FoundContact &c = contacts[i];
        if (c.finger < 0)
            continue; // the palm holds still
        const Eigen::Vector3d inLink = model::linkWorldPose(state, c.link).inverse() * c.point;
        // The finger's own joints press, not a forearm's wrist (model::fingerJacobian).
        const Eigen::MatrixXd j = handBase.linear() * model::fingerJacobian(hand, state, c.link, inLink);
        const Eigen::RowVectorXd along = c.normal.transpose() * j; // d(penetration)/dq
        const double strongest = along.cwiseAbs().maxCoeff();
        if (!(strongest > 1e-9))
            continue;
        for (int k = 0; k < m.nq(); ++k)
            if (std::abs(along[k]) >= o.pushingJoint * strongest && j.col(k).squaredNorm() > 1e-12) {
                t.squeezing[k] += along[k] * t.commanded[i];                  // J^T n F
                t.stiffness[k] += o.fingerStiffness * j.col(k).squaredNorm(); // k_tip |dp/dq|^2
                t.pushing[static_cast<std::size_t>(k)] = true;
            }
    }
    return t;
}

} // namespace gw::sim::detail
