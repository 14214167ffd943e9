#pragma once
// How a validation run presses and watches the fingers (validation.cpp): the torques that press
// each contact with its force, and each contact's force, slip and loss through the run.

#include "sim/physics/grasp_closing.h"
#include "sim/validation/validation.h"

#include "model/bodies/hand.h"
#include "model/kinematics/kinematics.h"

#include <Eigen/Core>

#include <vector>

namespace gw::sim::detail {

/// What the fingers press with: each contact's finger under torque control, tau = J^T n F with F
/// its force's normal part, on the joints that move its contact into the object; the others
/// (spread joints, the palm's) hold their positions. The tangential parts are friction's: the
/// contacts carry them as the weight comes in, pressed along their normals.
struct FingerTorques {
    std::vector<double> commanded; ///< per contact: its force's normal part, newtons
    Eigen::VectorXd squeezing;     ///< per joint: the torques of the normal parts
    Eigen::VectorXd stiffness;     ///< per joint: the fingertips' stiffness through its Jacobian
    std::vector<bool> pushing;     ///< per joint: under torque control
};

/// The torques for `forces` at `contacts`, the hand at `state`.
FingerTorques fingerTorques(const model::Hand &hand, const Eigen::Isometry3d &handBase, model::KinematicState &state,
    const std::vector<FoundContact> &contacts, const std::vector<Eigen::Vector3d> &forces, const ValidationOptions &o);

/// Each contact through a run: its point in its link's frame (where the finger touches) and, from
/// the end of settling, in the object's frame, so slip is how far the one moved over the other;
/// its forces, and when it was lost.
class ContactTracker {
public:
    ContactTracker(const std::vector<FoundContact> &contacts, const model::KinematicState &state,
        const std::vector<double> &commanded, ValidationRun &r)
        : m_contacts(contacts)
        , m_onLink(contacts.size())
        , m_onObject(contacts.size())
        , m_untouched(contacts.size(), 0)
        , m_forceSum(contacts.size(), 0.0)
    {
        r.contacts.resize(contacts.size());
        for (std::size_t i = 0; i < contacts.size(); ++i) {
            r.contacts[i].finger = contacts[i].finger;
            r.contacts[i].link = contacts[i].link;
            r.contacts[i].commandedForce = commanded[i];
            m_onLink[i] = model::linkWorldPose(state, contacts[i].link).inverse() * contacts[i].point;
        }
    }
    /// Where the contacts are on their links at `q`, world frame.
    std::vector<Eigen::Vector3d> linkPoints(
        const model::KinematicModel &m, model::KinematicState &state, const Eigen::VectorXd &q) const
    {
        model::forwardKinematics(m, state, q);
        std::vector<Eigen::Vector3d> p(m_contacts.size());
        for (std::size_t i = 0; i < m_contacts.size(); ++i)
            p[i] = model::linkWorldPose(state, m_contacts[i].link) * m_onLink[i];
        return p;
    }
    /// At the end of settling: where each contact is on the object.
    void settled(const Eigen::Isometry3d &object, const std::vector<Eigen::Vector3d> &points)
    {
        for (std::size_t i = 0; i < m_contacts.size(); ++i)
            m_onObject[i] = object.inverse() * points[i];
    }
    /// Every step from the end of settling: the forces summed, the touches counted.
    void count(const std::vector<double> &normal, double t, bool first, ValidationRun &r)
    {
        ++m_counted;
        for (std::size_t i = 0; i < m_contacts.size(); ++i) {
            m_forceSum[i] += normal[i];
            ContactTrace &c = r.contacts[i];
            if (normal[i] > 0.0 || first) {
                m_untouched[i] = 0;
                c.lostAt.reset();
            } else if (++m_untouched[i] == 1) {
                c.lostAt = t;
            }
        }
    }
    /// A kept sample: each contact's force and slip.
    void sample(const std::vector<double> &normal, double t, const Eigen::Isometry3d &object,
        const std::vector<Eigen::Vector3d> &points, ValidationRun &r) const
    {
        for (std::size_t i = 0; i < m_contacts.size(); ++i) {
            const double slip = (object.inverse() * points[i] - m_onObject[i]).norm();
            r.contacts[i].samples.push_back({ t, normal[i], slip });
            r.contacts[i].maxSlip = std::max(r.contacts[i].maxSlip, slip);
        }
    }
    void finish(ValidationRun &r) const
    {
        for (std::size_t i = 0; i < m_contacts.size(); ++i) {
            r.contacts[i].meanForce = m_counted > 0 ? m_forceSum[i] / m_counted : 0.0;
            // Lost for good only when it stayed untouched 20 ms or more until the end.
            if (r.contacts[i].lostAt && m_untouched[i] < 20)
                r.contacts[i].lostAt.reset();
        }
    }

private:
    const std::vector<FoundContact> &m_contacts;
    std::vector<Eigen::Vector3d> m_onLink, m_onObject;
    std::vector<int> m_untouched;
    std::vector<double> m_forceSum;
    int m_counted = 0;
};

} // namespace gw::sim::detail
