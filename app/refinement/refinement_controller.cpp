#include "refinement/refinement_controller.h"

#include "editing/document.h"

#include "model/bodies/hand.h"
#include "model/bodies/object.h"
#include "model/kinematics/kinematics.h"
#include "widgets/refinement/refinement_panel.h"

#include <QCoreApplication>
#include <QThread>

#include <atomic>
#include <cmath>

namespace gw::app {

namespace {

constexpr double kDegrees = 180.0 / 3.141592653589793;

/// The verdict of each direction of gravity a record keeps; a validation of the paper's single
/// lift (and every record of format version 1) as one direction "down".
QList<widgets::RefinementPanel::Direction> verdicts(const model::ValidationRecord &record)
{
    QList<widgets::RefinementPanel::Direction> out;
    if (record.gravity == "six-directions" && !record.directions.empty()) {
        for (const model::GravityVerdict &d : record.directions)
            out.push_back({ QString::fromStdString(d.direction), d.passed, d.maxTranslation, d.maxRotation,
                QString::fromStdString(d.reason), {} });
    } else {
        out.push_back({ QStringLiteral("down"), record.passed, record.maxTranslation, record.maxRotation,
            QString::fromStdString(record.reason), {} });
    }
    return out;
}

/// One direction's run as the panel plots it; `fingers` names the contacts' fingers by index.
widgets::RefinementPanel::Trace runTrace(const sim::ValidationRun &run, const QStringList &fingers)
{
    using Trace = widgets::RefinementPanel::Trace;
    Trace trace;
    for (const model::DriftSample &s : run.drift) {
        trace.translation.push_back({ s.time, s.translation });
        trace.rotation.push_back({ s.time, s.rotation });
    }
    for (const sim::ContactTrace &c : run.contacts) {
        Trace::Contact out;
        out.finger = c.finger >= 0 && c.finger < fingers.size() ? fingers[c.finger] : RefinementController::tr("palm");
        out.commandedForce = c.commandedForce;
        for (const sim::ContactTrace::Sample &s : c.samples)
            out.normalForce.push_back({ s.time, s.normalForce });
        out.meanForce = c.meanForce;
        out.maxSlip = c.maxSlip;
        out.lostAt = c.lostAt;
        trace.contacts.push_back(out);
    }
    for (const sim::ValidationPhase &p : run.phases)
        trace.phases.push_back({ QString::fromStdString(p.name), p.start, p.end, p.reached });
    trace.failedPhase = QString::fromStdString(run.failedPhase);
    for (const sim::ValidationFrame &f : run.frames)
        trace.frameTimes.push_back(f.time);
    return trace;
}

/// The panel's sentence on a validation: whether it held, in how many directions of gravity (or
/// with gravity down only, the paper's single lift), and where and why it failed. `run`, when the
/// validation was made here, names the phase the verdict fell in.
QString validationSentence(const model::ValidationRecord &record, const sim::ValidationResult *run)
{
    const QString phase = run && !run->failedPhase.empty()
        ? RefinementController::tr(" in %1").arg(QString::fromStdString(run->failedPhase))
        : QString();
    if (record.gravity != "six-directions" || record.directions.empty()) {
        if (record.passed)
            return RefinementController::tr("Validation passed with gravity down only (the paper's single lift): the "
                                            "object drifted %1 mm and %2 degrees in %3 s of lifting and shaking.")
                .arg(record.maxTranslation * 1000.0, 0, 'f', 1)
                .arg(record.maxRotation * kDegrees, 0, 'f', 1)
                .arg(record.duration, 0, 'f', 1);
        return RefinementController::tr("Validation failed%1 with gravity down only (the paper's single lift): %2.")
            .arg(phase, QString::fromStdString(record.reason));
    }
    int held = 0;
    QStringList failed;
    const model::GravityVerdict *first = nullptr;
    for (const model::GravityVerdict &d : record.directions) {
        held += d.passed;
        if (!d.passed) {
            failed << QString::fromStdString(d.direction);
            if (!first)
                first = &d;
        }
    }
    const int all = 6; // the directions a six-direction validation runs in; fewer when it stopped early
    const QString count = RefinementController::tr("held in %1 of %2 directions of gravity").arg(held).arg(all);
    if (record.passed)
        return RefinementController::tr("Validation passed: %1; the object drifted at most %2 mm and %3 degrees.")
            .arg(count)
            .arg(record.maxTranslation * 1000.0, 0, 'f', 1)
            .arg(record.maxRotation * kDegrees, 0, 'f', 1);
    if (!first) // cancelled, or stopped before a direction failed
        return RefinementController::tr("Validation failed: %1 (%2).")
            .arg(QString::fromStdString(record.reason), count);
    return RefinementController::tr("Validation failed with gravity along %1%2: %3. It %4; failed along %5.")
        .arg(QString::fromStdString(first->direction), phase, QString::fromStdString(first->reason), count,
            failed.join(QStringLiteral(", ")));
}

} // namespace

/// What one refinement needs, copied from the document so the work can run on another thread.
struct RefinementController::Job {
    std::shared_ptr<const model::Hand> hand;
    std::shared_ptr<const model::GraspObject> object;
    Eigen::Isometry3d handBase, objectPose;
    Eigen::VectorXd preshape, closed;
    sim::RefinementOptions options;
    std::vector<model::GraspContact> previous;
    std::atomic<bool> cancelled{ false };
    sim::RefinementResult result;
    QString error;
};

RefinementController::RefinementController(Document *document, widgets::RefinementPanel *panel, QObject *parent)
    : QObject(parent)
    , m_document(document)
    , m_panel(panel)
{
    connect(panel, &widgets::RefinementPanel::refineRequested, this, [this] { start(); });
    connect(panel, &widgets::RefinementPanel::cancelRequested, this, &RefinementController::cancel);
    connect(document, &Document::refinementChanged, this, &RefinementController::showRecord);
    connect(document, &Document::worldReset, this, &RefinementController::cancel);
}

RefinementController::~RefinementController()
{
    if (m_thread) {
        cancel();
        m_thread->wait();
        delete m_thread; // its finished() handler, which would have deleted it, dies with us
    }
}

std::optional<DocumentGrasp> documentGrasp(const Document &document, QString *error, ClosingStart start)
{
    auto fail = [error](const QString &why) {
        if (error)
            *error = why;
        return std::nullopt;
    };
    const model::Body *hand = document.hand();
    if (!hand || !hand->hand)
        return fail(RefinementController::tr("there is no hand to refine"));
    if (document.world().objects.empty() || !document.world().objects.front().object)
        return fail(RefinementController::tr("there is no object to grasp"));
    DocumentGrasp g;
    g.hand = hand->hand;
    g.object = document.world().objects.front().object;
    g.handBase = document.wristPose();
    g.objectPose = document.objectPose();
    g.preshape = hand->state.q;
    g.wholeHand = document.graspType() == QLatin1String("whole-hand");
    // Close toward the path's "close" waypoint, else the hand's "closed" preshape.
    g.closed = model::clampToLimits(*hand->model, hand->model->upperLimits().cwiseMin(1e3));
    try {
        g.closed = hand->hand->preshape("closed");
    } catch (const std::invalid_argument &) {
    }
    g.closed
        = sim::closingTarget(*g.hand, g.handBase, g.preshape, g.closed, g.objectPose * g.object->measures.centroid);
    for (const Waypoint &w : document.fingerPath())
        if (w.phase == "close" && w.q.size() == g.closed.size())
            g.closed = w.q;
    if (start == ClosingStart::PathPreshape)
        for (const Waypoint &w : document.fingerPath())
            if (w.phase == "preshape" && w.q.size() == g.preshape.size())
                g.preshape = w.q;
    return g;
}

std::shared_ptr<RefinementController::Job> RefinementController::prepare(QString *error) const
{
    const std::optional<DocumentGrasp> g = documentGrasp(*m_document, error);
    if (!g)
        return nullptr;
    auto job = std::make_shared<Job>();
    job->hand = g->hand;
    job->object = g->object;
    job->handBase = g->handBase;
    job->objectPose = g->objectPose;
    job->preshape = g->preshape;
    job->closed = g->closed;
    job->options = m_options;
    job->options.wholeHand = g->wholeHand;
    job->previous = m_document->refinement().contacts;
    return job;
}

static void run(RefinementController::Job &job, const std::function<void(double, const QString &)> &report)
{
    try {
        const sim::GraspGeometry geometry(*job.hand, *job.object);
        job.result = sim::refineGrasp(geometry, job.handBase, job.preshape, job.closed, job.objectPose, job.options,
            [&](double f, const std::string &stage) {
                report(f, QString::fromStdString(stage));
                return !job.cancelled.load();
            });
    } catch (const std::exception &e) {
        job.error = QString::fromUtf8(e.what());
    }
}

bool RefinementController::start(QString *error)
{
    if (m_running) {
        if (error)
            *error = tr("a refinement is running already");
        return false;
    }
    std::shared_ptr<Job> job = prepare(error);
    if (!job)
        return false;
    m_running = job;
    m_panel->setRunning(true);
    m_thread = QThread::create([this, job] {
        // Progress goes through the controller's own queue: events posted to it die with it, and
        // the panel may be gone first when the window closes.
        run(*job, [this](double f, const QString &stage) {
            QMetaObject::invokeMethod(
                this,
                [this, f, stage] {
                    if (m_panel)
                        m_panel->setProgress(f, stage);
                },
                Qt::QueuedConnection);
        });
    });
    connect(m_thread, &QThread::finished, this, [this, job] {
        m_thread->deleteLater();
        m_thread = nullptr;
        m_running.reset();
        if (m_panel)
            m_panel->setRunning(false);
        apply(*job);
    });
    m_thread->start();
    return true;
}

bool RefinementController::runNow(QString *error)
{
    std::shared_ptr<Job> job = prepare(error);
    if (!job)
        return false;
    run(*job, [](double, const QString &) {});
    if (!apply(*job)) {
        if (error)
            *error = job->error.isEmpty() ? tr("the refinement was cancelled") : job->error;
        return false;
    }
    return true;
}

void RefinementController::cancel()
{
    if (m_running)
        m_running->cancelled = true;
}

bool RefinementController::isRunning() const
{
    return m_running != nullptr;
}

bool RefinementController::apply(const Job &job)
{
    if (!job.error.isEmpty()) {
        emit finished(false, tr("Refinement failed: %1").arg(job.error));
        return false;
    }
    if (job.result.cancelled) {
        emit finished(false, tr("Refinement cancelled"));
        return false;
    }
    const sim::RefinementResult &r = job.result;
    const double friction = job.options.friction.value_or(job.object->surface.friction);
    model::Grasp grasp;
    grasp.contacts = job.previous;
    sim::storeRefinement(r, *job.hand, job.objectPose, job.options, friction, grasp);
    const RefinementRecord rec = recordOfRefinement(r, grasp, *job.hand, friction, job.options.coneEdges);
    // Kept before the record goes in: the document's change shows the panel's plots from it.
    m_validation = r.validation;
    m_validationRecord = rec.validation;
    m_validationBase = r.handBase;
    m_validationFingers.clear();
    for (const model::Finger &f : job.hand->fingers)
        m_validationFingers << QString::fromStdString(f.name);
    m_refined = grasp;
    // The hand closed on the object (the stored grasp's joints), not the preshape it closed from;
    // the path keeps the refined preshape, close, grasp and squeeze.
    m_document->applyRefinement(r.handBase, r.q, rec, grasp.path);
    emit finished(true, rec.log.isEmpty() ? tr("Refined") : rec.log.last());
    return true;
}

void RefinementController::showRecord()
{
    if (!m_panel)
        return;
    const RefinementRecord &rec = m_document->refinement();
    if (!rec.quality) {
        m_panel->clearResult();
        return;
    }
    auto quality = [](const model::GraspQualityRecord &q, int contacts) {
        widgets::RefinementPanel::Quality out;
        out.contacts = contacts;
        out.forceClosure = q.forceClosure;
        out.epsilonL1 = q.epsilonL1;
        out.volumeL1 = q.volumeL1;
        out.epsilonLinf = q.epsilonLinf;
        out.rank = q.graspMatrixRank;
        return out;
    };
    QList<widgets::RefinementPanel::Force> forces;
    for (const model::GraspContact &c : rec.contacts)
        forces.push_back({ QString::fromStdString(c.finger), c.force, c.appliedForce ? c.appliedForce->norm() : 0.0 });
    QString validation = rec.validation ? validationSentence(*rec.validation, this->validation()) : QString();
    if (!rec.wholeHand.isEmpty())
        validation = validation.isEmpty() ? rec.wholeHand : rec.wholeHand + "\n" + validation;
    m_panel->setResult(quality(rec.before.value_or(model::GraspQualityRecord{}), rec.contactsBefore),
        quality(*rec.quality, int(rec.contacts.size())), forces, validation);
    showTrace();
}

const sim::ValidationResult *RefinementController::validation() const
{
    if (!m_validation || !m_validationRecord || m_document->refinement().validation != m_validationRecord)
        return nullptr;
    return &*m_validation;
}

const sim::ValidationRun *RefinementController::plottedRun() const
{
    const sim::ValidationResult *v = validation();
    if (!v)
        return nullptr;
    const int row = m_panel ? m_panel->plottedDirection() : -1;
    if (row >= 0 && row < int(m_runOfDirection.size()) && m_runOfDirection[row] >= 0)
        return &v->directions[std::size_t(m_runOfDirection[row])];
    return v; // the shown run's fields
}

void RefinementController::showTrace()
{
    using Panel = widgets::RefinementPanel;
    QList<Panel::Direction> directions;
    m_runOfDirection.clear();
    int shown = 0;
    const std::optional<model::ValidationRecord> &record = m_document->refinement().validation;
    if (record) {
        directions = verdicts(*record);
        m_runOfDirection.assign(std::size_t(directions.size()), -1);
        for (int i = int(directions.size()) - 1; i >= 0; --i)
            if (!directions[i].passed)
                shown = i; // the first that failed: the run whose drift the record keeps
        // The drift is in every record, a stored grasp's too.
        for (const model::DriftSample &s : record->drift) {
            directions[shown].trace.translation.push_back({ s.time, s.translation });
            directions[shown].trace.rotation.push_back({ s.time, s.rotation });
        }
    }
    if (const sim::ValidationResult *v = validation()) {
        // Each direction's run of a refinement made here, matched to its row by name.
        for (int i = 0; i < directions.size() && i < int(v->directions.size()); ++i)
            if (directions[i].name.toStdString() == v->directions[std::size_t(i)].direction) {
                directions[i].trace = runTrace(v->directions[std::size_t(i)], m_validationFingers);
                m_runOfDirection[std::size_t(i)] = i;
            }
        if (v->shown >= 0 && v->shown < directions.size())
            shown = v->shown;
    }
    if (record)
        for (Panel::Direction &d : directions) {
            d.trace.translationTolerance = record->translationTolerance;
            d.trace.rotationTolerance = record->rotationTolerance;
        }
    m_panel->setDirections(directions, shown);
}

} // namespace gw::app
