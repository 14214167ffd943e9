// The main window's files: open (a grasp file with its hand and object, files dropped onto the
// window), save, the title with each document's mark, the recent worlds, the "save changes?"
// prompt, and the window's picture.
#include "window/main_window.h"

#include "database/database_controller.h"
#include "editing/document.h"
#include "editing/document_history.h"
#include "model/bodies/hand.h"
#include "scene/scene_view.h"
#include "widgets/viewport/viewport.h"
#include "window/recent_files.h"

#include <QApplication>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QImage>
#include <QMessageBox>
#include <QMimeData>
#include <QPainter>
#include <QStatusBar>
#include <QTimer>
#include <QUrl>

#include <iostream>

namespace gw::app {

void MainWindow::updateTitle()
{
    // Each document with its own mark: "pen_grasp.gwworld.xml* · trident-sample* — Graspwright".
    QString title = tr("%1[*]").arg(m_document->displayName()), database;
    if (m_database && m_database->database()) {
        database = QString::fromStdString(m_database->database()->name());
        title += tr(" · %1%2").arg(database, m_database->isModified() ? "*" : "");
    }
    setWindowTitle(tr("%1 — Graspwright").arg(title));
    setWindowModified(m_document->isModified());
    if (m_history)
        m_history->setNames(m_document->displayName(), database);
}

QStringList MainWindow::recentFiles() const
{
    return m_recent->files();
}

void MainWindow::addRecentFile(const QString &path)
{
    m_recent->add(path);
}

void MainWindow::reportError(const QString &title, const QString &message)
{
    statusBar()->showMessage(message, 10000);
    if (m_interactive)
        QMessageBox::warning(this, title, message);
    else
        std::cerr << "graspwright: " << message.toStdString() << std::endl;
}

bool MainWindow::openFile(const QString &path)
{
    QString error;
    if (DatabaseController::isDatabasePath(path)) { // into the database browser
        if (!m_database->open(path, &error))
            reportError(tr("Cannot open %1").arg(QFileInfo(path).fileName()), error);
        return error.isEmpty();
    }
    if (Document::isGraspFile(path))
        return openGraspFile(path);
    if (!m_document->open(path, &error)) {
        reportError(tr("Cannot open %1").arg(QFileInfo(path).fileName()), error);
        return false;
    }
    addRecentFile(path);
    statusBar()->showMessage(tr("Opened %1").arg(QFileInfo(path).fileName()), 5000);
    return true;
}

bool MainWindow::openGraspFile(const QString &path, const QString &hand, const QString &object)
{
    QString error;
    bool needsHand = false;
    const QString name = QFileInfo(path).fileName();
    if (m_document->openGrasp(path, hand, object, &error, &needsHand)) {
        // The scene was framed when the world came, before the grasp moved the hand onto the object.
        m_viewport->view().viewAll();
        m_viewport->redraw();
        addRecentFile(path);
        statusBar()->showMessage(m_document->world().objects.empty()
                ? tr("Opened %1; it names no object, the grasp is shown on the hand alone").arg(name)
                : tr("Opened %1").arg(name),
            5000);
        return true;
    }
    if (needsHand && m_interactive) {
        statusBar()->showMessage(tr("%1 names no hand: choose the hand it is for").arg(name));
        const QString chosen = QFileDialog::getOpenFileName(this, tr("%1 names no hand: choose the hand").arg(name),
            QFileInfo(path).absolutePath(), tr("Hands (*.urdf *.gwhand.xml);;All files (*)"));
        if (!chosen.isEmpty())
            return openGraspFile(path, chosen, object);
        statusBar()->showMessage(tr("%1 was not opened: it names no hand").arg(name), 10000);
        return false;
    }
    reportError(tr("Cannot open %1").arg(name), error);
    return false;
}

/// A file a hand may come from (a URDF or a hand description, as loadHand reads); anything else that
/// is not a world, a grasp file or a database is an object's (a description or a mesh).
static bool mayBeHand(const QString &f)
{
    return f.endsWith(".urdf", Qt::CaseInsensitive) || f.endsWith(".gwhand.xml", Qt::CaseInsensitive);
}

/// Whether a file a hand may come from is a hand's: a URDF in which no finger is found is an
/// object's (a YCB model.urdf). One that does not load counts as a hand's, whose opening says why.
static bool isHand(const QString &f, const model::PackagePath &packages)
{
    if (!f.endsWith(".urdf", Qt::CaseInsensitive))
        return mayBeHand(f);
    try {
        return !model::loadHand(f.toStdString(), packages).fingers.empty();
    } catch (const std::exception &) {
        return true;
    }
}

bool MainWindow::openFiles(const QStringList &files, const QString &hand, const QString &object, bool dropped)
{
    bool first = true;
    QStringList objects;
    for (const QString &f : files) {
        if (DatabaseController::isDatabasePath(f)) {
            if (!openFile(f))
                return false;
            continue;
        }
        const bool world = f.endsWith(".gwworld.xml", Qt::CaseInsensitive);
        if (Document::isGraspFile(f)) {
            if (!openGraspFile(f, hand, object))
                return false;
            first = false;
        } else if (world || (first && (dropped ? isHand(f, m_document->packages()) : mayBeHand(f)))) {
            if (!openFile(f))
                return false;
            first = false;
        } else {
            objects << f;
        }
    }
    for (const QString &f : objects) {
        QString error;
        // Objects that come with a world or a hand, or on the command line, join the world as it
        // opens; dropped alone, they are added to the world as it stands, one undo step each.
        if (!(dropped && first ? m_document->loadObject(f, &error) : m_document->addObject(f, &error))) {
            reportError(tr("Cannot open %1").arg(QFileInfo(f).fileName()), error);
            return false;
        }
    }
    return true;
}

/// The local files of a drag, or none when anything in it is not a local file.
static QStringList droppedFiles(const QMimeData *data)
{
    QStringList files;
    if (!data || !data->hasUrls())
        return files;
    for (const QUrl &url : data->urls()) {
        if (!url.isLocalFile())
            return {};
        files << url.toLocalFile();
    }
    return files;
}

void MainWindow::loadDialog(bool hand)
{
    const QString path = QFileDialog::getOpenFileName(this, hand ? tr("Load Hand") : tr("Load Object"), QString(),
        hand ? tr("Hands (*.urdf *.gwhand.xml);;All files (*)")
             : tr("Objects (*.urdf *.gwobject.xml *.stl *.obj *.dae *.glb *.gltf *.ply);;All files (*)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!(hand ? m_document->loadHand(path, &error) : m_document->loadObject(path, &error)))
        reportError(tr("Cannot load %1").arg(QFileInfo(path).fileName()), error);
}

void MainWindow::dragEnterEvent(QDragEnterEvent *event)
{
    if (!droppedFiles(event->mimeData()).isEmpty())
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent *event)
{
    const QStringList files = droppedFiles(event->mimeData());
    if (files.isEmpty())
        return;
    event->acceptProposedAction();
    // After the drop has ended, so that no dialog (save changes?, the hand a grasp file lacks) holds
    // the drag's source. Only the documents the files replace are asked about, as File > Open does;
    // objects alone join the world as it stands.
    QTimer::singleShot(0, this, [this, files] {
        bool database = false, document = false;
        for (const QString &f : files) {
            if (DatabaseController::isDatabasePath(f))
                database = true;
            else if (Document::isGraspFile(f) || f.endsWith(".gwworld.xml", Qt::CaseInsensitive)
                || isHand(f, m_document->packages()))
                document = true;
        }
        if ((database && !m_database->confirmDiscard()) || (document && !maybeSave()))
            return;
        openFiles(files, {}, {}, true);
    });
}

bool MainWindow::saveFile(const QString &path)
{
    QString error;
    if (!m_document->save(path, &error)) {
        reportError(tr("Cannot save %1").arg(QFileInfo(path).fileName()), error);
        return false;
    }
    addRecentFile(path);
    statusBar()->showMessage(tr("Saved %1").arg(QFileInfo(path).fileName()), 5000);
    return true;
}

QImage MainWindow::screenshot()
{
    QImage image = grab().toImage();
    if (m_viewport->backend() == widgets::Viewport::Backend::OpenGLWindow) {
        // A native GL window is not part of the widgets' grab: draw its picture in.
        const QImage view = m_viewport->renderImage();
        QPainter painter(&image);
        const QPoint at = m_viewport->mapTo(this, QPoint(0, 0));
        painter.drawImage(at, view); // at its own size: a native window may lag a resize by a frame
    }
    return image;
}

bool MainWindow::maybeSave()
{
    if (!m_document->isModified() || !m_interactive)
        return true;
    const auto answer = QMessageBox::warning(this, tr("Unsaved changes"),
        tr("The world %1 has unsaved changes. Save them?").arg(m_document->displayName()),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save)
        return save();
    return answer == QMessageBox::Discard;
}

void MainWindow::newDocument()
{
    if (maybeSave())
        m_document->clear();
}

void MainWindow::openDialog()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Open"), QString(),
        tr("Graspwright files (*.gwworld.xml *.gwgrasp.xml *.gwdb.xml index.xml);;Graspwright worlds "
           "(*.gwworld.xml);;Grasp files (*.gwgrasp.xml);;Grasp databases (*.gwdb.xml index.xml);;Hands and "
           "objects (*.urdf *.stl *.obj *.dae *.glb *.gltf *.ply);;All files (*)"));
    if (path.isEmpty())
        return;
    // Only the document the file replaces is asked about: a database leaves the world as it is.
    const bool database = DatabaseController::isDatabasePath(path);
    if (database ? !m_database->confirmDiscard() : !maybeSave())
        return;
    openFile(path);
}

bool MainWindow::save()
{
    if (m_document->filePath().isEmpty())
        return saveAs();
    return saveFile(m_document->filePath());
}

bool MainWindow::saveAs(bool grasp)
{
    const QString worlds = tr("Graspwright worlds (*.gwworld.xml)"), grasps = tr("Grasp files (*.gwgrasp.xml)");
    grasp = grasp || m_document->isGraspDocument();
    QString chosen = grasp ? grasps : worlds;
    QString path = QFileDialog::getSaveFileName(this, grasp ? tr("Save Grasp As") : tr("Save World As"),
        m_document->filePath(), grasp ? grasps + ";;" + worlds : worlds + ";;" + grasps, &chosen);
    if (path.isEmpty())
        return false;
    const QString suffix = chosen == grasps ? ".gwgrasp.xml" : ".gwworld.xml";
    if (!path.endsWith(".gwworld.xml", Qt::CaseInsensitive) && !Document::isGraspFile(path))
        path += suffix;
    return saveFile(path);
}

void MainWindow::about()
{
    QMessageBox::about(this, tr("About Graspwright"),
        tr("<h3>Graspwright %1</h3><p>Build grasp databases for robotic hands: pose grasps, refine "
           "them "
           "with physics, validate them and store them in a tree-structured XML database.</p>")
            .arg(QApplication::applicationVersion()));
}

} // namespace gw::app
