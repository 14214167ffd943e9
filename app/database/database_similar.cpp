// Find Similar: the database's entries most like the object being edited, their grasps
// transferred onto it (DatabaseController, database_controller.h).
#include "database/database_controller.h"

#include "attempt.h"
#include "database/entry_thumbnails.h"
#include "database/find_similar_dialog.h"
#include "editing/document.h"

#include "model/database/entry_object.h"
#include "model/grasp/grasp_template.h"

#include <QApplication>
#include <QMainWindow>
#include <QMessageBox>
#include <QProgressDialog>
#include <QStatusBar>
#include <QThread>

#include <atomic>

namespace gw::app {

namespace {

/// Why Find Similar cannot run now, or empty.
QString unavailable(const model::Database *database, const Document &document)
{
    if (!database)
        return DatabaseController::tr("no database is open");
    if (!document.hand() || !document.hand()->hand || !document.object())
        return DatabaseController::tr("load a hand and an object first");
    const std::string &want = database->handName(), &have = document.hand()->hand->name;
    if (!want.empty() && want != have)
        return DatabaseController::tr("the database holds grasps of the hand '%1', the editor has '%2'")
            .arg(QString::fromStdString(want), QString::fromStdString(have));
    return {};
}

} // namespace

bool DatabaseController::findSimilar(int k, model::QueryResult *result, QString *error) const
{
    if (const QString why = unavailable(m_database.get(), *m_document); !why.isEmpty())
        return fail(error, why);
    return attempt([&] { *result = app::findSimilar(*m_database, *m_document->object(), k); }, error);
}

std::optional<ProposedGrasp> DatabaseController::propose(const std::vector<model::QueryHit> &hits,
    const TransferRequest &request, bool refine, QString *error, const sim::RefinementProgress &progress) const
{
    if (const QString why = unavailable(m_database.get(), *m_document); !why.isEmpty()) {
        fail(error, why);
        return std::nullopt;
    }
    std::optional<ProposedGrasp> p;
    if (!attempt(
            [&] {
                p = proposeGrasp(*m_database, hits, request, *m_document->hand()->hand, *m_document->object(), refine,
                    {}, m_document->packages(), progress);
            },
            error))
        return std::nullopt;
    return p;
}

void DatabaseController::useProposal(const ProposedGrasp &proposal, const QString &entry)
{
    m_document->setGrasp(proposal.grasp, tr("Grasp from Similar '%1'").arg(entry));
    QString message = tr("Grasp from '%1'").arg(entry);
    if (proposal.transfer.entries.size() > 1)
        message += tr(", interpolated with %n more", nullptr, int(proposal.transfer.entries.size() - 1));
    if (proposal.refinement) {
        const auto &v = proposal.refinement->result.validation;
        message += proposal.passed() ? tr("; refined, it holds")
                                     : tr("; refined, it fails validation: %1")
                                           .arg(QString::fromStdString(v ? v->reason : std::string("not validated")));
    }
    m_window->statusBar()->showMessage(message, 15000);
}

void DatabaseController::findSimilarDialog()
{
    model::QueryResult result;
    QString error;
    if (!findSimilar(5, &result, &error)) {
        report(tr("Cannot find similar grasps"), error);
        return;
    }
    // Thumbnails of each candidate's own object held by its grasp.
    std::vector<ThumbnailScene> scenes;
    for (const model::QueryHit &h : result.hits) {
        ThumbnailScene s;
        attempt(
            [&] {
                s.object = std::make_shared<const model::GraspObject>(
                    model::entryObject(h.entry, m_database->folder(), m_document->packages()));
            },
            nullptr);
        s.hand = m_document->hand()->hand;
        if (!h.entry.grasps.empty())
            s.grasp = h.entry.grasps.front();
        scenes.push_back(std::move(s));
    }
    const std::vector<QImage> thumbnails = renderThumbnails(scenes, QSize(128, 96));
    FindSimilarDialog dialog(QString::fromStdString(m_document->object()->name), result.hits, m_database->components(),
        thumbnails, m_window);
    if (dialog.exec() != QDialog::Accepted)
        return;
    const TransferRequest request = dialog.request();
    const bool refine = dialog.refine();
    // The refinement search takes seconds: on a thread, with a dialog that can cancel it.
    QProgressDialog progress(tr("Transferring and refining the grasp…"), tr("Cancel"), 0, 100, m_window);
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(300);
    std::atomic<bool> cancelled = false;
    std::atomic<int> percent = 0;
    std::optional<ProposedGrasp> proposal;
    // The worker reads copies of what it needs: the hand and object as they are now, whatever the
    // window does meanwhile (its input is blocked by the modal progress dialog, not its events).
    const std::shared_ptr<const model::Hand> hand = m_document->hand()->hand;
    const std::shared_ptr<const model::GraspObject> object = m_document->world().objects.front().object;
    const model::PackagePath packages = m_document->packages();
    const model::Database &database = *m_database;
    QThread *worker = QThread::create([&] {
        attempt(
            [&] {
                proposal = proposeGrasp(database, result.hits, request, *hand, *object, refine, {}, packages,
                    [&](double fraction, const std::string &) {
                        percent = int(100 * fraction);
                        return !cancelled.load();
                    });
            },
            &error);
    });
    connect(&progress, &QProgressDialog::canceled, this, [&] { cancelled = true; });
    worker->start();
    while (!worker->wait(50)) {
        progress.setValue(std::min(99, percent.load()));
        QApplication::processEvents();
    }
    delete worker;
    progress.reset();
    if (cancelled)
        return;
    if (!proposal) {
        report(tr("Cannot transfer the grasp"), error);
        return;
    }
    useProposal(*proposal, QString::fromStdString(result.hits[request.hit].entry.name));
}

} // namespace gw::app
