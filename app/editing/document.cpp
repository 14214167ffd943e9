#include "editing/document.h"

#include "attempt.h"
#include "editing/document_commands.h"

#include "model/bodies/object.h"
#include "model/core/errors.h"
#include "model/grasp/alignment.h"
#include "model/grasp/grasp_xml.h"
#include "model/kinematics/inverse_kinematics.h"
#include "model/kinematics/kinematics.h"
#include "model/kinematics/pose.h"

#include <QFileInfo>
#include <QUndoStack>

#include <cmath>

namespace gw::app {

Document::Document(model::PackagePath packages, QObject *parent)
    : QObject(parent)
    , m_packages(std::move(packages))
    , m_undoStack(new QUndoStack(this))
{
    connect(m_undoStack, &QUndoStack::cleanChanged, this, [this](bool clean) { emit modifiedChanged(!clean); });
}

Document::~Document() = default;

/// The world's hand body for a loaded hand, its base at `pose`, at the neutral configuration.
static model::Body handBody(
    std::shared_ptr<const model::Hand> hand, const std::filesystem::path &file, const Eigen::Isometry3d &pose)
{
    model::Body body(hand->name, file, model::UrdfImport{ hand->model, hand->meshes });
    body.hand = std::move(hand);
    body.state.base = pose;
    model::forwardKinematics(*body.model, body.state, body.model->neutralConfiguration());
    return body;
}

static bool isWorldFile(const QString &path)
{
    return path.endsWith(".gwworld.xml", Qt::CaseInsensitive) || path.endsWith(".gwworld", Qt::CaseInsensitive);
}

/// An object body from a file (URDF, mesh or object description), at the origin.
static model::Body objectBody(const QString &path, const model::PackagePath &packages)
{
    auto object = std::make_shared<const model::GraspObject>(model::loadObject(path.toStdString(), packages));
    model::Body body(object->name, QFileInfo(path).absoluteFilePath().toStdString(),
        model::UrdfImport{ object->model, object->meshes });
    body.object = object;
    model::forwardKinematics(*body.model, body.state, body.model->neutralConfiguration());
    return body;
}

bool Document::open(const QString &path, QString *error)
{
    if (isGraspFile(path))
        return openGrasp(path, {}, {}, error);
    const std::string file = path.toStdString();
    return attempt(
        [&] {
            if (isWorldFile(path)) {
                replaceWorld(model::instantiateWorld(model::readWorld(file), file, m_packages), path);
                return;
            }
            model::World world;
            auto hand = std::make_shared<const model::Hand>(model::loadHand(file, m_packages));
            if (hand->fingers.empty()) // no finger: an object's URDF (a YCB model.urdf, the scissors), not a hand
                world.objects.push_back(objectBody(path, m_packages));
            else
                world.hand.emplace(handBody(
                    std::move(hand), QFileInfo(path).absoluteFilePath().toStdString(), Eigen::Isometry3d::Identity()));
            replaceWorld(std::move(world), QString());
        },
        error);
}

bool Document::isGraspFile(const QString &path)
{
    return path.endsWith(".gwgrasp.xml", Qt::CaseInsensitive);
}

bool Document::openGrasp(
    const QString &path, const QString &hand, const QString &object, QString *error, bool *needsHand)
{
    if (needsHand)
        *needsHand = false;
    model::GraspFile file;
    model::World world;
    const bool loaded = attempt(
        [&] {
            file = model::loadGraspFile(path.toStdString());
            if (!hand.isEmpty())
                file.hand = std::filesystem::absolute(hand.toStdString()).lexically_normal();
            if (!object.isEmpty())
                file.object = std::filesystem::absolute(object.toStdString()).lexically_normal();
            if (file.hand.empty())
                return;
            world.hand.emplace(handBody(std::make_shared<const model::Hand>(model::loadHand(file.hand, m_packages)),
                file.hand, Eigen::Isometry3d::Identity()));
            if (!world.hand->hand || world.hand->hand->fingers.empty())
                throw std::invalid_argument(file.hand.string() + ": no finger found: this is not a hand");
            if (!file.object.empty())
                world.objects.push_back(objectBody(QString::fromStdString(file.object.string()), m_packages));
        },
        error);
    if (!loaded)
        return false;
    if (file.hand.empty()) {
        if (needsHand)
            *needsHand = true;
        if (error)
            *error = tr("%1 names no hand (a grasp file names it with <hand href>): give the hand, with --hand "
                        "HAND on the command line")
                         .arg(path);
        return false;
    }
    replaceWorld(std::move(world), path);
    setGrasp(file.grasp, tr("Open Grasp"));
    m_undoStack->clear(); // the grasp as opened is where the history starts, unmodified
    m_openedGrasp = file.grasp;
    emit modifiedChanged(false);
    return true;
}

bool Document::addObject(const QString &path, QString *error)
{
    return attempt(
        [&] {
            model::World world = m_world;
            world.objects.push_back(objectBody(path, m_packages));
            replaceWorld(std::move(world), m_filePath);
        },
        error);
}

void Document::pushWorld(model::World world, const QString &text)
{
    auto before = std::make_shared<const model::World>(m_world);
    auto after = std::make_shared<const model::World>(std::move(world));
    m_undoStack->push(new SetWorldCommand(this, text, before, after));
}

bool Document::loadHand(const QString &path, QString *error)
{
    return attempt(
        [&] {
            model::WorldBody wb;
            wb.file = std::filesystem::absolute(path.toStdString()).lexically_normal();
            if (m_world.hand)
                wb.pose = m_world.hand->state.base;
            model::World world = m_world;
            world.hand.emplace(
                handBody(std::make_shared<const model::Hand>(model::loadWorldHand(wb, m_packages)), wb.file, wb.pose));
            pushWorld(std::move(world), tr("Load hand %1").arg(QFileInfo(path).fileName()));
        },
        error);
}

bool Document::loadObject(const QString &path, QString *error)
{
    return attempt(
        [&] {
            model::World world = m_world;
            world.objects.push_back(objectBody(path, m_packages));
            pushWorld(std::move(world), tr("Load object %1").arg(QFileInfo(path).fileName()));
        },
        error);
}

bool Document::save(const QString &path, QString *error)
{
    const bool saved = attempt(
        [&] {
            if (!isGraspFile(path)) {
                model::saveWorld(model::describeWorld(m_world), path.toStdString());
                return;
            }
            if (!m_world.hand)
                throw std::invalid_argument(tr("there is no hand to save a grasp of").toStdString());
            model::GraspFile file;
            file.grasp = m_openedGrasp && !isModified() ? *m_openedGrasp : grasp();
            if (m_openedGrasp && file.grasp.name.empty())
                file.grasp.name = m_openedGrasp->name;
            file.hand = m_world.hand->file;
            if (!m_world.objects.empty())
                file.object = m_world.objects.front().file;
            model::saveGraspFile(file, path.toStdString());
            m_openedGrasp = file.grasp; // what the file now holds, saved as it is while unmodified
        },
        error);
    if (!saved)
        return false;
    if (m_filePath != path) {
        m_filePath = path;
        emit filePathChanged(path);
    }
    m_undoStack->setClean();
    return true;
}

void Document::clear()
{
    replaceWorld(model::World(), QString());
}

void Document::replaceWorld(model::World world, const QString &path)
{
    m_world = std::move(world);
    m_path.clear();
    m_beforePreview.reset();
    m_graspType = QStringLiteral("fingertip"); // a new world starts a new grasp
    m_refinement = {};
    m_openedGrasp.reset();
    m_contacts.assign(m_world.hand && m_world.hand->hand ? m_world.hand->hand->fingers.size() : 0, ContactSetting{});
    for (std::size_t f = 0; f < m_contacts.size(); ++f)
        m_contacts[f].force = std::min(2.0, m_world.hand->hand->fingers[f].maxForce);
    m_undoStack->clear();
    m_filePath = path;
    emit filePathChanged(path);
    emit worldReset();
    emit graspChanged();
    emit refinementChanged();
    emit modifiedChanged(false);
}

QString Document::displayName() const
{
    return m_filePath.isEmpty() ? tr("untitled") : QFileInfo(m_filePath).fileName();
}

bool Document::isModified() const
{
    return !m_undoStack->isClean();
}

QString Document::jointName(int qIndex) const
{
    if (!m_world.hand)
        return {};
    for (int j : m_world.hand->model->actuatedJoints()) {
        const model::Joint &joint = m_world.hand->model->joints()[j];
        if (joint.qIndex == qIndex)
            return QString::fromStdString(joint.name);
    }
    return {};
}

int Document::jointIndex(const QString &name) const
{
    if (!m_world.hand)
        return -1;
    const int j = m_world.hand->model->jointIndex(name.toStdString());
    if (j < 0 || m_world.hand->model->joints()[j].qSize != 1)
        return -1;
    return m_world.hand->model->joints()[j].qIndex;
}

void Document::setJointValue(int qIndex, double value, int mergeKey)
{
    if (!m_world.hand || qIndex < 0 || qIndex >= m_world.hand->model->nq() || !std::isfinite(value))
        return;
    const model::KinematicModel &m = *m_world.hand->model;
    const double clamped = std::clamp(value, m.lowerLimits()[qIndex], m.upperLimits()[qIndex]);
    const double old = m_world.hand->state.q[qIndex];
    if (clamped == old && mergeKey == 0)
        return;
    // Merges within one drag of one joint: the command's text names the joint.
    m_undoStack->push(new SetJointCommand(this, qIndex, old, clamped, mergeKey));
}

Eigen::Isometry3d Document::wristPose() const
{
    return m_world.hand ? m_world.hand->state.base : Eigen::Isometry3d::Identity();
}

Eigen::Isometry3d Document::objectPose() const
{
    return m_world.objects.empty() ? Eigen::Isometry3d::Identity() : m_world.objects.front().state.base;
}

bool Document::setWristPose(const Eigen::Isometry3d &world, int mergeKey)
{
    if (!m_world.hand || !model::isFinite(world))
        return false;
    const Eigen::Isometry3d pose = withUnitRotation(world);
    if (sameValue(pose, wristPose()) && mergeKey == 0)
        return true;
    m_undoStack->push(new MoveWristCommand(this, tr("Move the wrist"), wristPose(), pose, mergeKey));
    return true;
}

void Document::applyWristPose(const Eigen::Isometry3d &pose)
{
    m_world.hand->state.base = pose;
    emit handStateChanged();
}

void Document::applyContacts(const std::vector<ContactSetting> &contacts)
{
    m_contacts = contacts;
    emit graspChanged();
}

void Document::applyGraspType(const QString &type)
{
    m_graspType = type;
    emit graspChanged();
}

void Document::applyFingerPath(const std::vector<Waypoint> &path)
{
    m_path = path;
    emit graspChanged();
}

void Document::applyRefinementRecord(const RefinementRecord &record)
{
    m_refinement = record;
    emit refinementChanged();
}

void Document::applyObject(const std::shared_ptr<const model::GraspObject> &object)
{
    m_world.objects.front().object = object;
    emit objectChanged();
}

void Document::applyWorld(const model::World &world)
{
    m_world = world;
    emit worldReset();
}

void Document::setHandConfiguration(const Eigen::VectorXd &q, const QString &text, int mergeKey)
{
    if (!m_world.hand || q.size() != m_world.hand->model->nq() || !q.allFinite())
        return;
    const Eigen::VectorXd clamped = model::clampToLimits(*m_world.hand->model, q);
    if (sameValue(clamped, m_world.hand->state.q) && mergeKey == 0)
        return;
    m_undoStack->push(new SetConfigurationCommand(this, text, m_world.hand->state.q, clamped, mergeKey));
}

void Document::applyConfiguration(const Eigen::VectorXd &q)
{
    model::forwardKinematics(*m_world.hand->model, m_world.hand->state, q);
    emit handStateChanged();
}

const model::GraspObject *Document::object() const
{
    return m_world.objects.empty() ? nullptr : m_world.objects.front().object.get();
}

void Document::pushObject(std::shared_ptr<const model::GraspObject> object, const QString &text)
{
    m_undoStack->push(new SetObjectCommand(this, text, m_world.objects.front().object, std::move(object)));
}

bool Document::setObjectSurface(const model::SurfaceProperties &surface)
{
    if (!object() || !std::isfinite(surface.friction) || surface.friction < 0 || !std::isfinite(surface.stiffness)
        || (surface.soft && surface.stiffness <= 0))
        return false;
    auto changed = std::make_shared<model::GraspObject>(*object());
    changed->surface = surface;
    pushObject(std::move(changed), tr("Surface of %1").arg(QString::fromStdString(object()->name)));
    return true;
}

bool Document::setObjectMass(double kilograms)
{
    if (!object() || !(kilograms > 0) || !std::isfinite(kilograms))
        return false;
    pushObject(std::make_shared<model::GraspObject>(model::withMass(*object(), kilograms)),
        tr("Mass of %1").arg(QString::fromStdString(object()->name)));
    return true;
}

void Document::recordWaypoint(const QString &phase)
{
    if (!m_world.hand)
        return;
    std::vector<Waypoint> path = m_path;
    path.push_back({ phase, m_path.empty() ? 0.0 : m_path.back().time + 1.0, m_world.hand->state.q, wristPose() });
    m_undoStack->push(new SetFingerPathCommand(this, tr("Record %1").arg(phase), m_path, path));
}

void Document::removeWaypoint(int index)
{
    if (index < 0 || index >= static_cast<int>(m_path.size()))
        return;
    std::vector<Waypoint> path = m_path;
    path.erase(path.begin() + index);
    m_undoStack->push(new SetFingerPathCommand(this, tr("Remove waypoint %1").arg(m_path[index].phase), m_path, path));
}

std::pair<Eigen::VectorXd, Eigen::Isometry3d> Document::pathAt(double time) const
{
    if (m_path.empty())
        return { m_world.hand ? m_world.hand->state.q : Eigen::VectorXd(), wristPose() };
    if (time <= m_path.front().time)
        return { m_path.front().q, m_path.front().wrist };
    for (std::size_t i = 1; i < m_path.size(); ++i) {
        const Waypoint &a = m_path[i - 1], &b = m_path[i];
        if (time > b.time)
            continue;
        const double t = b.time > a.time ? (time - a.time) / (b.time - a.time) : 1.0;
        Eigen::Isometry3d wrist = Eigen::Isometry3d::Identity();
        wrist.linear()
            = Eigen::Quaterniond(a.wrist.linear()).slerp(t, Eigen::Quaterniond(b.wrist.linear())).toRotationMatrix();
        wrist.translation() = (1 - t) * a.wrist.translation() + t * b.wrist.translation();
        return { (1 - t) * a.q + t * b.q, wrist };
    }
    return { m_path.back().q, m_path.back().wrist };
}

void Document::preview(const Eigen::VectorXd &q, const Eigen::Isometry3d &wrist)
{
    if (!m_world.hand || q.size() != m_world.hand->model->nq())
        return;
    if (!m_beforePreview)
        m_beforePreview.emplace(m_world.hand->state.q, wristPose());
    m_world.hand->state.base = wrist;
    applyConfiguration(q);
}

void Document::endPreview()
{
    if (!m_beforePreview)
        return;
    m_world.hand->state.base = m_beforePreview->second;
    applyConfiguration(m_beforePreview->first);
    m_beforePreview.reset();
}

bool Document::setContact(int finger, const ContactSetting &contact)
{
    if (!m_world.hand || !m_world.hand->hand || finger < 0
        || finger >= static_cast<int>(m_world.hand->hand->fingers.size()) || !std::isfinite(contact.force)
        || contact.force < 0)
        return false;
    std::vector<ContactSetting> all = m_contacts;
    all.resize(m_world.hand->hand->fingers.size());
    if (all[finger] == contact && all.size() == m_contacts.size())
        return true;
    all[finger] = contact;
    m_undoStack->push(new SetContactsCommand(this,
        tr("Contact of %1").arg(QString::fromStdString(m_world.hand->hand->fingers[finger].name)), m_contacts, all));
    return true;
}

void Document::setGraspType(const QString &type)
{
    if (type == m_graspType || (type != "fingertip" && type != "whole-hand"))
        return;
    m_undoStack->push(new SetGraspTypeCommand(this, m_graspType, type));
}

void Document::applyJointValue(int qIndex, double value)
{
    model::Body &hand = *m_world.hand;
    Eigen::VectorXd q = hand.state.q;
    q[qIndex] = value;
    model::forwardKinematics(*hand.model, hand.state, q);
    emit handStateChanged();
}

bool Document::storeStudies(const std::vector<model::StudyRecord> &studies, const model::ValidationRecord &nominal)
{
    if (!refinementIsCurrent() || studies.empty())
        return false;
    RefinementRecord record = m_refinement;
    if (!record.validation)
        record.validation = nominal;
    for (const model::StudyRecord &s : studies)
        record.validation->storeStudy(s);
    m_undoStack->beginMacro(tr("Store the Study"));
    m_undoStack->push(new SetRefinementCommand(this, m_refinement, record));
    m_undoStack->endMacro();
    return true;
}

bool Document::refinementIsCurrent() const
{
    if (!m_world.hand || !m_refinement.quality)
        return false;
    return m_refinement.describes(m_world.hand->state.q, wristPose());
}

} // namespace gw::app
