#include "main_window.h"

#include "document.h"

#include "scene/scene_view.h"
#include "widgets/joint_panel.h"
#include "widgets/viewport.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QUndoStack>

#include <iostream>

namespace gw::app {

namespace {
constexpr int kMaxRecentFiles = 10;
const char *kRecentFilesKey = "recentFiles";
const char *kGeometryKey = "mainWindow/geometry";
const char *kStateKey = "mainWindow/state";
} // namespace

MainWindow::MainWindow(Document *document, QSettings *settings, bool interactive, QWidget *parent)
    : QMainWindow(parent)
    , m_document(document)
    , m_settings(settings)
    , m_interactive(interactive)
    , m_viewport(new widgets::Viewport(widgets::Viewport::Backend::Auto, this))
    , m_jointPanel(new widgets::JointPanel)
    , m_handLabel(new QLabel(this))
{
    setObjectName("MainWindow");
    setCentralWidget(m_viewport);
    resize(1280, 800);

    auto *scroll = new QScrollArea;
    scroll->setWidget(m_jointPanel);
    scroll->setWidgetResizable(true);
    auto *jointDock = new QDockWidget(tr("Joints"), this);
    jointDock->setObjectName("JointDock");
    jointDock->setWidget(scroll);
    jointDock->setMinimumWidth(340);
    addDockWidget(Qt::RightDockWidgetArea, jointDock);

    createActions();
    createMenus();
    if (QMenu *view = menuBar()->findChild<QMenu *>("ViewMenu"))
        view->addAction(jointDock->toggleViewAction());
    statusBar()->addPermanentWidget(m_handLabel);

    connect(m_jointPanel, &widgets::JointPanel::jointEdited, m_document, &Document::setJointValue);
    connect(m_document, &Document::worldReset, this, &MainWindow::rebuildScene);
    connect(m_document, &Document::handStateChanged, this, &MainWindow::syncHand);
    connect(m_document, &Document::filePathChanged, this, &MainWindow::updateTitle);
    connect(m_document, &Document::modifiedChanged, this, &MainWindow::updateTitle);

    restoreGeometry(m_settings->value(kGeometryKey).toByteArray());
    restoreState(m_settings->value(kStateKey).toByteArray());
    updateRecentMenu();
    rebuildScene();
    updateTitle();
    if (!m_viewport->renderError().isEmpty())
        statusBar()->showMessage(m_viewport->renderError());
}

MainWindow::~MainWindow() = default;

void MainWindow::createActions()
{
    QMenu *file = menuBar()->addMenu(tr("&File"));
    file->setObjectName("FileMenu");
    file->addAction(tr("&New"), QKeySequence::New, this, &MainWindow::newDocument)
        ->setObjectName("actionNew");
    file->addAction(tr("&Open…"), QKeySequence::Open, this, &MainWindow::openDialog)
        ->setObjectName("actionOpen");
    m_recentMenu = file->addMenu(tr("Open &Recent"));
    m_recentMenu->setObjectName("RecentMenu");
    file->addSeparator();
    file->addAction(tr("&Save"), QKeySequence::Save, this, &MainWindow::save)
        ->setObjectName("actionSave");
    file->addAction(tr("Save &As…"), QKeySequence::SaveAs, this, &MainWindow::saveAs)
        ->setObjectName("actionSaveAs");
    file->addSeparator();
    QAction *quit = file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
    quit->setObjectName("actionQuit");
    quit->setMenuRole(QAction::QuitRole);

    QMenu *edit = menuBar()->addMenu(tr("&Edit"));
    edit->setObjectName("EditMenu");
    QAction *undo = m_document->undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    undo->setObjectName("actionUndo");
    QAction *redo = m_document->undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setShortcuts({ QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence::Redo });
    redo->setObjectName("actionRedo");
    edit->addAction(undo);
    edit->addAction(redo);
}

void MainWindow::createMenus()
{
    using NamedView = scene::SceneView::NamedView;
    QMenu *view = menuBar()->addMenu(tr("&View"));
    view->setObjectName("ViewMenu");
    const struct {
        const char *text;
        QKeySequence key;
        NamedView named;
    } views[] = { { QT_TR_NOOP("&Fit All"), QKeySequence(Qt::Key_F), NamedView::Iso },
        { QT_TR_NOOP("F&ront"), QKeySequence(Qt::Key_1), NamedView::Front },
        { QT_TR_NOOP("&Side"), QKeySequence(Qt::Key_3), NamedView::Right },
        { QT_TR_NOOP("&Top"), QKeySequence(Qt::Key_7), NamedView::Top } };
    for (const auto &v : views) {
        const NamedView named = v.named;
        view->addAction(tr(v.text), v.key, this, [this, named] {
            m_viewport->view().viewAll(named);
            m_viewport->redraw();
        });
    }
    view->addSeparator();
    m_gridAction = view->addAction(tr("Show &Grid"));
    m_gridAction->setCheckable(true);
    m_gridAction->setChecked(true);
    connect(m_gridAction, &QAction::toggled, this, [this](bool on) {
        m_viewport->view().setGridVisible(on);
        m_viewport->redraw();
    });
    view->addSeparator();

    QMenu *help = menuBar()->addMenu(tr("&Help"));
    help->setObjectName("HelpMenu");
    help->addAction(tr("&About Graspwright"), this, &MainWindow::about)
        ->setMenuRole(QAction::AboutRole);
    help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
}

void MainWindow::rebuildScene()
{
    using Role = scene::SceneView::Role;
    scene::SceneView &view = m_viewport->view();
    view.clearBodies();
    m_handBody = -1;
    const model::World &world = m_document->world();
    if (world.hand)
        m_handBody = view.addBody(world.hand->model, world.hand->state, Role::Hand);
    for (const model::Body &o : world.objects)
        view.addBody(o.model, o.state, Role::Object);
    for (const model::Body &e : world.environment)
        view.addBody(e.model, e.state, Role::Environment);
    view.viewAll();
    m_jointPanel->setModel(world.hand ? world.hand->model : nullptr);
    if (world.hand) {
        m_jointPanel->setConfiguration(world.hand->state.q);
        m_handLabel->setText(tr("Hand: %1, %2 actuated joints")
                                 .arg(QString::fromStdString(world.hand->model->name))
                                 .arg(m_jointPanel->rowCount()));
    } else {
        m_handLabel->setText(tr("No hand"));
    }
    m_viewport->redraw();
}

void MainWindow::syncHand()
{
    const model::Body *hand = m_document->hand();
    if (!hand || m_handBody < 0)
        return;
    m_viewport->view().updateBody(m_handBody, hand->state);
    m_jointPanel->setConfiguration(hand->state.q);
    m_viewport->redraw();
}

void MainWindow::updateTitle()
{
    setWindowTitle(tr("%1[*] — Graspwright").arg(m_document->displayName()));
    setWindowModified(m_document->isModified());
}

QStringList MainWindow::recentFiles() const
{
    return m_settings->value(kRecentFilesKey).toStringList();
}

void MainWindow::addRecentFile(const QString &path)
{
    QStringList files = recentFiles();
    const QString absolute = QFileInfo(path).absoluteFilePath();
    files.removeAll(absolute);
    files.prepend(absolute);
    while (files.size() > kMaxRecentFiles)
        files.removeLast();
    m_settings->setValue(kRecentFilesKey, files);
    updateRecentMenu();
}

void MainWindow::updateRecentMenu()
{
    m_recentMenu->clear();
    const QStringList files = recentFiles();
    for (const QString &f : files)
        m_recentMenu
            ->addAction(QFileInfo(f).fileName(), this,
                [this, f] {
                    if (maybeSave())
                        openFile(f);
                })
            ->setToolTip(f);
    if (!files.isEmpty()) {
        m_recentMenu->addSeparator();
        m_recentMenu->addAction(tr("Clear Menu"), this, [this] {
            m_settings->remove(kRecentFilesKey);
            updateRecentMenu();
        });
    }
    m_recentMenu->setEnabled(!files.isEmpty());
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
    return grab().toImage();
}

bool MainWindow::maybeSave()
{
    if (!m_document->isModified() || !m_interactive)
        return true;
    const auto answer = QMessageBox::warning(this, tr("Unsaved changes"),
        tr("%1 has unsaved changes. Save them?").arg(m_document->displayName()),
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
    if (!maybeSave())
        return;
    const QString path = QFileDialog::getOpenFileName(this, tr("Open"), QString(),
        tr("Graspwright worlds (*.gwworld.xml);;Hands and objects (*.urdf *.stl *.obj *.dae *.glb "
           "*.gltf *.ply);;All files (*)"));
    if (!path.isEmpty())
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
    QString path = QFileDialog::getSaveFileName(this, tr("Save World As"), m_document->filePath(),
        tr("Graspwright worlds (*.gwworld.xml)"));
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

void MainWindow::closeEvent(QCloseEvent *event)
{
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    m_settings->setValue(kGeometryKey, saveGeometry());
    m_settings->setValue(kStateKey, saveState());
    event->accept();
}

} // namespace gw::app
