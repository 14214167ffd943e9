#include "document.h"

#include "undo_commands.h"

#include "model/errors.h"
#include "model/kinematics.h"

#include <QFileInfo>
#include <QUndoStack>

#include <cmath>

namespace gw::app {

Document::Document(model::PackagePath packages, QObject *parent)
    : QObject(parent)
    , m_packages(std::move(packages))
    , m_undoStack(new QUndoStack(this))
{
    connect(m_undoStack, &QUndoStack::cleanChanged, this,
        [this](bool clean) { emit modifiedChanged(!clean); });
}

Document::~Document() = default;

static bool isWorldFile(const QString &path)
{
    return path.endsWith(".gwworld.xml", Qt::CaseInsensitive)
        || path.endsWith(".gwworld", Qt::CaseInsensitive);
}

bool Document::open(const QString &path, QString *error)
{
    const std::string file = path.toStdString();
    try {
        if (isWorldFile(path)) {
            replaceWorld(model::instantiateWorld(model::readWorld(file), file, m_packages), path);
        } else {
            model::World world;
            auto hand = std::make_shared<const model::Hand>(model::loadHand(file, m_packages));
            world.hand.emplace(hand->name, QFileInfo(path).absoluteFilePath().toStdString(),
                model::UrdfImport{hand->model, hand->meshes});
            world.hand->hand = hand;
            model::forwardKinematics(
                *world.hand->model, world.hand->state, world.hand->model->neutralConfiguration());
            replaceWorld(std::move(world), QString());
        }
        return true;
    } catch (const std::exception &e) {
        if (error)
            *error = QString::fromStdString(e.what());
        return false;
    }
}

bool Document::addObject(const QString &path, QString *error)
{
    try {
        const QFileInfo info(path);
        model::Body body(info.completeBaseName().toStdString(),
            info.absoluteFilePath().toStdString(),
            model::importBody(path.toStdString(), m_packages));
        model::forwardKinematics(*body.model, body.state, body.model->neutralConfiguration());
        model::World world = m_world;
        world.objects.push_back(std::move(body));
        replaceWorld(std::move(world), m_filePath);
        return true;
    } catch (const std::exception &e) {
        if (error)
            *error = QString::fromStdString(e.what());
        return false;
    }
}

bool Document::save(const QString &path, QString *error)
{
    try {
        model::saveWorld(model::describeWorld(m_world), path.toStdString());
    } catch (const std::exception &e) {
        if (error)
            *error = QString::fromStdString(e.what());
        return false;
    }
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
    m_undoStack->clear();
    m_filePath = path;
    emit filePathChanged(path);
    emit worldReset();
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
    m_undoStack->push(new SetJointValue(this, qIndex, old, clamped, mergeKey));
}

void Document::applyJointValue(int qIndex, double value)
{
    model::Body &hand = *m_world.hand;
    Eigen::VectorXd q = hand.state.q;
    q[qIndex] = value;
    model::forwardKinematics(*hand.model, hand.state, q);
    emit handStateChanged();
}

} // namespace gw::app
