#pragma once

#include <QObject>
#include <QStringList>

#include <functional>

class QMenu;
class QSettings;

namespace gw::app {

/// A recent-files list: kept in the settings under a key (absolute paths, the most recent first, at
/// most 10) and shown in a menu, one action a file (its name; the path as tooltip) and Clear Menu.
/// Choosing a file calls `open` with its path. File > Open Recent (worlds) and File > Database >
/// Recent Databases are two of them.
class RecentFiles : public QObject {
    Q_OBJECT

public:
    RecentFiles(QSettings *settings, QString key, QMenu *menu, std::function<void(const QString &)> open,
        QObject *parent = nullptr);

    QStringList files() const;
    /// Puts `path` first (once).
    void add(const QString &path);

private:
    void updateMenu();

    QSettings *m_settings;
    QString m_key;
    QMenu *m_menu;
    std::function<void(const QString &)> m_open;
};

} // namespace gw::app
