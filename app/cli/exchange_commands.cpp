#include "cli/exchange_commands.h"

#include "cli/cli_commands.h"
#include "cli/command_table.h"
#include "cli/db_arguments.h"
#include "database/database_refinement.h"

#include "model/bodies/hand.h"
#include "model/bodies/object.h"
#include "model/core/errors.h"
#include "model/database/database.h"
#include "model/exchange/exchange.h"
#include "model/grasp/grasp_xml.h"

#include <QJsonArray>

#include <filesystem>

namespace gw::app {

namespace {

namespace fs = std::filesystem;
using db::Arguments;
using db::qs;
namespace ex = model::exchange;

ex::Format formatOf(const QString &given, const fs::path &file)
{
    if (!given.isEmpty()) {
        try {
            return ex::formatByName(given.toStdString());
        } catch (const std::invalid_argument &e) {
            throw UsageError{ std::string("--format: ") + e.what() };
        }
    }
    if (const std::optional<ex::Format> f = ex::formatOfFile(file))
        return *f;
    if (!file.has_extension())
        return ex::Format::DexGraspBench; // a folder of one file per grasp
    throw UsageError{ file.string()
        + ": the file's name says no format; give --format moveit|simox|dexgraspbench|acronym" };
}

/// The hand, with the SRDF's preshapes and end effector when --srdf is given.
struct LoadedHand {
    model::Hand hand;
    ex::ExchangeHand exchange;
};

std::unique_ptr<LoadedHand> loadExchangeHand(const fs::path &file, Arguments &a)
{
    auto out = std::make_unique<LoadedHand>();
    out->hand = model::loadHand(file, packagePathFromEnvironment());
    out->exchange.hand = &out->hand;
    const QString srdf = a.value("--srdf"), endEffector = a.value("--end-effector");
    if (srdf.isEmpty()) {
        if (!endEffector.isEmpty())
            throw UsageError{ "--end-effector names an end effector of the SRDF: give --srdf F.srdf" };
        return out;
    }
    const ex::Srdf s = ex::loadSrdf(srdf.toStdString());
    ex::addSrdfPreshapes(out->hand, s);
    out->exchange.groupStates = s.groupStates;
    for (const ex::EndEffector &e : s.endEffectors)
        if (endEffector.isEmpty() ? s.endEffectors.size() == 1 : e.name == endEffector.toStdString())
            out->exchange.endEffector = e;
    if (!out->exchange.endEffector && (!endEffector.isEmpty() || s.endEffectors.size() > 1))
        throw Failure{ srdf.toStdString() + ": "
            + (endEffector.isEmpty() ? "the SRDF has several end effectors: name one with --end-effector NAME"
                                     : "the SRDF has no end effector '" + endEffector.toStdString() + "'") };
    return out;
}

QJsonObject exportCommand(Arguments a, std::size_t budget)
{
    const QString format = a.value("--format"), dbPath = a.value("--db"), entry = a.value("--entry");
    const QString graspPath = a.value("--grasp"), handPath = a.value("--hand");
    const bool validatedOnly = a.flag("--validated");
    const fs::path out = a.file();
    const ex::Format f = formatOf(format, out);
    if (dbPath.isEmpty() == graspPath.isEmpty())
        throw UsageError{ "export takes the grasps of a database (--db DB) or of a grasp file (--grasp G.xml)" };
    std::vector<ex::ObjectGrasps> objects;
    fs::path hand = handPath.toStdString();
    if (!dbPath.isEmpty()) {
        const model::Database d = model::Database::open(dbPath.toStdString(), budget);
        if (hand.empty())
            hand = d.handFile();
        std::vector<model::DatabaseEntry> entries;
        if (!entry.isEmpty()) {
            std::optional<model::DatabaseEntry> e = d.find(entry.toStdString());
            if (!e)
                throw Failure{ d.rootFile().string() + ": no entry '" + entry.toStdString() + "'" };
            entries.push_back(std::move(*e));
        } else
            entries = allEntries(d);
        for (model::DatabaseEntry &e : entries) {
            ex::ObjectGrasps o{ e.name, e.href.empty() ? fs::path() : (d.folder() / e.href).lexically_normal(), 1.0,
                e.mass, {} };
            for (model::Grasp &g : e.grasps)
                if (!validatedOnly || (g.validation && g.validation->passed))
                    o.grasps.push_back(std::move(g));
            if (!o.grasps.empty())
                objects.push_back(std::move(o));
        }
    } else {
        const model::GraspFile g = model::loadGraspFile(graspPath.toStdString());
        if (hand.empty())
            hand = g.hand;
        if (hand.empty())
            throw Failure{ graspPath.toStdString()
                + " names no hand (a grasp file names it with <hand href>): give --hand HAND" };
        ex::ObjectGrasps o{ "object", g.object, 1.0, std::nullopt, { g.grasp } };
        if (!g.object.empty()) {
            const model::GraspObject object = model::loadObject(g.object, packagePathFromEnvironment());
            o.object = object.name;
            o.mass = object.mass.mass;
        }
        objects.push_back(std::move(o));
    }
    const std::unique_ptr<LoadedHand> h = loadExchangeHand(hand, a);
    if (objects.empty())
        throw Failure{ validatedOnly ? "no grasp passed its validation: nothing to export" : "no grasps to export" };
    try {
        ex::exportGrasps(f, objects, h->exchange, out);
    } catch (const std::invalid_argument &e) {
        throw Failure{ out.string() + ": " + e.what() };
    }
    int grasps = 0;
    for (const ex::ObjectGrasps &o : objects)
        grasps += int(o.grasps.size());
    return { { "format", qs(std::string(ex::formatName(f))) }, { "out", qs(out.string()) },
        { "hand", qs(h->hand.name) }, { "objects", double(objects.size()) }, { "grasps", grasps },
        { "end_effector", h->exchange.endEffector ? qs(h->exchange.endEffector->name) : QString() } };
}

QJsonObject importCommand(Arguments a, std::size_t budget)
{
    const QString format = a.value("--format"), dbPath = a.value("--db"), entry = a.value("--entry");
    const QString outPath = a.value("--out"), handPath = a.value("--hand"), objectPath = a.value("--object");
    const long long index = a.number("--index", 0, 0);
    const fs::path in = a.file();
    const ex::Format f = formatOf(format, in);
    if (dbPath.isEmpty() == outPath.isEmpty())
        throw UsageError{ "import writes into a database (--db DB) or a grasp file (--out G.xml)" };
    std::optional<model::Database> d;
    fs::path hand = handPath.toStdString();
    if (!dbPath.isEmpty()) {
        d = model::Database::open(dbPath.toStdString(), budget);
        if (hand.empty())
            hand = d->handFile();
    }
    if (hand.empty())
        throw UsageError{ "import needs the hand the grasps are for: --hand HAND" };
    const std::unique_ptr<LoadedHand> h = loadExchangeHand(hand, a);
    const std::vector<ex::ObjectGrasps> objects = ex::importGrasps(f, in, h->exchange);
    QJsonArray read;
    int grasps = 0;
    for (const ex::ObjectGrasps &o : objects) {
        read.append(QJsonObject{ { "object", qs(o.object) }, { "grasps", double(o.grasps.size()) } });
        grasps += int(o.grasps.size());
    }
    QJsonObject result{ { "format", qs(std::string(ex::formatName(f))) }, { "file", qs(in.string()) },
        { "hand", qs(h->hand.name) }, { "objects", read }, { "grasps", grasps } };
    if (d) {
        for (const ex::ObjectGrasps &o : objects) {
            const std::string name = entry.isEmpty() ? o.object : entry.toStdString();
            if (!d->find(name))
                throw Failure{ d->rootFile().string() + ": no entry '" + name + "' for the grasps of " + o.object
                    + ": add the object first (db add), or name the entry with --entry NAME" };
            for (const model::Grasp &g : o.grasps)
                d->addGrasp(name, g);
        }
        d->save();
        result["database"] = qs(d->rootFile().string());
        return result;
    }
    std::vector<const model::Grasp *> all;
    for (const ex::ObjectGrasps &o : objects)
        for (const model::Grasp &g : o.grasps)
            all.push_back(&g);
    if (index >= (long long)all.size())
        throw Failure{ in.string() + ": --index " + std::to_string(index) + ", but the file holds "
            + std::to_string(all.size()) + " grasps" };
    model::GraspFile file{ *all[std::size_t(index)], hand, objectPath.toStdString() };
    model::saveGraspFile(file, outPath.toStdString());
    result["out"] = outPath;
    return result;
}

} // namespace

std::optional<int> runExchangeCommand(const QStringList &arguments)
{
    if (arguments.isEmpty() || (arguments.first() != "export" && arguments.first() != "import"))
        return std::nullopt;
    return reportCommand(
        [&] {
            QStringList args = arguments;
            const bool exporting = args.takeFirst() == "export";
            Arguments a(args);
            const std::size_t budget = std::size_t(a.number("--cache-mb", 256, 1)) << 20;
            printJson(exporting ? exportCommand(a, budget) : importCommand(a, budget));
            return 0;
        },
        usageOf(arguments.first().toStdString()));
}

} // namespace gw::app
