#include "widgets/refinement/refinement_panel.h"

#include "refinement/validation_charts.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QStandardItemModel>
#include <QTableWidget>
#include <QVBoxLayout>

namespace gw::widgets {

namespace {

QTableWidget *table(int rows, const QStringList &columns, QWidget *parent)
{
    auto *t = new QTableWidget(rows, int(columns.size()), parent);
    t->setHorizontalHeaderLabels(columns);
    t->setEditTriggers(QAbstractItemView::NoEditTriggers);
    t->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    t->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    return t;
}

/// A table exactly as tall as its rows, so the panel shows everything without scrolling.
void fitHeight(QTableWidget *t)
{
    t->resizeRowsToContents();
    int h = t->horizontalHeader()->height() + 2 * t->frameWidth();
    for (int r = 0; r < t->rowCount(); ++r)
        h += t->rowHeight(r);
    t->setFixedHeight(h);
}

QStringList qualityColumn(const RefinementPanel::Quality &q)
{
    return { QString::number(q.contacts), q.forceClosure ? QObject::tr("yes") : QObject::tr("no"),
        QString::number(q.epsilonL1, 'f', 4), QString::number(q.volumeL1, 'g', 4),
        q.epsilonLinf ? QString::number(*q.epsilonLinf, 'f', 4) : QObject::tr("-"), QString::number(q.rank) };
}

/// What the replay line says while the 3D view shows the document.
QString replayText(const RefinementPanel::Trace &trace)
{
    if (trace.frameTimes.isEmpty())
        return QObject::tr("No replay: the simulation's frames are kept for a refinement made in this session.");
    return QObject::tr("%1 frames over %2 s; the 3D view shows the grasp.")
        .arg(trace.frameTimes.size())
        .arg(trace.frameTimes.back(), 0, 'f', 2);
}

/// How the list above the plots names a direction of gravity.
QString directionChoice(const RefinementPanel::Direction &d)
{
    const QString gravity = d.name == QLatin1String("down") ? QObject::tr("gravity down (the paper's single lift)")
                                                            : QObject::tr("gravity along %1").arg(d.name);
    return d.passed ? QObject::tr("%1, held").arg(gravity) : QObject::tr("%1, failed").arg(gravity);
}

} // namespace

RefinementPanel::RefinementPanel(QWidget *parent)
    : QWidget(parent)
    , m_refine(new QPushButton(tr("&Refine"), this))
    , m_cancel(new QPushButton(tr("Cancel"), this))
    , m_progress(new QProgressBar(this))
    , m_stage(new QLabel(this))
    , m_quality(table(6, { tr("Before"), tr("After") }, this))
    , m_forces(table(0, { tr("Contact"), tr("Normal (N)"), tr("Force (N)") }, this))
    , m_validation(new QLabel(this))
    , m_gravity(table(0, { tr("Gravity"), tr("Held"), tr("Drift (mm)"), tr("Drift (°)"), tr("Why it failed") }, this))
    , m_directionRow(new QWidget(this))
    , m_direction(new QComboBox(this))
    , m_charts(new ValidationCharts(this))
    , m_contacts(table(0, { tr("Contact"), tr("Mean (N)"), tr("Max slip (mm)"), tr("Lost at (s)") }, this))
    , m_replay(new QSlider(Qt::Horizontal, this))
    , m_replayTime(new QLabel(this))
    , m_backToGrasp(new QPushButton(tr("Back to Grasp"), this))
    , m_traceBox(new QWidget(this))
{
    m_refine->setObjectName("RefineButton");
    m_refine->setToolTip(tr("Close the fingers onto the object, reposition the contacts to force closure, "
                            "optimise the forces and validate the grasp in simulation"));
    m_cancel->setObjectName("CancelRefineButton");
    m_quality->setObjectName("QualityTable");
    m_forces->setObjectName("ForcesTable");
    m_validation->setObjectName("ValidationLabel");
    m_validation->setWordWrap(true);
    m_quality->setVerticalHeaderLabels({ tr("Contacts"), tr("Force closure"), tr("Epsilon (L1)"), tr("Volume (L1)"),
        tr("Epsilon (L-inf)"), tr("Grasp matrix rank") });
    m_progress->setRange(0, 1000);
    m_progress->setTextVisible(false);
    auto *buttons = new QHBoxLayout;
    buttons->addWidget(m_refine);
    buttons->addWidget(m_cancel);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(buttons);
    layout->addWidget(m_progress);
    layout->addWidget(m_stage);
    layout->addWidget(new QLabel(tr("Grasp quality"), this));
    layout->addWidget(m_quality);
    layout->addWidget(new QLabel(tr("Contact forces"), this));
    layout->addWidget(m_forces);
    layout->addWidget(m_validation);
    layout->addWidget(m_gravity);
    layout->addWidget(m_traceBox);
    layout->addStretch(1);

    // The validation's verdict in each direction of gravity; a row's click plots its run.
    m_gravity->setObjectName("GravityTable");
    m_gravity->verticalHeader()->hide();
    m_gravity->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_gravity->setSelectionMode(QAbstractItemView::SingleSelection);
    for (int c = 0; c < 4; ++c)
        m_gravity->horizontalHeader()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
    m_gravity->setToolTip(tr("Each direction of gravity the validation ran in; click one to plot its run"));
    connect(m_gravity, &QTableWidget::currentCellChanged, this, [this](int row) { plotDirection(row); });
    // The reasons wrap: the rows grow and shrink with the column's width, and the table with
    // them, once the view has laid them out.
    connect(m_gravity->verticalHeader(), &QHeaderView::sectionResized, this, [this] {
        QMetaObject::invokeMethod(
            this, [this] { fitHeight(m_gravity); }, Qt::QueuedConnection);
    });
    m_direction->setObjectName("GravityDirectionCombo");
    m_direction->setToolTip(tr("Which direction of gravity's run the plots and the replay show"));
    connect(m_direction, &QComboBox::currentIndexChanged, this, &RefinementPanel::plotDirection);
    auto *choice = new QHBoxLayout(m_directionRow);
    choice->setContentsMargins(0, 0, 0, 0);
    choice->addWidget(new QLabel(tr("Plots of the run with"), m_directionRow));
    choice->addWidget(m_direction, 1);

    // The plotted run: its plots, each contact's record and the replay.
    m_contacts->setObjectName("ValidationContactsTable");
    m_contacts->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    m_replay->setObjectName("ReplaySlider");
    m_replay->setToolTip(tr("Replay the validation in the 3D view"));
    m_replayTime->setObjectName("ReplayTimeLabel");
    m_replayTime->setWordWrap(true);
    m_backToGrasp->setObjectName("BackToGraspButton");
    m_backToGrasp->setToolTip(tr("Show the grasp as it is again"));
    auto *replay = new QHBoxLayout;
    replay->addWidget(new QLabel(tr("Replay"), m_traceBox));
    replay->addWidget(m_replay, 1);
    replay->addWidget(m_backToGrasp);
    auto *traceLayout = new QVBoxLayout(m_traceBox);
    traceLayout->setContentsMargins(0, 0, 0, 0);
    traceLayout->addWidget(m_directionRow);
    traceLayout->addWidget(m_charts);
    traceLayout->addWidget(new QLabel(tr("Contacts in the validation"), m_traceBox));
    traceLayout->addWidget(m_contacts);
    traceLayout->addLayout(replay);
    traceLayout->addWidget(m_replayTime);
    connect(m_replay, &QSlider::valueChanged, this, &RefinementPanel::showReplayFrame);
    connect(m_backToGrasp, &QPushButton::clicked, this, &RefinementPanel::endReplay);

    connect(m_refine, &QPushButton::clicked, this, &RefinementPanel::refineRequested);
    connect(m_cancel, &QPushButton::clicked, this, &RefinementPanel::cancelRequested);
    setRunning(false);
    setTrace({});
    fitHeight(m_quality);
    fitHeight(m_forces);
}

RefinementPanel::~RefinementPanel() = default;

void RefinementPanel::setRunning(bool running)
{
    m_refine->setEnabled(!running);
    m_cancel->setEnabled(running);
    m_progress->setVisible(running);
    if (running)
        setProgress(0.0, tr("Starting"));
    else
        m_stage->clear();
}

bool RefinementPanel::isRunning() const
{
    return m_cancel->isEnabled();
}

void RefinementPanel::setProgress(double fraction, const QString &stage)
{
    m_progress->setValue(int(fraction * 1000));
    m_stage->setText(stage);
}

void RefinementPanel::setResult(
    const Quality &before, const Quality &after, const QList<Force> &forces, const QString &validation)
{
    const QStringList b = qualityColumn(before), a = qualityColumn(after);
    for (int r = 0; r < 6; ++r) {
        m_quality->setItem(r, 0, new QTableWidgetItem(b[r]));
        m_quality->setItem(r, 1, new QTableWidgetItem(a[r]));
    }
    m_forces->setRowCount(int(forces.size()));
    for (int i = 0; i < forces.size(); ++i) {
        m_forces->setItem(i, 0, new QTableWidgetItem(forces[i].finger));
        m_forces->setItem(i, 1, new QTableWidgetItem(QString::number(forces[i].normal, 'f', 2)));
        m_forces->setItem(i, 2, new QTableWidgetItem(QString::number(forces[i].magnitude, 'f', 2)));
    }
    m_validation->setText(validation);
    fitHeight(m_quality);
    fitHeight(m_forces);
}

void RefinementPanel::clearResult()
{
    m_quality->clearContents();
    m_forces->setRowCount(0);
    m_validation->clear();
    fitHeight(m_forces);
    setTrace({});
}

void RefinementPanel::setTrace(const Trace &trace)
{
    listDirections({});
    showTrace(trace);
}

void RefinementPanel::setDirections(const QList<Direction> &directions, int shown)
{
    listDirections(directions);
    int plot = shown >= 0 && shown < directions.size() && !directions[shown].trace.isEmpty() ? shown : -1;
    for (int i = 0; plot < 0 && i < directions.size(); ++i)
        if (!directions[i].trace.isEmpty())
            plot = i;
    m_plotted = plot;
    {
        const QSignalBlocker quietTable(m_gravity), quietList(m_direction);
        m_gravity->setCurrentCell(plot, 0);
        m_direction->setCurrentIndex(plot);
    }
    showTrace(plot >= 0 ? directions[plot].trace : Trace{});
}

void RefinementPanel::listDirections(const QList<Direction> &directions)
{
    m_directions = directions;
    m_plotted = -1;
    const QSignalBlocker quietTable(m_gravity), quietList(m_direction);
    m_gravity->clearSelection();
    m_gravity->setRowCount(int(directions.size()));
    m_direction->clear();
    for (int i = 0; i < directions.size(); ++i) {
        const Direction &d = directions[i];
        const QString cells[]
            = { d.name, d.passed ? tr("yes") : tr("no"), QString::number(d.maxTranslation * 1000.0, 'f', 1),
                  QString::number(d.maxRotation * 180.0 / 3.141592653589793, 'f', 1), d.reason };
        for (int c = 0; c < 5; ++c) {
            auto *item = new QTableWidgetItem(cells[c]);
            if (!d.passed && c == 1)
                item->setForeground(QColor(190, 30, 30));
            m_gravity->setItem(i, c, item);
        }
        m_gravity->item(i, 0)->setToolTip(d.name == QLatin1String("down")
                ? tr("Gravity down only: the paper's single lift, then the shake")
                : tr("Gravity along the object's %1 axis").arg(d.name));
        m_direction->addItem(directionChoice(d));
        // Only a run that was kept can be plotted.
        if (d.trace.isEmpty())
            qobject_cast<QStandardItemModel *>(m_direction->model())->item(i)->setEnabled(false);
    }
    fitHeight(m_gravity);
    m_gravity->setVisible(!directions.isEmpty());
    m_directionRow->setVisible(directions.size() > 1);
}

void RefinementPanel::plotDirection(int index)
{
    const bool changed
        = index >= 0 && index < m_directions.size() && index != m_plotted && !m_directions[index].trace.isEmpty();
    if (changed) {
        m_plotted = index;
        showTrace(m_directions[index].trace);
    }
    {
        // The list and the table follow the run plotted, also when `index` could not be plotted.
        const QSignalBlocker quietTable(m_gravity), quietList(m_direction);
        m_gravity->setCurrentCell(m_plotted, 0);
        m_direction->setCurrentIndex(m_plotted);
    }
    if (changed)
        emit directionChosen(index);
}

void RefinementPanel::showTrace(const Trace &trace)
{
    endReplay();
    m_trace = trace;
    m_charts->setTrace(trace);
    m_contacts->setRowCount(int(trace.contacts.size()));
    for (int i = 0; i < trace.contacts.size(); ++i) {
        const Trace::Contact &c = trace.contacts[i];
        auto *name = new QTableWidgetItem(c.finger);
        name->setData(Qt::DecorationRole, contactColour(i)); // the colour of its lines in the plot
        m_contacts->setItem(i, 0, name);
        m_contacts->setItem(i, 1, new QTableWidgetItem(QString::number(c.meanForce, 'f', 2)));
        m_contacts->setItem(i, 2, new QTableWidgetItem(QString::number(c.maxSlip * 1000.0, 'f', 2)));
        m_contacts->setItem(i, 3, new QTableWidgetItem(c.lostAt ? QString::number(*c.lostAt, 'f', 3) : tr("held")));
    }
    fitHeight(m_contacts);
    m_contacts->setVisible(!trace.contacts.isEmpty());
    const bool replayable = !trace.frameTimes.isEmpty();
    {
        const QSignalBlocker quiet(m_replay);
        m_replay->setRange(0, replayable ? int(trace.frameTimes.size()) - 1 : 0);
        m_replay->setValue(0);
    }
    m_replay->setEnabled(replayable);
    m_replayTime->setText(replayText(trace));
    m_traceBox->setVisible(!trace.isEmpty());
}

void RefinementPanel::showReplayFrame(int frame)
{
    if (frame < 0 || frame >= m_trace.frameTimes.size())
        return;
    if (m_replay->value() != frame) {
        const QSignalBlocker quiet(m_replay);
        m_replay->setValue(frame);
    }
    m_replayFrame = frame;
    const double t = m_trace.frameTimes[frame];
    QString phase;
    for (const Trace::Phase &p : m_trace.phases)
        if (t >= p.start && (t < p.end || &p == &m_trace.phases.back()))
            phase = p.name;
    m_replayTime->setText(phase.isEmpty() ? tr("%1 s").arg(t, 0, 'f', 2) : tr("%1 s, %2").arg(t, 0, 'f', 2).arg(phase));
    m_charts->setCursor(t);
    m_backToGrasp->setEnabled(true);
    emit replayFrameChosen(frame);
}

void RefinementPanel::endReplay()
{
    m_backToGrasp->setEnabled(false);
    if (m_replayFrame < 0)
        return;
    m_replayFrame = -1;
    {
        const QSignalBlocker quiet(m_replay);
        m_replay->setValue(0);
    }
    m_charts->setCursor(std::nullopt);
    m_replayTime->setText(replayText(m_trace));
    emit replayEnded();
}

QString RefinementPanel::validationText() const
{
    return m_validation->text();
}

QString RefinementPanel::qualityText(int row, int column) const
{
    const QTableWidgetItem *item = m_quality->item(row, column);
    return item ? item->text() : QString();
}

int RefinementPanel::forceRows() const
{
    return m_forces->rowCount();
}

} // namespace gw::widgets
