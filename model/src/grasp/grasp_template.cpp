#include "model/grasp/grasp_template.h"

#include "model/grasp/alignment.h"
#include "model/grasp/grasp_algorithm.h"
#include "model/kinematics/kinematics.h"

#include <algorithm>
#include <cstdio>
#include <random>
#include <stdexcept>

namespace gw::model {

namespace {

JointValues namedJoints(const KinematicModel &m, const Eigen::VectorXd &q)
{
    JointValues out;
    for (int j : m.actuatedJoints())
        if (m.joints()[j].qSize == 1)
            out[m.joints()[j].name] = q[m.joints()[j].qIndex];
    return out;
}

bool hasPreshape(const Hand &hand, const std::string &name)
{
    for (const Preshape &p : hand.preshapes)
        if (p.name == name)
            return true;
    return false;
}

} // namespace

GraspTemplate::GraspTemplate(const Hand &hand)
    : m_hand(hand.name)
{
    if (hand.fingers.empty())
        throw std::invalid_argument(whyNoFingers(hand));
    const KinematicModel &m = *hand.model;
    const Eigen::VectorXd open = hasPreshape(hand, "open") ? hand.preshape("open") : m.neutralConfiguration();
    m_open = namedJoints(m, open);
    if (hasPreshape(hand, "closed"))
        m_closed = namedJoints(m, hand.preshape("closed"));
    KinematicState s(m);
    forwardKinematics(m, s, clampToLimits(m, open));
    // Fingers first, the thumb last: P1 and P2 are fingers and P3 the thumb where there is one.
    std::vector<const Finger *> order;
    for (const Finger &f : hand.fingers)
        if (!f.thumb)
            order.push_back(&f);
    for (const Finger &f : hand.fingers)
        if (f.thumb)
            order.push_back(&f);
    for (const Finger *f : order) {
        m_fingers.push_back(f->name);
        m_links.push_back(m.links()[f->tipLink].name);
        m_tips.push_back(s.linkPoses[f->tipLink] * f->contactPoint);
        m_normals.push_back((s.linkPoses[f->tipLink].linear() * f->contactNormal).normalized());
    }
    m_palm = s.linkPoses[hand.palmLink >= 0 ? hand.palmLink : 0].translation();
    // The aperture over the fingers' workspace: the open preshape, then configurations drawn
    // within the joint limits (a fixed seed, so the same hand gives the same figure).
    auto widest = [&](const KinematicState &at) {
        for (std::size_t i = 0; i < order.size(); ++i)
            for (std::size_t j = i + 1; j < order.size(); ++j)
                m_aperture = std::max(m_aperture,
                    (at.linkPoses[order[i]->tipLink] * order[i]->contactPoint
                        - at.linkPoses[order[j]->tipLink] * order[j]->contactPoint)
                        .norm());
    };
    widest(s);
    std::mt19937 random(20261215);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const Eigen::VectorXd lower = m.lowerLimits().cwiseMax(-3.2), upper = m.upperLimits().cwiseMin(3.2);
    for (int sample = 0; sample < 2000 && order.size() > 1; ++sample) {
        Eigen::VectorXd q(m.nq());
        for (int c = 0; c < m.nq(); ++c)
            q[c] = lower[c] + (upper[c] - lower[c]) * unit(random);
        forwardKinematics(m, s, q);
        widest(s);
    }
}

std::string GraspTemplate::outOfReach(const ShapeMeasures &object) const
{
    const double narrowest = object.extents.minCoeff();
    // A hollow or open object (a mug: a fifth of its box) can be taken by a wall, a rim or a
    // handle narrower than the whole; only a solid one (a ball fills half its box, a cylinder
    // three quarters) is out of reach when it is wider than the hand opens.
    const double box = object.extents.prod();
    const bool solid = box > 0.0 && object.volume / box > 0.4;
    if (m_tips.size() < 2 || narrowest <= m_aperture || !solid)
        return {};
    char line[200];
    std::snprintf(line, sizeof line,
        "out of reach for hand '%s': the object's narrowest extent, %.1f mm, is wider than the hand opens "
        "(%.1f mm at most between two fingertips)",
        m_hand.c_str(), narrowest * 1000.0, m_aperture * 1000.0);
    return line;
}

Grasp GraspTemplate::placeAligned(const ShapeMeasures &object, AlignmentKind kind, bool compact) const
{
    Grasp g;
    g.name = "template";
    g.hand = m_hand;
    g.preshape = "open";
    const Eigen::Vector3d p1 = m_tips[0];
    const Eigen::Vector3d p2 = m_tips.size() > 1 ? m_tips[1] : m_tips[0] + Eigen::Vector3d(0.01, 0, 0);
    const Eigen::Vector3d p3 = m_tips.size() > 2 ? m_tips[2] : 0.5 * (p1 + p2);
    try {
        g.wrist = alignHandBase(
            kind, Eigen::Isometry3d::Identity(), p1, p2, p3, m_palm, object.centroid, object.principalAxes);
    } catch (const std::invalid_argument &) { // fingertips in a line with the palm: centre only
        g.wrist = alignHandBase(AlignmentKind::Spherical, Eigen::Isometry3d::Identity(), p1, p2, p3, m_palm,
            object.centroid, object.principalAxes);
    }
    g.provenance.method = "template";
    if (compact)
        return g;
    g.joints = m_open;
    // Approach from 10 cm out, along the line from the object's centre to the palm.
    Eigen::Vector3d away = g.wrist * m_palm - object.centroid;
    away = away.norm() > 1e-9 ? away.normalized() : Eigen::Vector3d::UnitZ();
    Eigen::Isometry3d approach = g.wrist;
    approach.pretranslate(0.1 * away);
    g.path.push_back({ "approach", 0.0, m_open, approach });
    g.path.push_back({ "preshape", 1.0, m_open, g.wrist });
    if (!m_closed.empty())
        g.path.push_back({ "close", 2.0, m_closed, g.wrist });
    for (std::size_t i = 0; i < m_fingers.size(); ++i) {
        GraspContact c;
        c.finger = m_fingers[i];
        c.link = m_links[i];
        c.point = g.wrist * m_tips[i];
        c.normal = g.wrist.linear() * m_normals[i];
        g.contacts.push_back(c);
    }
    return g;
}

Grasp GraspTemplate::placeCompact(const ShapeMeasures &object, const std::string &type) const
{
    Grasp g = seedingAlgorithm(fingerCount(), object).seed(*this, object, true);
    if (!type.empty())
        g.type = type;
    return g;
}

Grasp GraspTemplate::place(const ShapeMeasures &object, const std::string &type) const
{
    Grasp g = seedingAlgorithm(fingerCount(), object).seed(*this, object, false);
    if (!type.empty())
        g.type = type;
    return g;
}

} // namespace gw::model
