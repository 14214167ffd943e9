// The exchange formats' shared parts: their names, the SRDF, the postures a grasp gives a robot,
// and the dispatch of export and import to each format.
#include "exchange/exchange_private.h"
#include "exchange/format_writers.h"

#include "model/bodies/hand.h"
#include "model/core/atomic_file.h"
#include "model/core/errors.h"
#include "model/io/xml_document.h"
#include "model/kinematics/kinematic_state.h"
#include "model/kinematics/kinematics.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace gw::model::exchange {

namespace {

constexpr std::pair<Format, std::string_view> kNames[] = { { Format::MoveIt, "moveit" }, { Format::Simox, "simox" },
    { Format::DexGraspBench, "dexgraspbench" }, { Format::Acronym, "acronym" } };

std::string required(const XmlElement &e, std::string_view key, const std::filesystem::path &file)
{
    if (const std::string *v = e.attribute(key); v && !v->empty())
        return *v;
    throw LoadError(file.string(), e.line, e.column, "<" + e.name + "> needs a " + std::string(key) + " attribute.");
}

} // namespace

std::string_view formatName(Format format)
{
    for (const auto &[f, name] : kNames)
        if (f == format)
            return name;
    return {};
}

Format formatByName(std::string_view name)
{
    for (const auto &[f, n] : kNames)
        if (n == name)
            return f;
    throw std::invalid_argument(
        "unknown format '" + std::string(name) + "' (the formats: moveit, simox, dexgraspbench, acronym)");
}

std::optional<Format> formatOfFile(const std::filesystem::path &file)
{
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (ext == ".yaml" || ext == ".yml")
        return Format::MoveIt;
    if (ext == ".xml")
        return Format::Simox;
    if (ext == ".npy")
        return Format::DexGraspBench;
    if (ext == ".h5" || ext == ".hdf5")
        return Format::Acronym;
    return std::nullopt;
}

Srdf loadSrdf(const std::filesystem::path &file)
{
    const XmlElement root = readForeignXmlFile(file);
    if (root.name != "robot")
        throw LoadError(
            file.string(), root.line, root.column, "an SRDF's root element is <robot>, not <" + root.name + ">.");
    Srdf srdf;
    srdf.file = file;
    for (const XmlElement &e : root.children) {
        if (e.name == "end_effector") {
            EndEffector ee;
            ee.name = required(e, "name", file);
            ee.group = required(e, "group", file);
            ee.parentLink = required(e, "parent_link", file);
            if (const std::string *g = e.attribute("parent_group"))
                ee.parentGroup = *g;
            srdf.endEffectors.push_back(ee);
        } else if (e.name == "group_state") {
            GroupState s{ required(e, "name", file), required(e, "group", file), {} };
            for (const XmlElement &j : e.children) {
                if (j.name != "joint")
                    continue;
                // A list for a joint of several axes ("0.4 0 -1"); a hand's joints take the first.
                const std::string value = required(j, "value", file);
                const std::size_t first = value.find_first_not_of(" \t\n");
                const std::size_t last = first == std::string::npos ? first : value.find_first_of(" \t\n", first);
                const std::string word = first == std::string::npos ? "" : value.substr(first, last - first);
                double v = 0;
                const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
                if (word.empty() || ec != std::errc() || end != word.data() + word.size() || !std::isfinite(v))
                    throw LoadError(file.string(), j.line, j.column, "joint value '" + value + "' is not a number.");
                s.joints[required(j, "name", file)] = v;
            }
            srdf.groupStates.push_back(std::move(s));
        }
    }
    return srdf;
}

int addSrdfPreshapes(Hand &hand, const Srdf &srdf)
{
    int added = 0;
    for (const GroupState &s : srdf.groupStates) {
        const bool ours = !s.joints.empty() && std::all_of(s.joints.begin(), s.joints.end(), [&](const auto &j) {
            const int i = hand.model->jointIndex(j.first);
            return i >= 0 && hand.model->joints()[i].qSize == 1;
        });
        if (!ours)
            continue;
        auto p = std::find_if(
            hand.preshapes.begin(), hand.preshapes.end(), [&](const Preshape &x) { return x.name == s.name; });
        if (p == hand.preshapes.end())
            p = hand.preshapes.insert(p, Preshape{ s.name, {} });
        p->joints = s.joints;
        ++added;
    }
    return added;
}

std::vector<std::string> postureJoints(const Hand &hand)
{
    const KinematicModel &m = *hand.model;
    const std::vector<int> wrist = wristJoints(hand);
    std::vector<std::string> out;
    for (int j : m.actuatedJoints())
        if (m.joints()[j].qSize == 1 && std::find(wrist.begin(), wrist.end(), j) == wrist.end())
            out.push_back(m.joints()[j].name);
    return out;
}

void exportGrasps(Format format, const std::vector<ObjectGrasps> &objects, const ExchangeHand &hand,
    const std::filesystem::path &file)
{
    if (objects.empty())
        throw std::invalid_argument("there are no grasps to export");
    if (format == Format::DexGraspBench && file.extension() != ".npy") {
        // A folder of one file per grasp, FOLDER/OBJECT/I.npy, as DexGraspBench's evaluation finds them.
        for (const ObjectGrasps &o : objects)
            for (std::size_t i = 0; i < o.grasps.size(); ++i) {
                ObjectGrasps one = o;
                one.grasps = { o.grasps[i] };
                std::error_code ec;
                std::filesystem::create_directories(file / o.object, ec);
                if (ec)
                    throw SaveError(file.string() + ": cannot make the folder: " + ec.message());
                writeFileAtomically(
                    file / o.object / (std::to_string(i) + ".npy"), detail::writeDexGraspBench(one, hand));
            }
        return;
    }
    if (format == Format::Acronym)
        detail::checkTwoJaws(*hand.hand);
    if (format != Format::MoveIt && objects.size() != 1)
        throw std::invalid_argument(std::string(format == Format::Simox ? "a Simox file"
                                            : format == Format::Acronym ? "an ACRONYM file"
                                                                        : "a DexGraspBench .npy file")
            + " holds the grasps of one object: export one entry"
            + (format == Format::DexGraspBench ? ", or into a folder" : ""));
    std::string bytes;
    switch (format) {
    case Format::MoveIt:
        bytes = writeMoveIt(objects, hand);
        break;
    case Format::Simox:
        bytes = writeSimox(objects.front(), hand);
        break;
    case Format::DexGraspBench:
        bytes = detail::writeDexGraspBench(objects.front(), hand);
        break;
    case Format::Acronym:
        detail::writeAcronym(objects.front(), hand, file);
        return;
    }
    writeFileAtomically(file, bytes);
}

std::vector<ObjectGrasps> importGrasps(Format format, const std::filesystem::path &file, const ExchangeHand &hand)
{
    switch (format) {
    case Format::MoveIt:
        return readMoveIt(file, hand);
    case Format::Simox:
        return { readSimox(file, hand) };
    case Format::DexGraspBench:
        return { detail::readDexGraspBench(file, hand) };
    case Format::Acronym:
        return { detail::readAcronym(file, hand) };
    }
    return {};
}

namespace detail {

Eigen::VectorXd configuration(const Hand &hand, const JointValues &joints)
{
    const KinematicModel &m = *hand.model;
    Eigen::VectorXd q = m.neutralConfiguration();
    for (const auto &[name, value] : joints)
        if (const int j = m.jointIndex(name); j >= 0 && m.joints()[j].qSize == 1)
            q[m.joints()[j].qIndex] = value;
    return q;
}

std::string parentLinkName(const ExchangeHand &hand)
{
    return hand.endEffector ? hand.endEffector->parentLink
                            : hand.hand->model->links()[hand.hand->model->rootLink()].name;
}

Eigen::Isometry3d parentInRoot(const ExchangeHand &hand, const JointValues &joints)
{
    const KinematicModel &m = *hand.hand->model;
    const std::string name = parentLinkName(hand);
    const int link = m.linkIndex(name);
    if (link < 0)
        throw std::invalid_argument("the SRDF's end effector '" + hand.endEffector->name + "' has parent link '" + name
            + "', which is no link of hand '" + hand.hand->name + "'");
    KinematicState s(m);
    forwardKinematics(m, s, configuration(*hand.hand, joints));
    return s.linkPoses[std::size_t(link)];
}

const GraspWaypoint *waypoint(const Grasp &grasp, std::string_view phase)
{
    for (const GraspWaypoint &w : grasp.path)
        if (w.phase == phase)
            return &w;
    return nullptr;
}

JointValues preshapeJoints(const Grasp &grasp, const Hand &hand)
{
    if (const GraspWaypoint *w = waypoint(grasp, "preshape"))
        return w->joints;
    for (const std::string &name : { grasp.preshape, std::string("open") })
        for (const Preshape &p : hand.preshapes)
            if (p.name == name && !name.empty())
                return p.joints;
    return {};
}

std::vector<GraspWaypoint> closingPostures(const Grasp &grasp)
{
    std::vector<GraspWaypoint> out;
    for (const GraspWaypoint &w : grasp.path)
        if (w.phase == "grasp" || w.phase == "squeeze")
            out.push_back(w);
    if (out.empty())
        if (const GraspWaypoint *w = waypoint(grasp, "close"))
            out.push_back(*w);
    if (out.empty())
        out.push_back({ "close", 2.0, grasp.joints, grasp.wrist });
    return out;
}

std::string matchingGroupState(const ExchangeHand &hand, const JointValues &joints)
{
    for (const GroupState &s : hand.groupStates) {
        if (hand.endEffector && s.group != hand.endEffector->group)
            continue;
        const bool same = !s.joints.empty() && std::all_of(s.joints.begin(), s.joints.end(), [&](const auto &j) {
            const auto it = joints.find(j.first);
            return it != joints.end() && std::abs(it->second - j.second) <= 1e-9;
        });
        if (same)
            return s.name;
    }
    return {};
}

template <class Real> std::string shortest(Real value)
{
    char buffer[64];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    std::string s(buffer, end);
    if (s.find_first_of(".eni") == std::string::npos)
        s += ".0";
    return s;
}

std::string number(double value)
{
    return shortest(value);
}

std::string number(float value)
{
    return shortest(value);
}

std::vector<double> postureValues(
    const std::vector<std::string> &names, const JointValues &joints, const JointValues &fallback)
{
    std::vector<double> out;
    for (const std::string &n : names) {
        if (const auto it = joints.find(n); it != joints.end())
            out.push_back(it->second);
        else if (const auto f = fallback.find(n); f != fallback.end())
            out.push_back(f->second);
        else
            out.push_back(0.0); // neither names it: the joint at its zero
    }
    return out;
}

} // namespace detail
} // namespace gw::model::exchange
