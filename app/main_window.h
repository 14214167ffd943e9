#pragma once

#include <QMainWindow>

class QAction;
class QLabel;
class QMenu;
class QSettings;

namespace gw::widgets {
class JointPanel;
class Viewport;
} // namespace gw::widgets

namespace gw::app {

class Document;

/// The editor window: the 3D viewport in the middle, the joint panel in a dock, menus, status bar.
/// Window geometry, dock layout and recent files persist in the QSettings it is given.
class MainWindow : public QMainWindow {
    Q_OBJECT

public:
    /// `interactive` false (offscreen and scripted runs): problems go to standard error, never to a
    /// dialog, and closing never asks.
    MainWindow(
        Document *document, QSettings *settings, bool interactive, QWidget *parent = nullptr);
    ~MainWindow() override;

    Document *document() const { return m_document; }
    widgets::Viewport *viewport() const { return m_viewport; }
    widgets::JointPanel *jointPanel() const { return m_jointPanel; }
    QStringList recentFiles() const;

    /// Opens a file as File > Open does; reports failure the window's way and returns false.
    bool openFile(const QString &path);
    bool saveFile(const QString &path);
    /// A picture of the whole window with the 3D view in it.
    QImage screenshot();

protected:
    void closeEvent(QCloseEvent *event) override;

private:
    void createActions();
    void createMenus();
    void rebuildScene();
    void syncHand();
    void updateTitle();
    void updateRecentMenu();
    void addRecentFile(const QString &path);
    void reportError(const QString &title, const QString &message);
    bool maybeSave();
    void newDocument();
    void openDialog();
    bool save();
    bool saveAs();
    void about();

    Document *m_document;
    QSettings *m_settings;
    bool m_interactive;
    widgets::Viewport *m_viewport;
    widgets::JointPanel *m_jointPanel;
    QLabel *m_handLabel;
    QMenu *m_recentMenu = nullptr;
    int m_handBody = -1;
    QAction *m_gridAction = nullptr;
};

} // namespace gw::app
