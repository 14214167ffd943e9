// The hand in the document: its fingertips, a fingertip moved by IK, a named preshape, and the wrist
// aligned to the object (paper eq. 1 and 2) or to points.
#include "editing/document.h"

#include "editing/document_commands.h"

#include "model/bodies/object.h"
#include "model/grasp/alignment.h"
#include "model/kinematics/inverse_kinematics.h"
#include "model/kinematics/kinematics.h"
#include "model/kinematics/pose.h"

#include <QUndoStack>

namespace gw::app {

std::vector<Eigen::Vector3d> Document::fingertips() const
{
    std::vector<Eigen::Vector3d> out;
    if (!m_world.hand || !m_world.hand->hand)
        return out;
    for (std::size_t f = 0; f < m_world.hand->hand->fingers.size(); ++f)
        out.push_back(fingertip(static_cast<int>(f)));
    return out;
}

Eigen::Vector3d Document::fingertip(int finger) const
{
    const model::Body &hand = *m_world.hand;
    const model::Finger &f = hand.hand->fingers.at(static_cast<std::size_t>(finger));
    return model::linkWorldPose(hand.state, f.tipLink) * f.contactPoint;
}

double Document::setFingertip(int finger, const Eigen::Vector3d &world, int mergeKey)
{
    if (!m_world.hand || !m_world.hand->hand || finger < 0
        || finger >= static_cast<int>(m_world.hand->hand->fingers.size()) || !world.allFinite())
        return std::numeric_limits<double>::infinity();
    const model::Body &hand = *m_world.hand;
    const Eigen::Isometry3d toRoot = hand.state.base.inverse();
    std::vector<model::IkTarget> targets;
    for (std::size_t i = 0; i < hand.hand->fingers.size(); ++i) {
        const model::Finger &f = hand.hand->fingers[i];
        const Eigen::Vector3d goal = static_cast<int>(i) == finger ? world : fingertip(static_cast<int>(i));
        targets.push_back({ f.tipLink, f.contactPoint, toRoot * goal, std::nullopt });
    }
    model::IkOptions options;
    options.restarts = 0; // an edit follows the hand from where it is; no jumps to far configurations
    const model::IkResult r = model::solveIk(*hand.model, hand.state.q, targets, options);
    setHandConfiguration(r.q, tr("Move %1").arg(QString::fromStdString(hand.hand->fingers[finger].name)), mergeKey);
    return r.residuals[finger];
}

bool Document::applyPreshape(const QString &name)
{
    if (!m_world.hand || !m_world.hand->hand)
        return false;
    try {
        setHandConfiguration(m_world.hand->hand->preshape(name.toStdString()), tr("Preshape %1").arg(name));
        return true;
    } catch (const std::invalid_argument &) {
        return false;
    }
}

bool Document::align(bool cylindrical, QString *error)
{
    auto fail = [error](const QString &why) {
        if (error)
            *error = why;
        return false;
    };
    if (!m_world.hand || !m_world.hand->hand)
        return fail(tr("there is no hand to align"));
    if (m_world.objects.empty())
        return fail(tr("there is no object to align the hand to"));
    const model::Hand &h = *m_world.hand->hand;
    if (h.fingers.size() != 3)
        return fail(tr("the %1-contact grasp of %2 needs point alignment (grasp.align(\"points\", targets))")
                        .arg(h.fingers.size())
                        .arg(QString::fromStdString(h.name)));
    // P3 is the thumb when the hand has one, P1 and P2 the other two fingers.
    std::vector<int> order{ 0, 1, 2 };
    for (int i = 0; i < 3; ++i)
        if (h.fingers[i].thumb)
            std::swap(order[i], order[2]);
    const Eigen::Vector3d palm = model::linkWorldPose(m_world.hand->state, h.palmLink).translation();
    const model::Body &object = m_world.objects.front();
    const model::ShapeMeasures m = model::measureShape(*object.model, object.state);
    const Eigen::Matrix3d axes = object.state.base.linear() * m.principalAxes;
    try {
        const Eigen::Isometry3d base = model::alignHandBase(
            cylindrical ? model::AlignmentKind::Cylindrical : model::AlignmentKind::Spherical, wristPose(),
            fingertip(order[0]), fingertip(order[1]), fingertip(order[2]), palm, object.state.base * m.centroid, axes);
        m_undoStack->push(new MoveWristCommand(this, cylindrical ? tr("Align (cylindrical)") : tr("Align (spherical)"),
            wristPose(), withUnitRotation(base)));
    } catch (const std::invalid_argument &e) {
        return fail(QString::fromStdString(e.what()));
    }
    return true;
}

bool Document::alignToPoints(const std::vector<Eigen::Vector3d> &targets, QString *error)
{
    const std::vector<Eigen::Vector3d> tips = fingertips();
    if (tips.empty() || tips.size() != targets.size()) {
        if (error)
            *error = tr("point alignment needs one target per finger: expected %1, got %2")
                         .arg(tips.size())
                         .arg(targets.size());
        return false;
    }
    const Eigen::Isometry3d motion = model::alignPoints(tips, targets);
    m_undoStack->push(
        new MoveWristCommand(this, tr("Align (points)"), wristPose(), withUnitRotation(motion * wristPose())));
    return true;
}

} // namespace gw::app
