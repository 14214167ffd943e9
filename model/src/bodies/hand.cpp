#include "model/bodies/hand.h"

#include "bodies/hand_detection.h"
#include "model/core/errors.h"
#include "model/kinematics/jacobian.h"
#include "model/kinematics/kinematics.h"
#include "model/kinematics/link_bounds.h"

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

namespace {

bool isMoving(const Joint &j)
{
    return j.type != JointType::Fixed;
}

std::string lower(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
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

namespace detail {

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

} // namespace detail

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
        f.chain = detail::chainBetween(m, palm, c.tip);
        f.contactPoint = detail::farEnd(m.links()[c.tip]);
        hand.fingers.push_back(std::move(f));
    }
    findThumb(hand);
    detail::estimateNormals(hand);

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

} // namespace gw::model
