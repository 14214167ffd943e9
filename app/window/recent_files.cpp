#include "window/recent_files.h"

#include <QFileInfo>
#include <QMenu>
#include <QSettings>

namespace gw::app {

namespace {
constexpr int kMaxRecent = 10;
}

RecentFiles::RecentFiles(
    QSettings *settings, QString key, QMenu *menu, std::function<void(const QString &)> open, QObject *parent)
    : QObject(parent)
    , m_settings(settings)
    , m_key(std::move(key))
    , m_menu(menu)
    , m_open(std::move(open))
{
    updateMenu();
}

QStringList RecentFiles::files() const
{
    return m_settings->value(m_key).toStringList();
}

void RecentFiles::add(const QString &path)
{
    QStringList list = files();
    const QString absolute = QFileInfo(path).absoluteFilePath();
    list.removeAll(absolute);
    list.prepend(absolute);
    while (list.size() > kMaxRecent)
        list.removeLast();
    m_settings->setValue(m_key, list);
    updateMenu();
}

void RecentFiles::updateMenu()
{
    m_menu->clear();
    const QStringList list = files();
    for (const QString &path : list)
        m_menu->addAction(QFileInfo(path).fileName(), this, [this, path] { m_open(path); })->setToolTip(path);
    if (!list.isEmpty()) {
        m_menu->addSeparator();
        m_menu->addAction(tr("Clear Menu"), this, [this] {
            m_settings->remove(m_key);
            updateMenu();
        });
    }
    m_menu->setEnabled(!list.isEmpty());
}

} // namespace gw::app
