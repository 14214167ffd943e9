#pragma once

#include <QObject>
#include <QString>

class QAction;
class QLabel;
class QUndoGroup;
class QUndoStack;
class QWidget;

namespace gw::app {

/// The two documents' histories, Tiled's way: the world's undo stack and the open database's in one
/// QUndoGroup. Edit > Undo and Redo act on the document in focus (the Database dock: the database;
/// the 3D view and the editing panels: the world); the History panel shows that document's stack and
/// says which it is. Clicking in the History panel itself keeps the document it shows.
class DocumentHistory : public QObject {
    Q_OBJECT

public:
    enum class Document { World, Database };

    /// `window` is the main window whose focus decides; the panel and the actions are made here.
    DocumentHistory(QUndoStack *world, QUndoStack *database, QWidget *databaseDock, QWidget *window);

    QAction *undoAction() const { return m_undo; }
    QAction *redoAction() const { return m_redo; }
    /// The History panel: which document, then its stack.
    QWidget *panel() const { return m_panel; }
    QLabel *label() const { return m_label; }

    Document active() const { return m_active; }
    void setActive(Document document);
    /// The documents' names for the panel's label ("World: pen_grasp.gwworld.xml").
    void setNames(const QString &world, const QString &database);

signals:
    void activeChanged(Document document);

private:
    void focusChanged(QWidget *now);
    void updateLabel();

    QUndoGroup *m_group;
    QUndoStack *m_world, *m_database;
    QWidget *m_databaseDock, *m_window;
    QWidget *m_panel;
    QLabel *m_label;
    QAction *m_undo, *m_redo;
    Document m_active = Document::World;
    QString m_worldName, m_databaseName;
};

} // namespace gw::app
