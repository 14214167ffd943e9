#pragma once

// The named commands of the world's history: one class per kind of edit, each with its merge id
// (undo_commands.h). Document pushes them for every entry point alike (the panels, the 3D handles,
// the script API and the devices), so an edit is the same step whichever way it came. Each holds the
// value before and after and applies them through the Document.
#include "editing/document.h"
#include "editing/undo_commands.h"

#include "model/bodies/object.h"
#include "model/bodies/world.h"

namespace gw::app {

/// A pose whose rotation is made a rotation again (a unit quaternion), as every wrist edit keeps it.
inline Eigen::Isometry3d withUnitRotation(const Eigen::Isometry3d &pose)
{
    Eigen::Isometry3d out = pose;
    out.linear() = Eigen::Quaterniond(pose.linear()).normalized().toRotationMatrix();
    return out;
}

/// One joint, named in the step ("Set knuckle"); merges within one slider drag.
class SetJointCommand final : public ChangeValue<double> {
public:
    SetJointCommand(Document *d, int qIndex, double from, double to, int mergeKey)
        : ChangeValue(Document::tr("Set %1").arg(d->jointName(qIndex)), kSetJointValueId, mergeKey, from, to,
            [d, qIndex](const double &v) { d->applyJointValue(qIndex, v); })
    {
    }
};

/// The wrist (the hand's base): a drag of the wrist panel or handle, an alignment.
class MoveWristCommand final : public ChangeValue<Eigen::Isometry3d> {
public:
    MoveWristCommand(
        Document *d, const QString &text, const Eigen::Isometry3d &from, const Eigen::Isometry3d &to, int mergeKey = 0)
        : ChangeValue(
            text, kSetWristPoseId, mergeKey, from, to, [d](const Eigen::Isometry3d &p) { d->applyWristPose(p); })
    {
    }
};

/// The whole configuration: a preshape, a fingertip moved by IK, a refined or loaded grasp.
class SetConfigurationCommand final : public ChangeValue<Eigen::VectorXd> {
public:
    SetConfigurationCommand(
        Document *d, const QString &text, const Eigen::VectorXd &from, const Eigen::VectorXd &to, int mergeKey = 0)
        : ChangeValue(text, kSetHandConfigurationId, mergeKey, from, to,
            [d](const Eigen::VectorXd &q) { d->applyConfiguration(q); })
    {
    }
};

/// Every finger's desired force and whether it is active.
class SetContactsCommand final : public ChangeValue<std::vector<ContactSetting>> {
public:
    SetContactsCommand(
        Document *d, const QString &text, std::vector<ContactSetting> from, std::vector<ContactSetting> to)
        : ChangeValue(text, kSetContactsId, 0, std::move(from), std::move(to),
            [d](const std::vector<ContactSetting> &c) { d->applyContacts(c); })
    {
    }
};

/// "fingertip" or "whole-hand".
class SetGraspTypeCommand final : public ChangeValue<QString> {
public:
    SetGraspTypeCommand(Document *d, const QString &from, const QString &to)
        : ChangeValue(
            Document::tr("Grasp type"), kSetGraspTypeId, 0, from, to, [d](const QString &t) { d->applyGraspType(t); })
    {
    }
};

/// The finger path's waypoints.
class SetFingerPathCommand final : public ChangeValue<std::vector<Waypoint>> {
public:
    SetFingerPathCommand(Document *d, const QString &text, std::vector<Waypoint> from, std::vector<Waypoint> to)
        : ChangeValue(text, kSetFingerPathId, 0, std::move(from), std::move(to),
            [d](const std::vector<Waypoint> &p) { d->applyFingerPath(p); })
    {
    }
};

/// The refinement manager's result, as the viewport and the Refinement panel show it.
class SetRefinementCommand final : public ChangeValue<RefinementRecord> {
public:
    SetRefinementCommand(Document *d, RefinementRecord from, RefinementRecord to)
        : ChangeValue(Document::tr("Refinement record"), kSetRefinementId, 0, std::move(from), std::move(to),
            [d](const RefinementRecord &r) { d->applyRefinementRecord(r); })
    {
    }
};

/// The first object: its surface, its mass, or another object file in its place.
class SetObjectCommand final : public ChangeValue<std::shared_ptr<const model::GraspObject>> {
public:
    SetObjectCommand(Document *d, const QString &text, std::shared_ptr<const model::GraspObject> from,
        std::shared_ptr<const model::GraspObject> to)
        : ChangeValue(text, kSetObjectId, 0, std::move(from), std::move(to),
            [d](const std::shared_ptr<const model::GraspObject> &o) { d->applyObject(o); })
    {
    }
};

/// The whole world: a hand or an object loaded.
class SetWorldCommand final : public ChangeValue<std::shared_ptr<const model::World>> {
public:
    SetWorldCommand(Document *d, const QString &text, std::shared_ptr<const model::World> from,
        std::shared_ptr<const model::World> to)
        : ChangeValue(text, kSetWorldId, 0, std::move(from), std::move(to),
            [d](const std::shared_ptr<const model::World> &w) { d->applyWorld(*w); })
    {
    }
};

} // namespace gw::app
