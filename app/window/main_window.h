#pragma once

#include <Eigen/Geometry>

#include <QMainWindow>
#include <QPointF>

#include <utility>
#include <vector>

namespace gw::model {
struct Body;
}

namespace gw::sim {
struct ValidationFrame;
}

class QAction;
class QDockWidget;
class QLabel;
class QMenu;
class QSettings;
class QTimer;

namespace gw::widgets {
class DevicePanel;
class FingertipPanel;
class GraspPanel;
class JointPanel;
class ObjectPanel;
class RefinementPanel;
class Viewport;
class WristPosePanel;
} // namespace gw::widgets

namespace gw::app {

class DatabaseController;
class DeviceManager;
class Document;
class DocumentHistory;
class RefinementController;
class RecentFiles;
class Recovery;

/// The editor window: the 3D viewport in the middle, the joint panel in a dock, menus, status bar.
/// Window geometry, dock layout and recent files persist in the QSettings it is given.
class MainWindow : public QMainWindow {
    Q_OBJECT

public:
    /// `interactive` false (offscreen and scripted runs): problems go to standard error, never to a
    /// dialog, and closing never asks.
    /// `viewportBackend` is a widgets::Viewport::Backend (Auto by default).
    MainWindow(
        Document *document, QSettings *settings, bool interactive, QWidget *parent = nullptr, int viewportBackend = 0);
    ~MainWindow() override;

    Document *document() const { return m_document; }
    widgets::Viewport *viewport() const { return m_viewport; }
    widgets::JointPanel *jointPanel() const { return m_jointPanel; }
    widgets::WristPosePanel *wristPanel() const { return m_wristPanel; }
    widgets::FingertipPanel *fingertipPanel() const { return m_fingertipPanel; }
    widgets::GraspPanel *graspPanel() const { return m_graspPanel; }
    widgets::ObjectPanel *objectPanel() const { return m_objectPanel; }
    widgets::RefinementPanel *refinementPanel() const { return m_refinementPanel; }
    RefinementController *refinement() const { return m_refinement; }
    /// The world's and the database's undo stacks, Edit > Undo and the History panel.
    DocumentHistory *history() const { return m_history; }
    /// The open grasp database, its dock and its menu.
    DatabaseController *databaseController() const { return m_database; }
    /// The input devices of the session and their panel (main_window_devices.cpp).
    DeviceManager *devices() const { return m_devices; }
    /// The recovery of unsaved edits (recovery/recovery.h).
    Recovery *recovery() const { return m_recovery; }
    /// At start-up (interactive only): offers each session a run left unsaved to be restored,
    /// discarded or kept for later.
    void offerRecovery();
    widgets::DevicePanel *devicePanel() const { return m_devicePanel; }
    QStringList recentFiles() const;

    /// Opens a file as File > Open does; reports failure the window's way and returns false.
    bool openFile(const QString &path);
    /// Opens a grasp file with the hand and object it names, or `hand` and `object` where given.
    /// One that names no hand asks for it (a file dialog) when the window is interactive; else
    /// the message says to give it with --hand.
    bool openGraspFile(const QString &path, const QString &hand = {}, const QString &object = {});
    /// Opens files as the command line and a drop do: databases in the browser; the first world,
    /// grasp file or hand replaces the document (a grasp file with `hand` and `object`, where
    /// given); objects and meshes, wherever they come, are added to it afterwards. `dropped`: a URDF
    /// without fingers is an object's, and objects alone join the world as it stands, undoably.
    bool openFiles(
        const QStringList &files, const QString &hand = {}, const QString &object = {}, bool dropped = false);
    bool saveFile(const QString &path);
    /// A picture of the whole window with the 3D view in it.
    QImage screenshot();
    /// The 3D view's id of a body of the document (its hand, an object, the environment); -1 for none.
    int sceneId(const model::Body *body) const;
    /// Whether the 3D view shows a frame of the validation's replay rather than the document.
    bool isReplaying() const { return m_replaying; }
    /// Shows a moment of a validation in the 3D view: the hand at the frame's joints on `handBase`
    /// and the first object at `objectPose` (world frame), until endReplay(); `what` names it in
    /// the status bar.
    void showValidationFrame(const sim::ValidationFrame &frame, const Eigen::Isometry3d &handBase,
        const Eigen::Isometry3d &objectPose, const QString &what);
    /// The 3D view shows the document again.
    void endReplay();

protected:
    void closeEvent(QCloseEvent *event) override;
    /// Files dropped onto the window open as File > Open would (openFiles), after asking to save.
    void dragEnterEvent(QDragEnterEvent *event) override;
    void dropEvent(QDropEvent *event) override;

private:
    void createActions();
    void createHistory(DatabaseController *database);
    void createPanels();
    void createDevices();
    void syncDevicePanel();
    void onHandleDragged(int index, QPointF press, QPointF pixel, Qt::KeyboardModifiers modifiers, int mergeKey);
    void syncOverlays();
    void showPicked(QPointF pixel);
    void syncGrasp();
    void playFingerPath();
    void createMenus();
    void rebuildScene();
    void syncHand();
    void showReplayFrame(int frame);
    void updateTitle();
    void addRecentFile(const QString &path);
    void reportError(const QString &title, const QString &message);
    bool maybeSave();
    void newDocument();
    void openDialog();
    /// File > Load Hand… and Load Object…: into the world as it stands, one undo step.
    void loadDialog(bool hand);
    bool save();
    /// Save As with the document's kind of file first (a world, or a grasp file), or grasp files
    /// first for Save Grasp As.
    bool saveAs(bool grasp = false);
    void about();

    Document *m_document;
    QSettings *m_settings;
    bool m_interactive;
    widgets::Viewport *m_viewport;
    widgets::JointPanel *m_jointPanel;
    widgets::WristPosePanel *m_wristPanel = nullptr;
    widgets::FingertipPanel *m_fingertipPanel = nullptr;
    widgets::GraspPanel *m_graspPanel = nullptr;
    widgets::ObjectPanel *m_objectPanel = nullptr;
    widgets::RefinementPanel *m_refinementPanel = nullptr;
    RefinementController *m_refinement = nullptr;
    DocumentHistory *m_history = nullptr;
    DatabaseController *m_database = nullptr;
    DeviceManager *m_devices = nullptr;
    Recovery *m_recovery = nullptr;
    widgets::DevicePanel *m_devicePanel = nullptr;
    QMenu *m_editMenu = nullptr;
    QDockWidget *m_historyDock = nullptr;
    QAction *m_contactsAction = nullptr;
    QAction *m_framesAction = nullptr;
    QAction *m_handlesAction = nullptr;
    QTimer *m_playTimer = nullptr;
    double m_playTime = 0.0;
    int m_dragKey = 0;
    Eigen::Isometry3d m_dragStartWrist = Eigen::Isometry3d::Identity();
    Eigen::Vector3d m_dragAnchor = Eigen::Vector3d::Zero();
    QLabel *m_handLabel;
    RecentFiles *m_recent = nullptr;
    int m_handBody = -1;
    std::vector<std::pair<int, const model::Body *>> m_bodies; ///< scene ids of objects and environment
    QAction *m_gridAction = nullptr;
    bool m_replaying = false; ///< the view shows a replay frame: a display state, not the document's
};

} // namespace gw::app
