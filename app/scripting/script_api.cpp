#include "scripting/script_api.h"
#include "scene/scene_view.h"
#include "scripting/script_values.h"
#include "widgets/viewport/viewport.h"

#include "editing/document_history.h"

#include "database/database_controller.h"
#include "editing/document.h"
#include "refinement/refinement_controller.h"
#include "scripting/script_database_api.h"
#include "window/main_window.h"

#include <QApplication>
#include <QDockWidget>
#include <QEventLoop>
#include <QFileInfo>
#include <QImage>
#include <QJSEngine>
#include <QMenu>
#include <QScrollArea>
#include <QTimer>
#include <QUndoStack>

#include "model/kinematics/kinematics.h"
#include "model/kinematics/pose.h"

#include <cmath>
#include <iostream>

namespace gw::app {

AppApi::AppApi(MainWindow *window, QJSEngine *engine, QObject *parent)
    : QObject(parent)
    , m_window(window)
    , m_engine(engine)
{
}

void AppApi::fail(const QString &message)
{
    m_engine->throwError(QJSValue::GenericError, message);
}

QString AppApi::version() const
{
    return QApplication::applicationVersion();
}
QString AppApi::fileName() const
{
    return m_window->document()->filePath();
}
bool AppApi::modified() const
{
    return m_window->document()->isModified();
}
int AppApi::undoCount() const
{
    return m_window->document()->undoStack()->count();
}
int AppApi::undoIndex() const
{
    return m_window->document()->undoStack()->index();
}

QString AppApi::history() const
{
    return m_window->history()->active() == DocumentHistory::Document::World ? QStringLiteral("world")
                                                                             : QStringLiteral("database");
}

void AppApi::setHistory(const QString &document)
{
    if (document != "world" && document != "database") {
        m_engine->throwError(QJSValue::RangeError,
            tr("app.history: '%1' is no document; it is \"world\" or \"database\"").arg(document));
        return;
    }
    m_window->history()->setActive(
        document == "world" ? DocumentHistory::Document::World : DocumentHistory::Document::Database);
}

QObject *AppApi::database()
{
    auto *controller = m_window->databaseController();
    if (!controller || !controller->database())
        return nullptr;
    if (!m_database) {
        m_database = new DatabaseApi(controller, m_engine, this);
        QJSEngine::setObjectOwnership(m_database, QJSEngine::CppOwnership);
    }
    return m_database;
}

void AppApi::openDatabase(const QString &path)
{
    QString error;
    if (!m_window->databaseController()->open(path, &error))
        fail(error);
}

void AppApi::newDatabase(const QString &path)
{
    QString error;
    if (!m_window->databaseController()->create(path, &error))
        fail(error);
}

void AppApi::open(const QString &path)
{
    QString error;
    if (!m_window->document()->open(path, &error))
        fail(error);
}

void AppApi::loadHand(const QString &path)
{
    QString error;
    if (!m_window->document()->loadHand(path, &error))
        fail(error);
}

void AppApi::loadObject(const QString &path)
{
    QString error;
    if (!m_window->document()->loadObject(path, &error))
        fail(error);
}

void AppApi::save(const QString &path)
{
    const QString target = path.isEmpty() ? m_window->document()->filePath() : path;
    if (target.isEmpty())
        return fail(tr("app.save: the document has no file yet; give a path"));
    QString error;
    if (!m_window->document()->save(target, &error))
        fail(error);
}

void AppApi::undo()
{
    m_window->document()->undoStack()->undo();
}
void AppApi::redo()
{
    m_window->document()->undoStack()->redo();
}

void AppApi::fitView()
{
    m_window->viewport()->view().viewAll();
    m_window->viewport()->redraw();
}

void AppApi::screenshot(const QString &path, const QString &panel)
{
    QImage image;
    if (panel.isEmpty()) {
        QApplication::processEvents(); // panels rebuilt by the script lay themselves out first
        image = m_window->screenshot();
    } else {
        QDockWidget *dock = nullptr;
        for (QDockWidget *d : m_window->findChildren<QDockWidget *>())
            if (d->windowTitle() == panel)
                dock = d;
        // A menu by its object name ("DatabaseMenu"), drawn as it opens.
        if (QMenu *menu = m_window->findChild<QMenu *>(panel); !dock && menu) {
            menu->ensurePolished();
            menu->adjustSize();
            image = menu->grab().toImage();
            if (image.isNull() || !image.save(path, "PNG"))
                fail(tr("app.screenshot: cannot write %1").arg(path));
            return;
        }
        if (!dock)
            return fail(tr("app.screenshot: there is no panel or menu '%1'").arg(panel));
        dock->show();
        dock->raise();
        QApplication::processEvents();
        // A panel that scrolls in its dock is drawn whole, not just the part in view.
        if (auto *scroll = qobject_cast<QScrollArea *>(dock->widget()); scroll && scroll->widget()) {
            QWidget *inner = scroll->widget();
            inner->resize(inner->width(), std::max(inner->height(), inner->sizeHint().height()));
            image = inner->grab().toImage();
        } else {
            image = dock->grab().toImage();
        }
    }
    if (image.isNull() || !image.save(path, "PNG"))
        fail(tr("app.screenshot: cannot write %1").arg(path));
}

void AppApi::wait(int ms)
{
    if (ms < 0 || ms > 600000) {
        m_engine->throwError(QJSValue::RangeError, tr("app.wait: %1 ms is not between 0 and 600000").arg(ms));
        return;
    }
    QEventLoop loop;
    QTimer::singleShot(ms, &loop, &QEventLoop::quit);
    loop.exec();
}

void AppApi::quit(int code)
{
    m_quitRequested = true;
    m_exitCode = code;
    m_engine->setInterrupted(true); // stops the script here
}

HandApi::HandApi(Document *document, QJSEngine *engine, QObject *parent)
    : QObject(parent)
    , m_document(document)
    , m_engine(engine)
{
}

QStringList HandApi::joints() const
{
    QStringList names;
    if (const model::Body *hand = m_document->hand())
        for (int j : hand->model->actuatedJoints())
            if (hand->model->joints()[j].qSize == 1)
                names << QString::fromStdString(hand->model->joints()[j].name);
    return names;
}

QString HandApi::name() const
{
    const model::Body *hand = m_document->hand();
    return hand ? QString::fromStdString(hand->model->name) : QString();
}

int HandApi::coordinate(const QString &name, const char *function)
{
    if (!m_document->hand()) {
        m_engine->throwError(QJSValue::GenericError, tr("%1: no hand is loaded").arg(function));
        return -1;
    }
    const int q = m_document->jointIndex(name);
    if (q < 0)
        m_engine->throwError(QJSValue::RangeError,
            tr("%1: the hand has no actuated joint '%2'; its joints are %3").arg(function, name, joints().join(", ")));
    return q;
}

double HandApi::joint(const QString &name)
{
    const int q = coordinate(name, "hand.joint");
    return q < 0 ? std::nan("") : m_document->hand()->state.q[q];
}

void HandApi::setJoint(const QString &name, double value)
{
    const int q = coordinate(name, "hand.setJoint");
    if (q < 0)
        return;
    if (!std::isfinite(value)) {
        m_engine->throwError(
            QJSValue::RangeError, tr("hand.setJoint: the value for '%1' is not a finite number").arg(name));
        return;
    }
    m_document->setJointValue(q, value);
}

QStringList HandApi::fingers() const
{
    QStringList names;
    if (const model::Body *hand = m_document->hand(); hand && hand->hand)
        for (const model::Finger &f : hand->hand->fingers)
            names << QString::fromStdString(f.name);
    return names;
}

int HandApi::fingerIndex(const QString &name, const char *function)
{
    const int i = fingers().indexOf(name);
    if (i < 0)
        m_engine->throwError(QJSValue::RangeError,
            tr("%1: the hand has no finger '%2'; its fingers are %3").arg(function, name, fingers().join(", ")));
    return i;
}

bool HandApi::frameOk(const QString &frame, const QString &other, const char *function)
{
    if (frame == "world" || frame == other)
        return true;
    m_engine->throwError(
        QJSValue::RangeError, tr("%1: the frame is \"world\" or \"%2\", not \"%3\"").arg(function, other, frame));
    return false;
}

Eigen::Isometry3d HandApi::frameTransform(const QString &frame) const
{
    const model::Body *hand = m_document->hand();
    if (frame == "object")
        return m_document->objectPose();
    if (frame == "palm" && hand && hand->hand)
        return model::linkWorldPose(hand->state, hand->hand->palmLink);
    return Eigen::Isometry3d::Identity();
}

QJSValue HandApi::wristPose(const QString &frame)
{
    if (!frameOk(frame, "object", "hand.wristPose"))
        return {};
    const Eigen::Isometry3d p = frameTransform(frame).inverse() * m_document->wristPose();
    const Eigen::Vector3d rpy = model::rpyFromRotation(p.linear());
    QJSValue o = m_engine->newObject();
    o.setProperty("x", p.translation().x());
    o.setProperty("y", p.translation().y());
    o.setProperty("z", p.translation().z());
    o.setProperty("roll", rpy.x());
    o.setProperty("pitch", rpy.y());
    o.setProperty("yaw", rpy.z());
    return o;
}

void HandApi::setWristPose(const QJSValue &pose, const QString &frame)
{
    if (!m_document->hand())
        return m_engine->throwError(QJSValue::GenericError, tr("hand.setWristPose: no hand is loaded"));
    if (!frameOk(frame, "object", "hand.setWristPose"))
        return;
    // Keys left out keep their current value.
    const QJSValue now = wristPose(frame);
    double v[6];
    const char *keys[6] = { "x", "y", "z", "roll", "pitch", "yaw" };
    for (int i = 0; i < 6; ++i) {
        const QJSValue given = pose.property(keys[i]);
        v[i] = given.isUndefined() ? now.property(keys[i]).toNumber() : given.toNumber();
        if (!given.isUndefined() && (!given.isNumber() || !std::isfinite(v[i])))
            return m_engine->throwError(
                QJSValue::RangeError, tr("hand.setWristPose: %1 is not a finite number").arg(keys[i]));
    }
    m_document->setWristPose(frameTransform(frame) * model::poseFromXyzRpy({ v[0], v[1], v[2] }, { v[3], v[4], v[5] }));
}

QJSValue HandApi::fingertip(const QString &finger, const QString &frame)
{
    const int f = fingerIndex(finger, "hand.fingertip");
    if (f < 0 || !frameOk(frame, "palm", "hand.fingertip"))
        return {};
    return toArray(m_engine, frameTransform(frame).inverse() * m_document->fingertip(f));
}

double HandApi::setFingertip(const QString &finger, const QJSValue &position, const QString &frame)
{
    const int f = fingerIndex(finger, "hand.setFingertip");
    if (f < 0 || !frameOk(frame, "palm", "hand.setFingertip"))
        return std::nan("");
    bool ok = false;
    const Eigen::Vector3d p = toVector(position, &ok);
    if (!ok) {
        m_engine->throwError(QJSValue::TypeError, tr("hand.setFingertip: the position is not three finite numbers"));
        return std::nan("");
    }
    return m_document->setFingertip(f, frameTransform(frame) * p);
}

void HandApi::preshape(const QString &name)
{
    if (!m_document->applyPreshape(name))
        m_engine->throwError(QJSValue::RangeError, tr("hand.preshape: the hand has no preshape '%1'").arg(name));
}

void ConsoleApi::write(int stream, const QString &text)
{
    (stream == 0 ? std::cout : std::cerr) << text.toStdString() << std::endl;
}

} // namespace gw::app
