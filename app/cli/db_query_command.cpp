// `graspwright db query`: the entries nearest an object by the database's metric, each with its
// distance per descriptor component, and the grasp for the object (transferred, interpolated,
// refined when asked).
#include "cli/db_arguments.h"

#include "database/similar_grasps.h"

#include "model/database/database.h"
#include "model/grasp/grasp_algorithm.h"
#include "model/grasp/grasp_template.h"
#include "model/grasp/grasp_xml.h"
#include "model/kinematics/pose.h"
#include "model/matching/descriptor.h"

#include <QJsonArray>

#include <chrono>
#include <filesystem>
#include <iostream>

namespace gw::app::db {

namespace {

namespace fs = std::filesystem;

QJsonObject poseJson(const Eigen::Isometry3d &p)
{
    return { { "xyz", vec(p.translation()) }, { "rpy", vec(model::rpyFromRotation(p.linear())) } };
}

QJsonObject jointsJson(const model::JointValues &j)
{
    QJsonObject o;
    for (const auto &[name, value] : j)
        o[qs(name)] = value;
    return o;
}

QJsonObject graspJson(const model::Grasp &g)
{
    QJsonArray path, contacts;
    for (const model::GraspWaypoint &w : g.path)
        path.append(QJsonObject{ { "phase", qs(w.phase) }, { "time", w.time }, { "wrist", poseJson(w.wrist) },
            { "joints", jointsJson(w.joints) } });
    for (const model::GraspContact &c : g.contacts)
        contacts.append(QJsonObject{ { "finger", qs(c.finger) }, { "point", vec(c.point) }, { "normal", vec(c.normal) },
            { "force", c.force }, { "active", c.active } });
    return { { "name", qs(g.name) }, { "type", qs(g.type) }, { "hand", qs(g.hand) }, { "preshape", qs(g.preshape) },
        { "algorithm", qs(g.algorithm) }, { "wrist", poseJson(g.wrist) }, { "joints", jointsJson(g.joints) },
        { "path", path }, { "contacts", contacts },
        { "provenance", QJsonObject{ { "method", qs(g.provenance.method) }, { "note", qs(g.provenance.note) } } } };
}

QJsonObject hitJson(const model::QueryHit &h, const std::vector<model::DescriptorComponent> &names)
{
    QJsonArray grasps;
    for (const model::Grasp &g : h.entry.grasps)
        grasps.append(QJsonObject{ { "name", qs(g.name) }, { "type", qs(g.type) }, { "algorithm", qs(g.algorithm) },
            { "method", qs(g.provenance.method) } });
    QJsonObject components;
    for (std::size_t c = 0; c < h.components.size() && c < names.size(); ++c)
        components[qs(names[c].name)] = h.components[c];
    return { { "name", qs(h.entry.name) }, { "family", qs(h.entry.family) }, { "distance", h.distance },
        { "components", components }, { "href", qs(h.entry.href) },
        { "shape", h.entry.shape ? qs(std::string(model::shapeKindName(h.entry.shape->kind))) : QJsonValue() },
        { "grasps", grasps } };
}

} // namespace

QJsonObject query(Arguments a, std::size_t budget)
{
    const QString object = a.value("--object"), out = a.value("--out");
    QString type = a.value("--type");
    const int k = int(a.number("-k", 5, 1));
    const int repeat = int(a.number("--repeat", 0, 0));
    const bool linear = a.flag("--linear");
    const double epsilon = a.real("--epsilon", 0, 0);
    const int maxLeaves = int(a.number("--max-leaves", 0, 1));
    const bool refine = a.flag("--refine");
    const bool interpolate = !a.flag("--no-interpolate");
    sim::RefinementOptions refineOptions;
    refineOptions.searchJobs = int(a.number("--jobs", 2, 1));
    refineOptions.validation.jobs = refineOptions.searchJobs;
    applyGravityOption(a.value("--gravity"), refineOptions.validation);
    const std::string db = a.file(); // after every option: what is left must be the database
    if (object.isEmpty())
        throw UsageError{ "db query needs --object OBJ" };
    if (!type.isEmpty() && type != "fingertip" && type != "whole-hand")
        throw UsageError{ "--type is fingertip or whole-hand, not '" + type.toStdString() + "'" };

    const auto open0 = std::chrono::steady_clock::now();
    model::Database d = model::Database::open(db, budget);
    const double openMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - open0).count();
    const model::GraspObject o = model::loadObject(object.toStdString(), packagePathFromEnvironment());
    const std::vector<float> descriptor = model::describeObject(o, model::descriptorMethod(d.options().descriptor));
    model::QueryOptions options;
    options.k = k;
    options.type = type.toStdString();
    options.maxLeaves = maxLeaves;
    options.epsilon = epsilon;
    auto run = [&] { return linear ? d.queryLinear(descriptor, options) : d.query(descriptor, options); };
    const auto t0 = std::chrono::steady_clock::now();
    const model::QueryResult result = run();
    const double firstUs = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();

    QJsonArray hits;
    for (const model::QueryHit &h : result.hits)
        hits.append(hitJson(h, d.components()));
    QJsonObject json{ { "database", qs(d.rootFile().string()) }, { "object", qs(o.name) }, { "k", k },
        { "method", linear ? "linear" : "tree" }, { "entries", double(d.size()) }, { "hits", hits },
        { "visited_nodes", double(result.stats.visitedNodes) }, { "loaded_files", double(result.stats.loadedFiles) },
        { "distances", double(result.stats.distances) }, { "first_query_us", firstUs }, { "open_ms", openMs } };
    if (epsilon > 0)
        json["epsilon"] = epsilon;
    if (maxLeaves > 0)
        json["max_leaves"] = maxLeaves;
    if (repeat > 0) {
        std::vector<double> us;
        for (int i = 0; i < repeat; ++i) {
            const auto s = std::chrono::steady_clock::now();
            run();
            us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - s).count());
        }
        std::nth_element(us.begin(), us.begin() + us.size() / 2, us.end());
        json["repeat"] = repeat;
        json["median_query_us"] = us[us.size() / 2];
    }
    // The best grasp of the nearest entry that has one, transferred to the query object.
    for (std::size_t i = 0; i < result.hits.size(); ++i) {
        const model::QueryHit &h = result.hits[i];
        auto g = std::find_if(h.entry.grasps.begin(), h.entry.grasps.end(),
            [&](const model::Grasp &x) { return type.isEmpty() || x.type == options.type; });
        if (g == h.entry.grasps.end())
            continue;
        const model::Hand hand = model::loadHand(d.handFile(), packagePathFromEnvironment());
        TransferRequest request;
        request.hit = i;
        request.grasp = std::size_t(g - h.entry.grasps.begin());
        request.interpolate = interpolate;
        const ProposedGrasp p
            = proposeGrasp(d, result.hits, request, hand, o, refine, refineOptions, packagePathFromEnvironment());
        model::Grasp applied = p.grasp;
        applied.provenance.time = nowUtc();
        QJsonArray sources;
        for (std::size_t s = 0; s < p.transfer.entries.size(); ++s)
            sources.append(QJsonObject{ { "entry", qs(p.transfer.entries[s]) }, { "weight", p.transfer.weights[s] } });
        QJsonObject best{ { "entry", qs(h.entry.name) }, { "distance", h.distance },
            { "transfer",
                QJsonObject{ { "sources", sources }, { "frame", qs(p.transfer.frame) },
                    { "fit_mm", p.transfer.fit * 1000.0 },
                    { "scale", QJsonArray{ p.transfer.scale.x(), p.transfer.scale.y(), p.transfer.scale.z() } } } },
            { "grasp", graspJson(applied) } };
        if (p.refinement) {
            const auto &v = p.refinement->result.validation;
            best["refined"] = QJsonObject{ { "passed", p.passed() }, { "reason", v ? qs(v->reason) : QJsonValue() },
                { "epsilonL1", p.refinement->result.after.epsilonL1 },
                { "forceClosure", p.refinement->result.after.forceClosure },
                { "attempts", int(p.refinement->result.attempts.size()) } };
        }
        json["best"] = best;
        if (!out.isEmpty()) {
            model::saveGraspFile(
                { applied, d.handFile(), std::filesystem::absolute(object.toStdString()) }, out.toStdString());
            json["out"] = out;
        }
        break;
    }
    if (!json.contains("best") && !out.isEmpty())
        throw Failure{ db + ": no entry has a grasp" + (type.isEmpty() ? "" : " of type " + type.toStdString()) };
    return json;
}

} // namespace gw::app::db
