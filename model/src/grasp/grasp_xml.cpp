#include "model/grasp/grasp_xml.h"

#include "io/xml_values.h"
#include "model/core/atomic_file.h"
#include "model/core/errors.h"
#include "model/kinematics/pose.h"

#include <sstream>

namespace gw::model {

namespace {

[[noreturn]] void fail(const std::string &file, const XmlElement &e, const std::string &sentence)
{
    throw LoadError(file, e.line, e.column, sentence);
}

void readJoint(const XmlElement &c, const std::string &file, JointValues &joints)
{
    const std::string &name = *c.attribute("name");
    if (!joints.emplace(name, std::stod(*c.attribute("value"))).second)
        fail(file, c, "joint '" + name + "' is given twice.");
}

std::string text(const std::string *s)
{
    return s ? *s : std::string();
}

/// `path` as a file in `folder` names it: relative where it can be, with forward slashes.
std::string reference(const std::filesystem::path &path, const std::filesystem::path &folder)
{
    const std::filesystem::path absolute = std::filesystem::absolute(path).lexically_normal();
    const std::filesystem::path relative = absolute.lexically_relative(folder);
    return (relative.empty() ? absolute : relative).generic_string();
}

void writeJoints(XmlWriter &w, const JointValues &joints)
{
    for (const auto &[name, value] : joints) {
        w.startElement("joint");
        w.attribute("name", name);
        w.attribute("value", value);
        w.endElement();
    }
}

void optionalAttribute(XmlWriter &w, std::string_view name, const std::string &value)
{
    if (!value.empty())
        w.attribute(name, value);
}

} // namespace

Eigen::Isometry3d readPlacement(const XmlElement &e, const std::string &file)
{
    const std::string *rpy = e.attribute("rpy");
    const std::string *rotation = e.attribute("rotation");
    if (rpy && rotation)
        fail(file, e, "<" + e.name + "> gives both rpy and rotation; give one.");
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = xml::vector3(e.attribute("xyz"));
    if (rpy)
        pose.linear() = rotationFromRpy(xml::vector3(rpy));
    if (rotation) {
        std::istringstream in(*rotation);
        Eigen::Matrix3d r;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                in >> r(i, j);
        if ((r * r.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 || r.determinant() < 0)
            fail(file, e, "<" + e.name + "> has a rotation that is not a rotation matrix.");
        pose.linear() = r;
    }
    return pose;
}

void writePlacement(XmlWriter &w, const Eigen::Isometry3d &pose)
{
    const Eigen::Vector3d xyz = pose.translation();
    if (!xyz.isZero(0.0))
        w.attribute("xyz", xyz);
    const Eigen::Matrix3d r = pose.linear();
    if (r == Eigen::Matrix3d::Identity())
        return;
    const Eigen::Vector3d rpy = rpyFromRotation(r);
    if (rotationFromRpy(rpy) == r) {
        w.attribute("rpy", rpy);
        return;
    }
    std::string s;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            if (!s.empty())
                s += ' ';
            s += XmlWriter::number(r(i, j));
        }
    w.attribute("rotation", s);
}

StudyRecord readStudy(const XmlElement &e, const std::string &file)
{
    StudyRecord s;
    s.name = text(e.attribute("name"));
    if (const std::string *k = e.attribute("kind"))
        s.kind = *k;
    s.time = text(e.attribute("time"));
    s.handFollows = xml::boolean(e.attribute("handFollows"), false);
    s.palmOffset = xml::number(e.attribute("palmOffset"), 0.0);
    s.passed = std::stoi(*e.attribute("passed"));
    s.low = xml::number(e.attribute("low"), 0.0);
    s.high = xml::number(e.attribute("high"), 1.0);
    int held = 0;
    for (const XmlElement &t : e.children) {
        StudyTrialRecord r;
        r.offset = xml::vector3(t.attribute("offset"));
        r.angle = xml::number(t.attribute("angle"), 0.0);
        if (t.attribute("axis"))
            r.axis = xml::vector3(t.attribute("axis"));
        r.frictionScale = xml::number(t.attribute("friction"), 1.0);
        r.massScale = xml::number(t.attribute("mass"), 1.0);
        r.passed = xml::boolean(t.attribute("passed"), false);
        r.maxTranslation = xml::number(t.attribute("maxTranslation"), 0.0);
        r.maxRotation = xml::number(t.attribute("maxRotation"), 0.0);
        r.reason = text(t.attribute("reason"));
        held += r.passed;
        s.trials.push_back(std::move(r));
    }
    if (held != s.passed)
        fail(file, e,
            "study '" + s.name + "' says " + std::to_string(s.passed) + " trials passed, its trials say "
                + std::to_string(held));
    if (s.low > s.high)
        fail(file, e, "study '" + s.name + "' has its interval's low above its high");
    return s;
}

/// A verdict's attributes, as a study's trial and a direction of gravity keep them.
void writeVerdict(XmlWriter &w, bool passed, double maxTranslation, double maxRotation, const std::string &reason)
{
    w.attribute("passed", passed ? "true" : "false");
    w.attribute("maxTranslation", maxTranslation);
    w.attribute("maxRotation", maxRotation);
    optionalAttribute(w, "reason", reason);
}

void writeStudy(XmlWriter &w, const StudyRecord &s)
{
    w.startElement("study");
    w.attribute("name", s.name);
    w.attribute("kind", s.kind);
    optionalAttribute(w, "time", s.time);
    w.attribute("handFollows", s.handFollows ? "true" : "false");
    w.attribute("palmOffset", s.palmOffset);
    w.attribute("passed", std::to_string(s.passed));
    w.attribute("low", s.low);
    w.attribute("high", s.high);
    for (const StudyTrialRecord &t : s.trials) {
        w.startElement("trial");
        w.attribute("offset", t.offset);
        w.attribute("angle", t.angle);
        if (t.axis != Eigen::Vector3d::UnitZ())
            w.attribute("axis", t.axis);
        if (t.frictionScale != 1.0)
            w.attribute("friction", t.frictionScale);
        if (t.massScale != 1.0)
            w.attribute("mass", t.massScale);
        writeVerdict(w, t.passed, t.maxTranslation, t.maxRotation, t.reason);
        w.endElement();
    }
    w.endElement();
}

Grasp readGrasp(const XmlElement &e, const std::string &file)
{
    Grasp g;
    g.name = text(e.attribute("name"));
    g.type = e.attribute("type") ? *e.attribute("type") : "fingertip";
    g.hand = text(e.attribute("hand"));
    g.preshape = text(e.attribute("preshape"));
    g.algorithm.clear();
    g.provenance.method.clear();
    for (const XmlElement &c : e.children) {
        if (c.name == "wrist")
            g.wrist = readPlacement(c, file);
        else if (c.name == "joint")
            readJoint(c, file, g.joints);
        else if (c.name == "path") {
            for (const XmlElement &p : c.children) {
                GraspWaypoint w;
                w.phase = *p.attribute("phase");
                w.time = std::stod(*p.attribute("time"));
                if (!g.path.empty() && w.time < g.path.back().time)
                    fail(file, p,
                        "waypoint '" + w.phase + "' comes before the one above it (time " + *p.attribute("time")
                            + " s); times must not decrease.");
                for (const XmlElement &q : p.children) {
                    if (q.name == "wrist")
                        w.wrist = readPlacement(q, file);
                    else
                        readJoint(q, file, w.joints);
                }
                g.path.push_back(std::move(w));
            }
        } else if (c.name == "contact") {
            GraspContact k;
            k.finger = *c.attribute("finger");
            k.link = text(c.attribute("link"));
            k.point = xml::vector3(c.attribute("xyz"));
            k.normal = xml::vector3(c.attribute("normal"));
            k.force = xml::number(c.attribute("force"), 2.0);
            k.active = xml::boolean(c.attribute("active"), true);
            if (c.attribute("applied"))
                k.appliedForce = xml::vector3(c.attribute("applied"));
            g.contacts.push_back(std::move(k));
        } else if (c.name == "algorithm") {
            g.algorithm = *c.attribute("name");
            for (const XmlElement &p : c.children)
                if (!g.parameters.emplace(*p.attribute("name"), *p.attribute("value")).second)
                    fail(file, p, "parameter '" + *p.attribute("name") + "' is given twice.");
        } else if (c.name == "quality") {
            GraspQualityRecord q;
            q.forceClosure = xml::boolean(c.attribute("forceClosure"), false);
            q.epsilonL1 = xml::number(c.attribute("epsilonL1"), 0.0);
            q.volumeL1 = xml::number(c.attribute("volumeL1"), 0.0);
            if (c.attribute("epsilonLinf"))
                q.epsilonLinf = std::stod(*c.attribute("epsilonLinf"));
            q.graspMatrixRank = std::stoi(*c.attribute("rank"));
            q.friction = xml::number(c.attribute("friction"), 0.5);
            q.coneEdges = std::stoi(*c.attribute("coneEdges"));
            g.quality = q;
        } else if (c.name == "validation") {
            ValidationRecord v;
            v.passed = xml::boolean(c.attribute("passed"), false);
            v.reason = text(c.attribute("reason"));
            v.translationTolerance = xml::number(c.attribute("translationTolerance"), 0.0);
            v.rotationTolerance = xml::number(c.attribute("rotationTolerance"), 0.0);
            v.shakeAcceleration = xml::number(c.attribute("shakeAcceleration"), 0.0);
            v.duration = xml::number(c.attribute("duration"), 0.0);
            v.maxTranslation = xml::number(c.attribute("maxTranslation"), 0.0);
            v.maxRotation = xml::number(c.attribute("maxRotation"), 0.0);
            v.gravity = c.attribute("gravity") ? *c.attribute("gravity") : ValidationRecord{}.gravity;
            for (const XmlElement &d : c.children) {
                if (d.name == "study")
                    v.studies.push_back(readStudy(d, file));
                else if (d.name == "direction")
                    v.directions.push_back({ *d.attribute("name"), xml::boolean(d.attribute("passed"), false),
                        xml::number(d.attribute("maxTranslation"), 0.0), xml::number(d.attribute("maxRotation"), 0.0),
                        text(d.attribute("reason")) });
                else
                    v.drift.push_back({ xml::number(d.attribute("time"), 0.0),
                        xml::number(d.attribute("translation"), 0.0), xml::number(d.attribute("rotation"), 0.0) });
            }
            g.validation = std::move(v);
        } else if (c.name == "provenance") {
            g.provenance.author = text(c.attribute("author"));
            g.provenance.time = text(c.attribute("time"));
            g.provenance.method = *c.attribute("method");
            g.provenance.note = text(c.attribute("note"));
        }
    }
    if (g.algorithm.empty())
        g.algorithm = Grasp{}.algorithm;
    if (g.provenance.method.empty())
        g.provenance.method = Provenance{}.method;
    return g;
}

/// The grasp's element; a standalone file's also names its hand and object (relative to `folder`).
static void writeGraspElement(
    XmlWriter &w, const Grasp &g, bool standalone, const GraspFile *file, const std::filesystem::path &folder)
{
    w.startElement("grasp");
    if (standalone) {
        w.attribute("xmlns", kXmlNamespace);
        w.attribute("version", kGraspFormatVersion);
    }
    optionalAttribute(w, "name", g.name);
    w.attribute("type", g.type);
    optionalAttribute(w, "hand", g.hand);
    optionalAttribute(w, "preshape", g.preshape);
    if (file)
        for (const auto &[name, path] : { std::pair{ "hand", &file->hand }, std::pair{ "object", &file->object } })
            if (!path->empty()) {
                w.startElement(name);
                w.attribute("href", reference(*path, folder));
                w.endElement();
            }
    if (g.wrist.matrix() != Eigen::Matrix4d::Identity()) {
        w.startElement("wrist");
        writePlacement(w, g.wrist);
        w.endElement();
    }
    writeJoints(w, g.joints);
    if (!g.path.empty()) {
        w.startElement("path");
        for (const GraspWaypoint &p : g.path) {
            w.startElement("waypoint");
            w.attribute("phase", p.phase);
            w.attribute("time", p.time);
            if (p.wrist.matrix() != Eigen::Matrix4d::Identity()) {
                w.startElement("wrist");
                writePlacement(w, p.wrist);
                w.endElement();
            }
            writeJoints(w, p.joints);
            w.endElement();
        }
        w.endElement();
    }
    for (const GraspContact &c : g.contacts) {
        w.startElement("contact");
        w.attribute("finger", c.finger);
        optionalAttribute(w, "link", c.link);
        w.attribute("xyz", c.point);
        w.attribute("normal", c.normal);
        w.attribute("force", c.force);
        w.attribute("active", c.active ? "true" : "false");
        if (c.appliedForce)
            w.attribute("applied", *c.appliedForce);
        w.endElement();
    }
    w.startElement("algorithm");
    w.attribute("name", g.algorithm);
    for (const auto &[name, value] : g.parameters) {
        w.startElement("parameter");
        w.attribute("name", name);
        w.attribute("value", value);
        w.endElement();
    }
    w.endElement();
    if (g.quality) {
        const GraspQualityRecord &q = *g.quality;
        w.startElement("quality");
        w.attribute("forceClosure", q.forceClosure ? "true" : "false");
        w.attribute("epsilonL1", q.epsilonL1);
        w.attribute("volumeL1", q.volumeL1);
        if (q.epsilonLinf)
            w.attribute("epsilonLinf", *q.epsilonLinf);
        w.attribute("rank", std::to_string(q.graspMatrixRank));
        w.attribute("friction", q.friction);
        w.attribute("coneEdges", std::to_string(q.coneEdges));
        w.endElement();
    }
    if (g.validation) {
        const ValidationRecord &v = *g.validation;
        w.startElement("validation");
        w.attribute("passed", v.passed ? "true" : "false");
        optionalAttribute(w, "reason", v.reason);
        w.attribute("translationTolerance", v.translationTolerance);
        w.attribute("rotationTolerance", v.rotationTolerance);
        w.attribute("shakeAcceleration", v.shakeAcceleration);
        w.attribute("duration", v.duration);
        w.attribute("maxTranslation", v.maxTranslation);
        w.attribute("maxRotation", v.maxRotation);
        w.attribute("gravity", v.gravity);
        for (const GravityVerdict &d : v.directions) {
            w.startElement("direction");
            w.attribute("name", d.direction);
            writeVerdict(w, d.passed, d.maxTranslation, d.maxRotation, d.reason);
            w.endElement();
        }
        for (const DriftSample &d : v.drift) {
            w.startElement("drift");
            w.attribute("time", d.time);
            w.attribute("translation", d.translation);
            w.attribute("rotation", d.rotation);
            w.endElement();
        }
        for (const StudyRecord &s : v.studies)
            writeStudy(w, s);
        w.endElement();
    }
    w.startElement("provenance");
    optionalAttribute(w, "author", g.provenance.author);
    optionalAttribute(w, "time", g.provenance.time);
    w.attribute("method", g.provenance.method);
    optionalAttribute(w, "note", g.provenance.note);
    w.endElement();
    w.endElement();
}

void writeGrasp(XmlWriter &w, const Grasp &g, bool standalone)
{
    writeGraspElement(w, g, standalone, nullptr, {});
}

GraspFile loadGraspFile(const std::filesystem::path &file)
{
    const XmlElement root = readXmlFile(file);
    if (root.name != "grasp")
        throw LoadError(
            file.string(), root.line, root.column, "expected a <grasp> document, found <" + root.name + ">.");
    GraspFile out;
    out.grasp = readGrasp(root, file.string());
    const std::filesystem::path folder = std::filesystem::absolute(file).parent_path();
    for (const XmlElement &c : root.children)
        if (c.name == "hand" || c.name == "object")
            (c.name == "hand" ? out.hand : out.object) = (folder / *c.attribute("href")).lexically_normal();
    return out;
}

Grasp loadGrasp(const std::filesystem::path &file)
{
    return loadGraspFile(file).grasp;
}

std::string writeGraspFile(const GraspFile &file, const std::filesystem::path &folder)
{
    XmlWriter w;
    writeGraspElement(w, file.grasp, true, &file, folder);
    return w.finish();
}

std::string writeGraspFile(const Grasp &grasp)
{
    return writeGraspFile(GraspFile{ grasp, {}, {} }, {});
}

void saveGraspFile(const GraspFile &grasp, const std::filesystem::path &file)
{
    std::string text;
    try {
        text = writeGraspFile(grasp, std::filesystem::absolute(file).lexically_normal().parent_path());
    } catch (const std::invalid_argument &e) {
        throw SaveError(file.string() + ": " + e.what());
    }
    writeFileAtomically(file, text);
}

void saveGrasp(const Grasp &grasp, const std::filesystem::path &file)
{
    saveGraspFile(GraspFile{ grasp, {}, {} }, file);
}

} // namespace gw::model
