#include "window/main_window.h"

#include "editing/document_history.h"
#include "window/recent_files.h"

#include "refinement/refinement_controller.h"
#include "study/study_dialog.h"
#include "widgets/refinement/refinement_panel.h"

#include "database/database_controller.h"
#include "editing/document.h"
#include "recovery/recovery.h"

#include "model/kinematics/kinematics.h"
#include "model/kinematics/pose.h"
#include "scene/scene_view.h"
#include "sim/validation/validation.h"
#include "widgets/panels/joint_panel.h"
#include "widgets/panels/object_panel.h"
#include "widgets/panels/pose_panels.h"
#include "widgets/viewport/viewport.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPainter>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QUndoStack>

#include <iostream>

namespace gw::app {

namespace {
const char *kRecentFilesKey = "recentFiles";
const char *kGeometryKey = "mainWindow/geometry";
const char *kStateKey = "mainWindow/state";
} // namespace

MainWindow::MainWindow(Document *document, QSettings *settings, bool interactive, QWidget *parent, int viewportBackend)
    : QMainWindow(parent)
    , m_document(document)
    , m_settings(settings)
    , m_interactive(interactive)
    , m_viewport(new widgets::Viewport(static_cast<widgets::Viewport::Backend>(viewportBackend), this))
    , m_jointPanel(new widgets::JointPanel)
    , m_handLabel(new QLabel(this))
{
    setObjectName("MainWindow");
    setAcceptDrops(true);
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
    createPanels();
    createHistory(new DatabaseController(m_document, m_settings, m_interactive, this)); // the database dock and menu
    createDevices();
    if (QMenu *view = menuBar()->findChild<QMenu *>("ViewMenu")) {
        view->addSeparator();
        for (QDockWidget *dock : findChildren<QDockWidget *>())
            view->addAction(dock->toggleViewAction());
    }
    statusBar()->addPermanentWidget(m_handLabel);

    connect(m_jointPanel, &widgets::JointPanel::jointEdited, m_document, &Document::setJointValue);
    connect(m_document, &Document::worldReset, this, &MainWindow::rebuildScene);
    connect(m_document, &Document::handStateChanged, this, &MainWindow::syncHand);
    connect(m_document, &Document::filePathChanged, this, &MainWindow::updateTitle);
    connect(m_document, &Document::modifiedChanged, this, &MainWindow::updateTitle);
    connect(m_viewport, &widgets::Viewport::handleDragged, this, &MainWindow::onHandleDragged);
    connect(m_viewport, &widgets::Viewport::clicked, this, &MainWindow::showPicked);

    restoreGeometry(m_settings->value(kGeometryKey).toByteArray());
    restoreState(m_settings->value(kStateKey).toByteArray());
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
    file->addAction(tr("&New"), QKeySequence::New, this, &MainWindow::newDocument)->setObjectName("actionNew");
    file->addAction(tr("&Open…"), QKeySequence::Open, this, &MainWindow::openDialog)->setObjectName("actionOpen");
    QMenu *recent = file->addMenu(tr("Open &Recent"));
    recent->setObjectName("RecentMenu");
    m_recent = new RecentFiles(
        m_settings, kRecentFilesKey, recent,
        [this](const QString &path) {
            if (maybeSave())
                openFile(path);
        },
        this);
    file->addAction(tr("Load &Hand…"), this, [this] { loadDialog(true); })->setObjectName("actionLoadHand");
    file->addAction(tr("Load O&bject…"), this, [this] { loadDialog(false); })->setObjectName("actionLoadObject");
    file->addSeparator();
    file->addAction(tr("&Save"), QKeySequence::Save, this, &MainWindow::save)->setObjectName("actionSave");
    file->addAction(tr("Save &As…"), QKeySequence::SaveAs, this, [this] { saveAs(); })->setObjectName("actionSaveAs");
    file->addAction(tr("Save &Grasp As…"), this, [this] { saveAs(true); })->setObjectName("actionSaveGraspAs");
    file->addSeparator();
    QAction *quit = file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
    quit->setObjectName("actionQuit");
    quit->setMenuRole(QAction::QuitRole);

    m_editMenu = menuBar()->addMenu(tr("&Edit")); // Undo and Redo come with the histories
    m_editMenu->setObjectName("EditMenu");
}

void MainWindow::createHistory(DatabaseController *database)
{
    m_database = database;
    if (QMenu *grasp = menuBar()->findChild<QMenu *>("GraspMenu")) {
        grasp->insertAction(grasp->actions().value(1), database->findSimilarAction()); // after New from Template
    }
    m_history = new DocumentHistory(m_document->undoStack(), database->undoStack(), database->dock(), this);
    QAction *undo = m_history->undoAction();
    undo->setShortcut(QKeySequence::Undo);
    undo->setObjectName("actionUndo");
    QAction *redo = m_history->redoAction();
    redo->setShortcuts({ QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence::Redo });
    redo->setObjectName("actionRedo");
    m_editMenu->addAction(undo);
    m_editMenu->addAction(redo);
    m_historyDock->setWidget(m_history->panel());
    connect(database, &DatabaseController::modifiedChanged, this, &MainWindow::updateTitle);
    connect(database, &DatabaseController::databaseReplaced, this, &MainWindow::updateTitle);
    m_recovery = new Recovery(m_document, database, this);
    connect(m_recovery, &Recovery::failed, this, [this](const QString &message) {
        statusBar()->showMessage(message, 10000);
        if (!m_interactive)
            std::cerr << "graspwright: " << message.toStdString() << std::endl;
    });
}

void MainWindow::offerRecovery()
{
    for (const RecoverySession &session : Recovery::abandoned()) {
        QMessageBox box(QMessageBox::Question, tr("Restore Unsaved Edits"),
            tr("Graspwright ended without saving %1.").arg(session.describe()), QMessageBox::NoButton, this);
        box.setObjectName("RecoveryDialog");
        box.setInformativeText(tr("Restore puts the edits back, unsaved, on the files as they were saved. "
                                  "Discard forgets them; Not Now asks again at the next start."));
        QPushButton *restore = box.addButton(tr("Restore"), QMessageBox::AcceptRole);
        QPushButton *discard = box.addButton(tr("Discard"), QMessageBox::DestructiveRole);
        box.addButton(tr("Not Now"), QMessageBox::RejectRole);
        box.setDefaultButton(restore);
        box.exec();
        if (box.clickedButton() == discard)
            Recovery::discard(session);
        if (box.clickedButton() != restore)
            continue;
        QString error;
        if (!m_recovery->restore(session, &error))
            QMessageBox::warning(this, tr("Restore Unsaved Edits"), tr("Cannot restore the edits: %1").arg(error));
        return; // one session's edits at a time: the others are offered at the next start
    }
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
    m_handlesAction = view->addAction(tr("Show Fingertip &Handles"));
    m_contactsAction = view->addAction(tr("Show &Contacts"));
    m_framesAction = view->addAction(tr("Show Palm and Object &Frames"));
    for (QAction *a : { m_handlesAction, m_contactsAction, m_framesAction }) {
        a->setCheckable(true);
        a->setChecked(a != m_framesAction);
        connect(a, &QAction::toggled, this, [this] {
            syncOverlays();
            m_viewport->redraw();
        });
    }
    view->addSeparator();

    QMenu *graspMenu = menuBar()->addMenu(tr("&Grasp"));
    graspMenu->setObjectName("GraspMenu");
    QAction *seed = graspMenu->addAction(tr("&New from Template"), this, [this] {
        QString error;
        if (!m_document->seedFromTemplate(&error))
            statusBar()->showMessage(tr("Cannot seed a grasp: %1").arg(error), 10000);
    });
    seed->setObjectName("actionNewFromTemplate");
    QAction *refine = graspMenu->addAction(tr("&Refine"), QKeySequence(Qt::CTRL | Qt::Key_R), this, [this] {
        QString error;
        if (!m_refinement->start(&error))
            statusBar()->showMessage(tr("Cannot refine: %1").arg(error), 10000);
    });
    refine->setObjectName("actionRefine");
    graspMenu->addAction(tr("&Cancel Refinement"), this, [this] { m_refinement->cancel(); });
    QAction *study = graspMenu->addAction(tr("Parametric &Study…"), this, [this] {
        auto *dialog = findChild<StudyDialog *>();
        if (!dialog) {
            dialog = new StudyDialog(m_document, this);
            connect(dialog, &StudyDialog::finished, this,
                [this](const QString &message) { statusBar()->showMessage(message, 10000); });
            connect(dialog, &StudyDialog::frameChosen, this, &MainWindow::showValidationFrame);
            connect(dialog, &StudyDialog::replayEnded, this, &MainWindow::endReplay);
        }
        dialog->show();
        dialog->raise();
    });
    study->setObjectName("actionParametricStudy");

    QMenu *help = menuBar()->addMenu(tr("&Help"));
    help->setObjectName("HelpMenu");
    help->addAction(tr("&About Graspwright"), this, &MainWindow::about)->setMenuRole(QAction::AboutRole);
    help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
}

void MainWindow::createPanels()
{
    auto addDock = [this](const QString &title, const char *name, QWidget *panel, Qt::DockWidgetArea area) {
        auto *dock = new QDockWidget(title, this);
        dock->setObjectName(name);
        dock->setWidget(panel);
        addDockWidget(area, dock);
        return dock;
    };
    QDockWidget *joints = findChild<QDockWidget *>("JointDock");
    m_wristPanel = new widgets::WristPosePanel;
    m_fingertipPanel = new widgets::FingertipPanel;
    m_graspPanel = new widgets::GraspPanel;
    // Joints, wrist and fingertips share the upper dock; the grasp and the undo history the lower one.
    QDockWidget *grasp = addDock(tr("Grasp"), "GraspDock", m_graspPanel, Qt::RightDockWidgetArea);
    QDockWidget *wrist = addDock(tr("Wrist"), "WristDock", m_wristPanel, Qt::RightDockWidgetArea);
    QDockWidget *tips = addDock(tr("Fingertips"), "FingertipDock", m_fingertipPanel, Qt::RightDockWidgetArea);
    m_objectPanel = new widgets::ObjectPanel;
    QDockWidget *objectDock = addDock(tr("Object"), "ObjectDock", m_objectPanel, Qt::RightDockWidgetArea);
    // The History panel comes with the histories (createHistory).
    QDockWidget *historyDock = m_historyDock
        = addDock(tr("History"), "HistoryDock", new QWidget, Qt::RightDockWidgetArea);
    m_refinementPanel = new widgets::RefinementPanel;
    auto *refineScroll = new QScrollArea; // its tables would otherwise set the window's least height
    refineScroll->setWidget(m_refinementPanel);
    refineScroll->setWidgetResizable(true);
    QDockWidget *refineDock = addDock(tr("Refinement"), "RefinementDock", refineScroll, Qt::RightDockWidgetArea);
    m_refinement = new RefinementController(m_document, m_refinementPanel, this);
    connect(m_refinement, &RefinementController::finished, this,
        [this](bool, const QString &message) { statusBar()->showMessage(message, 10000); });
    connect(m_document, &Document::refinementChanged, this, [this] {
        syncOverlays();
        m_viewport->redraw();
    });
    // The replay of a validation shows its frames in the 3D view without touching the document;
    // any change of the hand brings the view back to the document.
    connect(m_refinementPanel, &widgets::RefinementPanel::replayFrameChosen, this, &MainWindow::showReplayFrame);
    connect(m_refinementPanel, &widgets::RefinementPanel::replayEnded, this, &MainWindow::endReplay);
    connect(m_document, &Document::handStateChanged, m_refinementPanel, &widgets::RefinementPanel::endReplay);
    tabifyDockWidget(joints, wrist);
    tabifyDockWidget(joints, tips);
    tabifyDockWidget(grasp, objectDock);
    tabifyDockWidget(grasp, historyDock);
    tabifyDockWidget(grasp, refineDock);
    joints->raise();
    grasp->raise();
    resizeDocks({ joints, grasp }, { 520, 200 }, Qt::Vertical);

    connect(m_wristPanel, &widgets::WristPosePanel::poseEdited, this,
        [this](const Eigen::Matrix<double, 6, 1> &v, int frame) {
            const Eigen::Isometry3d local = model::poseFromXyzRpy(v.head<3>(), v.tail<3>());
            m_document->setWristPose(
                frame == widgets::WristPosePanel::Object ? m_document->objectPose() * local : local);
        });
    connect(m_wristPanel, &widgets::WristPosePanel::frameChanged, this, &MainWindow::syncHand);
    connect(m_fingertipPanel, &widgets::FingertipPanel::fingertipEdited, this,
        [this](int finger, const Eigen::Vector3d &p, int frame) {
            const model::Body *hand = m_document->hand();
            if (!hand || !hand->hand)
                return;
            const Eigen::Vector3d world = frame == widgets::FingertipPanel::Palm
                ? Eigen::Vector3d(model::linkWorldPose(hand->state, hand->hand->palmLink) * p)
                : p;
            m_fingertipPanel->setResidual(finger, m_document->setFingertip(finger, world));
        });
    connect(m_fingertipPanel, &widgets::FingertipPanel::frameChanged, this, &MainWindow::syncHand);
    connect(m_graspPanel, &widgets::GraspPanel::graspTypeChosen, m_document, &Document::setGraspType);
    connect(m_graspPanel, &widgets::GraspPanel::preshapeChosen, m_document, &Document::applyPreshape);
    connect(m_graspPanel, &widgets::GraspPanel::alignRequested, this, [this](bool cylindrical) {
        QString error;
        if (!m_document->align(cylindrical, &error))
            reportError(tr("Cannot align"), error);
    });
    connect(m_document, &Document::graspChanged, this, &MainWindow::syncGrasp);
    connect(m_graspPanel, &widgets::GraspPanel::recordRequested, m_document, &Document::recordWaypoint);
    connect(m_graspPanel, &widgets::GraspPanel::removeRequested, m_document, &Document::removeWaypoint);
    connect(m_graspPanel, &widgets::GraspPanel::contactEdited, this, [this](int finger, double force, bool active) {
        m_document->setContact(finger, { force, active });
    });
    connect(m_graspPanel, &widgets::GraspPanel::playRequested, this, &MainWindow::playFingerPath);
    m_playTimer = new QTimer(this);
    m_playTimer->setInterval(1000 / 30);
    connect(m_playTimer, &QTimer::timeout, this, [this] {
        const auto &path = m_document->fingerPath();
        m_playTime += m_playTimer->interval() / 1000.0;
        if (path.empty() || m_playTime > path.back().time + 0.5) {
            m_playTimer->stop();
            m_document->endPreview();
            statusBar()->clearMessage();
            return;
        }
        const auto [q, wrist] = m_document->pathAt(m_playTime);
        m_document->preview(q, wrist);
        statusBar()->showMessage(tr("Playing the finger path: %1 s").arg(m_playTime, 0, 'f', 1));
    });
    connect(m_objectPanel, &widgets::ObjectPanel::surfaceEdited, m_document, &Document::setObjectSurface);
    connect(m_objectPanel, &widgets::ObjectPanel::massEdited, m_document, &Document::setObjectMass);
    connect(m_document, &Document::objectChanged, this, [this] { m_objectPanel->setObject(m_document->object()); });
}

void MainWindow::syncGrasp()
{
    m_graspPanel->setGraspType(m_document->graspType());
    QStringList waypoints;
    for (const Waypoint &w : m_document->fingerPath())
        waypoints << tr("%1 at %2 s").arg(w.phase).arg(w.time, 0, 'f', 1);
    m_graspPanel->setPath(waypoints);
    QStringList fingers;
    std::vector<std::pair<double, bool>> contacts;
    if (const model::Body *hand = m_document->hand(); hand && hand->hand)
        for (std::size_t f = 0; f < hand->hand->fingers.size(); ++f) {
            fingers << QString::fromStdString(hand->hand->fingers[f].name);
            const ContactSetting c = f < m_document->contacts().size() ? m_document->contacts()[f] : ContactSetting{};
            contacts.emplace_back(c.force, c.active);
        }
    m_graspPanel->setContacts(fingers, contacts);
}

void MainWindow::playFingerPath()
{
    if (m_document->fingerPath().size() < 2) {
        reportError(tr("Nothing to play"), tr("record two waypoints or more to play a finger path"));
        return;
    }
    m_playTime = 0.0;
    m_playTimer->start();
}

void MainWindow::onHandleDragged(int index, QPointF press, QPointF pixel, Qt::KeyboardModifiers modifiers, int mergeKey)
{
    const model::Body *hand = m_document->hand();
    if (!hand || !hand->hand)
        return;
    scene::SceneView &view = m_viewport->view();
    const int fingers = static_cast<int>(hand->hand->fingers.size());
    if (mergeKey != m_dragKey) { // a new drag: remember where it began
        m_dragKey = mergeKey;
        m_dragStartWrist = m_document->wristPose();
        m_dragAnchor = index < fingers
            ? m_document->fingertip(index)
            : Eigen::Vector3d(model::linkWorldPose(hand->state, hand->hand->palmLink).translation());
    }
    if (index < fingers) {
        const Eigen::Vector3d target = view.pointOnViewPlane(pixel.x(), pixel.y(), m_dragAnchor);
        m_fingertipPanel->setResidual(index, m_document->setFingertip(index, target, mergeKey));
        return;
    }
    Eigen::Isometry3d pose = m_dragStartWrist;
    if (modifiers & Qt::ControlModifier) { // turn about the view direction through the palm
        Eigen::Vector3d eye, centre, up;
        view.cameraLookAt(eye, centre, up);
        const Eigen::AngleAxisd turn((pixel.x() - press.x()) * 0.01, (centre - eye).normalized());
        pose.linear() = turn * m_dragStartWrist.linear();
        pose.translation() = m_dragAnchor + turn * (m_dragStartWrist.translation() - m_dragAnchor);
    } else {
        pose.translation() += view.pointOnViewPlane(pixel.x(), pixel.y(), m_dragAnchor)
            - view.pointOnViewPlane(press.x(), press.y(), m_dragAnchor);
    }
    m_document->setWristPose(pose, mergeKey);
}

void MainWindow::showPicked(QPointF pixel)
{
    const scene::SceneView::Pick pick = m_viewport->view().pick(pixel.x(), pixel.y());
    const model::Body *body = nullptr;
    if (pick.body >= 0 && pick.body == m_handBody)
        body = m_document->hand();
    for (std::size_t i = 0; !body && i < m_bodies.size(); ++i)
        if (m_bodies[i].first == pick.body)
            body = m_bodies[i].second;
    if (!body) {
        statusBar()->clearMessage();
        return;
    }
    const model::Link &link = body->model->links()[pick.link];
    QString text = tr("%1: link %2").arg(QString::fromStdString(body->name), QString::fromStdString(link.name));
    if (link.parentJoint >= 0) {
        const model::Joint &joint = body->model->joints()[link.parentJoint];
        text
            += tr(", joint %1 (%2")
                   .arg(QString::fromStdString(joint.name), QString::fromUtf8(model::jointTypeName(joint.type).data()));
        if (joint.type == model::JointType::Revolute || joint.type == model::JointType::Continuous)
            text += tr(", %1°").arg(body->state.jointValues[link.parentJoint] * 180.0 / M_PI, 0, 'f', 1);
        else if (joint.type == model::JointType::Prismatic)
            text += tr(", %1 mm").arg(body->state.jointValues[link.parentJoint] * 1000.0, 0, 'f', 1);
        text += ")";
    }
    statusBar()->showMessage(text);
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
