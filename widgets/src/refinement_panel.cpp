#include "widgets/refinement_panel.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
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
    layout->addStretch(1);
    connect(m_refine, &QPushButton::clicked, this, &RefinementPanel::refineRequested);
    connect(m_cancel, &QPushButton::clicked, this, &RefinementPanel::cancelRequested);
    setRunning(false);
    fitHeight(m_quality);
    fitHeight(m_forces);
}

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

void RefinementPanel::setResult(const Quality &before, const Quality &after, const QList<Force> &forces,
                                const QString &validation)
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
