#include "script_api.h"

#include "document.h"
#include "main_window.h"

#include <QApplication>
#include <QFileInfo>
#include <QImage>
#include <QJSEngine>
#include <QUndoStack>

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

void AppApi::open(const QString &path)
{
    QString error;
    if (!m_window->document()->open(path, &error))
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

void AppApi::screenshot(const QString &path)
{
    const QImage image = m_window->screenshot();
    if (image.isNull() || !image.save(path, "PNG"))
        fail(tr("app.screenshot: cannot write %1").arg(path));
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
            tr("%1: the hand has no actuated joint '%2'; its joints are %3")
                .arg(function, name, joints().join(", ")));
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
        m_engine->throwError(QJSValue::RangeError,
            tr("hand.setJoint: the value for '%1' is not a finite number").arg(name));
        return;
    }
    m_document->setJointValue(q, value);
}

void ConsoleApi::write(int stream, const QString &text)
{
    (stream == 0 ? std::cout : std::cerr) << text.toStdString() << std::endl;
}

} // namespace gw::app
