#pragma once

#include <QObject>
#include <QPointer>
#include <QProgressDialog>
#include <QString>

#include <memory>

class QAction;
class QThread;

namespace gw::app {

class DatabaseController;

/// Database > Refine All: refines and validates every grasp of the open database on worker threads
/// (BatchRefinement) with a progress dialog, "Grasp i of N", that can cancel. Cancel lets the grasps
/// in progress finish and starts no more; what was refined is kept. The results go into the open
/// database as one undo step (not saved: Save Database writes them). A grasp edited while the batch
/// ran is not overwritten, and a batch whose database was closed or replaced writes nothing; a
/// grasp that fails to refine (an exception, not a failed validation) writes nothing at all.
class RefineAllController : public QObject {
    Q_OBJECT

public:
    /// Adds Refine All to the database menu `menu` (object name "actionDatabaseRefineAll").
    RefineAllController(DatabaseController *database, bool interactive);
    ~RefineAllController() override;

    QAction *action() const { return m_action; }
    /// Starts the batch. False with `error` set when no database is open or a batch runs already.
    bool start(QString *error = nullptr);
    /// Stops after the grasps in progress.
    void cancel();
    bool isRunning() const { return m_job != nullptr; }
    /// Grasps refined at once (default: the cores but one, at least one).
    int jobs() const { return m_jobs; }
    void setJobs(int jobs);
    QProgressDialog *progressDialog() const { return m_dialog; }

    struct Job;

signals:
    /// One grasp ended: `ended` of `total`, and a line saying how ("pen / template: passed (1.2 s)").
    void progress(int ended, int total, const QString &line);
    /// The batch ended: `refined` of `total` grasps written, `passed` of them pass validation.
    void finished(int refined, int total, int passed, bool cancelled, const QString &message);

private:
    void apply(Job &job);

    DatabaseController *m_database;
    bool m_interactive;
    QAction *m_action = nullptr;
    std::shared_ptr<Job> m_job;
    QThread *m_thread = nullptr;
    QPointer<QProgressDialog> m_dialog;
    int m_jobs = 1;
};

} // namespace gw::app
