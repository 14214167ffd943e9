#include "database/refine_all_controller.h"

#include "database/database_controller.h"
#include "database/database_refinement.h"
#include "editing/document.h"

#include "model/bodies/hand.h"

#include <QAction>
#include <QDockWidget>
#include <QMainWindow>
#include <QProgressDialog>
#include <QPushButton>
#include <QStatusBar>
#include <QThread>

#include <algorithm>
#include <atomic>
#include <map>
#include <thread>

namespace gw::app {

/// One Refine All: what it started from (copies, so the work can run on another thread) and what
/// it ended with.
struct RefineAllController::Job {
    std::vector<model::DatabaseEntry> entries; ///< as they were when the batch started
    std::filesystem::path handFile, folder;
    model::PackagePath packages;
    quint64 generation = 0;
    int jobs = 1;
    std::atomic<bool> cancelled{ false };
    std::vector<BatchOutcome> outcomes;
    QString error;
};

RefineAllController::RefineAllController(DatabaseController *database, bool interactive)
    : QObject(database)
    , m_database(database)
    , m_interactive(interactive)
    , m_action(new QAction(tr("Re&fine All…"), this))
    , m_jobs(std::max(1, int(std::thread::hardware_concurrency()) - 1))
{
    setObjectName("RefineAllController");
    m_action->setObjectName("actionDatabaseRefineAll");
    m_action->setStatusTip(tr("Refine and validate every grasp of the database"));
    connect(m_action, &QAction::triggered, this, [this] {
        QString error;
        if (!start(&error))
            m_database->reportEditFailure(tr("refine the database"), error);
    });
}

RefineAllController::~RefineAllController()
{
    if (m_thread) {
        cancel();
        m_thread->wait();
        delete m_thread; // its finished() handler, which would have deleted it, dies with us
    }
}

void RefineAllController::setJobs(int jobs)
{
    m_jobs = std::max(1, jobs);
}

bool RefineAllController::start(QString *error)
{
    auto fail = [error](const QString &why) {
        if (error)
            *error = why;
        return false;
    };
    const model::Database *db = m_database->database();
    if (!db)
        return fail(tr("no database is open"));
    if (m_job)
        return fail(tr("a Refine All is running already"));
    auto job = std::make_shared<Job>();
    try {
        job->entries = allEntries(*db); // reads every subtree, here: the tree is not thread-safe to edit
    } catch (const std::exception &e) {
        return fail(QString::fromStdString(e.what()));
    }
    job->handFile = db->handFile();
    job->folder = db->folder();
    job->packages = m_database->document()->packages();
    job->generation = m_database->generation();
    job->jobs = m_jobs;
    std::size_t total = 0;
    for (const model::DatabaseEntry &e : job->entries)
        total += e.grasps.size();
    m_job = job;
    m_action->setEnabled(false);

    QWidget *window = m_database->dock()->window();
    m_dialog = new QProgressDialog(tr("Grasp 1 of %1").arg(total), tr("Cancel"), 0, int(total), window);
    m_dialog->setObjectName("RefineAllProgress");
    m_dialog->setWindowTitle(tr("Refine All"));
    m_dialog->setWindowModality(Qt::NonModal); // the editor stays usable; results never overwrite edits
    m_dialog->setMinimumDuration(0);
    m_dialog->setAutoClose(false);
    m_dialog->setAutoReset(false);
    m_dialog->setMinimumWidth(460);
    m_dialog->setValue(0);
    connect(m_dialog, &QProgressDialog::canceled, this, &RefineAllController::cancel);
    m_dialog->show();

    m_thread = QThread::create([this, job] {
        try {
            auto hand = std::make_shared<const model::Hand>(model::loadHand(job->handFile, job->packages));
            BatchRefinement batch(hand, job->entries, job->folder, job->packages);
            const int total = int(batch.size());
            job->outcomes = batch.run(
                job->jobs,
                [this, total](const BatchOutcome &o, std::size_t ended) {
                    const QString line = QString::fromStdString(outcomeLine(o));
                    // Through the controller's own queue: events posted to it die with it.
                    QMetaObject::invokeMethod(
                        this,
                        [this, ended, total, line] {
                            if (m_dialog) {
                                m_dialog->setValue(int(ended));
                                if (!m_job || !m_job->cancelled)
                                    m_dialog->setLabelText(tr("Grasp %1 of %2\n%3")
                                                               .arg(std::min(int(ended) + 1, total))
                                                               .arg(total)
                                                               .arg(line));
                            }
                            emit progress(int(ended), total, line);
                        },
                        Qt::QueuedConnection);
                },
                &job->cancelled);
        } catch (const std::exception &e) {
            job->error = QString::fromStdString(e.what());
        }
    });
    connect(m_thread, &QThread::finished, this, [this, job] {
        m_thread->deleteLater();
        m_thread = nullptr;
        m_job.reset();
        if (m_dialog)
            m_dialog->deleteLater();
        m_action->setEnabled(m_database->database() != nullptr);
        apply(*job);
    });
    m_thread->start();
    return true;
}

void RefineAllController::cancel()
{
    if (!m_job)
        return;
    m_job->cancelled = true;
    if (m_dialog) {
        m_dialog->setLabelText(tr("Cancelling: the grasps in progress finish and are kept…"));
        if (auto *button = m_dialog->findChild<QPushButton *>())
            button->setEnabled(false); // nothing more to cancel (deleting it here would delete the sender)
    }
}

void RefineAllController::apply(Job &job)
{
    const int total = int(job.outcomes.size());
    auto end = [&](int refined, int passed, const QString &message) {
        if (QMainWindow *window = qobject_cast<QMainWindow *>(m_database->dock()->window()))
            window->statusBar()->showMessage(message, 10000);
        emit finished(refined, total, passed, job.cancelled.load(), message);
    };
    QString error = job.error;
    for (const BatchOutcome &o : job.outcomes)
        if (error.isEmpty() && !o.error.empty())
            error = tr("entry '%1', grasp '%2': %3")
                        .arg(QString::fromStdString(o.entry), QString::fromStdString(o.grasp),
                            QString::fromStdString(o.error));
    if (!error.isEmpty()) {
        m_database->reportEditFailure(tr("refine the database"), error + tr("; nothing was written"));
        return end(0, 0, tr("Refine All failed: %1; nothing was written").arg(error));
    }
    model::Database *db = m_database->database();
    if (!db || m_database->generation() != job.generation)
        return end(0, 0, tr("Refine All: the database was closed while it ran; nothing was written"));

    // Each refined grasp replaces the grasp it was refined from, unless that was edited meanwhile.
    std::map<std::string, const model::DatabaseEntry *> original;
    for (const model::DatabaseEntry &e : job.entries)
        original[e.name] = &e;
    std::vector<std::pair<std::string, std::vector<model::Grasp>>> changes;
    std::vector<bool> changed;
    int refined = 0, passed = 0, kept = 0;
    for (const BatchOutcome &o : job.outcomes) {
        if (!o.done)
            continue;
        if (changes.empty() || changes.back().first != o.entry) {
            const std::optional<model::DatabaseEntry> now = db->find(o.entry);
            changes.emplace_back(o.entry, now ? now->grasps : std::vector<model::Grasp>{});
            changed.push_back(false);
        }
        std::vector<model::Grasp> &grasps = changes.back().second;
        const model::Grasp &from = original.at(o.entry)->grasps[o.index];
        if (o.index >= grasps.size() || !(grasps[o.index] == from)) {
            ++kept;
            continue;
        }
        grasps[o.index] = o.refined;
        changed.back() = true;
        ++refined;
        passed += o.passed;
    }
    for (std::size_t i = changes.size(); i-- > 0;)
        if (!changed[i])
            changes.erase(changes.begin() + std::ptrdiff_t(i));
    QString message = job.cancelled
        ? tr("Refine All cancelled: refined %1 of %2 grasps, %3 pass validation").arg(refined).arg(total).arg(passed)
        : tr("Refined %1 of %2 grasps: %3 pass validation").arg(refined).arg(total).arg(passed);
    if (kept > 0)
        message += tr("; %1 edited while it ran kept as they were").arg(kept);
    if (refined > 0) {
        QString pushError;
        if (!m_database->setEntryGrasps(tr("Refine %1 grasps").arg(refined), changes, &pushError)) {
            m_database->reportEditFailure(tr("refine the database"), pushError);
            return end(0, 0, tr("Refine All failed: %1").arg(pushError));
        }
    }
    end(refined, passed, message);
}

} // namespace gw::app
