// The document's grasp as a model::Grasp, and a grasp put back onto the hand: what the database
// stores and what selecting one of its grasps loads into the editor; and the grasp the hand's own
// template seeds for the object.
#include "editing/document.h"

#include "editing/document_commands.h"

#include "model/bodies/object.h"
#include "model/grasp/grasp_template.h"
#include "model/kinematics/kinematics.h"
#include "model/kinematics/pose.h"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QUndoStack>

#include <algorithm>

namespace gw::app {

namespace {

/// The actuated one-coordinate joints of a hand by name, from a configuration.
model::JointValues namedJoints(const model::KinematicModel &m, const Eigen::VectorXd &q)
{
    model::JointValues out;
    for (int j : m.actuatedJoints()) {
        const model::Joint &joint = m.joints()[j];
        if (joint.qSize == 1 && joint.qIndex < q.size())
            out[joint.name] = q[joint.qIndex];
    }
    return out;
}

/// `base` with the joints of `values` that the hand has set (others are ignored), clamped.
Eigen::VectorXd withNamedJoints(const model::KinematicModel &m, Eigen::VectorXd q, const model::JointValues &values)
{
    for (const auto &[name, value] : values) {
        const int j = m.jointIndex(name);
        if (j >= 0 && m.joints()[j].qSize == 1 && std::isfinite(value))
            q[m.joints()[j].qIndex] = value;
    }
    return model::clampToLimits(m, q);
}

/// A stored waypoint (object frame, joints by name) as the document keeps it: in the world, the
/// joints it does not name at `q`'s values, within the limits.
Waypoint waypointIn(const model::KinematicModel &m, const Eigen::Isometry3d &object, const Eigen::VectorXd &q,
    const model::GraspWaypoint &w)
{
    return { QString::fromStdString(w.phase), w.time, withNamedJoints(m, q, w.joints),
        withUnitRotation(object * w.wrist) };
}

QString userName()
{
    for (const char *variable : { "USER", "USERNAME", "LOGNAME" })
        if (const QString name = qEnvironmentVariable(variable); !name.isEmpty())
            return name;
    return QDir::home().dirName();
}

} // namespace

model::Grasp Document::grasp() const
{
    model::Grasp g;
    g.type = m_graspType.toStdString();
    g.algorithm = m_graspType == "whole-hand" ? "whole-hand-thumb-active" : "fingertip-spherical";
    g.provenance.author = userName().toStdString();
    g.provenance.time = QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString();
    g.provenance.method = "supervised";
    if (!m_world.hand)
        return g;
    const model::Body &hand = *m_world.hand;
    const Eigen::Isometry3d toObject = objectPose().inverse();
    g.hand = hand.hand ? hand.hand->name : hand.name;
    g.wrist = toObject * wristPose();
    g.joints = namedJoints(*hand.model, hand.state.q);
    for (const Waypoint &w : m_path)
        g.path.push_back({ w.phase.toStdString(), w.time, namedJoints(*hand.model, w.q), toObject * w.wrist });
    if (!hand.hand)
        return g;
    for (std::size_t f = 0; f < hand.hand->fingers.size(); ++f) {
        const model::Finger &finger = hand.hand->fingers[f];
        const Eigen::Isometry3d tip = model::linkWorldPose(hand.state, finger.tipLink);
        model::GraspContact c;
        c.finger = finger.name;
        c.link = hand.model->links()[finger.tipLink].name;
        c.point = toObject * (tip * finger.contactPoint);
        c.normal
            = (toObject.linear() * tip.linear() * finger.contactNormal).normalized(); // out of the pad: into the object
        const ContactSetting setting = f < m_contacts.size() ? m_contacts[f] : ContactSetting{};
        c.force = setting.force;
        c.active = setting.active;
        g.contacts.push_back(std::move(c));
    }
    // A refinement of the hand as it stands: its contacts, forces, quality and validation.
    if (refinementIsCurrent()) {
        m_refinement.storeInto(g);
        g.provenance.method = "refined";
    }
    return g;
}

void Document::setGrasp(const model::Grasp &g, const QString &undoText)
{
    if (!m_world.hand || !model::isFinite(g.wrist))
        return;
    const model::KinematicModel &m = *m_world.hand->model;
    const Eigen::Isometry3d object = objectPose();
    // As the single edits do: the wrist kept a rotation, the joints within their limits.
    const Eigen::Isometry3d wrist = withUnitRotation(object * g.wrist);
    const Eigen::VectorXd q = model::clampToLimits(m, withNamedJoints(m, m_world.hand->state.q, g.joints));
    std::vector<Waypoint> path;
    for (const model::GraspWaypoint &w : g.path)
        path.push_back(waypointIn(m, object, q, w));
    std::vector<ContactSetting> contacts = m_contacts;
    if (m_world.hand->hand) {
        contacts.resize(m_world.hand->hand->fingers.size());
        for (const model::GraspContact &c : g.contacts)
            for (std::size_t f = 0; f < contacts.size(); ++f)
                if (m_world.hand->hand->fingers[f].name == c.finger)
                    contacts[f] = { c.force, c.active };
    }
    const QString type
        = QString::fromStdString(g.type) == "whole-hand" ? QStringLiteral("whole-hand") : QStringLiteral("fingertip");

    const bool moveWrist = !sameValue(wrist, wristPose());
    const bool moveJoints = !sameValue(q, m_world.hand->state.q);
    // A stored refinement comes with the grasp: its forces show in the viewport again.
    const RefinementRecord refined = recordOfGrasp(g, q, wrist);
    if (!moveWrist && !moveJoints && path == m_path && contacts == m_contacts && type == m_graspType
        && refined == m_refinement)
        return;
    m_undoStack->beginMacro(undoText);
    if (moveWrist)
        m_undoStack->push(new MoveWristCommand(this, tr("Move the wrist"), wristPose(), wrist));
    if (moveJoints)
        m_undoStack->push(new SetConfigurationCommand(this, tr("Joints"), m_world.hand->state.q, q));
    if (path != m_path)
        m_undoStack->push(new SetFingerPathCommand(this, tr("Finger path"), m_path, path));
    if (contacts != m_contacts)
        m_undoStack->push(new SetContactsCommand(this, tr("Contacts"), m_contacts, contacts));
    if (type != m_graspType)
        m_undoStack->push(new SetGraspTypeCommand(this, m_graspType, type));
    if (!(refined == m_refinement))
        m_undoStack->push(new SetRefinementCommand(this, m_refinement, refined));
    m_undoStack->endMacro();
}

bool Document::seedFromTemplate(QString *error)
{
    auto fail = [error](const QString &why) {
        if (error)
            *error = why;
        return false;
    };
    if (!m_world.hand || !m_world.hand->hand || m_world.objects.empty())
        return fail(tr("load a hand and an object first"));
    const model::Body &body = m_world.objects.front();
    const model::ShapeMeasures measures
        = body.object ? body.object->measures : model::measureShape(*body.model, body.state);
    try {
        const model::GraspTemplate seed(*m_world.hand->hand);
        if (const std::string why = seed.outOfReach(measures); !why.empty())
            return fail(QString::fromStdString(why));
        setGrasp(seed.place(measures, model::GraspTemplate::typeFor(measures)), tr("New Grasp from Template"));
    } catch (const std::invalid_argument &e) { // a hand without fingers
        return fail(QString::fromStdString(e.what()));
    }
    return true;
}

bool Document::replaceObject(const QString &path, QString *error)
{
    try {
        auto object = std::make_shared<const model::GraspObject>(model::loadObject(path.toStdString(), m_packages));
        model::Body body(object->name, QFileInfo(path).absoluteFilePath().toStdString(),
            model::UrdfImport{ object->model, object->meshes });
        body.object = object;
        body.state.base = objectPose();
        model::forwardKinematics(*body.model, body.state, body.model->neutralConfiguration());
        model::World world = m_world;
        if (world.objects.empty())
            world.objects.push_back(std::move(body));
        else
            world.objects.front() = std::move(body);
        pushWorld(std::move(world), tr("Object %1").arg(QString::fromStdString(object->name)));
        return true;
    } catch (const std::exception &e) {
        if (error)
            *error = QString::fromStdString(e.what());
        return false;
    }
}

void Document::applyRefinement(const Eigen::Isometry3d &wrist, const Eigen::VectorXd &q, const RefinementRecord &record,
    const std::vector<model::GraspWaypoint> &refinedPath)
{
    if (!m_world.hand)
        return;
    m_undoStack->beginMacro(tr("Refine the grasp"));
    setWristPose(wrist);
    setHandConfiguration(q, tr("Refine the grasp"));
    std::vector<Waypoint> path = m_path;
    auto phase = [](auto &waypoints, const std::string &name) {
        return std::find_if(
            waypoints.begin(), waypoints.end(), [&](const auto &w) { return w.phase == QString::fromStdString(name); });
    };
    // The path's own timing stays: a phase it has keeps its time, and one it lacks keeps its place
    // from the refined "close" (the grasp as it touched, the squeeze 0.3 s later).
    double shift = 0.0;
    const auto refinedClose = std::find_if(
        refinedPath.begin(), refinedPath.end(), [](const model::GraspWaypoint &w) { return w.phase == "close"; });
    if (const auto close = phase(path, "close"); close != path.end() && refinedClose != refinedPath.end())
        shift = close->time - refinedClose->time;
    for (const model::GraspWaypoint &r : refinedPath) {
        Waypoint w = waypointIn(*m_world.hand->model, objectPose(), q, r);
        if (const auto it = phase(path, r.phase); it != path.end()) {
            w.time = it->time;
            *it = w;
        } else {
            w.time += shift;
            path.push_back(w);
        }
    }
    std::stable_sort(path.begin(), path.end(), [](const Waypoint &a, const Waypoint &b) { return a.time < b.time; });
    if (!(path == m_path))
        m_undoStack->push(new SetFingerPathCommand(this, tr("Refined closing"), m_path, path));
    if (m_world.hand->hand) {
        std::vector<ContactSetting> contacts = m_contacts;
        contacts.resize(m_world.hand->hand->fingers.size());
        for (const model::GraspContact &c : record.contacts)
            for (std::size_t f = 0; f < contacts.size(); ++f)
                if (m_world.hand->hand->fingers[f].name == c.finger)
                    contacts[f].force = c.force;
        if (contacts != m_contacts)
            m_undoStack->push(new SetContactsCommand(this, tr("Refined forces"), m_contacts, contacts));
    }
    RefinementRecord stamped = record;
    stamped.stamp(m_world.hand->state.q, wristPose());
    m_undoStack->push(new SetRefinementCommand(this, m_refinement, stamped));
    m_undoStack->endMacro();
}

} // namespace gw::app
