#include "refinement/validation_charts.h"

#include <QAreaSeries>
#include <QCategoryAxis>
#include <QChart>
#include <QChartView>
#include <QLegendMarker>
#include <QLineSeries>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <utility>

namespace gw::widgets {

namespace {

constexpr double kDegrees = 180.0 / 3.141592653589793;
const QColor kContactColours[] = { { 31, 119, 180 }, { 44, 160, 44 }, { 214, 39, 40 }, { 148, 103, 189 },
    { 140, 86, 75 }, { 227, 119, 194 }, { 127, 127, 127 }, { 188, 189, 34 } };
const QColor kTranslation(31, 119, 180), kRotation(230, 120, 20), kTolerance(200, 30, 30);

/// A tick step of 1, 2 or 5 times a power of ten giving about five intervals up to `max`.
double niceStep(double max)
{
    const double raw = max / 5.0, power = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : { 1.0, 2.0, 5.0 })
        if (m * power >= raw)
            return m * power;
    return 10.0 * power;
}

/// printf format for labels `step` apart.
const char *labelFormat(double step)
{
    return step >= 1.0 - 1e-9 && std::abs(step - std::round(step)) < 1e-9 ? "%.0f" : step >= 0.1 ? "%.1f" : "%.2f";
}

QFont smallFont(int points)
{
    QFont f;
    f.setPointSize(points);
    return f;
}

/// Replaces the view's chart with an empty one and returns it.
QChart *freshChart(QChartView *view, const QString &title)
{
    auto *chart = new QChart;
    chart->setTitle(title);
    chart->setTitleFont(smallFont(9));
    chart->setMargins(QMargins(0, 0, 0, 0));
    chart->setBackgroundRoundness(0);
    chart->legend()->setAlignment(Qt::AlignBottom);
    chart->legend()->setFont(smallFont(8));
    chart->legend()->setMarkerShape(QLegend::MarkerShapeFromSeries);
    QChart *old = view->chart();
    view->setChart(chart); // the view owns the new chart and lets go of the old one
    delete old;
    return chart;
}

/// An axis from 0 to `max` with `intervals` ticks apart.
QValueAxis *valueAxis(
    QChart *chart, Qt::Alignment side, const QString &title, double max, int intervals, const QColor &colour = {})
{
    auto *a = new QValueAxis;
    a->setRange(0.0, max);
    a->setTickCount(intervals + 1);
    a->setLabelFormat(labelFormat(max / intervals));
    a->setTruncateLabels(false);
    a->setTitleText(title);
    a->setTitleFont(smallFont(8));
    a->setLabelsFont(smallFont(8));
    if (colour.isValid()) {
        a->setTitleBrush(colour);
        a->setLabelsColor(colour);
    }
    chart->addAxis(a, side);
    return a;
}

/// Time along the bottom to where the run ended, ticks every half second from the start (a nice
/// step on runs much shorter or longer): a run of 1.6 s and one of 3.1 s read alike.
QValueAxis *timeAxis(QChart *chart, double end)
{
    QValueAxis *a = valueAxis(chart, Qt::AlignBottom, QObject::tr("Time (s)"), end, 4);
    const double step = end > 1.0 && end <= 6.0 ? 0.5 : niceStep(end);
    a->setTickType(QValueAxis::TicksDynamic);
    a->setTickAnchor(0.0);
    a->setTickInterval(step);
    a->setLabelFormat(labelFormat(step));
    a->setGridLineVisible(false);
    return a;
}

/// A nice axis end at or above `max`, and its number of intervals.
std::pair<double, int> niceRange(double max)
{
    const double step = niceStep(max);
    const int intervals = std::max(1, int(std::ceil(max / step - 1e-9)));
    return { intervals * step, intervals };
}

/// The phases' names along the top, their boundaries as grid lines through the plot.
void phaseAxis(QChart *chart, const QList<RefinementPanel::Trace::Phase> &phases, double end)
{
    if (phases.isEmpty())
        return;
    auto *a = new QCategoryAxis;
    a->setRange(0.0, end);
    a->setStartValue(phases.front().start);
    for (const RefinementPanel::Trace::Phase &p : phases)
        a->append(p.name, p.end);
    a->setLabelsPosition(QCategoryAxis::AxisLabelsPositionCenter);
    a->setLabelsFont(smallFont(7));
    a->setGridLinePen(QPen(QColor(120, 120, 120), 1.0, Qt::DotLine));
    chart->addAxis(a, Qt::AlignTop);
}

QLineSeries *line(QChart *chart, const QString &id, const QString &name, const QList<QPointF> &points, const QPen &pen,
    QAbstractAxis *x, QAbstractAxis *y, bool inLegend = true)
{
    auto *s = new QLineSeries;
    s->setObjectName(id);
    s->setName(name);
    s->replace(points);
    chart->addSeries(s);
    s->setPen(pen);
    s->attachAxis(x);
    s->attachAxis(y);
    if (!inLegend)
        for (QLegendMarker *m : chart->legend()->markers(s))
            m->setVisible(false);
    return s;
}

double traceEnd(const RefinementPanel::Trace &trace)
{
    if (!trace.phases.isEmpty())
        return trace.phases.back().end;
    double end = 0.0;
    if (!trace.translation.isEmpty())
        end = trace.translation.back().x();
    for (const RefinementPanel::Trace::Contact &c : trace.contacts)
        if (!c.normalForce.isEmpty())
            end = std::max(end, c.normalForce.back().x());
    return end > 0.0 ? end : 1.0;
}

/// The chart's plot height in the units of its left axis.
double leftMax(QChart *chart)
{
    for (QAbstractAxis *a : chart->axes(Qt::Vertical))
        if (a->alignment() == Qt::AlignLeft)
            return static_cast<QValueAxis *>(a)->max();
    return 1.0;
}

} // namespace

QColor contactColour(int index)
{
    return kContactColours[index % std::size(kContactColours)];
}

ValidationCharts::ValidationCharts(QWidget *parent)
    : QWidget(parent)
    , m_forces(new QChartView(this))
    , m_drift(new QChartView(this))
{
    m_forces->setObjectName("ForceChart");
    m_drift->setObjectName("DriftChart");
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    for (QChartView *v : { m_forces, m_drift }) {
        v->setRenderHint(QPainter::Antialiasing);
        layout->addWidget(v);
    }
    m_forces->setMinimumHeight(240);
    m_drift->setMinimumHeight(265); // and its legend
    setTrace({});
}

void ValidationCharts::setTrace(const RefinementPanel::Trace &trace)
{
    const double end = traceEnd(trace);
    const QPen cursorPen(QColor(60, 60, 60), 1.0);

    // Normal forces, each over its commanded force.
    QChart *forces = freshChart(m_forces, tr("Normal force at each contact (dashed: commanded)"));
    forces->legend()->hide(); // the table of contacts below is the legend
    double top = 0.0;
    for (const RefinementPanel::Trace::Contact &c : trace.contacts) {
        top = std::max(top, c.commandedForce);
        for (const QPointF &p : c.normalForce)
            top = std::max(top, p.y());
    }
    phaseAxis(forces, trace.phases, end);
    QValueAxis *x = timeAxis(forces, end);
    const auto [forceTop, forceIntervals] = niceRange(top > 0.0 ? 1.15 * top : 1.0);
    QValueAxis *y = valueAxis(forces, Qt::AlignLeft, tr("Normal force (N)"), forceTop, forceIntervals);
    for (int i = 0; i < trace.contacts.size(); ++i) {
        const RefinementPanel::Trace::Contact &c = trace.contacts[i];
        const QColor colour = contactColour(i);
        line(forces, QStringLiteral("force:%1").arg(i), c.finger, c.normalForce, QPen(colour, 1.6), x, y);
        line(forces, QStringLiteral("commanded:%1").arg(i), tr("%1 commanded").arg(c.finger),
            { { 0.0, c.commandedForce }, { end, c.commandedForce } }, QPen(colour, 1.2, Qt::DashLine), x, y, false);
    }
    m_forceCursor = line(forces, "cursor", QString(), {}, cursorPen, x, y, false);

    // Drift: the two axes are scaled so that both tolerances lie on one line.
    QChart *drift = freshChart(m_drift, tr("Drift of the object in the hand"));
    const double tolMm = trace.translationTolerance * 1000.0, tolDeg = trace.rotationTolerance * kDegrees;
    double highest = 1.2 * tolMm;
    for (const QPointF &p : trace.translation)
        highest = std::max(highest, 1.05 * p.y() * 1000.0);
    for (const QPointF &p : trace.rotation)
        highest = std::max(highest, 1.05 * p.y() * kDegrees * tolMm / tolDeg);
    const auto [mm, intervals] = niceRange(highest);
    phaseAxis(drift, trace.phases, end);
    x = timeAxis(drift, end);
    y = valueAxis(drift, Qt::AlignLeft, tr("Translation (mm)"), mm, intervals, kTranslation);
    QValueAxis *yr = valueAxis(drift, Qt::AlignRight, tr("Rotation (°)"), mm * tolDeg / tolMm, intervals, kRotation);
    for (const RefinementPanel::Trace::Phase &p : trace.phases)
        if (p.name == trace.failedPhase) {
            auto *band = new QAreaSeries;
            band->setObjectName("failed");
            band->setName(tr("failed in %1").arg(p.name));
            band->setUpperSeries(new QLineSeries(band));
            band->setLowerSeries(new QLineSeries(band));
            band->upperSeries()->append({ { p.start, mm }, { p.end, mm } });
            band->lowerSeries()->append({ { p.start, 0.0 }, { p.end, 0.0 } });
            drift->addSeries(band);
            band->setPen(Qt::NoPen);
            band->setBrush(QColor(220, 60, 60, 45));
            band->attachAxis(x);
            band->attachAxis(y);
        }
    QList<QPointF> translation, rotation;
    for (const QPointF &p : trace.translation)
        translation.push_back({ p.x(), p.y() * 1000.0 });
    for (const QPointF &p : trace.rotation)
        rotation.push_back({ p.x(), p.y() * kDegrees });
    line(drift, "translation", tr("translation"), translation, QPen(kTranslation, 1.6), x, y);
    line(drift, "rotation", tr("rotation"), rotation, QPen(kRotation, 1.6), x, yr);
    line(drift, "tolerance", tr("tolerance (%1 mm, %2°)").arg(tolMm, 0, 'g', 3).arg(tolDeg, 0, 'g', 3),
        { { 0.0, tolMm }, { end, tolMm } }, QPen(kTolerance, 1.2, Qt::DashLine), x, y);
    m_driftCursor = line(drift, "cursor", QString(), {}, cursorPen, x, y, false);
}

void ValidationCharts::setCursor(std::optional<double> time)
{
    for (QLineSeries *cursor : { m_forceCursor, m_driftCursor }) {
        if (!time) {
            cursor->clear();
            continue;
        }
        const double top = leftMax(cursor->chart());
        cursor->replace(QList<QPointF>{ { *time, 0.0 }, { *time, top } });
    }
}

} // namespace gw::widgets
