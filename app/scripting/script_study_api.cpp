// grasp.study(options): the parametric study of the grasp being edited, for scripts and batch work.
#include "scripting/script_api.h"

#include "editing/document.h"
#include "refinement/refinement_controller.h"
#include "scripting/script_values.h"
#include "sim/study/study.h"
#include "study/store_study.h"

#include <QDateTime>

#include <numbers>

namespace gw::app {

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

std::vector<double> numbers(const QJSValue &list, double unit)
{
    std::vector<double> out;
    const int n = list.property("length").toInt();
    for (int i = 0; i < n; ++i)
        out.push_back(list.property(quint32(i)).toNumber() * unit);
    return out;
}

} // namespace

QJSValue GraspApi::study(const QJSValue &options)
{
    auto error = [this](const QString &why) {
        m_engine->throwError(QJSValue::GenericError, tr("grasp.study: %1").arg(why));
        return QJSValue();
    };
    QString why;
    const std::optional<DocumentGrasp> g = documentGrasp(*m_document, &why, ClosingStart::PathPreshape);
    if (!g)
        return error(why);
    sim::StudyDefinition definition;
    try {
        const QJSValue grid = options.property("grid"), mc = options.property("monteCarlo");
        if (mc.isObject()) {
            sim::MonteCarloOptions o;
            o.count = mc.property("count").toInt();
            if (mc.hasProperty("seed"))
                o.seed = std::uint32_t(mc.property("seed").toUInt());
            if (mc.hasProperty("sigmaMm"))
                o.positionSigma = mc.property("sigmaMm").toNumber() / 1000;
            if (mc.hasProperty("sigmaDeg"))
                o.angleSigma = mc.property("sigmaDeg").toNumber() * kDegree;
            definition = sim::monteCarloStudy(o);
        } else if (grid.isObject()) {
            definition = sim::gridStudy("grid", numbers(grid.property("x_cm"), 0.01),
                numbers(grid.property("y_cm"), 0.01), numbers(grid.property("angle_deg"), kDegree),
                grid.hasProperty("friction") ? numbers(grid.property("friction"), 1) : std::vector<double>{ 1.0 },
                grid.hasProperty("mass") ? numbers(grid.property("mass"), 1) : std::vector<double>{ 1.0 });
        } else if (grid.isUndefined() || grid.toString() == "paper") {
            definition = sim::paperStudy();
        } else {
            return error(tr("grid must be \"paper\" or {x_cm, y_cm, angle_deg}, not '%1'").arg(grid.toString()));
        }
    } catch (const std::invalid_argument &e) {
        return error(QString::fromUtf8(e.what()));
    }
    definition.handFollows = options.property("follow").toBool();
    sim::StudyGrasp grasp{ g->objectPose.inverse() * g->handBase, g->preshape, g->closed };
    const double palmOffset
        = options.hasProperty("palmOffset") ? options.property("palmOffset").toNumber() / 1000 : 0.0;
    if (palmOffset != 0.0)
        grasp = sim::withPalmOffset(*g->hand, grasp, palmOffset);
    const bool store = options.property("store").toBool();
    if (store && !m_document->refinementIsCurrent())
        return error(tr("refine the grasp first: a study is kept with the grasp's validation"));
    sim::RefinementOptions refinement;
    refinement.wholeHand = g->wholeHand;
    const int jobs = options.hasProperty("jobs") ? std::max(1, options.property("jobs").toInt()) : 2;
    const sim::StudyResult r = sim::runStudy(*g->hand, *g->object, grasp, definition, refinement, jobs);

    QJSValue out = m_engine->newObject();
    if (store) { // kept with the grasp's validation, one undo step: the database gets it with the grasp
        const model::StudyRecord record = sim::studyRecord(
            definition, r, palmOffset, QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString());
        if (!storeStudies(*m_document, { record }, r, &why))
            return error(why);
    }
    out.setProperty("stored", store);
    out.setProperty("study", QString::fromStdString(definition.name));
    out.setProperty("count", int(r.trials.size()));
    out.setProperty("passed", r.passed());
    const sim::Interval rate = r.successRate();
    out.setProperty("rate", rate.estimate);
    out.setProperty("low", rate.low);
    out.setProperty("high", rate.high);
    QJSValue trials = m_engine->newArray(uint(r.trials.size()));
    for (std::size_t i = 0; i < r.trials.size(); ++i) {
        const sim::TrialResult &t = r.trials[i];
        QJSValue o = m_engine->newObject();
        o.setProperty("offset", toArray(m_engine, t.perturbation.offset));
        o.setProperty("angle_deg", t.perturbation.angle / kDegree);
        o.setProperty("passed", t.passed);
        o.setProperty("reason", QString::fromStdString(t.reason));
        o.setProperty("maxTranslation", t.maxTranslation);
        trials.setProperty(quint32(i), o);
    }
    out.setProperty("trials", trials);
    if (definition.isGrid()) {
        const auto table = sim::studyTable(definition, r);
        QJSValue rows = m_engine->newArray(uint(table.size()));
        for (std::size_t row = 0; row < table.size(); ++row) {
            QJSValue cells = m_engine->newArray(uint(table[row].size()));
            for (std::size_t c = 0; c < table[row].size(); ++c) {
                const sim::StudyCell &cell = table[row][c];
                QJSValue o = m_engine->newObject();
                o.setProperty("x_cm", cell.x * 100);
                o.setProperty("y_cm", cell.y * 100);
                o.setProperty("colour", cell.colourName());
                QJSValue failed = m_engine->newArray(uint(cell.failedAngles.size()));
                for (std::size_t a = 0; a < cell.failedAngles.size(); ++a)
                    failed.setProperty(quint32(a), cell.failedAngles[a] / kDegree);
                o.setProperty("failed", failed);
                cells.setProperty(quint32(c), o);
            }
            rows.setProperty(quint32(row), cells);
        }
        out.setProperty("table", rows);
    }
    return out;
}

} // namespace gw::app
