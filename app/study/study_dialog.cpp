#include "study/study_dialog.h"

#include "study/store_study.h"

#include "editing/document.h"

#include "model/core/atomic_file.h"
#include "widgets/refinement/study_grid_view.h"

#include <QCheckBox>
#include <QDateTime>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPixmap>
#include <QProgressBar>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QThread>
#include <QUndoStack>
#include <QVBoxLayout>

#include <chrono>
#include <numbers>

namespace gw::app {

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

QString numberText(double v)
{
    const double rounded = std::round(v * 100.0) / 100.0;
    return QString::number(rounded == 0.0 ? 0.0 : rounded, 'g', 6);
}

} // namespace

StudyDialog::StudyDialog(Document *document, QWidget *parent)
    : QDialog(parent)
    , m_document(document)
    , m_cancelled(std::make_shared<std::atomic<bool>>(false))
{
    setWindowTitle(tr("Parametric Study"));
    setObjectName("StudyDialog");
    m_tableA = new widgets::StudyGridView(this);
    m_tableA->setObjectName("StudyTableA");
    m_tableB = new widgets::StudyGridView(this);
    m_tableB->setObjectName("StudyTableB");
    m_summaryA = new QLabel(tr("(a) the grasp as it is: not run"), this);
    m_summaryB = new QLabel(tr("(b) revised: not run"), this);
    m_status = new QLabel(this);
    m_status->setObjectName("StudyStatus");
    m_progress = new QProgressBar(this);
    m_progress->setRange(0, 100);
    m_offset = new QDoubleSpinBox(this);
    m_offset->setObjectName("StudyPalmOffset");
    m_offset->setRange(-20.0, 20.0);
    m_offset->setDecimals(1);
    m_offset->setSingleStep(0.5);
    m_offset->setValue(3.0);
    m_offset->setSuffix(tr(" mm"));
    m_offset->setToolTip(tr("The revision: the palm moved back along the approach (negative: closer)"));
    m_follows = new QCheckBox(tr("The hand re-aims at each location (else: the object's pose error)"), this);
    m_follows->setObjectName("StudyHandFollows");
    m_jobs = new QSpinBox(this);
    m_jobs->setRange(1, 64);
    m_jobs->setValue(std::max(1, QThread::idealThreadCount()));
    m_run = new QPushButton(tr("Run Paper Study"), this);
    m_run->setObjectName("StudyRun");
    m_revise = new QPushButton(tr("Revise and Rerun"), this);
    m_revise->setObjectName("StudyRevise");
    m_cancel = new QPushButton(tr("Cancel"), this);
    m_cancel->setEnabled(false);
    m_replay = new QSlider(Qt::Horizontal, this);
    m_replay->setObjectName("StudyReplay");
    m_replay->setEnabled(false);
    m_replayLabel = new QLabel(tr("Click a cell to replay its trial in the 3D view."), this);
    m_store = new QPushButton(tr("Store in Grasp"), this);
    m_store->setObjectName("StudyStore");
    m_store->setEnabled(false);
    m_store->setToolTip(tr("Keep the studies with the grasp's validation: the database gets them with the grasp"));
    auto *csv = new QPushButton(tr("Export CSV…"), this);
    auto *png = new QPushButton(tr("Export PNG…"), this);

    auto *tables = new QGridLayout;
    tables->addWidget(m_summaryA, 0, 0);
    tables->addWidget(m_summaryB, 0, 1);
    tables->addWidget(m_tableA, 1, 0);
    tables->addWidget(m_tableB, 1, 1);
    auto *form = new QFormLayout;
    form->addRow(tr("Palm offset of the revision:"), m_offset);
    form->addRow(tr("Trials:"), m_follows);
    form->addRow(tr("Workers:"), m_jobs);
    auto *buttons = new QHBoxLayout;
    for (QPushButton *b : { m_run, m_revise, m_cancel, m_store, csv, png })
        buttons->addWidget(b);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(tables, 1);
    layout->addWidget(m_replayLabel);
    layout->addWidget(m_replay);
    layout->addLayout(form);
    layout->addWidget(m_progress);
    layout->addWidget(m_status);
    layout->addLayout(buttons);
    resize(1100, 520);

    connect(m_run, &QPushButton::clicked, this, [this] {
        QString error;
        if (!start(sim::paperStudy(), false, &error))
            m_status->setText(tr("Cannot run the study: %1").arg(error));
    });
    connect(m_revise, &QPushButton::clicked, this, [this] {
        QString error;
        if (!start(m_definition.trials.empty() ? sim::paperStudy() : m_definition, true, &error))
            m_status->setText(tr("Cannot run the study: %1").arg(error));
    });
    connect(m_cancel, &QPushButton::clicked, this, &StudyDialog::cancel);
    connect(m_store, &QPushButton::clicked, this, [this] {
        QString error;
        m_status->setText(storeInGrasp(&error) ? tr("The study is kept with the grasp's validation")
                                               : tr("Cannot store the study: %1").arg(error));
    });
    connect(m_tableA, &widgets::StudyGridView::cellChosen, this, [this](int r, int c) { chooseCell(false, r, c); });
    connect(m_tableB, &widgets::StudyGridView::cellChosen, this, [this](int r, int c) { chooseCell(true, r, c); });
    connect(m_replay, &QSlider::valueChanged, this, &StudyDialog::showFrame);
    connect(csv, &QPushButton::clicked, this, [this] {
        const QString file = QFileDialog::getSaveFileName(this, tr("Export CSV"), {}, tr("CSV (*.csv)"));
        QString error;
        if (!file.isEmpty() && !exportCsv(file, &error))
            m_status->setText(error);
    });
    connect(png, &QPushButton::clicked, this, [this] {
        const QString file = QFileDialog::getSaveFileName(this, tr("Export PNG"), {}, tr("PNG (*.png)"));
        QString error;
        if (!file.isEmpty() && !exportPng(file, &error))
            m_status->setText(error);
    });
}

StudyDialog::~StudyDialog()
{
    if (m_thread) {
        cancel();
        m_thread->wait();
        delete m_thread;
    }
}

bool StudyDialog::start(const sim::StudyDefinition &definition, bool revised, QString *error)
{
    if (m_thread) {
        if (error)
            *error = tr("a study is running already");
        return false;
    }
    const std::optional<DocumentGrasp> g = documentGrasp(*m_document, error, ClosingStart::PathPreshape);
    if (!g)
        return false;
    // The study's object is at the origin: the hand's base in the object's frame.
    sim::StudyGrasp grasp{ g->objectPose.inverse() * g->handBase, g->preshape, g->closed };
    m_objectPose = g->objectPose;
    if (revised) {
        m_revisedOffset = m_offset->value() / 1000.0;
        grasp = sim::withPalmOffset(*g->hand, grasp, m_revisedOffset);
    }
    m_undoIndex[revised] = m_document->undoStack()->index();
    sim::RefinementOptions options;
    options.wholeHand = g->wholeHand;
    m_definition = definition;
    m_definition.handFollows = m_follows->isChecked();
    const int jobs = m_jobs->value();
    m_cancelled->store(false);
    for (QPushButton *b : { m_run, m_revise, m_store })
        b->setEnabled(false);
    m_cancel->setEnabled(true);
    m_progress->setValue(0);
    m_status->setText(tr("Running %n trial(s)…", nullptr, int(definition.trials.size())));
    auto cancelled = m_cancelled;
    const auto hand = g->hand;
    const auto object = g->object;
    m_thread = QThread::create(
        [this, hand, object, grasp, definition = m_definition, options, jobs, revised, cancelled] {
            const auto began = std::chrono::steady_clock::now();
            sim::StudyResult r = sim::runStudy(*hand, *object, grasp, definition, options, jobs, [&](int done, int n) {
                const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
                QMetaObject::invokeMethod(this, [this, done, n, seconds] {
                    m_progress->setValue(100 * done / n);
                    m_status->setText(tr("%1 of %2 trials, about %3 s left")
                                          .arg(done)
                                          .arg(n)
                                          .arg(std::round(seconds / done * (n - done))));
                });
                return !cancelled->load();
            });
            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
            QMetaObject::invokeMethod(
                this, [this, revised, r = std::move(r), seconds]() mutable { finish(revised, std::move(r), seconds); });
        });
    m_thread->start();
    return true;
}

void StudyDialog::cancel()
{
    m_cancelled->store(true);
}

void StudyDialog::finish(bool revised, sim::StudyResult result, double seconds)
{
    m_thread->wait();
    delete m_thread;
    m_thread = nullptr;
    if (m_replayTrial) { // the trial replayed may be one of the study replaced
        m_replayTrial = nullptr;
        m_replay->setEnabled(false);
        emit replayEnded();
    }
    (revised ? m_revised : m_nominal) = std::move(result);
    showTable(revised);
    for (QPushButton *b : { m_run, m_revise })
        b->setEnabled(true);
    m_store->setEnabled(m_nominal && !m_nominal->cancelled);
    m_cancel->setEnabled(false);
    const sim::StudyResult &r = *(revised ? m_revised : m_nominal);
    const QString message = r.cancelled
        ? tr("Study cancelled after %1 of %2 trials").arg(r.ran()).arg(r.trials.size())
        : tr("Study done: %1 of %2 held in %3 s").arg(r.passed()).arg(r.ran()).arg(seconds, 0, 'f', 1);
    m_status->setText(message);
    emit finished(message);
}

void StudyDialog::showTable(bool revised)
{
    const sim::StudyResult &r = *(revised ? m_revised : m_nominal);
    const sim::Interval rate = r.successRate();
    const QString what = revised ? tr("(b) palm %1 mm back").arg(m_offset->value()) : tr("(a) the grasp as it is");
    (revised ? m_summaryB : m_summaryA)
        ->setText(tr("%1: %2 of %3 held, %4 % (95 % interval %5–%6 %)")
                      .arg(what)
                      .arg(r.passed())
                      .arg(r.ran())
                      .arg(100 * rate.estimate, 0, 'f', 1)
                      .arg(100 * rate.low, 0, 'f', 1)
                      .arg(100 * rate.high, 0, 'f', 1));
    if (!m_definition.isGrid())
        return;
    const auto table = sim::studyTable(m_definition, r);
    QStringList rows, columns;
    for (const sim::StudyCell &c : table.front())
        columns << tr("x %1 cm").arg(numberText(c.x * 100));
    QVector<QVector<widgets::StudyGridView::Cell>> cells;
    for (const auto &row : table) {
        rows << tr("y %1 cm").arg(numberText(row.front().y * 100));
        QVector<widgets::StudyGridView::Cell> line;
        for (const sim::StudyCell &c : row) {
            QStringList angles;
            for (double a : c.failedAngles)
                angles << numberText(a / kDegree);
            widgets::StudyGridView::Cell cell;
            cell.text = c.trials == 0 ? QStringLiteral("–")
                : angles.isEmpty()    ? tr("P")
                                      : tr("F [%1]").arg(angles.join(", "));
            cell.colour = c.colour() == sim::StudyCell::Colour::Green ? widgets::StudyGridView::green()
                : c.colour() == sim::StudyCell::Colour::Yellow        ? widgets::StudyGridView::yellow()
                                                                      : widgets::StudyGridView::red();
            cell.toolTip
                = tr("%1 trials; failed at %2°").arg(c.trials).arg(angles.isEmpty() ? tr("none") : angles.join(", "));
            line << cell;
        }
        cells << line;
    }
    (revised ? m_tableB : m_tableA)->setTable(rows, columns, cells);
}

bool StudyDialog::storeInGrasp(QString *error)
{
    auto fail = [error](const QString &why) {
        if (error)
            *error = why;
        return false;
    };
    if (!m_nominal || m_nominal->cancelled)
        return fail(tr("run the study to the end first"));
    const int now = m_document->undoStack()->index();
    if (m_undoIndex[0] != now)
        return fail(tr("the grasp changed since the study ran: run it again"));
    const std::string time = QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString();
    std::vector<model::StudyRecord> studies{ sim::studyRecord(m_definition, *m_nominal, 0.0, time) };
    if (m_revised && !m_revised->cancelled && m_undoIndex[1] == now)
        studies.push_back(sim::studyRecord(m_definition, *m_revised, m_revisedOffset, time));
    if (!storeStudies(*m_document, studies, *m_nominal, error))
        return false;
    m_undoIndex[0] = m_undoIndex[1] = m_document->undoStack()->index(); // the grasp is the one studied still
    return true;
}

bool StudyDialog::chooseCell(bool revised, int row, int column)
{
    const std::optional<sim::StudyResult> &r = result(revised);
    if (!r || !m_definition.isGrid())
        return false;
    const auto table = sim::studyTable(m_definition, *r);
    if (row < 0 || row >= int(table.size()) || column < 0 || column >= int(table[std::size_t(row)].size()))
        return false;
    const sim::StudyCell &cell = table[std::size_t(row)][std::size_t(column)];
    const sim::TrialResult *chosen = nullptr;
    for (const sim::TrialResult &t : r->trials) {
        if (!t.ran || !t.validation || std::abs(t.perturbation.offset.x() - cell.x) > 1e-12
            || std::abs(t.perturbation.offset.y() - cell.y) > 1e-12)
            continue;
        const bool failedHere = !cell.failedAngles.empty() && t.perturbation.angle == cell.failedAngles.front();
        if (!chosen || (failedHere && chosen->passed))
            chosen = &t;
    }
    if (!chosen || chosen->validation->frames.empty())
        return false;
    m_replayTrial = chosen;
    m_replayWhat = tr("%1 trial x %2 cm, y %3 cm, %4°")
                       .arg(revised ? tr("the revised grasp's") : tr("the grasp's"))
                       .arg(numberText(cell.x * 100))
                       .arg(numberText(cell.y * 100))
                       .arg(numberText(chosen->perturbation.angle / kDegree));
    m_replayLabel->setText(tr("Replaying %1 (%2)")
                               .arg(m_replayWhat)
                               .arg(chosen->passed ? tr("held") : QString::fromStdString(chosen->reason)));
    m_replay->setEnabled(true);
    const QSignalBlocker block(m_replay);
    m_replay->setRange(0, int(chosen->validation->frames.size()) - 1);
    m_replay->setValue(0);
    showFrame(0);
    return true;
}

void StudyDialog::showFrame(int frame)
{
    if (!m_replayTrial || frame < 0 || frame >= int(m_replayTrial->validation->frames.size()))
        return;
    const sim::ValidationFrame &f = m_replayTrial->validation->frames[std::size_t(frame)];
    // The study ran with the object's nominal pose at the origin: back to the world.
    emit frameChosen(f, m_objectPose * m_replayTrial->handBase, m_objectPose * f.object, m_replayWhat);
}

void StudyDialog::hideEvent(QHideEvent *event)
{
    if (m_replayTrial)
        emit replayEnded();
    QDialog::hideEvent(event);
}

bool StudyDialog::exportCsv(const QString &file, QString *error) const
{
    std::string text; // one header, then each study's rows with the grasp they are of: a or b
    for (const bool revised : { false, true }) {
        const std::optional<sim::StudyResult> &r = result(revised);
        if (!r)
            continue;
        const std::string csv = sim::studyCsv(*r);
        const std::size_t headerEnd = csv.find('\n');
        if (text.empty())
            text = "grasp," + csv.substr(0, headerEnd + 1);
        for (std::size_t at = headerEnd + 1; at < csv.size();) {
            const std::size_t end = csv.find('\n', at);
            text += (revised ? "b," : "a,") + csv.substr(at, end + 1 - at);
            at = end + 1;
        }
    }
    if (text.empty()) {
        if (error)
            *error = tr("there is no study to export");
        return false;
    }
    try {
        model::writeFileAtomically(file.toStdString(), text);
    } catch (const std::exception &e) {
        if (error)
            *error = QString::fromUtf8(e.what());
        return false;
    }
    return true;
}

bool StudyDialog::exportPng(const QString &file, QString *error)
{
    QWidget *tables = m_tableA->parentWidget();
    const QPixmap picture
        = tables->grab(m_tableA->geometry().united(m_tableB->geometry()).united(m_summaryA->geometry()));
    if (!picture.save(file, "PNG")) {
        if (error)
            *error = tr("%1: cannot write the picture").arg(file);
        return false;
    }
    return true;
}

} // namespace gw::app
