// Simox's ManipulationObject with a GraspSet: per grasp the object's pose in the end effector's
// frame (Simox's "poseTcp", millimetres) and the hand's joints as a Configuration, as Simox's own
// writer lays them out (single quotes, tabs).
#include "exchange/exchange_private.h"

#include "model/bodies/hand.h"
#include "model/core/errors.h"
#include "model/io/xml_document.h"
#include "model/io/xml_writer.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace gw::model::exchange {

namespace {

/// Text for a single-quoted attribute, as Simox writes them.
std::string quoted(const std::string &s)
{
    std::string out;
    for (char c : XmlWriter::escape(s))
        out += c == '\'' ? std::string("&apos;") : std::string(1, c);
    return out;
}

std::string full(double v)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", v);
    return buffer;
}

std::string lower(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

/// An attribute by name in any case, as Simox matches them.
const std::string *attribute(const XmlElement &e, std::string_view key)
{
    for (const auto &[k, v] : e.attributes)
        if (lower(k) == lower(std::string(key)))
            return &v;
    return nullptr;
}

double real(const XmlElement &e, std::string_view key, const std::string &file, double otherwise)
{
    const std::string *s = attribute(e, key);
    if (!s)
        return otherwise;
    double v = 0;
    const auto [end, ec] = std::from_chars(s->data(), s->data() + s->size(), v);
    if (ec != std::errc() || end != s->data() + s->size() || !std::isfinite(v))
        throw LoadError(file, e.line, e.column, std::string(key) + "='" + *s + "' is not a finite number.");
    return v;
}

/// Simox's <Transform> of one <Matrix4x4> (translation in millimetres unless it says metres).
Eigen::Isometry3d readTransform(const XmlElement &t, const std::string &file)
{
    const XmlElement *m = nullptr;
    for (const XmlElement &c : t.children)
        if (lower(c.name) == "matrix4x4")
            m = &c;
    if (!m)
        throw LoadError(file, t.line, t.column, "a grasp's <Transform> needs a <Matrix4x4>.");
    Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();
    for (const XmlElement &row : m->children)
        for (int r = 0; r < 4; ++r)
            if (const std::string name = lower(row.name);
                name.size() == 4 && name.rfind("row", 0) == 0 && name[3] == char('1' + r))
                for (int c = 0; c < 4; ++c) {
                    const char key[3] = { 'c', char('1' + c), '\0' };
                    matrix(r, c) = real(row, key, file, matrix(r, c));
                }
    double scale = 0.001; // millimetres
    for (const char *key : { "units", "unit", "unitsLength" })
        if (const std::string *u = attribute(*m, key);
            u && (lower(*u) == "m" || lower(*u) == "meter" || lower(*u) == "metre"))
            scale = 1.0;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = matrix.topLeftCorner<3, 3>();
    pose.translation() = matrix.topRightCorner<3, 1>() * scale;
    if (!(pose.linear() * pose.linear().transpose()).isApprox(Eigen::Matrix3d::Identity(), 1e-5))
        throw LoadError(file, m->line, m->column, "the grasp's rotation is not orthonormal.");
    return pose;
}

} // namespace

std::string writeSimox(const ObjectGrasps &object, const ExchangeHand &hand)
{
    const Hand &h = *hand.hand;
    const std::vector<std::string> names = postureJoints(h);
    const std::string eef = hand.endEffector ? hand.endEffector->name : h.name;
    std::ostringstream out;
    out << "<?xml version='1.0' encoding='UTF-8'?>\n";
    out << "<ManipulationObject name='" << quoted(object.object) << "'>\n";
    if (!object.objectFile.empty()) {
        out << "\t<Visualization>\n\t\t<File>" << quoted(object.objectFile.string()) << "</File>\n\t</Visualization>\n";
        out << "\t<CollisionModel>\n\t\t<File>" << quoted(object.objectFile.string())
            << "</File>\n\t</CollisionModel>\n";
    }
    out << "\t<GraspSet name='Graspwright' RobotType='" << quoted(h.name) << "' EndEffector='" << quoted(eef) << "'>\n";
    for (const Grasp &g : object.grasps) {
        // The object in the end effector's frame, millimetres.
        const Eigen::Isometry3d tcp = g.wrist * detail::parentInRoot(hand, detail::closingPostures(g).back().joints);
        Eigen::Matrix4d m = tcp.inverse().matrix();
        m.topRightCorner<3, 1>() *= 1000.0;
        out << "\t\t<Grasp name='" << quoted(g.name) << "' quality='" << full(g.quality ? g.quality->epsilonL1 : 0.0)
            << "' Creation='Graspwright " << quoted(g.provenance.method) << "'";
        if (!g.preshape.empty())
            out << " Preshape='" << quoted(g.preshape) << "'";
        out << ">\n\t\t\t<Transform>\n\t\t\t\t<Matrix4x4>\n";
        for (int r = 0; r < 4; ++r) {
            out << "\t\t\t\t\t<row" << r + 1;
            for (int c = 0; c < 4; ++c)
                out << " c" << c + 1 << "='" << full(m(r, c)) << "'";
            out << "/>\n";
        }
        out << "\t\t\t\t</Matrix4x4>\n\t\t\t</Transform>\n";
        out << "\t\t\t<Configuration name='" << quoted(g.name) << "'>\n";
        // The hand as it holds the object: the squeeze, the touch, or the closing's target.
        const JointValues held = detail::closingPostures(g).back().joints;
        JointValues sorted;
        for (const std::string &n : names)
            if (const auto it = held.find(n); it != held.end())
                sorted[n] = it->second;
        for (const auto &[n, v] : sorted)
            out << "\t\t\t\t<Node name='" << quoted(n) << "' unit='radian' value='" << full(v) << "'/>\n";
        out << "\t\t\t</Configuration>\n\t\t</Grasp>\n";
    }
    out << "\t</GraspSet>\n</ManipulationObject>\n";
    return out.str();
}

ObjectGrasps readSimox(const std::filesystem::path &path, const ExchangeHand &hand)
{
    const Hand &h = *hand.hand;
    const std::string file = path.string();
    const XmlElement root = readForeignXmlFile(path);
    ObjectGrasps out;
    std::vector<const XmlElement *> sets;
    if (lower(root.name) == "graspset")
        sets.push_back(&root);
    else if (lower(root.name) == "manipulationobject") {
        if (const std::string *n = attribute(root, "name"))
            out.object = *n;
        for (const XmlElement &c : root.children)
            if (lower(c.name) == "graspset")
                sets.push_back(&c);
            else if (lower(c.name) == "visualization")
                for (const XmlElement &f : c.children)
                    if (lower(f.name) == "file" && out.objectFile.empty())
                        out.objectFile = f.text;
    } else
        throw LoadError(file, root.line, root.column,
            "a Simox grasp file's root is <ManipulationObject> or <GraspSet>, not <" + root.name + ">.");
    if (sets.empty())
        throw LoadError(file, root.line, root.column, "the file has no <GraspSet>.");
    for (const XmlElement *set : sets)
        for (const XmlElement &e : set->children) {
            if (lower(e.name) != "grasp")
                throw LoadError(file, e.line, e.column, "a <GraspSet> holds <Grasp> elements, not <" + e.name + ">.");
            Grasp g;
            g.hand = h.name;
            if (const std::string *n = attribute(e, "name"))
                g.name = *n;
            if (const std::string *p = attribute(e, "preshape"))
                g.preshape = *p;
            const XmlElement *transform = nullptr;
            for (const XmlElement &c : e.children)
                if (lower(c.name) == "transform")
                    transform = &c;
                else if (lower(c.name) == "configuration")
                    for (const XmlElement &node : c.children) {
                        const std::string *name = attribute(node, "name");
                        if (lower(node.name) != "node" || !name)
                            continue;
                        const int j = h.model->jointIndex(*name);
                        if (j < 0 || h.model->joints()[j].qSize != 1)
                            throw LoadError(file, node.line, node.column,
                                "joint '" + *name + "' is no joint of hand '" + h.name + "' that moves.");
                        double v = real(node, "value", file, 0.0);
                        if (const std::string *u = attribute(node, "unit"); u && lower(*u).rfind("deg", 0) == 0)
                            v *= M_PI / 180.0;
                        g.joints[*name] = v;
                    }
            if (!transform)
                throw LoadError(file, e.line, e.column, "a <Grasp> needs a <Transform>.");
            const Eigen::Isometry3d tcp = readTransform(*transform, file).inverse();
            g.wrist = tcp * detail::parentInRoot(hand, g.joints).inverse();
            JointValues pre;
            for (const Preshape &p : h.preshapes)
                if (p.name == (g.preshape.empty() ? std::string("open") : g.preshape))
                    pre = p.joints;
            g.path = { { "preshape", 1.0, pre, g.wrist }, { "close", 2.0, g.joints, g.wrist } };
            if (const double q = real(e, "quality", file, 0.0); q > 0) {
                g.quality = GraspQualityRecord{};
                g.quality->forceClosure = true;
                g.quality->epsilonL1 = q;
                g.quality->graspMatrixRank = 6;
            }
            g.provenance.method = "imported";
            g.provenance.note = "Simox GraspSet from " + path.filename().string();
            out.grasps.push_back(std::move(g));
        }
    return out;
}

} // namespace gw::model::exchange
