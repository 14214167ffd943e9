#include "cli/study_command.h"

#include "cli/cli_commands.h"
#include "cli/command_table.h"
#include "refinement/grasp_refinement.h"

#include "model/bodies/hand.h"
#include "model/bodies/object.h"
#include "model/core/atomic_file.h"
#include "model/database/database.h"
#include "model/database/entry_object.h"
#include "model/grasp/grasp_template.h"
#include "model/grasp/grasp_xml.h"
#include "sim/study/study.h"

#include <QDateTime>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>

namespace gw::app {

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

/// A grid file: {"name": "...", "x_cm": [...], "y_cm": [...], "angle_deg": [...], "friction": [...],
/// "mass": [...]} (the last two are scales of the nominal, [1] when absent).
sim::StudyDefinition gridFromFile(const QString &path)
{
    const QJsonObject o = readJson(path);
    auto values = [&](const char *key, double unit, bool required) {
        std::vector<double> out;
        const QJsonValue v = o.value(key);
        if (v.isUndefined() && !required)
            return std::vector<double>{ 1.0 };
        if (!v.isArray() || v.toArray().isEmpty())
            throw Failure{ path.toStdString() + ": \"" + key + "\" must be a list of numbers" };
        for (const QJsonValue &x : v.toArray()) {
            if (!x.isDouble())
                throw Failure{ path.toStdString() + ": \"" + key + "\" must be a list of numbers" };
            out.push_back(x.toDouble() * unit);
        }
        return out;
    };
    for (const QString &key : o.keys())
        if (key != "name" && key != "x_cm" && key != "y_cm" && key != "angle_deg" && key != "friction" && key != "mass")
            throw Failure{ path.toStdString() + ": unknown key \"" + key.toStdString()
                + "\" (a grid has name, x_cm, y_cm, angle_deg, friction, mass)" };
    try {
        return sim::gridStudy(o.value("name").toString(QFileInfo(path).baseName()).toStdString(),
            values("x_cm", 0.01, true), values("y_cm", 0.01, true), values("angle_deg", kDegree, true),
            values("friction", 1.0, false), values("mass", 1.0, false));
    } catch (const std::invalid_argument &e) {
        throw Failure{ path.toStdString() + ": " + e.what() };
    }
}

/// The command line of `study`, every option taken out of it.
struct StudyArguments {
    QString hand, object, grasp, grid, jobs, csv, monteCarlo, seed, sigmaMm, sigmaDeg, frictionSpread, massRange,
        palmOffset, out, db, entry, index, gravity;
    bool follow = false;
};

StudyArguments parseStudyArguments(QStringList args)
{
    StudyArguments a;
    for (auto [option, value] : std::initializer_list<std::pair<const char *, QString *>>{ { "--hand", &a.hand },
             { "--object", &a.object }, { "--grasp", &a.grasp }, { "--grid", &a.grid }, { "--jobs", &a.jobs },
             { "--csv", &a.csv }, { "--monte-carlo", &a.monteCarlo }, { "--seed", &a.seed },
             { "--sigma-mm", &a.sigmaMm }, { "--sigma-deg", &a.sigmaDeg }, { "--friction-spread", &a.frictionSpread },
             { "--mass-range", &a.massRange }, { "--palm-offset", &a.palmOffset }, { "--out", &a.out },
             { "--db", &a.db }, { "--entry", &a.entry }, { "--index", &a.index }, { "--gravity", &a.gravity } })
        *value = takeOption(args, option);
    a.follow = args.removeAll("--follow") > 0;
    if (!a.db.isEmpty()) {
        if (!a.hand.isEmpty() || !a.object.isEmpty() || !a.grasp.isEmpty())
            throw UsageError{ "--db takes the hand, the object and the grasp from the database: give no "
                              "--hand, --object or --grasp with it" };
        if (a.entry.isEmpty())
            throw UsageError{ "--db needs --entry NAME" };
    } else if (a.hand.isEmpty() || a.object.isEmpty() || a.grasp.isEmpty()) {
        throw UsageError{ "study needs --hand HAND, --object OBJ and --grasp GRASP.xml, or --db DB --entry NAME" };
    } else if (!a.entry.isEmpty() || !a.index.isEmpty()) {
        throw UsageError{ "--entry and --index belong to --db" };
    }
    if (!args.isEmpty())
        throw UsageError{ "unexpected '" + args.join(' ').toStdString() + "'" };
    if (!a.grid.isEmpty() && !a.monteCarlo.isEmpty())
        throw UsageError{ "--grid and --monte-carlo are two kinds of study: give one" };
    return a;
}

/// The trials: Monte Carlo draws, a grid from a file, or the paper's grid.
sim::StudyDefinition studyDefinition(const StudyArguments &a)
{
    sim::StudyDefinition definition;
    if (!a.monteCarlo.isEmpty()) {
        sim::MonteCarloOptions mc;
        mc.count = int(wholeNumber(a.monteCarlo, "--monte-carlo", 1, "a number of trials"));
        if (!a.seed.isEmpty())
            mc.seed = std::uint32_t(realNumber(a.seed, "--seed"));
        if (!a.sigmaMm.isEmpty())
            mc.positionSigma = realNumber(a.sigmaMm, "--sigma-mm") / 1000;
        if (!a.sigmaDeg.isEmpty())
            mc.angleSigma = realNumber(a.sigmaDeg, "--sigma-deg") * kDegree;
        if (!a.frictionSpread.isEmpty())
            mc.frictionSpread = realNumber(a.frictionSpread, "--friction-spread");
        if (!a.massRange.isEmpty()) {
            const QStringList range = a.massRange.split(',');
            if (range.size() != 2)
                throw UsageError{ "--mass-range expects MIN,MAX, not '" + a.massRange.toStdString() + "'" };
            mc.massMin = realNumber(range[0], "--mass-range");
            mc.massMax = realNumber(range[1], "--mass-range");
        }
        try {
            definition = sim::monteCarloStudy(mc);
        } catch (const std::invalid_argument &e) {
            throw UsageError{ e.what() };
        }
    } else {
        if (!a.seed.isEmpty() || !a.sigmaMm.isEmpty() || !a.sigmaDeg.isEmpty() || !a.frictionSpread.isEmpty()
            || !a.massRange.isEmpty())
            throw UsageError{ "--seed, --sigma-mm, --sigma-deg, --friction-spread and --mass-range belong to "
                              "--monte-carlo" };
        definition = a.grid.isEmpty() || a.grid == "paper" ? sim::paperStudy() : gridFromFile(a.grid);
    }
    definition.handFollows = a.follow;
    return definition;
}

/// What is studied: the hand, the object and the grasp, from files or from a database's entry.
struct StudySubject {
    std::optional<model::Database> db;
    std::optional<model::DatabaseEntry> entry;
    std::size_t graspIndex = 0;
    std::optional<model::Hand> hand;
    std::optional<model::GraspObject> object;
    model::Grasp grasp;
    std::string source;                         ///< the grasp's file, or the database's entry and index, for messages
    std::filesystem::path handFile, objectFile; ///< what a grasp file written from it names (object: empty for a shape)
};

StudySubject loadSubject(const StudyArguments &a)
{
    const model::PackagePath packages = packagePathFromEnvironment();
    StudySubject s;
    if (!a.db.isEmpty()) {
        s.db = model::Database::open(a.db.toStdString());
        s.entry = s.db->find(a.entry.toStdString());
        if (!s.entry)
            throw Failure{ s.db->rootFile().string() + ": the database has no entry '" + a.entry.toStdString() + "'" };
        if (!a.index.isEmpty())
            s.graspIndex = std::size_t(wholeNumber(a.index, "--index", 0, "a grasp's number from 0"));
        if (s.graspIndex >= s.entry->grasps.size())
            throw Failure{ s.db->rootFile().string() + ": entry '" + s.entry->name + "' has "
                + std::to_string(s.entry->grasps.size()) + " grasps, no grasp " + std::to_string(s.graspIndex) };
        s.hand = model::loadHand(s.db->handFile(), packages);
        s.object = model::entryObject(*s.entry, s.db->folder(), packages);
        s.handFile = s.db->handFile();
        if (!s.entry->href.empty())
            s.objectFile = (s.db->folder() / s.entry->href).lexically_normal();
        s.grasp = s.entry->grasps[s.graspIndex];
        s.source = s.db->rootFile().string() + ": entry '" + s.entry->name + "', grasp " + std::to_string(s.graspIndex);
    } else {
        s.hand = model::loadHand(a.hand.toStdString(), packages);
        s.object = model::loadObject(a.object.toStdString(), packages);
        s.handFile = std::filesystem::absolute(a.hand.toStdString());
        s.objectFile = std::filesystem::absolute(a.object.toStdString());
        s.grasp = model::loadGrasp(a.grasp.toStdString());
        s.source = a.grasp.toStdString();
    }
    return s;
}

/// The study's trials on `jobs` workers, its progress every tenth on standard error.
sim::StudyResult runWithProgress(const StudySubject &s, const sim::StudyGrasp &nominal,
    const sim::StudyDefinition &definition, const sim::RefinementOptions &options, int jobs)
{
    const auto started = std::chrono::steady_clock::now();
    int reported = 0;
    return sim::runStudy(*s.hand, *s.object, nominal, definition, options, jobs, [&](int done, int n) {
        if (done * 10 / n > reported || done == n) {
            reported = done * 10 / n;
            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
            char line[96];
            std::snprintf(line, sizeof line, "study: %d of %d trials, %.0f s, about %.0f s left\n", done, n, seconds,
                seconds / done * (n - done));
            std::cerr << line;
        }
        return true;
    });
}

/// The study as JSON: every trial, the success rate, and a grid's table.
QJsonObject studyJson(const sim::StudyDefinition &definition, const sim::StudyResult &result, int jobs, double seconds)
{
    QJsonArray trials;
    for (const sim::TrialResult &t : result.trials) {
        const sim::Perturbation &p = t.perturbation;
        trials.append(
            QJsonObject{ { "offset", vec(p.offset) }, { "angle_deg", p.angle / kDegree }, { "axis", vec(p.axis) },
                { "friction_scale", p.frictionScale }, { "mass_scale", p.massScale }, { "passed", t.passed },
                { "reason", QString::fromStdString(t.reason) }, { "max_translation_mm", t.maxTranslation * 1000 },
                { "max_rotation_deg", t.maxRotation / kDegree }, { "contacts", t.contacts } });
    }
    const sim::Interval rate = result.successRate();
    QJsonObject out{ { "study", QString::fromStdString(definition.name) }, { "trials", trials },
        { "hand_follows", definition.handFollows }, { "passed", result.passed() },
        { "count", int(definition.trials.size()) }, { "jobs", jobs }, { "seconds", seconds },
        { "success", QJsonObject{ { "rate", rate.estimate }, { "low", rate.low }, { "high", rate.high } } } };
    if (definition.isGrid()) {
        QJsonArray rows;
        for (const auto &row : sim::studyTable(definition, result)) {
            QJsonArray cells;
            for (const sim::StudyCell &c : row) {
                QJsonArray failed;
                for (double angle : c.failedAngles)
                    failed.append(angle / kDegree);
                cells.append(QJsonObject{ { "x_cm", c.x * 100 }, { "y_cm", c.y * 100 }, { "colour", c.colourName() },
                    { "failed_angles_deg", failed } });
            }
            rows.append(cells);
        }
        out["table"] = rows;
    }
    return out;
}

/// The study's summary into the grasp's validation: into the database's entry, or a grasp file.
void storeStudyResult(StudySubject &s, const StudyArguments &a, const sim::StudyDefinition &definition,
    const sim::StudyResult &result, double palm, const sim::RefinementOptions &options, QJsonObject &out)
{
    if (!s.db && a.out.isEmpty())
        return;
    const std::string now = QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString();
    if (!sim::storeStudy(s.grasp, sim::studyRecord(definition, result, palm, now), result, options.validation))
        throw Failure{ s.source
            + ": the grasp was never validated and the study has no nominal trial to validate it by; nothing was "
              "stored" };
    if (!a.out.isEmpty()) {
        model::saveGraspFile({ s.grasp, s.handFile, s.objectFile }, a.out.toStdString());
        out["out"] = a.out;
    }
    if (s.db) {
        s.entry->grasps[s.graspIndex] = std::move(s.grasp);
        s.db->setGrasps(s.entry->name, std::move(s.entry->grasps));
        s.db->save();
        out["database"] = QString::fromStdString(s.db->rootFile().string());
        out["entry"] = QString::fromStdString(s.entry->name);
        out["index"] = double(s.graspIndex);
    }
}

} // namespace

std::optional<int> runStudyCommand(const QStringList &arguments)
{
    if (arguments.isEmpty() || arguments.first() != "study")
        return std::nullopt;
    return reportCommand(
        [&] {
            const StudyArguments a = parseStudyArguments(arguments.mid(1));
            const int jobs = a.jobs.isEmpty() ? 2 : int(wholeNumber(a.jobs, "--jobs", 1));
            const sim::StudyDefinition definition = studyDefinition(a);
            StudySubject s = loadSubject(a);
            sim::StudyGrasp nominal;
            try {
                const RefinementInputs in = refinementInputs(*s.hand, *s.object, s.grasp);
                nominal = { in.handBase, in.start, in.closed };
            } catch (const std::invalid_argument &e) {
                throw Failure{ s.source + ": " + e.what() };
            }
            const double palm = a.palmOffset.isEmpty() ? 0.0 : realNumber(a.palmOffset, "--palm-offset") / 1000;
            if (palm != 0.0) // the paper's revision: the palm moved back along the approach
                nominal = sim::withPalmOffset(*s.hand, nominal, palm);
            sim::RefinementOptions options;
            options.wholeHand = s.grasp.type == "whole-hand";
            applyGravityOption(a.gravity, options.validation);

            const auto started = std::chrono::steady_clock::now();
            const sim::StudyResult result = runWithProgress(s, nominal, definition, options, jobs);
            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
            std::cerr << sim::studyTableText(definition, result);
            QJsonObject out = studyJson(definition, result, jobs, seconds);
            if (!a.csv.isEmpty()) {
                model::writeFileAtomically(a.csv.toStdString(), sim::studyCsv(result));
                out["csv"] = a.csv;
            }
            storeStudyResult(s, a, definition, result, palm, options, out);
            printJson(out);
            return 0;
        },
        usageOf("study"));
}

} // namespace gw::app
