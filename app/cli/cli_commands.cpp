#include "cli/cli_commands.h"
#include "cli/command_table.h"
#include "cli/exchange_commands.h"

#include "cli/db_commands.h"
#include "cli/kdl_ik.h"
#include "cli/refine_command.h"
#include "cli/study_command.h"

#include "model/bodies/hand.h"
#include "model/bodies/object.h"
#include "model/core/errors.h"
#include "model/core/limits.h"
#include "model/kinematics/inverse_kinematics.h"
#include "model/kinematics/kinematics.h"
#include "model/kinematics/pose.h"
#include "sim/quality/grasp_quality.h"
#include "sim/validation/validation.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <random>

namespace gw::app {

QJsonArray vec(const Eigen::Vector3d &v)
{
    return { v.x(), v.y(), v.z() };
}

/// The value after `--name` in `args`, removed from it; "" when absent.
QString takeOption(QStringList &args, const QString &name)
{
    const int i = args.indexOf(name);
    if (i < 0)
        return {};
    if (i + 1 >= args.size())
        throw UsageError{ name.toStdString() + " needs a value" };
    const QString value = args[i + 1];
    args.remove(i, 2);
    return value;
}

long long wholeNumber(const QString &text, const std::string &option, long long minimum, const std::string &expected)
{
    bool ok = false;
    const long long n = text.toLongLong(&ok);
    if (ok && n >= minimum)
        return n;
    const std::string what = !expected.empty() ? expected : "a whole number of at least " + std::to_string(minimum);
    throw UsageError{ option + " expects " + what + ", not '" + text.toStdString() + "'" };
}

double realNumber(const QString &text, const std::string &option, double minimum)
{
    bool ok = false;
    const double x = text.toDouble(&ok);
    if (ok && std::isfinite(x) && x >= minimum)
        return x;
    throw UsageError{ option + " expects a number"
        + (std::isfinite(minimum) ? " of at least " + QString::number(minimum).toStdString() : std::string())
        + ", not '" + text.toStdString() + "'" };
}

void applyGravityOption(const QString &value, sim::ValidationOptions &options)
{
    if (value == "down")
        options.directions = sim::GravityDirections::Down;
    else if (value.isEmpty() || value == "six")
        options.directions = sim::GravityDirections::Six;
    else
        throw UsageError{ "--gravity expects six or down, not '" + value.toStdString() + "'" };
}

namespace {

QJsonObject poseJson(const Eigen::Isometry3d &p)
{
    return { { "xyz", vec(p.translation()) }, { "rpy", vec(model::rpyFromRotation(p.linear())) } };
}

QJsonArray matrix(const Eigen::Matrix3d &m)
{
    QJsonArray rows;
    for (int i = 0; i < 3; ++i)
        rows.append(QJsonArray{ m(i, 0), m(i, 1), m(i, 2) });
    return rows;
}

/// Joint values by name from {"name": value, ...}, onto q.
void applyJoints(const model::KinematicModel &m, const QJsonObject &joints, Eigen::VectorXd &q, const std::string &file)
{
    for (auto it = joints.begin(); it != joints.end(); ++it) {
        const int j = m.jointIndex(it.key().toStdString());
        if (j < 0 || m.joints()[j].qSize != 1)
            throw Failure{ file + ": the hand has no actuated joint '" + it.key().toStdString() + "'" };
        if (!it.value().isDouble())
            throw Failure{ file + ": joint '" + it.key().toStdString() + "': expected a number" };
        q[m.joints()[j].qIndex] = it.value().toDouble();
    }
}

QJsonObject jointValues(const model::KinematicModel &m, const Eigen::VectorXd &q)
{
    QJsonObject out;
    for (int j : m.actuatedJoints())
        if (m.joints()[j].qSize == 1)
            out[QString::fromStdString(m.joints()[j].name)] = q[m.joints()[j].qIndex];
    return out;
}

QJsonObject handInfo(const model::Hand &hand)
{
    const model::KinematicModel &m = *hand.model;
    QJsonArray links, joints, dofs, fingers, preshapes, meshes;
    for (const model::Link &l : m.links())
        links.append(QJsonObject{ { "name", QString::fromStdString(l.name) }, { "visuals", int(l.visuals.size()) },
            { "collisions", int(l.collisions.size()) }, { "mass", l.inertial.mass } });
    for (const model::Joint &j : m.joints()) {
        QJsonObject o{ { "name", QString::fromStdString(j.name) },
            { "type", QString::fromUtf8(model::jointTypeName(j.type).data()) },
            { "parent", QString::fromStdString(m.links()[j.parentLink].name) },
            { "child", QString::fromStdString(m.links()[j.childLink].name) }, { "axis", vec(j.axis) },
            { "origin", poseJson(j.origin) } };
        o["limits"]
            = j.hasLimits ? QJsonValue(QJsonObject{ { "lower", j.lower }, { "upper", j.upper } }) : QJsonValue();
        o["mimic"] = j.mimic
            ? QJsonValue(QJsonObject{ { "joint", QString::fromStdString(m.joints()[j.mimic->joint].name) },
                { "multiplier", j.mimic->multiplier }, { "offset", j.mimic->offset } })
            : QJsonValue();
        joints.append(o);
    }
    for (int j : m.actuatedJoints())
        dofs.append(QString::fromStdString(m.joints()[j].name));
    for (const model::Finger &f : hand.fingers) {
        QJsonArray chain;
        for (int j : f.chain)
            chain.append(QString::fromStdString(m.joints()[j].name));
        fingers.append(QJsonObject{ { "name", QString::fromStdString(f.name) },
            { "tip", QString::fromStdString(m.links()[f.tipLink].name) }, { "chain", chain },
            { "contactPoint", vec(f.contactPoint) }, { "contactNormal", vec(f.contactNormal) }, { "weight", f.weight },
            { "maxForce", f.maxForce }, { "thumb", f.thumb } });
    }
    for (const model::Preshape &p : hand.preshapes) {
        QJsonObject values;
        for (const auto &[joint, value] : p.joints)
            values[QString::fromStdString(joint)] = value;
        preshapes.append(QJsonObject{ { "name", QString::fromStdString(p.name) }, { "joints", values } });
    }
    for (const model::MeshReference &r : hand.meshes)
        meshes.append(QJsonObject{ { "link", QString::fromStdString(r.link) }, { "uri", QString::fromStdString(r.uri) },
            { "file", QString::fromStdString(r.file) }, { "collision", r.collision } });
    int mimics = 0;
    for (const model::Joint &j : m.joints())
        mimics += j.mimic.has_value();
    return { { "name", QString::fromStdString(hand.name) }, { "urdf", QString::fromStdString(hand.urdfFile.string()) },
        { "description", QString::fromStdString(hand.descriptionFile.string()) },
        { "palm", QString::fromStdString(m.links()[hand.palmLink].name) },
        { "counts",
            QJsonObject{ { "links", int(m.links().size()) }, { "joints", int(m.joints().size()) },
                { "actuated", m.nq() }, { "mimic", mimics }, { "fingers", int(hand.fingers.size()) },
                { "meshes", int(hand.meshes.size()) } } },
        { "links", links }, { "joints", joints }, { "dofs", dofs }, { "fingers", fingers }, { "preshapes", preshapes },
        { "meshes", meshes } };
}

QJsonObject handFk(const model::Hand &hand, const QString &jointsFile)
{
    const model::KinematicModel &m = *hand.model;
    const QJsonObject input = readJson(jointsFile);
    Eigen::VectorXd q = m.neutralConfiguration();
    applyJoints(m, input.contains("joints") ? input["joints"].toObject() : input, q, jointsFile.toStdString());
    model::KinematicState s(m);
    forwardKinematics(m, s, model::clampToLimits(m, q));
    QJsonObject links;
    for (std::size_t l = 0; l < m.links().size(); ++l)
        links[QString::fromStdString(m.links()[l].name)] = poseJson(s.linkPoses[l]);
    QJsonArray tips;
    const Eigen::Isometry3d palmInverse = s.linkPoses[hand.palmLink].inverse();
    for (const model::Finger &f : hand.fingers) {
        const Eigen::Vector3d p = s.linkPoses[f.tipLink] * f.contactPoint;
        tips.append(QJsonObject{ { "finger", QString::fromStdString(f.name) }, { "world", vec(p) },
            { "palm", vec(palmInverse * p) }, { "normal", vec(s.linkPoses[f.tipLink].linear() * f.contactNormal) } });
    }
    return { { "joints", jointValues(m, s.q) }, { "fingertips", tips }, { "links", links } };
}

QJsonObject handIk(
    const model::Hand &hand, const QString &targetsFile, const QString &solver, int repeat, unsigned seed)
{
    const model::KinematicModel &m = *hand.model;
    const std::string file = targetsFile.toStdString();
    const QJsonObject input = readJson(targetsFile);
    const QString frame = input["frame"].toString("world");
    if (frame != "world" && frame != "palm")
        throw Failure{ file + ": frame must be \"world\" or \"palm\", not \"" + frame.toStdString() + "\"" };
    Eigen::VectorXd start = m.neutralConfiguration();
    applyJoints(m, input["start"].toObject(), start, file);

    // Palm-frame targets are taken at the start configuration's palm pose.
    model::KinematicState s(m);
    forwardKinematics(m, s, model::clampToLimits(m, start));
    const Eigen::Isometry3d toWorld = frame == "palm" ? s.linkPoses[hand.palmLink] : Eigen::Isometry3d::Identity();
    std::vector<model::IkTarget> targets;
    std::vector<std::string> names;
    for (const QJsonValue &v : input["targets"].toArray()) {
        const QJsonObject t = v.toObject();
        const std::string finger = t["finger"].toString().toStdString();
        const model::Finger *f = hand.finger(finger);
        if (!f)
            throw Failure{ file + ": the hand has no finger '" + finger + "'" };
        model::IkTarget target{ f->tipLink, f->contactPoint,
            toWorld * vector3(t["position"], file + ": " + finger + ": position"), std::nullopt };
        if (t.contains("normal")) {
            target.normal = (toWorld.linear() * vector3(t["normal"], file + ": " + finger + ": normal")).normalized();
            target.normalInLink = f->contactNormal;
        }
        targets.push_back(target);
        names.push_back(finger);
    }
    if (targets.empty())
        throw Failure{ file + ": no targets" };
    if (solver == "kdl"
        && std::any_of(targets.begin(), targets.end(), [](const auto &t) { return t.normal.has_value(); }))
        throw Failure{ file
            + ": the KDL baseline solves positions only; remove the normals or use --solver graspwright" };

    std::unique_ptr<KdlFingertipSolver> kdl;
    if (solver == "kdl")
        kdl = std::make_unique<KdlFingertipSolver>(m, targets);
    auto solveFrom
        = [&](const Eigen::VectorXd &q0) { return kdl ? kdl->solve(q0, targets) : model::solveIk(m, q0, targets); };
    const model::IkResult result = solveFrom(start);

    QJsonObject residuals;
    for (std::size_t i = 0; i < names.size(); ++i)
        residuals[QString::fromStdString(names[i])] = result.residuals[i];
    QJsonObject out{ { "solver", solver }, { "frame", frame }, { "success", result.success },
        { "joints", jointValues(m, result.q) }, { "residuals", residuals }, { "iterations", result.iterations },
        { "attempts", result.attempts } };

    if (repeat > 0) {
        // N solves of the same targets, each from its own random start within the limits.
        std::mt19937 rng(seed);
        const Eigen::VectorXd lo = m.lowerLimits(), hi = m.upperLimits();
        std::vector<double> micros;
        int successes = 0;
        for (int i = 0; i < repeat; ++i) {
            Eigen::VectorXd q0(m.nq());
            for (int c = 0; c < q0.size(); ++c)
                q0[c] = std::uniform_real_distribution<double>(
                    std::isfinite(lo[c]) ? lo[c] : -M_PI, std::isfinite(hi[c]) ? hi[c] : M_PI)(rng);
            const auto t0 = std::chrono::steady_clock::now();
            const model::IkResult r = solveFrom(q0);
            micros.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
            successes += r.success;
        }
        std::nth_element(micros.begin(), micros.begin() + micros.size() / 2, micros.end());
        out["repeat"] = repeat;
        out["median_solve_us"] = micros[micros.size() / 2];
        out["success_rate"] = double(successes) / repeat;
    }
    return out;
}

QJsonObject objectInfo(const model::GraspObject &o)
{
    const model::ShapeMeasures &m = o.measures;
    QJsonArray axes;
    for (int i = 0; i < 3; ++i)
        axes.append(vec(m.principalAxes.col(i)));
    return { { "name", QString::fromStdString(o.name) }, { "file", QString::fromStdString(o.file.string()) },
        { "description", QString::fromStdString(o.descriptionFile.string()) },
        { "links", int(o.model->links().size()) }, { "articulated", o.isArticulated() }, { "dofs", o.model->nq() },
        { "extents", vec(m.extents) }, { "principalAxes", axes }, { "volume", m.volume }, { "area", m.area },
        { "centre", vec(m.centroid) },
        { "bounds", QJsonObject{ { "min", vec(m.bounds.min()) }, { "max", vec(m.bounds.max()) } } },
        { "mass",
            QJsonObject{ { "value", o.mass.mass }, { "source", QString::fromStdString(o.mass.source) },
                { "centreOfMass", vec(o.mass.centerOfMass) }, { "inertia", matrix(o.mass.inertia) } } },
        { "surface",
            QJsonObject{ { "friction", o.surface.friction }, { "softness", o.surface.soft ? "soft" : "rigid" },
                { "stiffness", o.surface.stiffness }, { "fragile", o.surface.fragile } } },
        { "descriptor", QJsonObject{ { "extents", vec(m.extents) }, { "volume", m.volume }, { "area", m.area } } } };
}

QJsonObject quality(const QString &contactsFile)
{
    const QualityInput in = readQualityInput(contactsFile);
    const std::vector<sim::Contact> &contacts = in.contacts;
    const sim::QualityOptions &options = in.options;
    const sim::GraspQuality q = sim::evaluateGrasp(contacts, options);
    QJsonObject out{ { "forceClosure", q.forceClosure }, { "epsilonL1", q.epsilonL1 }, { "volumeL1", q.volumeL1 },
        { "graspMatrixRank", q.graspMatrixRank }, { "center", vec(q.center) }, { "torqueScale", q.torqueScale },
        { "contacts", int(contacts.size()) }, { "coneEdges", options.coneEdges }, { "friction", options.friction } };
    if (q.epsilonLinf)
        out["epsilonLinf"] = *q.epsilonLinf;
    return out;
}

QJsonObject run(QStringList args)
{
    const QString noun = args.takeFirst();
    if (args.isEmpty())
        throw UsageError{ "'" + noun.toStdString() + "' needs a command" };
    const QString verb = args.takeFirst();
    const QString joints = takeOption(args, "--joints");
    if (args.size() != 1 || args.first().startsWith("--"))
        throw UsageError{ args.isEmpty() ? "a file is missing" : "unexpected '" + args.join(' ').toStdString() + "'" };
    const std::string file = args.first().toStdString();

    if (noun == "object") {
        if (verb != "info")
            throw UsageError{ "unknown command 'object " + verb.toStdString() + "'" };
        return objectInfo(model::loadObject(file, packagePathFromEnvironment()));
    }
    const model::Hand hand = model::loadHand(file, packagePathFromEnvironment());
    if (verb == "info")
        return handInfo(hand);
    if (verb == "fk") {
        if (joints.isEmpty())
            throw UsageError{ "hand fk needs --joints J.json" };
        return handFk(hand, joints);
    }
    throw UsageError{ "unknown command 'hand " + verb.toStdString() + "'" };
}

} // namespace

model::PackagePath packagePathFromEnvironment()
{
    return model::PackagePath::fromEnvironment();
}

std::optional<int> runBatchCommand(const QStringList &arguments)
{
    if (arguments.isEmpty())
        return std::nullopt;
    std::vector<std::string> args;
    for (const QString &a : arguments)
        args.push_back(a.toStdString());
    const auto found = findCommand(args);
    if (!found)
        return helpOrUnknownCommand(args);
    const Command &command = *found->first;
    const std::vector<std::string> rest(args.begin() + found->second, args.end());
    if (std::find_if(rest.begin(), rest.end(), [](const std::string &a) { return a == "--help" || a == "-h"; })
        != rest.end()) {
        std::cout << commandHelp(command);
        return 0;
    }
    if (const std::optional<std::string> bad = unknownOption(command, rest)) {
        std::cerr << "graspwright: " << *bad << "\n" << usageOf(command.name) << std::endl;
        return 2;
    }
    if (const std::optional<int> db = runDbCommand(arguments))
        return db;
    if (const std::optional<int> refine = runRefineCommand(arguments))
        return refine;
    if (const std::optional<int> study = runStudyCommand(arguments))
        return study;
    if (const std::optional<int> exchange = runExchangeCommand(arguments))
        return exchange;
    if (arguments.isEmpty()
        || (arguments.first() != "hand" && arguments.first() != "object" && arguments.first() != "quality"))
        return std::nullopt;
    return reportCommand(
        [&] {
            QStringList args = arguments;
            QJsonObject result;
            if (args[0] == "quality") {
                args.removeFirst();
                const QString contacts = takeOption(args, "--contacts");
                if (contacts.isEmpty() || !args.isEmpty())
                    throw UsageError{ contacts.isEmpty() ? "quality needs --contacts C.json"
                                                         : "unexpected '" + args.join(' ').toStdString() + "'" };
                result = quality(contacts);
            } else if (args.size() >= 2 && args[0] == "hand" && args[1] == "ik") {
                args.remove(0, 2);
                const QString targets = takeOption(args, "--targets");
                QString solver = takeOption(args, "--solver");
                const QString repeat = takeOption(args, "--repeat"), seed = takeOption(args, "--seed");
                if (solver.isEmpty())
                    solver = "graspwright";
                if (solver != "graspwright" && solver != "kdl")
                    throw UsageError{ "--solver is graspwright or kdl, not '" + solver.toStdString() + "'" };
                const int n = repeat.isEmpty() ? 0 : int(wholeNumber(repeat, "--repeat", 0));
                const unsigned s = seed.isEmpty() ? 1u : unsigned(wholeNumber(seed, "--seed", 0));
                if (targets.isEmpty())
                    throw UsageError{ "hand ik needs --targets T.json" };
                if (args.size() != 1)
                    throw UsageError{ args.isEmpty() ? "a file is missing"
                                                     : "unexpected '" + args.join(' ').toStdString() + "'" };
                result = handIk(
                    model::loadHand(args.first().toStdString(), packagePathFromEnvironment()), targets, solver, n, s);
            } else {
                result = run(args);
            }
            printJson(result);
            return 0;
        },
        usageOf(arguments.first().toStdString()));
}

void printJson(const QJsonObject &result)
{
    std::cout << QJsonDocument(result).toJson(QJsonDocument::Indented).toStdString();
}

int reportCommand(const std::function<int()> &work, const std::string &usage)
{
    try {
        return work();
    } catch (const UsageError &e) {
        std::cerr << "graspwright: " << e.message << "\n" << usage << std::endl;
        return 2;
    } catch (const Failure &e) {
        std::cerr << "graspwright: " << e.message << std::endl;
        return 1;
    } catch (const std::exception &e) {
        std::cerr << "graspwright: " << e.what() << std::endl;
        return 1;
    }
}

} // namespace gw::app
