#include "cli/refine_command.h"

#include "cli/cli_commands.h"
#include "cli/command_table.h"
#include "refinement/grasp_refinement.h"

#include "model/bodies/hand.h"
#include "model/bodies/object.h"
#include "model/grasp/grasp_xml.h"
#include "model/kinematics/pose.h"
#include "sim/refinement/refinement.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <filesystem>
#include <iostream>

namespace gw::app {

namespace {

QJsonObject json(const sim::GraspQuality &q, int contacts)
{
    QJsonObject o{ { "contacts", contacts }, { "forceClosure", q.forceClosure }, { "epsilonL1", q.epsilonL1 },
        { "volumeL1", q.volumeL1 }, { "graspMatrixRank", q.graspMatrixRank } };
    if (q.epsilonLinf)
        o["epsilonLinf"] = *q.epsilonLinf;
    return o;
}

/// A validation for people and scripts: the verdict, each phase's drift and each contact's
/// forces, slip and when it was lost.
QJsonObject runJson(const sim::ValidationRun &v, const model::Hand &hand)
{
    QJsonArray phases;
    for (const sim::ValidationPhase &p : v.phases) {
        if (!p.reached)
            continue;
        phases.append(QJsonObject{ { "name", QString::fromStdString(p.name) }, { "start", p.start }, { "end", p.end },
            { "maxTranslation", p.maxTranslation }, { "maxRotation", p.maxRotation } });
    }
    QJsonArray contacts;
    for (const sim::ContactTrace &c : v.contacts) {
        QJsonArray samples;
        for (const sim::ContactTrace::Sample &s : c.samples)
            samples.append(QJsonArray{ s.time, s.normalForce, s.slip });
        QJsonObject o{ { "finger", QString::fromStdString(c.finger >= 0 ? hand.fingers[c.finger].name : "palm") },
            { "link", QString::fromStdString(hand.model->links()[c.link].name) },
            { "commandedForce", c.commandedForce }, { "meanForce", c.meanForce }, { "maxSlip", c.maxSlip },
            { "samples", samples } };
        o["lostAt"] = c.lostAt ? QJsonValue(*c.lostAt) : QJsonValue();
        contacts.append(o);
    }
    return QJsonObject{ { "direction", QString::fromStdString(v.direction) }, { "passed", v.passed },
        { "reason", QString::fromStdString(v.reason) }, { "failedPhase", QString::fromStdString(v.failedPhase) },
        { "maxTranslation", v.maxTranslation }, { "maxRotation", v.maxRotation },
        { "simulatedSeconds", v.simulatedSeconds }, { "samples", int(v.drift.size()) }, { "phases", phases },
        { "contacts", contacts } };
}

/// The verdict over every direction of gravity, the shown direction's details at the top (as
/// before directions), and each direction's run.
QJsonObject validationJson(const sim::ValidationResult &v, const model::Hand &hand, sim::GravityDirections mode)
{
    QJsonObject out = runJson(v, hand);
    out["passed"] = v.passed;
    out["reason"] = QString::fromStdString(v.reason);
    out["maxTranslation"] = v.maxTranslation;
    out["maxRotation"] = v.maxRotation;
    out["simulatedSeconds"] = v.simulatedSeconds;
    out["gravity"] = mode == sim::GravityDirections::Down ? "down" : "six-directions";
    int held = 0;
    QJsonArray directions;
    for (const sim::ValidationRun &d : v.directions) {
        held += d.passed;
        directions.append(runJson(d, hand));
    }
    out["directions"] = directions;
    out["directionsHeld"] = held;
    return out;
}

} // namespace

std::optional<int> runRefineCommand(const QStringList &arguments)
{
    if (arguments.isEmpty() || arguments.first() != "refine")
        return std::nullopt;
    return reportCommand(
        [&] {
            QStringList args = arguments.mid(1);
            QString handFile, objectFile, graspFile, outFile;
            sim::RefinementOptions options;
            {
                handFile = takeOption(args, "--hand");
                objectFile = takeOption(args, "--object");
                graspFile = takeOption(args, "--grasp");
                outFile = takeOption(args, "--out");
                const QString iterations = takeOption(args, "--iterations");
                const QString jobs = takeOption(args, "--jobs");
                applyGravityOption(takeOption(args, "--gravity"), options.validation);
                if (args.removeAll("--no-validate") > 0)
                    options.validate = false;
                if (args.removeAll("--no-search") > 0)
                    options.search = false;
                if (!jobs.isEmpty())
                    options.searchJobs = int(wholeNumber(jobs, "--jobs", 1));
                options.validation.jobs = options.searchJobs;
                if (!iterations.isEmpty())
                    options.maxIterations = int(wholeNumber(iterations, "--iterations", 0));
                if (handFile.isEmpty() || objectFile.isEmpty() || graspFile.isEmpty())
                    throw UsageError{ "refine needs --hand HAND, --object OBJ and --grasp GRASP.xml" };
                if (!args.isEmpty())
                    throw UsageError{ "unexpected '" + args.join(' ').toStdString() + "'" };
            }
            const model::Hand hand = model::loadHand(handFile.toStdString(), packagePathFromEnvironment());
            const model::GraspObject object = model::loadObject(objectFile.toStdString(), packagePathFromEnvironment());
            model::Grasp grasp = model::loadGrasp(graspFile.toStdString());
            RefinedGrasp refined;
            try {
                refined = refineStoredGrasp(hand, object, grasp, options);
            } catch (const GraspInputError &e) {
                throw Failure{ graspFile.toStdString() + ": " + e.what() };
            }
            const sim::RefinementResult &r = refined.result;
            if (!outFile.isEmpty())
                model::saveGraspFile({ grasp, std::filesystem::absolute(handFile.toStdString()),
                                         std::filesystem::absolute(objectFile.toStdString()) },
                    outFile.toStdString());

            QJsonArray contacts;
            for (std::size_t i = 0; i < r.contacts.size(); ++i) {
                const sim::FoundContact &c = r.contacts[i];
                QJsonObject o{ { "finger", QString::fromStdString(grasp.contacts[i].finger) },
                    { "link", QString::fromStdString(grasp.contacts[i].link) }, { "point", vec(c.point) },
                    { "normal", vec(c.normal) } };
                if (i < r.forces.forces.size()) {
                    o["force"] = vec(r.forces.forces[i]);
                    o["normalForce"] = r.forces.forces[i].dot(c.normal);
                }
                contacts.append(o);
            }
            QJsonObject forces{ { "feasible", r.forces.feasible }, { "objective", r.forces.objective },
                { "residual", r.forces.residual }, { "share", r.forces.share } };
            if (!r.forces.feasible)
                forces["reason"] = QString::fromStdString(r.forces.reason);
            QJsonArray log;
            for (const std::string &line : r.log)
                log.append(QString::fromStdString(line));
            QJsonObject out{ { "contacts", contacts },
                { "quality",
                    QJsonObject{ { "before", json(r.before, r.contactsBefore) },
                        { "after", json(r.after, int(r.contacts.size())) } } },
                { "forces", forces },
                { "wrist",
                    QJsonObject{ { "xyz", vec(r.handBase.translation()) },
                        { "rpy", vec(model::rpyFromRotation(r.handBase.linear())) } } },
                { "evaluations", r.evaluations }, { "log", log } };
            QJsonArray attempts;
            for (const sim::SearchAttempt &a : r.attempts)
                attempts.append(QJsonObject{ { "what", QString::fromStdString(a.what) }, { "passed", a.passed },
                    { "reason", QString::fromStdString(a.reason) }, { "contacts", a.contacts },
                    { "forceClosure", a.forceClosure }, { "epsilonL1", a.epsilon },
                    { "maxTranslation", a.translation } });
            out["search"] = QJsonObject{ { "attempts", attempts }, { "chosen", r.chosen } };
            if (r.validation)
                out["validation"] = validationJson(*r.validation, hand, options.validation.directions);
            if (r.wholeHand) {
                out["wholeHand"]
                    = QJsonObject{ { "finger", QString::fromStdString(hand.fingers[r.wholeHand->active].name) },
                          { "targetForce", r.wholeHand->targetForce },
                          { "meanActiveReading", r.wholeHand->meanActiveReading },
                          { "finalSpeed", r.wholeHand->finalSpeed }, { "holds", r.wholeHand->holds } };
            }
            if (!outFile.isEmpty())
                out["out"] = outFile;
            printJson(out);
            for (const std::string &line : r.log)
                std::cerr << line << "\n";
            return 0;
        },
        usageOf("refine"));
}

} // namespace gw::app
