#include "cli/study_command.h"

#include "cli/cli_commands.h"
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

const char *kStudyUsage
    = "Usage:\n"
      "  graspwright study --hand HAND --object OBJ --grasp GRASP.xml [--grid paper|FILE] [--jobs N] [--csv F]\n"
      "                    [--palm-offset MM] [--follow] [--out OUT.xml] [--gravity six|down]\n"
      "  graspwright study --db DB --entry NAME [--index I] ...   (the entry's grasp; the study is stored with it)\n"
      "  graspwright study ... --monte-carlo N [--seed S] [--sigma-mm MM] [--sigma-deg DEG]\n"
      "                        [--friction-spread F] [--mass-range MIN,MAX]";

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

} // namespace

std::optional<int> runStudyCommand(const QStringList &arguments)
{
    if (arguments.isEmpty() || arguments.first() != "study")
        return std::nullopt;
    return reportCommand(
        [&] {
            QStringList args = arguments.mid(1);
            const QString handFile = takeOption(args, "--hand"), objectFile = takeOption(args, "--object"),
                          graspFile = takeOption(args, "--grasp"), grid = takeOption(args, "--grid"),
                          jobsText = takeOption(args, "--jobs"), csvFile = takeOption(args, "--csv"),
                          monteCarlo = takeOption(args, "--monte-carlo"), seed = takeOption(args, "--seed"),
                          sigmaMm = takeOption(args, "--sigma-mm"), sigmaDeg = takeOption(args, "--sigma-deg"),
                          frictionSpread = takeOption(args, "--friction-spread"),
                          massRange = takeOption(args, "--mass-range"), palmOffset = takeOption(args, "--palm-offset"),
                          outFile = takeOption(args, "--out"), dbFile = takeOption(args, "--db"),
                          entryName = takeOption(args, "--entry"), indexText = takeOption(args, "--index"),
                          gravityText = takeOption(args, "--gravity");
            const bool follow = args.removeAll("--follow") > 0;
            if (!dbFile.isEmpty()) {
                if (!handFile.isEmpty() || !objectFile.isEmpty() || !graspFile.isEmpty())
                    throw UsageError{ "--db takes the hand, the object and the grasp from the database: give no "
                                      "--hand, --object or --grasp with it" };
                if (entryName.isEmpty())
                    throw UsageError{ "--db needs --entry NAME" };
            } else if (handFile.isEmpty() || objectFile.isEmpty() || graspFile.isEmpty()) {
                throw UsageError{
                    "study needs --hand HAND, --object OBJ and --grasp GRASP.xml, or --db DB --entry NAME"
                };
            } else if (!entryName.isEmpty() || !indexText.isEmpty()) {
                throw UsageError{ "--entry and --index belong to --db" };
            }
            if (!args.isEmpty())
                throw UsageError{ "unexpected '" + args.join(' ').toStdString() + "'" };
            if (!grid.isEmpty() && !monteCarlo.isEmpty())
                throw UsageError{ "--grid and --monte-carlo are two kinds of study: give one" };
            int jobs = 2;
            if (!jobsText.isEmpty())
                jobs = int(wholeNumber(jobsText, "--jobs", 1));
            sim::StudyDefinition definition;
            if (!monteCarlo.isEmpty()) {
                sim::MonteCarloOptions mc;
                mc.count = int(wholeNumber(monteCarlo, "--monte-carlo", 1, "a number of trials"));
                if (!seed.isEmpty())
                    mc.seed = std::uint32_t(realNumber(seed, "--seed"));
                if (!sigmaMm.isEmpty())
                    mc.positionSigma = realNumber(sigmaMm, "--sigma-mm") / 1000;
                if (!sigmaDeg.isEmpty())
                    mc.angleSigma = realNumber(sigmaDeg, "--sigma-deg") * kDegree;
                if (!frictionSpread.isEmpty())
                    mc.frictionSpread = realNumber(frictionSpread, "--friction-spread");
                if (!massRange.isEmpty()) {
                    const QStringList range = massRange.split(',');
                    if (range.size() != 2)
                        throw UsageError{ "--mass-range expects MIN,MAX, not '" + massRange.toStdString() + "'" };
                    mc.massMin = realNumber(range[0], "--mass-range");
                    mc.massMax = realNumber(range[1], "--mass-range");
                }
                try {
                    definition = sim::monteCarloStudy(mc);
                } catch (const std::invalid_argument &e) {
                    throw UsageError{ e.what() };
                }
            } else {
                if (!seed.isEmpty() || !sigmaMm.isEmpty() || !sigmaDeg.isEmpty() || !frictionSpread.isEmpty()
                    || !massRange.isEmpty())
                    throw UsageError{ "--seed, --sigma-mm, --sigma-deg, --friction-spread and --mass-range belong to "
                                      "--monte-carlo" };
                definition = grid.isEmpty() || grid == "paper" ? sim::paperStudy() : gridFromFile(grid);
            }

            definition.handFollows = follow;
            const model::PackagePath packages = packagePathFromEnvironment();
            std::optional<model::Database> db;
            std::optional<model::DatabaseEntry> entry;
            std::size_t graspIndex = 0;
            if (!dbFile.isEmpty()) {
                db = model::Database::open(dbFile.toStdString());
                entry = db->find(entryName.toStdString());
                if (!entry)
                    throw Failure{ db->rootFile().string() + ": the database has no entry '" + entryName.toStdString()
                        + "'" };
                if (!indexText.isEmpty())
                    graspIndex = std::size_t(wholeNumber(indexText, "--index", 0, "a grasp's number from 0"));
                if (graspIndex >= entry->grasps.size())
                    throw Failure{ db->rootFile().string() + ": entry '" + entry->name + "' has "
                        + std::to_string(entry->grasps.size()) + " grasps, no grasp " + std::to_string(graspIndex) };
            }
            const model::Hand hand
                = model::loadHand(db ? db->handFile() : std::filesystem::path(handFile.toStdString()), packages);
            const model::GraspObject object = db ? model::entryObject(*entry, db->folder(), packages)
                                                 : model::loadObject(objectFile.toStdString(), packages);
            model::Grasp grasp = db ? entry->grasps[graspIndex] : model::loadGrasp(graspFile.toStdString());
            const std::string graspSource = db
                ? db->rootFile().string() + ": entry '" + entry->name + "', grasp " + std::to_string(graspIndex)
                : graspFile.toStdString();
            sim::StudyGrasp nominal;
            try {
                const RefinementInputs in = refinementInputs(hand, object, grasp);
                nominal = { in.handBase, in.start, in.closed };
            } catch (const std::invalid_argument &e) {
                throw Failure{ graspSource + ": " + e.what() };
            }
            const double palm = palmOffset.isEmpty() ? 0.0 : realNumber(palmOffset, "--palm-offset") / 1000;
            if (palm != 0.0) // the paper's revision: the palm moved back along the approach
                nominal = sim::withPalmOffset(hand, nominal, palm);
            sim::RefinementOptions options;
            options.wholeHand = grasp.type == "whole-hand";
            applyGravityOption(gravityText, options.validation);

            const auto started = std::chrono::steady_clock::now();
            const int total = int(definition.trials.size());
            int reported = 0;
            const sim::StudyResult result
                = sim::runStudy(hand, object, nominal, definition, options, jobs, [&](int done, int n) {
                      if (done * 10 / n > reported || done == n) {
                          reported = done * 10 / n;
                          const double seconds
                              = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
                          char line[96];
                          std::snprintf(line, sizeof line, "study: %d of %d trials, %.0f s, about %.0f s left\n", done,
                              n, seconds, seconds / done * (n - done));
                          std::cerr << line;
                      }
                      return true;
                  });
            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
            std::cerr << sim::studyTableText(definition, result);

            QJsonArray trials;
            for (const sim::TrialResult &t : result.trials) {
                const sim::Perturbation &p = t.perturbation;
                trials.append(QJsonObject{ { "offset", vec(p.offset) }, { "angle_deg", p.angle / kDegree },
                    { "axis", vec(p.axis) }, { "friction_scale", p.frictionScale }, { "mass_scale", p.massScale },
                    { "passed", t.passed }, { "reason", QString::fromStdString(t.reason) },
                    { "max_translation_mm", t.maxTranslation * 1000 }, { "max_rotation_deg", t.maxRotation / kDegree },
                    { "contacts", t.contacts } });
            }
            const sim::Interval rate = result.successRate();
            QJsonObject out{ { "study", QString::fromStdString(definition.name) }, { "trials", trials },
                { "hand_follows", definition.handFollows }, { "passed", result.passed() }, { "count", total },
                { "jobs", jobs }, { "seconds", seconds },
                { "success", QJsonObject{ { "rate", rate.estimate }, { "low", rate.low }, { "high", rate.high } } } };
            if (definition.isGrid()) {
                QJsonArray rows;
                for (const auto &row : sim::studyTable(definition, result)) {
                    QJsonArray cells;
                    for (const sim::StudyCell &c : row) {
                        QJsonArray failed;
                        for (double a : c.failedAngles)
                            failed.append(a / kDegree);
                        cells.append(QJsonObject{ { "x_cm", c.x * 100 }, { "y_cm", c.y * 100 },
                            { "colour", c.colourName() }, { "failed_angles_deg", failed } });
                    }
                    rows.append(cells);
                }
                out["table"] = rows;
            }
            if (!csvFile.isEmpty()) {
                model::writeFileAtomically(csvFile.toStdString(), sim::studyCsv(result));
                out["csv"] = csvFile;
            }
            // The summary goes into the grasp's validation: into the database's entry, or a grasp file.
            if (db || !outFile.isEmpty()) {
                const std::string now = QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString();
                if (!sim::storeStudy(
                        grasp, sim::studyRecord(definition, result, palm, now), result, options.validation))
                    throw Failure{ graspSource
                        + ": the grasp was never validated and the study has no nominal trial to validate it by; "
                          "nothing was stored" };
                if (!outFile.isEmpty()) {
                    model::saveGrasp(grasp, outFile.toStdString());
                    out["out"] = outFile;
                }
                if (db) {
                    entry->grasps[graspIndex] = std::move(grasp);
                    db->setGrasps(entry->name, std::move(entry->grasps));
                    db->save();
                    out["database"] = QString::fromStdString(db->rootFile().string());
                    out["entry"] = QString::fromStdString(entry->name);
                    out["index"] = double(graspIndex);
                }
            }
            printJson(out);
            return 0;
        },
        kStudyUsage);
}

} // namespace gw::app
