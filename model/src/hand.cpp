#include "model/hand.h"

#include "model/errors.h"
#include "model/jacobian.h"
#include "model/kinematics.h"
#include "model/link_bounds.h"
#include "model/xml_document.h"
#include "model/xml_writer.h"
#include "xml_values.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

namespace gw::model {

namespace fs = std::filesystem;

const Finger *Hand::finger(std::string_view fingerName) const
{
    for (const Finger &f : fingers)
        if (f.name == fingerName)
            return &f;
    return nullptr;
}

Eigen::VectorXd Hand::preshape(std::string_view preshapeName) const
{
    for (const Preshape &p : preshapes) {
        if (p.name != preshapeName)
            continue;
        Eigen::VectorXd q = model->neutralConfiguration();
        for (const auto &[joint, value] : p.joints) {
            const int j = model->jointIndex(joint);
            if (j < 0 || model->joints()[j].qSize != 1)
                throw std::invalid_argument(
                    "preshape '" + p.name + "' sets joint '" + joint + "', which is not an actuated joint of the hand");
            q[model->joints()[j].qIndex] = value;
        }
        return clampToLimits(*model, q);
    }
    throw std::invalid_argument("the hand has no preshape '" + std::string(preshapeName) + "'");
}

bool visualBounds(const Link &link, Eigen::AlignedBox3d &box)
{
    for (const Geometry &g : link.visuals) {
        Eigen::AlignedBox3d local;
        switch (g.kind) {
        case Geometry::Kind::Box:
            local = Eigen::AlignedBox3d(-g.boxSize / 2, g.boxSize / 2);
            break;
        case Geometry::Kind::Cylinder: {
            const Eigen::Vector3d h(g.radius, g.radius, g.length / 2);
            local = Eigen::AlignedBox3d(-h, h);
            break;
        }
        case Geometry::Kind::Sphere:
            local = Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-g.radius), Eigen::Vector3d::Constant(g.radius));
            break;
        case Geometry::Kind::Mesh: {
            const auto [lo, hi] = g.mesh->bounds();
            local = Eigen::AlignedBox3d(
                lo.cast<double>().cwiseProduct(g.meshScale), hi.cast<double>().cwiseProduct(g.meshScale));
            local = Eigen::AlignedBox3d(local.min().cwiseMin(local.max()), local.max().cwiseMax(local.min()));
            break;
        }
        }
        for (int c = 0; c < 8; ++c)
            box.extend(g.origin * local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
    }
    return !box.isEmpty();
}

namespace {

bool isMoving(const Joint &j)
{
    return j.type != JointType::Fixed;
}

/// The far end of a tip link: where the line from the link's origin through the centre of its
/// geometry leaves the geometry's bounds.
Eigen::Vector3d farEnd(const Link &link)
{
    Eigen::AlignedBox3d box;
    if (!visualBounds(link, box))
        return Eigen::Vector3d::Zero();
    const Eigen::Vector3d c = box.center();
    if (c.norm() < 1e-9)
        return c;
    const Eigen::Vector3d d = c.normalized();
    const Eigen::Vector3d half = box.sizes() / 2;
    double t = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i)
        if (std::abs(d[i]) > 1e-12)
            t = std::min(t, half[i] / std::abs(d[i]));
    return c + t * d;
}

std::vector<int> chainBetween(const KinematicModel &m, int palm, int tip)
{
    std::vector<int> chain;
    for (int l = tip; l != palm; l = m.joints()[m.links()[l].parentJoint].parentLink) {
        if (m.links()[l].parentJoint < 0)
            return {};
        chain.push_back(m.links()[l].parentJoint);
    }
    std::reverse(chain.begin(), chain.end());
    return chain;
}

std::string lower(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

/// Pads face the middle of the hand: each finger's normal points from its contact toward the mean of
/// all contacts, at the neutral configuration.
void estimateNormals(Hand &hand)
{
    if (hand.fingers.size() < 2)
        return;
    KinematicState s(*hand.model);
    forwardKinematics(*hand.model, s, hand.model->neutralConfiguration());
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const Finger &f : hand.fingers)
        mean += s.linkPoses[f.tipLink] * f.contactPoint;
    mean /= double(hand.fingers.size());
    for (Finger &f : hand.fingers) {
        const Eigen::Isometry3d &tip = s.linkPoses[f.tipLink];
        const Eigen::Vector3d toward = tip.linear().transpose() * (mean - tip * f.contactPoint);
        if (toward.norm() > 1e-9)
            f.contactNormal = toward.normalized();
    }
}

/// A hand of three or more fingers: the thumb is the finger whose tip, at the neutral
/// configuration, stands clearly apart from the others' (a third farther from their mean than any
/// other finger's). Only where no tip stands apart does a name decide: the one finger whose tip
/// link is named a thumb, if there is one.
void findThumb(Hand &hand)
{
    if (hand.fingers.size() < 3)
        return;
    KinematicState s(*hand.model);
    forwardKinematics(*hand.model, s, hand.model->neutralConfiguration());
    const std::vector<Eigen::Vector3d> tips = fingertipPoints(hand, s);
    std::vector<std::pair<double, std::size_t>> apart;
    for (std::size_t i = 0; i < tips.size(); ++i) {
        Eigen::Vector3d others = Eigen::Vector3d::Zero();
        for (std::size_t j = 0; j < tips.size(); ++j)
            if (j != i)
                others += tips[j] / double(tips.size() - 1);
        apart.push_back({ (tips[i] - others).norm(), i });
    }
    std::sort(apart.rbegin(), apart.rend());
    if (apart[0].first > 1.3 * apart[1].first) {
        hand.fingers[apart[0].second].thumb = true;
        return;
    }
    std::vector<Finger *> named;
    for (Finger &f : hand.fingers)
        if (lower(f.name).find("thumb") != std::string::npos)
            named.push_back(&f);
    if (named.size() == 1)
        named.front()->thumb = true;
}

} // namespace

std::string whyNoFingers(const Hand &hand)
{
    if (!hand.fingers.empty() || !hand.model)
        return {};
    const KinematicModel &m = *hand.model;
    std::vector<const Joint *> moving;
    for (int j : m.jointOrder())
        if (isMoving(m.joints()[j]))
            moving.push_back(&m.joints()[j]);
    const std::string start = "hand '" + hand.name + "' has no fingers to grasp with: ";
    if (moving.empty())
        return start + "every joint of its URDF is fixed, so nothing in it can close on an object";
    // detectHand walks down while a single moving chain goes on: it found no link where two branch.
    return start + "its " + std::to_string(moving.size()) + " movable joint" + (moving.size() == 1 ? "" : "s")
        + " form one chain, from '" + m.links()[moving.front()->parentLink].name + "' to '"
        + m.links()[moving.back()->childLink].name
        + "', with no palm where two chains branch (an arm without a hand, or a single finger, cannot hold an "
          "object)";
}

Hand detectHand(UrdfImport import, const fs::path &urdfFile)
{
    Hand hand;
    hand.model = std::move(import.model);
    hand.meshes = std::move(import.meshes);
    hand.urdfFile = urdfFile;
    hand.name = hand.model->name;
    const KinematicModel &m = *hand.model;

    // movingBelow[l]: some joint in the subtree under link l moves.
    std::vector<bool> movingBelow(m.links().size(), false);
    for (auto it = m.jointOrder().rbegin(); it != m.jointOrder().rend(); ++it) {
        const Joint &j = m.joints()[*it];
        if (isMoving(j) || movingBelow[j.childLink])
            movingBelow[j.parentLink] = true;
    }
    auto leadsToMotion
        = [&](int joint) { return isMoving(m.joints()[joint]) || movingBelow[m.joints()[joint].childLink]; };

    int palm = m.rootLink();
    for (;;) {
        std::vector<int> moving;
        for (int c : m.links()[palm].childJoints)
            if (leadsToMotion(c))
                moving.push_back(c);
        if (moving.size() != 1)
            break;
        palm = m.joints()[moving.front()].childLink;
    }
    hand.palmLink = palm;

    struct Candidate {
        int tip, depth;
        bool mimicOnly;
    };
    std::vector<Candidate> candidates;
    for (int c : m.links()[palm].childJoints) {
        if (!leadsToMotion(c))
            continue;
        Candidate best{ m.joints()[c].childLink, 1, true };
        std::vector<std::pair<int, int>> stack{ { c, 1 } };
        while (!stack.empty()) {
            const auto [j, depth] = stack.back();
            stack.pop_back();
            const Joint &joint = m.joints()[j];
            if (joint.isActuated())
                best.mimicOnly = false;
            if (depth > best.depth) {
                best.depth = depth;
                best.tip = joint.childLink;
            }
            for (int k : m.links()[joint.childLink].childJoints)
                stack.push_back({ k, depth + 1 });
        }
        candidates.push_back(best);
    }
    int deepest = 0;
    for (const Candidate &c : candidates)
        deepest = std::max(deepest, c.depth);
    for (const Candidate &c : candidates) {
        if (c.mimicOnly && c.depth < deepest)
            continue; // a linkage's passive link, not a finger
        Finger f;
        f.tipLink = c.tip;
        f.name = m.links()[c.tip].name;
        f.chain = chainBetween(m, palm, c.tip);
        f.contactPoint = farEnd(m.links()[c.tip]);
        hand.fingers.push_back(std::move(f));
    }
    findThumb(hand);
    estimateNormals(hand);

    // "closed" puts each joint at its upper limit, but a spread joint where it is (spreadJoints), a
    // joint whose limits are placeholders a quarter turn on (placeholderClosing), and a prismatic
    // jaw at the limit that brings the fingertips together (the Panda's closes toward 0); "open" is
    // the neutral configuration unless a jaw is already closed there, then its other limit.
    Preshape open{ "open", {} }, closed{ "closed", {} };
    const Eigen::VectorXd neutral = m.neutralConfiguration(), lowerLimit = m.lowerLimits(), upper = m.upperLimits();
    KinematicState state(m);
    auto tipSpread = [&](const Eigen::VectorXd &q) {
        forwardKinematics(m, state, q);
        return spread(fingertipPoints(hand, state));
    };
    const double closer = 1e-4 / double(std::max<std::size_t>(1, hand.fingers.size())); // 0.1 mm in all
    // The joints between the URDF's root and the palm (a forearm's wrist) carry every finger
    // alike: they are the wrist's, not a finger's, and closing leaves them where they are.
    std::vector<bool> wrist(m.joints().size(), false);
    for (int j : wristJoints(hand))
        wrist[static_cast<std::size_t>(j)] = true;
    const std::vector<bool> spreads = spreadJoints(hand);
    for (int j : m.actuatedJoints()) {
        const Joint &joint = m.joints()[j];
        if (joint.qSize != 1)
            continue;
        const int c = joint.qIndex;
        if (wrist[static_cast<std::size_t>(j)] || spreads[static_cast<std::size_t>(j)]) {
            const double still = std::clamp(neutral[c], lowerLimit[c], upper[c]);
            open.joints[joint.name] = closed.joints[joint.name] = still;
            continue;
        }
        if (const std::optional<double> bend = placeholderClosing(hand, j, neutral)) {
            open.joints[joint.name] = std::clamp(neutral[c], lowerLimit[c], upper[c]);
            closed.joints[joint.name] = *bend;
            continue;
        }
        double shut = std::isfinite(upper[c]) ? upper[c] : neutral[c];
        double start = neutral[c];
        if (joint.type == JointType::Prismatic && std::isfinite(upper[c]) && std::isfinite(lowerLimit[c])
            && hand.fingers.size() > 1) {
            Eigen::VectorXd atLower = neutral, atUpper = neutral;
            atLower[c] = lowerLimit[c];
            atUpper[c] = upper[c];
            const double range = upper[c] - lowerLimit[c];
            if (tipSpread(atLower) < tipSpread(atUpper) - closer) {
                shut = lowerLimit[c];
                if (neutral[c] - lowerLimit[c] < 0.05 * range)
                    start = upper[c];
            } else if (upper[c] - neutral[c] < 0.05 * range && tipSpread(atUpper) < tipSpread(atLower) - closer) {
                start = lowerLimit[c];
            }
        }
        open.joints[joint.name] = start;
        closed.joints[joint.name] = shut;
    }
    hand.preshapes = { open, closed };
    return hand;
}

std::vector<int> wristJoints(const Hand &hand)
{
    const KinematicModel &m = *hand.model;
    std::vector<int> out;
    for (int l = hand.palmLink >= 0 ? hand.palmLink : m.rootLink(); m.links()[l].parentJoint >= 0;
         l = m.joints()[m.links()[l].parentJoint].parentLink)
        out.push_back(m.links()[l].parentJoint);
    std::reverse(out.begin(), out.end());
    return out;
}

Eigen::MatrixXd fingerJacobian(
    const Hand &hand, const KinematicState &state, int link, const Eigen::Vector3d &pointInLink)
{
    Eigen::MatrixXd j = linkJacobian(*hand.model, state, link, pointInLink).topRows<3>();
    for (int w : wristJoints(hand)) {
        const Joint &joint = hand.model->joints()[w];
        for (int d = 0; d < joint.qSize; ++d)
            j.col(joint.qIndex + d).setZero();
    }
    return j;
}

std::vector<Eigen::Vector3d> fingertipPoints(const Hand &hand, const KinematicState &state)
{
    std::vector<Eigen::Vector3d> tips;
    for (const Finger &f : hand.fingers)
        tips.push_back(linkWorldPose(state, f.tipLink) * f.contactPoint);
    return tips;
}

double spread(const std::vector<Eigen::Vector3d> &points)
{
    if (points.empty())
        return 0.0;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d &p : points)
        centre += p / double(points.size());
    double sum = 0.0;
    for (const Eigen::Vector3d &p : points)
        sum += (p - centre).norm() / double(points.size());
    return sum;
}

Hand loadHand(const fs::path &file, const PackagePath &packages)
{
    if (!file.string().ends_with(".gwhand.xml"))
        return detectHand(importUrdf(file, packages), file);

    const XmlElement root = readXmlFile(file);
    const std::string where = file.string();
    if (root.name != "handDescription")
        throw LoadError(
            where, root.line, root.column, "expected a <handDescription> document, found <" + root.name + ">.");
    const fs::path urdf = (fs::absolute(file).parent_path() / *root.attribute("urdf")).lexically_normal();
    Hand hand = detectHand(importUrdf(urdf, packages), urdf);
    hand.descriptionFile = fs::absolute(file).lexically_normal();
    if (const std::string *name = root.attribute("name"))
        hand.name = *name;
    const KinematicModel &m = *hand.model;

    auto linkNamed = [&](const XmlElement &e, const char *attribute) {
        const std::string &name = *e.attribute(attribute);
        const int l = m.linkIndex(name);
        if (l < 0)
            throw LoadError(where, e.line, e.column, "the URDF has no link '" + name + "'.");
        return l;
    };
    if (root.attribute("palm"))
        hand.palmLink = linkNamed(root, "palm");

    std::vector<Finger> fingers;
    std::vector<bool> explicitNormal;
    for (const XmlElement &e : root.children) {
        if (e.name == "finger") {
            Finger f;
            f.name = *e.attribute("name");
            f.tipLink = linkNamed(e, "tip");
            f.chain = chainBetween(m, hand.palmLink, f.tipLink);
            if (f.chain.empty())
                throw LoadError(where, e.line, e.column,
                    "finger '" + f.name + "': link '" + *e.attribute("tip") + "' is not below the palm '"
                        + m.links()[hand.palmLink].name + "'.");
            f.thumb = xml::boolean(e.attribute("thumb"), false);
            f.weight = xml::number(e.attribute("weight"), 1.0);
            f.maxForce = xml::number(e.attribute("maxForce"), 10.0);
            f.contactPoint = farEnd(m.links()[f.tipLink]);
            explicitNormal.push_back(false);
            if (const XmlElement *contact = e.child("contact")) {
                if (contact->attribute("xyz"))
                    f.contactPoint = xml::vector3(contact->attribute("xyz"));
                if (contact->attribute("normal")) {
                    const Eigen::Vector3d n = xml::vector3(contact->attribute("normal"));
                    if (n.norm() < 1e-9)
                        throw LoadError(where, contact->line, contact->column,
                            "finger '" + f.name + "': the contact normal has no length.");
                    f.contactNormal = n.normalized();
                    explicitNormal.back() = true;
                }
            }
            fingers.push_back(std::move(f));
        } else if (e.name == "preshape") {
            Preshape p{ *e.attribute("name"), {} };
            for (const XmlElement &j : e.children) {
                const std::string &joint = *j.attribute("name");
                const int index = m.jointIndex(joint);
                if (index < 0 || m.joints()[index].qSize != 1)
                    throw LoadError(where, j.line, j.column,
                        "preshape '" + p.name + "': the hand has no actuated joint '" + joint + "'.");
                p.joints[joint] = xml::number(j.attribute("value"), 0.0);
            }
            auto same = std::find_if(
                hand.preshapes.begin(), hand.preshapes.end(), [&](const Preshape &o) { return o.name == p.name; });
            if (same != hand.preshapes.end())
                *same = std::move(p);
            else
                hand.preshapes.push_back(std::move(p));
        }
    }
    if (!fingers.empty()) {
        hand.fingers = std::move(fingers);
        // Fingers described without a normal get the estimate for the described fingers.
        Hand estimate = hand;
        estimateNormals(estimate);
        for (std::size_t i = 0; i < hand.fingers.size(); ++i)
            if (!explicitNormal[i])
                hand.fingers[i].contactNormal = estimate.fingers[i].contactNormal;
    }
    return hand;
}

std::string writeHandDescription(const Hand &hand, const fs::path &descriptionFile)
{
    const fs::path folder = fs::absolute(descriptionFile).lexically_normal().parent_path();
    const KinematicModel &m = *hand.model;
    XmlWriter w;
    w.startElement("handDescription");
    w.attribute("xmlns", kXmlNamespace);
    w.attribute("version", "1");
    w.attribute("name", hand.name);
    w.attribute("urdf", fs::absolute(hand.urdfFile).lexically_normal().lexically_relative(folder).generic_string());
    w.attribute("palm", m.links()[hand.palmLink].name);
    for (const Finger &f : hand.fingers) {
        w.startElement("finger");
        w.attribute("name", f.name);
        w.attribute("tip", m.links()[f.tipLink].name);
        if (f.thumb)
            w.attribute("thumb", "true");
        w.attribute("weight", f.weight);
        w.attribute("maxForce", f.maxForce);
        w.startElement("contact");
        w.attribute("xyz", f.contactPoint);
        w.attribute("normal", f.contactNormal);
        w.endElement();
        w.endElement();
    }
    for (const Preshape &p : hand.preshapes) {
        w.startElement("preshape");
        w.attribute("name", p.name);
        for (const auto &[joint, value] : p.joints) {
            w.startElement("joint");
            w.attribute("name", joint);
            w.attribute("value", value);
            w.endElement();
        }
        w.endElement();
    }
    w.endElement();
    return w.finish();
}

} // namespace gw::model
