// moveit_msgs/Grasp as YAML, in the layout `ros2 topic echo` prints (block style, fields in the
// message's order, each message ended by "---"): the preshape as pre_grasp_posture, the touch and
// squeeze as grasp_posture, the end effector's parent link as grasp_pose in the object's frame.
#include "exchange/exchange_private.h"

#include "core/text_file.h"
#include "model/bodies/hand.h"
#include "model/core/errors.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <sstream>

namespace gw::model::exchange {

namespace {

using detail::number;

/// A scalar as PyYAML prints it: plain when it cannot be read as anything else, else quoted.
std::string text(const std::string &s)
{
    if (s.empty())
        return "''";
    bool plain = (std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_' || s[0] == '/') && s.back() != ' ';
    for (char c : s)
        plain = plain
            && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '/' || c == '.' || c == '-'
                || c == ' ');
    plain = plain && s.find("  ") == std::string::npos;
    for (const char *word : { "true", "false", "yes", "no", "null", "on", "off", "y", "n" })
        plain = plain && s != word;
    if (plain)
        return s;
    std::string out = "'";
    for (char c : s)
        out += c == '\'' ? std::string("''") : std::string(1, c);
    return out + "'";
}

/// Lines at an indentation, PyYAML's: sequences are not indented under their key.
class Emitter {
public:
    void line(int indent, const std::string &s) { m_out << std::string(std::size_t(indent), ' ') << s << '\n'; }
    void header(int indent, const std::string &frame)
    {
        line(indent, "header:");
        line(indent + 2, "stamp:");
        line(indent + 4, "sec: 0");
        line(indent + 4, "nanosec: 0");
        line(indent + 2, "frame_id: " + text(frame));
    }
    void numbers(int indent, const std::string &key, const std::vector<double> &values)
    {
        if (values.empty())
            return line(indent, key + ": []");
        line(indent, key + ":");
        for (double v : values)
            line(indent, "- " + number(v));
    }
    void trajectory(int indent, const std::string &key, const std::vector<std::string> &names,
        const std::vector<GraspWaypoint> &points, const JointValues &fallback)
    {
        line(indent, key + ":");
        header(indent + 2, "");
        if (names.empty())
            line(indent + 2, "joint_names: []");
        else {
            line(indent + 2, "joint_names:");
            for (const std::string &n : names)
                line(indent + 2, "- " + text(n));
        }
        if (points.empty())
            return line(indent + 2, "points: []");
        line(indent + 2, "points:");
        for (const GraspWaypoint &p : points) {
            const std::vector<double> q = detail::postureValues(names, p.joints, fallback);
            if (q.empty())
                line(indent + 2, "- positions: []");
            else {
                line(indent + 2, "- positions:");
                for (double v : q)
                    line(indent + 4, "- " + number(v));
            }
            for (const char *empty : { "velocities", "accelerations", "effort" })
                line(indent + 4, std::string(empty) + ": []");
            const double seconds = std::floor(p.time);
            line(indent + 4, "time_from_start:");
            line(indent + 6, "sec: " + std::to_string(static_cast<long long>(seconds)));
            line(indent + 6,
                "nanosec: " + std::to_string(static_cast<long long>(std::llround((p.time - seconds) * 1e9))));
        }
    }
    void translation(
        int indent, const std::string &key, const std::string &frame, const Eigen::Vector3d &direction, double distance)
    {
        line(indent, key + ":");
        line(indent + 2, "direction:");
        header(indent + 4, frame);
        line(indent + 4, "vector:");
        line(indent + 6, "x: " + number(direction.x()));
        line(indent + 6, "y: " + number(direction.y()));
        line(indent + 6, "z: " + number(direction.z()));
        line(indent + 2, "desired_distance: " + number(float(distance)));
        line(indent + 2, "min_distance: " + number(float(distance)));
    }
    std::string str() const { return m_out.str(); }

private:
    std::ostringstream m_out;
};

/// The approach: from the "approach" waypoint's wrist to the preshape's, in the parent link's
/// frame at the preshape; zero when the grasp has no approach.
std::pair<Eigen::Vector3d, double> approachOf(const Grasp &g, const Eigen::Isometry3d &parentInObject)
{
    const GraspWaypoint *from = detail::waypoint(g, "approach");
    const GraspWaypoint *to = detail::waypoint(g, "preshape");
    const Eigen::Vector3d end = to ? to->wrist.translation() : g.wrist.translation();
    if (!from || (end - from->wrist.translation()).norm() < 1e-9)
        return { Eigen::Vector3d::Zero(), 0.0 };
    const Eigen::Vector3d d = end - from->wrist.translation();
    return { parentInObject.linear().transpose() * d.normalized(), d.norm() };
}

} // namespace

std::string writeMoveIt(const std::vector<ObjectGrasps> &objects, const ExchangeHand &hand)
{
    const Hand &h = *hand.hand;
    const std::vector<std::string> names = postureJoints(h);
    const std::string parent = detail::parentLinkName(hand);
    Emitter e;
    for (const ObjectGrasps &o : objects)
        for (const Grasp &g : o.grasps) {
            const JointValues pre = detail::preshapeJoints(g, h);
            const Eigen::Isometry3d pose = g.wrist * detail::parentInRoot(hand, pre);
            e.line(0, "id: " + text(o.object + "/" + g.name));
            GraspWaypoint preshape{ "preshape", 0.0, pre, g.wrist };
            if (const GraspWaypoint *w = detail::waypoint(g, "preshape"))
                preshape.time = w->time;
            e.trajectory(0, "pre_grasp_posture", names, { preshape }, pre);
            e.trajectory(0, "grasp_posture", names, detail::closingPostures(g), pre);
            e.line(0, "grasp_pose:");
            e.header(2, o.object);
            const Eigen::Quaterniond r(pose.linear());
            e.line(2, "pose:");
            e.line(4, "position:");
            e.line(6, "x: " + number(pose.translation().x()));
            e.line(6, "y: " + number(pose.translation().y()));
            e.line(6, "z: " + number(pose.translation().z()));
            e.line(4, "orientation:");
            e.line(6, "x: " + number(r.x()));
            e.line(6, "y: " + number(r.y()));
            e.line(6, "z: " + number(r.z()));
            e.line(6, "w: " + number(r.w()));
            e.line(0, "grasp_quality: " + number(g.quality ? g.quality->epsilonL1 : 0.0));
            const auto [direction, distance] = approachOf(g, pose);
            e.translation(0, "pre_grasp_approach", parent, direction, distance);
            // Back the way it came, as far: a grasp holds no retreat of its own.
            e.translation(0, "post_grasp_retreat", parent, -direction, distance);
            e.translation(0, "post_place_retreat", parent, -direction, distance);
            double maxForce = 0;
            for (const GraspContact &c : g.contacts)
                maxForce = std::max(maxForce, c.force);
            if (g.contacts.empty())
                if (const auto it = g.parameters.find("max_contact_force"); it != g.parameters.end())
                    maxForce = std::strtod(it->second.c_str(), nullptr);
            e.line(0, "max_contact_force: " + number(float(maxForce)));
            e.line(0, "allowed_touch_objects:");
            e.line(0, "- " + text(o.object));
            e.line(0, "---");
        }
    return e.str();
}

namespace {

/// A node that must be there, or the file's line and column with the field's name.
class Reader {
public:
    explicit Reader(std::string file)
        : m_file(std::move(file))
    {
    }
    YAML::Node at(const YAML::Node &map, const char *key) const
    {
        if (!map.IsMap())
            fail(map, "a map was expected here.");
        const YAML::Node n = map[key];
        if (!n)
            fail(map, std::string("the field '") + key + "' is missing.");
        return n;
    }
    double real(const YAML::Node &map, const char *key) const
    {
        const YAML::Node n = at(map, key);
        try {
            const double v = n.as<double>();
            if (std::isfinite(v))
                return v;
        } catch (const YAML::Exception &) {
        }
        fail(n, std::string("'") + key + "' is not a finite number.");
    }
    std::string string(const YAML::Node &map, const char *key) const
    {
        const YAML::Node n = at(map, key);
        if (!n.IsScalar())
            fail(n, std::string("'") + key + "' is not a string.");
        return n.as<std::string>();
    }
    [[noreturn]] void fail(const YAML::Node &n, const std::string &sentence) const
    {
        const YAML::Mark m = n.Mark();
        throw LoadError(m_file, m.line + 1, m.column + 1, sentence);
    }

private:
    std::string m_file;
};

/// Throws LoadError at the first character YAML does not allow: a C0 control but tab, line feed
/// and carriage return, or bytes that are no UTF-8 (an overlong form, a surrogate, past U+10FFFF).
void checkYamlText(const std::string &text, const std::string &file)
{
    int line = 1, column = 1;
    for (std::size_t i = 0; i < text.size();) {
        const auto u = static_cast<unsigned char>(text[i]);
        std::size_t length = u < 0x80 ? 1 : (u >> 5) == 6 ? 2 : (u >> 4) == 14 ? 3 : (u >> 3) == 30 ? 4 : 0;
        char32_t code = length == 1 ? u : length == 2 ? u & 0x1f : length == 3 ? u & 0x0f : u & 0x07;
        for (std::size_t k = 1; k < length; ++k) {
            const auto c = i + k < text.size() ? static_cast<unsigned char>(text[i + k]) : 0;
            if ((c >> 6) != 2)
                length = 0;
            code = (code << 6) | (c & 0x3f);
        }
        const char32_t least[] = { 0, 0, 0x80, 0x800, 0x10000 };
        if (length == 0 || code < least[length] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF))
            throw LoadError(file, line, column, "bytes that are no UTF-8, which YAML needs.");
        if (code < 0x20 && code != '\t' && code != '\n' && code != '\r') {
            char hex[8];
            std::snprintf(hex, sizeof hex, "0x%02x", unsigned(code));
            throw LoadError(
                file, line, column, std::string("a control character (") + hex + "), which YAML does not allow.");
        }
        column = code == '\n' ? 1 : column + 1;
        line += code == '\n';
        i += length;
    }
}

/// A JointTrajectory's points as waypoints of `phases` (the last repeats), their joints checked.
std::vector<GraspWaypoint> readTrajectory(const Reader &r, const YAML::Node &msg, const char *key, const Hand &hand)
{
    const YAML::Node t = r.at(msg, key);
    const YAML::Node names = r.at(t, "joint_names");
    const YAML::Node points = r.at(t, "points");
    if (!names.IsSequence() || !points.IsSequence())
        r.fail(t, std::string(key) + ": joint_names and points are lists.");
    std::vector<std::string> joints;
    for (const YAML::Node &n : names) {
        const std::string name = n.as<std::string>();
        const int j = hand.model->jointIndex(name);
        if (j < 0 || hand.model->joints()[j].qSize != 1)
            r.fail(n, "joint '" + name + "' is no joint of hand '" + hand.name + "' that moves.");
        joints.push_back(name);
    }
    std::vector<GraspWaypoint> out;
    for (const YAML::Node &p : points) {
        const YAML::Node positions = r.at(p, "positions");
        if (!positions.IsSequence() || positions.size() != joints.size())
            r.fail(p,
                std::string(key) + ": a point has " + std::to_string(positions.size()) + " positions for "
                    + std::to_string(joints.size()) + " joints.");
        GraspWaypoint w;
        for (std::size_t i = 0; i < joints.size(); ++i) {
            const double v = positions[i].as<double>();
            if (!std::isfinite(v))
                r.fail(positions[i], "a joint position is not finite.");
            w.joints[joints[i]] = v;
        }
        const YAML::Node time = r.at(p, "time_from_start");
        w.time = r.real(time, "sec") + r.real(time, "nanosec") * 1e-9;
        out.push_back(std::move(w));
    }
    return out;
}

} // namespace

std::vector<ObjectGrasps> readMoveIt(const std::filesystem::path &file, const ExchangeHand &hand)
{
    const Hand &h = *hand.hand;
    const Reader r(file.string());
    std::vector<YAML::Node> messages;
    // Read within the limits, and checked for what YAML does not allow (yaml-cpp 0.7 loops for
    // ever on some inputs with a NUL byte or bytes that are no UTF-8: found by fuzz_exchange).
    const std::string text = readTextFile(file);
    checkYamlText(text, file.string());
    try {
        for (const YAML::Node &doc : YAML::LoadAll(text)) {
            if (doc.IsSequence())
                for (const YAML::Node &m : doc)
                    messages.push_back(m);
            else if (doc.IsMap())
                messages.push_back(doc);
        }
    } catch (const YAML::Exception &e) {
        throw LoadError(file.string(), e.mark.line + 1, e.mark.column + 1, e.msg + ".");
    }
    if (messages.empty())
        throw LoadError(file.string(), 1, 1, "no moveit_msgs/Grasp in the file.");
    std::vector<ObjectGrasps> out;
    for (const YAML::Node &m : messages) {
        const YAML::Node stamped = r.at(m, "grasp_pose");
        const std::string object = r.string(r.at(stamped, "header"), "frame_id");
        const YAML::Node pose = r.at(stamped, "pose");
        const YAML::Node p = r.at(pose, "position"), q = r.at(pose, "orientation");
        Eigen::Isometry3d parent = Eigen::Isometry3d::Identity();
        parent.translation() = Eigen::Vector3d(r.real(p, "x"), r.real(p, "y"), r.real(p, "z"));
        const Eigen::Quaterniond rotation(r.real(q, "w"), r.real(q, "x"), r.real(q, "y"), r.real(q, "z"));
        if (std::abs(rotation.norm() - 1.0) > 1e-6)
            r.fail(q, "the orientation is not a unit quaternion.");
        parent.linear() = rotation.normalized().toRotationMatrix();

        Grasp g;
        g.hand = h.name;
        g.name = r.string(m, "id");
        if (g.name.rfind(object + "/", 0) == 0)
            g.name = g.name.substr(object.size() + 1);
        const std::vector<GraspWaypoint> pre = readTrajectory(r, m, "pre_grasp_posture", h);
        std::vector<GraspWaypoint> closing = readTrajectory(r, m, "grasp_posture", h);
        if (pre.size() != 1 || closing.empty())
            r.fail(m, "a grasp needs one point of pre_grasp_posture and at least one of grasp_posture.");
        g.wrist = parent * detail::parentInRoot(hand, pre.front().joints).inverse();
        g.preshape = detail::matchingGroupState(hand, pre.front().joints);

        const YAML::Node approach = r.at(m, "pre_grasp_approach");
        const double distance = r.real(approach, "desired_distance");
        const YAML::Node v = r.at(r.at(approach, "direction"), "vector");
        const Eigen::Vector3d direction(r.real(v, "x"), r.real(v, "y"), r.real(v, "z"));
        if (distance > 0 && direction.norm() > 0) {
            Eigen::Isometry3d from = g.wrist;
            from.translation() -= parent.linear() * direction.normalized() * distance;
            g.path.push_back({ "approach", 0.0, pre.front().joints, from });
        }
        g.path.push_back({ "preshape", pre.front().time, pre.front().joints, g.wrist });
        for (std::size_t i = 0; i < closing.size(); ++i) {
            closing[i].phase = closing.size() == 1 ? "close" : i == 0 ? "grasp" : "squeeze";
            closing[i].wrist = g.wrist;
            g.path.push_back(closing[i]);
        }
        g.joints = closing.back().joints;
        if (const double quality = r.real(m, "grasp_quality"); quality > 0) {
            g.quality = GraspQualityRecord{};
            g.quality->forceClosure = true;
            g.quality->epsilonL1 = quality;
            g.quality->graspMatrixRank = 6;
        }
        if (const double force = r.real(m, "max_contact_force"); force > 0)
            g.parameters["max_contact_force"] = detail::number(float(force));
        g.provenance.method = "imported";
        g.provenance.note = "moveit_msgs/Grasp from " + file.filename().string();

        auto it = std::find_if(out.begin(), out.end(), [&](const ObjectGrasps &o) { return o.object == object; });
        if (it == out.end())
            it = out.insert(out.end(), ObjectGrasps{ object, {}, 1.0, std::nullopt, {} });
        it->grasps.push_back(std::move(g));
    }
    return out;
}

} // namespace gw::model::exchange
