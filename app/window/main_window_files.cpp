// The main window's files: open, save, the title with each document's mark, the recent worlds, the
// "save changes?" prompt, and the window's picture.
#include "window/main_window.h"

#include "database/database_controller.h"
#include "editing/document.h"
#include "editing/document_history.h"
#include "widgets/viewport/viewport.h"
#include "window/recent_files.h"

#include <QApplication>
#include <QFileDialog>
#include <QFileInfo>
#include <QImage>
#include <QMessageBox>
#include <QPainter>
#include <QStatusBar>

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
    if (!m_document->open(path, &error)) {
        reportError(tr("Cannot open %1").arg(QFileInfo(path).fileName()), error);
        return false;
    }
    addRecentFile(path);
    statusBar()->showMessage(tr("Opened %1").arg(QFileInfo(path).fileName()), 5000);
    return true;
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
        tr("Graspwright worlds (*.gwworld.xml);;Hands and objects (*.urdf *.stl *.obj *.dae *.glb "
           "*.gltf *.ply);;All files (*)"));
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

bool MainWindow::saveAs()
{
    QString path = QFileDialog::getSaveFileName(
        this, tr("Save World As"), m_document->filePath(), tr("Graspwright worlds (*.gwworld.xml)"));
    if (path.isEmpty())
        return false;
    if (!path.endsWith(".gwworld.xml"))
        path += ".gwworld.xml";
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
