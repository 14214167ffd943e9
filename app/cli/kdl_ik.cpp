#include "cli/kdl_ik.h"

#include "model/kinematics/kinematics.h"

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include <cmath>
#include <limits>
#include <random>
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
    std::unique_ptr<KDL::ChainFkSolverPos_recursive> fk;
    std::unique_ptr<KDL::ChainJntToJacSolver> jac;

    /// The chain's joint values for a model configuration (mimic joints from their leaders).
    KDL::JntArray values(const model::KinematicModel &m, const Eigen::VectorXd &q) const
    {
        KDL::JntArray a(chain.getNrOfJoints());
        for (std::size_t k = 0; k < joints.size(); ++k) {
            const model::Joint &joint = m.joints()[joints[k]];
            a(k) = joint.mimic
                ? joint.mimic->multiplier * q[m.joints()[joint.mimic->joint].qIndex] + joint.mimic->offset
                : q[joint.qIndex];
        }
        return a;
    }
};

KdlFingertipSolver::KdlFingertipSolver(const model::KinematicModel &model, std::span<const model::IkTarget> targets)
    : m_model(model)
{
    for (const model::IkTarget &t : targets) {
        auto c = std::make_unique<Chain>();
        std::vector<int> path;
        for (int l = t.link; model.links()[l].parentJoint >= 0;
             l = model.joints()[model.links()[l].parentJoint].parentLink)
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
                throw std::invalid_argument(
                    "KDL baseline: joint '" + joint.name + "' is neither revolute, prismatic nor fixed");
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
        c->fk = std::make_unique<KDL::ChainFkSolverPos_recursive>(c->chain);
        c->jac = std::make_unique<KDL::ChainJntToJacSolver>(c->chain);
        m_chains.push_back(std::move(c));
    }
}

KdlFingertipSolver::~KdlFingertipSolver() = default;

void KdlFingertipSolver::forward(const Eigen::VectorXd &q, std::vector<Eigen::Vector3d> &points)
{
    points.resize(m_chains.size());
    for (std::size_t i = 0; i < m_chains.size(); ++i) {
        KDL::Frame f;
        m_chains[i]->fk->JntToCart(m_chains[i]->values(m_model, q), f);
        points[i] = Eigen::Vector3d(f.p.x(), f.p.y(), f.p.z());
    }
}

double KdlFingertipSolver::jacobians(const Eigen::VectorXd &q)
{
    double sum = 0.0;
    for (const auto &c : m_chains) {
        KDL::Jacobian j(c->chain.getNrOfJoints());
        c->jac->JntToJac(c->values(m_model, q), j);
        sum += j.data.sum();
    }
    return sum;
}

model::IkResult KdlFingertipSolver::solve(const Eigen::VectorXd &start, std::span<const model::IkTarget> targets,
    double tolerance, int restarts, unsigned seed)
{
    model::IkResult best;
    best.attempts = 0;
    double bestWorst = std::numeric_limits<double>::infinity();
    std::mt19937 rng(seed);
    const Eigen::VectorXd lo = m_model.lowerLimits(), hi = m_model.upperLimits();
    model::KinematicState s(m_model);
    int iterations = 0;
    for (int attempt = 0; attempt <= restarts; ++attempt) {
        Eigen::VectorXd q = start;
        if (attempt > 0)
            for (int c = 0; c < q.size(); ++c)
                q[c] = std::uniform_real_distribution<double>(
                    std::isfinite(lo[c]) ? lo[c] : -M_PI, std::isfinite(hi[c]) ? hi[c] : M_PI)(rng);
        for (std::size_t i = 0; i < targets.size() && i < m_chains.size(); ++i) {
            Chain &c = *m_chains[i];
            const KDL::JntArray init = c.values(m_model, q);
            KDL::JntArray out(c.chain.getNrOfJoints());
            const Eigen::Vector3d &p = targets[i].position;
            c.ik->CartToJnt(init, KDL::Frame(KDL::Vector(p.x(), p.y(), p.z())), out);
            iterations += c.ik->lastNrOfIter;
            for (std::size_t k = 0; k < c.joints.size(); ++k) {
                const model::Joint &joint = m_model.joints()[c.joints[k]];
                if (!joint.mimic) // KDL moves a mimic joint freely: the model makes it follow its leader
                    q[joint.qIndex] = out(k);
            }
        }
        q = model::clampToLimits(m_model, q);
        model::forwardKinematics(m_model, s, q);
        model::IkResult r;
        r.q = q;
        r.success = true;
        double worst = 0.0;
        for (const model::IkTarget &t : targets) {
            const double residual = (s.linkPoses[t.link] * t.pointInLink - t.position).norm();
            r.residuals.push_back(residual);
            r.normalErrors.push_back(0.0);
            r.success = r.success && residual <= tolerance;
            worst = std::max(worst, residual);
        }
        if (worst < bestWorst) {
            bestWorst = worst;
            best = std::move(r);
        }
        best.attempts = attempt + 1;
        if (best.success)
            break;
    }
    best.iterations = iterations;
    return best;
}

} // namespace gw::app
