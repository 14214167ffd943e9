#include "cli/db_commands.h"

#include "cli/cli_commands.h"
#include "cli/command_table.h"
#include "cli/db_arguments.h"
#include "database/database_refinement.h"
#include "database/similar_grasps.h"

#include "model/bodies/hand.h"
#include "model/core/errors.h"
#include "model/database/database.h"
#include "model/database/database_generator.h"
#include "model/database/grasp_library.h"
#include "model/grasp/grasp_algorithm.h"
#include "model/grasp/grasp_template.h"
#include "model/grasp/grasp_xml.h"
#include "model/io/xml_document.h"
#include "model/kinematics/pose.h"
#include "model/matching/descriptor.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>

namespace gw::app {

namespace {

namespace fs = std::filesystem;
using db::Arguments;
using db::nowUtc;
using db::qs;

model::DatabaseOptions treeOptions(Arguments &a)
{
    model::DatabaseOptions o;
    o.name = a.value("--name").toStdString();
    o.leafCapacity = int(a.number("--leaf-capacity", o.leafCapacity, 2));
    o.nodeCapacity = int(a.number("--node-capacity", o.nodeCapacity, 2));
    o.splitEntries = std::size_t(a.number("--split-entries", (long long)o.splitEntries, 0));
    if (const QString d = a.value("--descriptor"); !d.isEmpty()) {
        try {
            o.descriptor = model::descriptorMethod(d.toStdString()).name();
        } catch (const std::invalid_argument &e) {
            throw UsageError{ std::string("--descriptor: ") + e.what() };
        }
    }
    return o;
}

bool exists(const std::string &db)
{
    std::error_code ec;
    return fs::exists(fs::is_directory(db, ec) ? fs::path(db) / "index.xml" : fs::path(db), ec);
}

QJsonObject dbNew(Arguments a)
{
    const QString hand = a.value("--hand");
    model::DatabaseOptions o = treeOptions(a);
    const std::string db = a.file();
    if (hand.isEmpty())
        throw UsageError{ "db new needs --hand HAND" };
    if (exists(db))
        throw Failure{ db + ": a database is there already" };
    const model::Hand h = model::loadHand(hand.toStdString(), packagePathFromEnvironment());
    if (const std::string why = model::whyNoFingers(h); !why.empty())
        throw Failure{ hand.toStdString() + ": " + why }; // no grasp could ever go in
    model::Database d = model::Database::create(db, hand.toStdString(), h.name, o);
    d.save();
    return { { "database", qs(d.rootFile().string()) }, { "hand", qs(h.name) }, { "entries", 0 },
        { "descriptor", qs(o.descriptor) } };
}

QJsonObject dbStats(Arguments a, std::size_t budget)
{
    const std::string db = a.file();
    model::Database d = model::Database::open(db, budget);
    const model::DatabaseStats s = d.stats();
    QJsonObject families;
    return { { "database", qs(d.rootFile().string()) }, { "name", qs(d.name()) }, { "hand", qs(d.handName()) },
        { "entries", double(s.entries) }, { "objects", double(s.entries) }, { "grasps", double(s.grasps) },
        { "branches", double(s.branches) }, { "leaves", double(s.leaves) }, { "depth", s.depth },
        { "files", double(s.files) }, { "bytes", double(s.bytes) }, { "descriptor", qs(d.options().descriptor) },
        { "dimensions", d.dimensions() }, { "leafCapacity", d.options().leafCapacity },
        { "nodeCapacity", d.options().nodeCapacity } };
}

/// Schema problems of every file of the database, then the tree's consistency. Exit 1 on any.
int dbCheck(Arguments a, std::size_t budget)
{
    const std::string db = a.file();
    std::error_code ec;
    const fs::path root = fs::is_directory(db, ec) ? fs::path(db) / "index.xml" : fs::path(db);
    std::vector<std::string> problems;
    std::optional<std::string> descriptor;
    int files = 0;
    auto validate = [&](const fs::path &file) {
        ++files;
        std::ifstream in(file, std::ios::binary);
        if (!in) {
            problems.push_back(file.string() + ": cannot open the file.");
            return false;
        }
        std::ostringstream text;
        text << in.rdbuf();
        const auto p = model::validateXml(text.str(), file.string());
        problems.insert(problems.end(), p.begin(), p.end());
        return p.empty();
    };
    if (validate(root)) {
        std::error_code dirError;
        const fs::path nodes = root.parent_path() / "nodes";
        if (fs::is_directory(nodes, dirError)) {
            std::vector<fs::path> subtrees;
            for (const auto &f : fs::directory_iterator(nodes, dirError))
                subtrees.push_back(f.path());
            std::sort(subtrees.begin(), subtrees.end());
            for (const fs::path &f : subtrees)
                validate(f);
        }
        if (problems.empty()) {
            try {
                model::Database d = model::Database::open(db, budget);
                descriptor = d.options().descriptor;
                const auto p = d.check();
                problems.insert(problems.end(), p.begin(), p.end());
            } catch (const model::LoadError &e) {
                problems.push_back(e.what());
            }
        }
    }
    QJsonArray list;
    for (const std::string &p : problems) {
        std::cerr << p << "\n";
        list.append(qs(p));
    }
    QJsonObject out{ { "database", qs(root.string()) }, { "ok", problems.empty() }, { "files", files },
        { "problems", list } };
    if (descriptor) {
        // Not a problem: queries compare descriptors of one method. But a query object described
        // by another method cannot be matched against it, and a rebuilt database would match better.
        out["descriptor"] = qs(*descriptor);
        if (*descriptor != model::defaultDescriptorMethod().name()) {
            const std::string note = root.string() + ": built with the descriptor '" + *descriptor
                + "'; new databases use '" + model::defaultDescriptorMethod().name() + "'.";
            std::cerr << note << "\n";
            out["notes"] = QJsonArray{ qs(note) };
        }
    }
    printJson(out);
    return problems.empty() ? 0 : 1;
}

QJsonObject dbAdd(Arguments a, std::size_t budget)
{
    const QString object = a.value("--object"), graspFile = a.value("--grasp"), family = a.value("--family");
    QString name = a.value("--name");
    const std::string db = a.file();
    if (object.isEmpty())
        throw UsageError{ "db add needs --object OBJ" };
    model::Database d = model::Database::open(db, budget);
    const model::GraspObject o = model::loadObject(object.toStdString(), packagePathFromEnvironment());
    model::DatabaseEntry e;
    const fs::path objectFile = o.descriptionFile.empty() ? o.file : o.descriptionFile;
    e.name = name.isEmpty() ? model::defaultEntryName(d, o.name, objectFile) : name.toStdString();
    e.family = family.toStdString();
    e.descriptor = model::describeObject(o, model::descriptorMethod(d.options().descriptor));
    e.href = fs::absolute(objectFile).lexically_normal().lexically_relative(d.folder()).generic_string();
    e.surface = o.surface;
    e.mass = o.mass.mass;
    if (!graspFile.isEmpty()) {
        e.grasps.push_back(model::loadGrasp(graspFile.toStdString()));
    } else {
        const model::Hand hand = model::loadHand(d.handFile(), packagePathFromEnvironment());
        const model::GraspTemplate seed(hand);
        if (const std::string why = seed.outOfReach(o.measures); !why.empty())
            throw Failure{ object.toStdString() + ": " + why };
        model::Grasp g = seed.place(o.measures);
        g.provenance.time = nowUtc();
        e.grasps.push_back(std::move(g));
    }
    const std::string added = e.name, algorithm = e.grasps.front().algorithm;
    try {
        d.add(std::move(e));
    } catch (const std::invalid_argument &x) {
        throw Failure{ d.rootFile().string() + ": " + x.what() };
    }
    d.save();
    return { { "database", qs(d.rootFile().string()) }, { "added", qs(added) },
        { "name", name.isEmpty() ? "default" : "given" }, { "entries", double(d.size()) },
        { "grasp", graspFile.isEmpty() ? "template" : graspFile }, { "algorithm", qs(algorithm) },
        { "shape_class", qs(std::string(model::shapeClassName(model::shapeClass(o.measures)))) } };
}

QJsonObject dbGenerate(Arguments a)
{
    const QString hand = a.value("--hand");
    const long long entries = a.number("--entries", -1, 0);
    const long long seed = a.number("--seed", 1, 0);
    const long long computed = a.number("--computed", std::numeric_limits<long long>::max(), 1);
    model::DatabaseOptions o = treeOptions(a);
    const std::string db = a.file();
    if (hand.isEmpty() || entries < 0)
        throw UsageError{ "db generate needs --hand HAND and --entries N" };
    if (exists(db))
        throw Failure{ db + ": a database is there already" };
    const model::Hand h = model::loadHand(hand.toStdString(), packagePathFromEnvironment());
    if (o.name.empty())
        o.name = "generated-" + std::to_string(entries) + "-seed-" + std::to_string(seed);
    const auto t0 = std::chrono::steady_clock::now();
    model::Database d = model::Database::create(db, hand.toStdString(), h.name, o);
    model::GenerateOptions g;
    g.entries = std::size_t(entries);
    g.seed = std::uint32_t(seed);
    g.computedShapes = std::size_t(std::min(computed, entries));
    model::generateEntries(
        d, h, g, [](std::size_t n) { std::cerr << "generated " << n << " entries\r" << std::flush; });
    d.setMetadata("generator",
        "graspwright db generate --entries " + std::to_string(entries) + " --seed " + std::to_string(seed)
            + (computed < entries ? " --computed " + std::to_string(computed) : std::string()));
    d.save();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return { { "database", qs(d.rootFile().string()) }, { "entries", double(d.size()) }, { "seed", double(seed) },
        { "computed", double(g.computedShapes) }, { "seconds", seconds } };
}

/// Refines and validates every grasp of the database (or of one entry) and writes them back in one
/// save after the last: a failure before leaves the database as it was.
QJsonObject dbRefine(Arguments a, std::size_t budget)
{
    const std::string only = a.value("--entry").toStdString();
    const int jobs = int(a.number("--jobs", 1, 1));
    sim::RefinementOptions options;
    applyGravityOption(a.value("--gravity"), options.validation);
    const std::string db = a.file();
    const auto t0 = std::chrono::steady_clock::now();
    model::Database d = model::Database::open(db, budget);
    std::vector<model::DatabaseEntry> entries;
    if (!only.empty()) {
        std::optional<model::DatabaseEntry> e = d.find(only);
        if (!e)
            throw Failure{ d.rootFile().string() + ": the database has no entry '" + only + "'" };
        entries.push_back(std::move(*e));
    } else {
        entries = allEntries(d);
    }
    const model::PackagePath packages = packagePathFromEnvironment();
    auto hand = std::make_shared<const model::Hand>(model::loadHand(d.handFile(), packages));
    BatchRefinement batch(hand, std::move(entries), d.folder(), packages, options);
    const std::size_t total = batch.size();
    const std::vector<BatchOutcome> outcomes = batch.run(jobs, [total](const BatchOutcome &o, std::size_t ended) {
        std::cerr << "[" << ended << "/" << total << "] " << outcomeLine(o) << std::endl;
    });
    for (const BatchOutcome &o : outcomes)
        if (!o.error.empty())
            throw Failure{ d.rootFile().string() + ": entry '" + o.entry + "', grasp '" + o.grasp + "': " + o.error
                + "; nothing was written" };
    const std::string stamp = nowUtc();
    for (auto &[name, grasps] : batch.results(outcomes)) {
        for (model::Grasp &g : grasps)
            if (g.provenance.method == "refined")
                g.provenance.time = stamp;
        d.setGrasps(name, std::move(grasps));
    }
    d.save();

    QJsonArray list;
    int passed = 0;
    for (const BatchOutcome &o : outcomes) {
        passed += o.passed;
        list.append(QJsonObject{ { "entry", qs(o.entry) }, { "grasp", qs(o.grasp) }, { "index", double(o.index) },
            { "passed", o.passed }, { "reason", qs(o.reason) }, { "epsilonBefore", o.epsilonBefore },
            { "epsilonAfter", o.epsilonAfter }, { "forceClosureBefore", o.forceClosureBefore },
            { "forceClosureAfter", o.forceClosureAfter }, { "evaluations", o.evaluations }, { "seconds", o.seconds } });
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cerr << passed << " of " << total << " grasps pass validation" << std::endl;
    return { { "database", qs(d.rootFile().string()) }, { "entry", only.empty() ? QJsonValue() : qs(only) },
        { "jobs", jobs }, { "grasps", list },
        { "totals",
            QJsonObject{ { "grasps", double(total) }, { "passed", passed }, { "failed", int(total) - passed },
                { "seconds", seconds } } } };
}

QJsonObject dbExportLib(Arguments a, std::size_t budget)
{
    const auto [db, out] = a.twoFiles("db export-lib");
    const auto start = std::chrono::steady_clock::now();
    const model::Database d = model::Database::open(db, budget);
    model::exportLibrary(d, out);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::error_code ec;
    return { { "database", qs(d.rootFile().string()) }, { "library", qs(out) }, { "entries", double(d.size()) },
        { "bytes", double(fs::file_size(out, ec)) }, { "seconds", seconds } };
}

} // namespace

std::optional<int> runDbCommand(const QStringList &arguments)
{
    if (arguments.isEmpty() || arguments.first() != "db")
        return std::nullopt;
    return reportCommand(
        [&] {
            QStringList args = arguments.mid(1);
            if (args.isEmpty())
                throw UsageError{ "'db' needs a command" };
            const QString verb = args.takeFirst();
            Arguments a(args);
            const std::size_t budget = std::size_t(a.number("--cache-mb", 256, 1)) << 20;
            QJsonObject result;
            if (verb == "new")
                result = dbNew(std::move(a));
            else if (verb == "check")
                return dbCheck(std::move(a), budget);
            else if (verb == "stats")
                result = dbStats(std::move(a), budget);
            else if (verb == "query")
                result = db::query(std::move(a), budget);
            else if (verb == "add")
                result = dbAdd(std::move(a), budget);
            else if (verb == "generate")
                result = dbGenerate(std::move(a));
            else if (verb == "refine")
                result = dbRefine(std::move(a), budget);
            else if (verb == "export-lib")
                result = dbExportLib(std::move(a), budget);
            else
                throw UsageError{ "unknown command 'db " + verb.toStdString() + "'" };
            printJson(result);
            return 0;
        },
        usageOf("db"));
}

} // namespace gw::app
