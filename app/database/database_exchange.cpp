// Database > Export Grasps and Import Grasps: the database's grasps in the formats other tools read
// (docs/file-formats.md), for the database's hand.
#include "database/database_commands.h"
#include "database/database_controller.h"
#include "database/database_refinement.h"

#include "attempt.h"
#include "model/bodies/hand.h"
#include "model/exchange/exchange.h"

#include <QFileDialog>
#include <QMainWindow>
#include <QStatusBar>
#include <QUndoStack>

namespace gw::app {

namespace {

namespace ex = model::exchange;
namespace fs = std::filesystem;

const QStringList kFilters{ QObject::tr("MoveIt grasps (*.yaml *.yml)"), QObject::tr("Simox grasp set (*.xml)"),
    QObject::tr("DexGraspBench grasp data (*.npy)"), QObject::tr("ACRONYM grasps, two jaws (*.h5 *.hdf5)") };

ex::Format formatOf(const QString &format, const QString &path)
{
    if (!format.isEmpty())
        return ex::formatByName(format.toStdString());
    if (const std::optional<ex::Format> f = ex::formatOfFile(path.toStdString()))
        return *f;
    throw std::invalid_argument(
        path.toStdString() + ": the file's name says no format (.yaml, .xml, .npy, .h5); name the format");
}

} // namespace

bool DatabaseController::exportGrasps(
    const QString &path, const QString &format, const QString &entry, QString *error, int *count) const
{
    if (!m_database)
        return fail(error, tr("no database is open"));
    return attempt(
        [&] {
            const ex::Format f = formatOf(format, path);
            const model::Hand hand = model::loadHand(m_database->handFile(), model::PackagePath::fromEnvironment());
            std::vector<model::DatabaseEntry> entries;
            if (entry.isEmpty())
                entries = app::allEntries(*m_database);
            else if (std::optional<model::DatabaseEntry> e = m_database->find(entry.toStdString()))
                entries.push_back(std::move(*e));
            else
                throw std::invalid_argument("the database has no entry " + entry.toStdString());
            std::vector<ex::ObjectGrasps> objects;
            int n = 0;
            for (model::DatabaseEntry &e : entries) {
                if (e.grasps.empty())
                    continue;
                n += int(e.grasps.size());
                objects.push_back(
                    { e.name, e.href.empty() ? fs::path() : (m_database->folder() / e.href).lexically_normal(), 1.0,
                        e.mass, std::move(e.grasps) });
            }
            ex::exportGrasps(f, objects, ex::ExchangeHand{ &hand, std::nullopt, {} }, path.toStdString());
            if (count)
                *count = n;
        },
        error);
}

bool DatabaseController::importGrasps(
    const QString &path, const QString &format, const QString &entry, QString *error, int *count)
{
    if (!m_database)
        return fail(error, tr("no database is open"));
    EntryGrasps grasps;
    int n = 0;
    if (!attempt(
            [&] {
                const ex::Format f = formatOf(format, path);
                const model::Hand hand = model::loadHand(m_database->handFile(), model::PackagePath::fromEnvironment());
                for (ex::ObjectGrasps &o :
                    ex::importGrasps(f, path.toStdString(), ex::ExchangeHand{ &hand, std::nullopt, {} })) {
                    const std::string name = entry.isEmpty() ? o.object : entry.toStdString();
                    auto it
                        = std::find_if(grasps.begin(), grasps.end(), [&](const auto &g) { return g.first == name; });
                    if (it == grasps.end()) {
                        const std::optional<model::DatabaseEntry> e = m_database->find(name);
                        if (!e)
                            throw std::invalid_argument("the database has no entry " + name + " for the grasps of "
                                + o.object + ": add the object first, or import into an entry you choose");
                        it = grasps.insert(grasps.end(), { name, e->grasps });
                    }
                    n += int(o.grasps.size());
                    for (model::Grasp &g : o.grasps)
                        it->second.push_back(std::move(g));
                }
            },
            error))
        return false;
    if (count)
        *count = n;
    return setEntryGrasps(tr("Import %n grasps", nullptr, n), grasps, error);
}

void DatabaseController::exportDialog()
{
    if (!m_database || !m_interactive)
        return;
    QString filter = kFilters.first();
    const QString path = QFileDialog::getSaveFileName(
        m_window, tr("Export Grasps"), QString::fromStdString(m_database->name()), kFilters.join(";;"), &filter);
    if (path.isEmpty())
        return;
    static const QStringList formats{ "moveit", "simox", "dexgraspbench", "acronym" };
    const QString format = ex::formatOfFile(path.toStdString()) ? QString() : formats[kFilters.indexOf(filter)];
    QString error;
    int n = 0;
    if (!exportGrasps(path, format, QString(), &error, &n))
        return report(tr("Cannot export the grasps"), error);
    m_window->statusBar()->showMessage(tr("Exported %n grasps to %1", nullptr, n).arg(path), 5000);
}

void DatabaseController::importDialog()
{
    if (!m_database || !m_interactive)
        return;
    const QString path = QFileDialog::getOpenFileName(m_window, tr("Import Grasps"), QString(),
        tr("Grasps of other tools (*.yaml *.yml *.xml *.npy *.h5 *.hdf5)") + ";;" + kFilters.join(";;"));
    if (path.isEmpty())
        return;
    QString error;
    int n = 0;
    if (!importGrasps(path, QString(), QString(), &error, &n))
        return report(tr("Cannot import the grasps"), error);
    m_window->statusBar()->showMessage(tr("Imported %n grasps from %1", nullptr, n).arg(path), 5000);
}

} // namespace gw::app
