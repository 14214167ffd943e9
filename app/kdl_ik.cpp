#include "kdl_ik.h"

#include "model/kinematics.h"

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>

#include <stdexcept>

namespace gw::app {

namespace {

KDL::Frame toKdl(const Eigen::Isometry3d &t)
{
    const Eigen::Matrix3d &r = t.linear();
    return KDL::Frame(KDL::Rotation(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)),
        KDL::Vector(t.translation().x(), t.translation().y(), t.translation().z()));
}

} // namespace

struct KdlFingertipSolver::Chain {
    KDL::Chain chain;
    std::vector<int> joints; ///< the model joint behind each KDL joint
    std::unique_ptr<KDL::ChainIkSolverPos_LMA> ik;
};

KdlFingertipSolver::KdlFingertipSolver(const model::KinematicModel &model, std::span<const model::IkTarget> targets)
    : m_model(model)
{
    for (const model::IkTarget &t : targets) {
        auto c = std::make_unique<Chain>();
        std::vector<int> path;
        for (int l = t.link; model.links()[l].parentJoint >= 0; l = model.joints()[model.links()[l].parentJoint].parentLink)
            path.push_back(model.links()[l].parentJoint);
        std::reverse(path.begin(), path.end());
        for (int j : path) {
            const model::Joint &joint = model.joints()[j];
            const KDL::Frame origin = toKdl(joint.origin);
            const KDL::Vector axis = origin.M * KDL::Vector(joint.axis.x(), joint.axis.y(), joint.axis.z());
            KDL::Joint::JointType type = KDL::Joint::None;
            if (joint.type == model::JointType::Revolute || joint.type == model::JointType::Continuous)
                type = KDL::Joint::RotAxis;
            else if (joint.type == model::JointType::Prismatic)
                type = KDL::Joint::TransAxis;
            else if (joint.type != model::JointType::Fixed)
                throw std::invalid_argument("KDL baseline: joint '" + joint.name + "' is neither revolute, prismatic nor fixed");
            const KDL::Joint kdlJoint = type == KDL::Joint::None ? KDL::Joint(joint.name, KDL::Joint::None)
                                                                 : KDL::Joint(joint.name, origin.p, axis, type);
            c->chain.addSegment(KDL::Segment(model.links()[joint.childLink].name, kdlJoint, origin));
            if (type != KDL::Joint::None)
                c->joints.push_back(j);
        }
        c->chain.addSegment(KDL::Segment("contact", KDL::Joint(KDL::Joint::None),
            KDL::Frame(KDL::Vector(t.pointInLink.x(), t.pointInLink.y(), t.pointInLink.z()))));
        Eigen::Matrix<double, 6, 1> weights;
        weights << 1, 1, 1, 0, 0, 0; // position only
        c->ik = std::make_unique<KDL::ChainIkSolverPos_LMA>(c->chain, weights, 1e-10, 500, 1e-15);
        m_chains.push_back(std::move(c));
    }
}

KdlFingertipSolver::~KdlFingertipSolver() = default;

model::IkResult KdlFingertipSolver::solve(const Eigen::VectorXd &start, std::span<const model::IkTarget> targets,
                                          double tolerance)
{
    model::IkResult result;
    result.q = start;
    result.attempts = 1;
    for (std::size_t i = 0; i < targets.size() && i < m_chains.size(); ++i) {
        Chain &c = *m_chains[i];
        KDL::JntArray init(c.chain.getNrOfJoints()), out(c.chain.getNrOfJoints());
        for (std::size_t k = 0; k < c.joints.size(); ++k) {
            const model::Joint &joint = m_model.joints()[c.joints[k]];
            init(k) = joint.mimic ? joint.mimic->multiplier * result.q[m_model.joints()[joint.mimic->joint].qIndex] + joint.mimic->offset
                                  : result.q[joint.qIndex];
        }
        const Eigen::Vector3d &p = targets[i].position;
        c.ik->CartToJnt(init, KDL::Frame(KDL::Vector(p.x(), p.y(), p.z())), out);
        result.iterations += c.ik->lastNrOfIter;
        for (std::size_t k = 0; k < c.joints.size(); ++k) {
            const model::Joint &joint = m_model.joints()[c.joints[k]];
            if (!joint.mimic) // KDL moves a mimic joint freely: the model makes it follow its leader
                result.q[joint.qIndex] = out(k);
        }
    }
    result.q = model::clampToLimits(m_model, result.q);
    model::KinematicState s(m_model);
    model::forwardKinematics(m_model, s, result.q);
    result.success = true;
    for (const model::IkTarget &t : targets) {
        const double r = (s.linkPoses[t.link] * t.pointInLink - t.position).norm();
        result.residuals.push_back(r);
        result.normalErrors.push_back(0.0);
        result.success = result.success && r <= tolerance;
    }
    return result;
}

} // namespace gw::app
