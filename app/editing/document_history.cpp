#include "editing/document_history.h"

#include <QAction>
#include <QApplication>
#include <QLabel>
#include <QUndoGroup>
#include <QUndoStack>
#include <QUndoView>
#include <QVBoxLayout>

namespace gw::app {

DocumentHistory::DocumentHistory(QUndoStack *world, QUndoStack *database, QWidget *databaseDock, QWidget *window)
    : QObject(window)
    , m_group(new QUndoGroup(this))
    , m_world(world)
    , m_database(database)
    , m_databaseDock(databaseDock)
    , m_window(window)
    , m_panel(new QWidget)
    , m_label(new QLabel)
{
    m_group->addStack(world);
    m_group->addStack(database);
    m_group->setActiveStack(world);
    m_undo = m_group->createUndoAction(this, tr("&Undo"));
    m_redo = m_group->createRedoAction(this, tr("&Redo"));

    m_label->setObjectName("HistoryDocumentLabel");
    m_label->setWordWrap(true);
    auto *view = new QUndoView(m_group);
    view->setObjectName("HistoryView");
    view->setEmptyLabel(tr("<opened>"));
    auto *layout = new QVBoxLayout(m_panel);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(m_label);
    layout->addWidget(view);
    updateLabel();
    connect(qApp, &QApplication::focusChanged, this, [this](QWidget *, QWidget *now) { focusChanged(now); });
}

void DocumentHistory::setActive(Document document)
{
    m_group->setActiveStack(document == Document::World ? m_world : m_database);
    if (m_active == document)
        return;
    m_active = document;
    updateLabel();
    emit activeChanged(document);
}

void DocumentHistory::setNames(const QString &world, const QString &database)
{
    m_worldName = world;
    m_databaseName = database;
    updateLabel();
}

void DocumentHistory::focusChanged(QWidget *now)
{
    if (!now || !m_window->isAncestorOf(now) || m_panel->isAncestorOf(now))
        return; // another window, a menu, or the History panel itself: the document stays
    setActive(m_databaseDock->isAncestorOf(now) ? Document::Database : Document::World);
}

void DocumentHistory::updateLabel()
{
    if (m_active == Document::World)
        m_label->setText(tr("History of the world: %1").arg(m_worldName));
    else if (m_databaseName.isEmpty())
        m_label->setText(tr("History of the database: none is open"));
    else
        m_label->setText(tr("History of the database: %1").arg(m_databaseName));
}

} // namespace gw::app
