// The world's unsaved edits kept for the recovery of unsaved work (recovery/recovery.h): the world
// file and the grasp file a save would write, and both put back as one step on the file as saved.
#include "editing/document.h"

#include "attempt.h"

#include "model/core/errors.h"
#include "model/grasp/grasp_xml.h"

#include <QDir>
#include <QFileInfo>
#include <QUndoStack>

namespace gw::app {

namespace {

const char *kWorldFile = "world.gwworld.xml";
const char *kGraspFile = "grasp.gwgrasp.xml";

std::filesystem::path in(const QString &folder, const char *name)
{
    return QDir(folder).filePath(QString::fromLatin1(name)).toStdString();
}

} // namespace

void Document::writeRecovery(const QString &folder) const
{
    model::saveWorld(model::describeWorld(m_world), in(folder, kWorldFile));
    if (!m_world.hand)
        return;
    model::GraspFile file;
    file.grasp = grasp();
    file.hand = m_world.hand->file;
    if (!m_world.objects.empty())
        file.object = m_world.objects.front().file;
    model::saveGraspFile(file, in(folder, kGraspFile));
}

bool Document::restoreRecovery(const QString &folder, const QString &original, QString *error)
{
    QString ignored; // a file that no longer opens: the edits go onto an untitled world
    if (original.isEmpty() || !open(original, &ignored))
        clear();
    model::World world;
    std::optional<model::Grasp> grasp;
    if (!attempt(
            [&] {
                const std::filesystem::path worldFile = in(folder, kWorldFile);
                world = model::instantiateWorld(model::readWorld(worldFile), worldFile.string(), m_packages);
                if (std::filesystem::exists(in(folder, kGraspFile)))
                    grasp = model::loadGrasp(in(folder, kGraspFile));
            },
            error))
        return false;
    m_undoStack->beginMacro(tr("Restore Unsaved Edits"));
    pushWorld(std::move(world), tr("World"));
    if (grasp)
        setGrasp(*grasp, tr("Grasp"));
    m_undoStack->endMacro();
    return true;
}

} // namespace gw::app
