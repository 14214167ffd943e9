#include "sim/physics/grasp_closing.h"

#include "physics/bullet_convert.h"
#include "physics/collision_shapes.h"
#include "physics/distance.h"

#include "model/bodies/hand.h"
#include "model/bodies/object.h"
#include "model/kinematics/kinematics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace gw::sim {

struct GraspGeometry::Private {
    const model::Hand *hand = nullptr;
    const model::GraspObject *object = nullptr;
    std::vector<ShapeSet> links; ///< per hand link; compound == nullptr without geometry
    std::vector<int> fingerOf;   ///< per hand link
    ShapeSet objectShape;        ///< every object link's shape, object frame
};

GraspGeometry::GraspGeometry(const model::Hand &hand, const model::GraspObject &object)
    : d(std::make_unique<Private>())
{
    d->hand = &hand;
    d->object = &object;
    const model::KinematicModel &m = *hand.model;
    for (const model::Link &link : m.links())
        d->links.push_back(makeLinkShape(link));

    // Finger links: the child links of each chain, and whatever hangs from them by fixed joints.
    d->fingerOf.assign(m.links().size(), -2);
    for (int f = 0; f < static_cast<int>(hand.fingers.size()); ++f)
        for (int j : hand.fingers[f].chain)
            d->fingerOf[m.joints()[j].childLink] = f;
    if (hand.palmLink >= 0)
        d->fingerOf[hand.palmLink] = -1;
    for (int j : m.jointOrder()) {
        const model::Joint &joint = m.joints()[j];
        if (joint.type == model::JointType::Fixed && d->fingerOf[joint.childLink] == -2)
            d->fingerOf[joint.childLink] = d->fingerOf[joint.parentLink];
    }

    d->objectShape = makeModelShape(*object.model);
}

GraspGeometry::~GraspGeometry() = default;

const model::Hand &GraspGeometry::hand() const
{
    return *d->hand;
}

const model::GraspObject &GraspGeometry::object() const
{
    return *d->object;
}

int GraspGeometry::fingerOf(int link) const
{
    return d->fingerOf.at(static_cast<std::size_t>(link));
}

bool GraspGeometry::hasShape(int link) const
{
    return d->links.at(static_cast<std::size_t>(link)).compound != nullptr;
}

double GraspGeometry::distance(int link, const Eigen::Isometry3d &linkPose, const Eigen::Isometry3d &objectPose,
    Eigen::Vector3d *point, Eigen::Vector3d *normal) const
{
    const btCompoundShape *shape = d->links.at(static_cast<std::size_t>(link)).compound;
    if (!shape || !d->objectShape.compound)
        return std::numeric_limits<double>::infinity();
    const ClosestPoints c = closestPoints(*shape, toBullet(linkPose), *d->objectShape.compound, toBullet(objectPose));
    if (point)
        *point = c.onB;
    if (normal)
        *normal = -c.normalOnB; // out of the object toward the link, so into the object reversed
    return c.distance;
}

namespace {

/// The configuration coordinates a finger's chain moves (a mimic joint moves its leader's).
std::vector<int> fingerCoordinates(const model::KinematicModel &m, const model::Finger &finger)
{
    std::vector<int> coords;
    for (int j : finger.chain) {
        const model::Joint &joint = m.joints()[j];
        int q = joint.qIndex;
        if (joint.mimic)
            q = m.joints()[joint.mimic->joint].qIndex;
        if (q >= 0 && std::find(coords.begin(), coords.end(), q) == coords.end())
            coords.push_back(q);
    }
    return coords;
}

struct Nearest {
    double distance = std::numeric_limits<double>::infinity();
    int link = -1;
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

Nearest nearestLink(
    const GraspGeometry &g, const model::KinematicState &state, int finger, const Eigen::Isometry3d &objectPose)
{
    Nearest best;
    for (int l = 0; l < static_cast<int>(state.linkPoses.size()); ++l) {
        if (g.fingerOf(l) != finger || !g.hasShape(l))
            continue;
        Eigen::Vector3d p, n;
        const double dist = g.distance(l, model::linkWorldPose(state, l), objectPose, &p, &n);
        if (dist < best.distance)
            best = { dist, l, p, n };
    }
    return best;
}

} // namespace

ClosingResult closeFingers(const GraspGeometry &g, const Eigen::Isometry3d &handBase, const Eigen::VectorXd &from,
    const Eigen::VectorXd &to, const Eigen::Isometry3d &objectPose, const ClosingOptions &options)
{
    const model::Hand &hand = g.hand();
    const model::KinematicModel &m = *hand.model;
    const int fingers = static_cast<int>(hand.fingers.size());
    std::vector<std::vector<int>> coords(fingers);
    for (int f = 0; f < fingers; ++f)
        coords[f] = fingerCoordinates(m, hand.fingers[f]);

    // Progress of each finger along its path, 0 at `from` and 1 at `to`; a coordinate shared by
    // fingers moves with the least advanced of them.
    std::vector<double> s(fingers, 0.0);
    auto configuration = [&](const std::vector<double> &progress) {
        Eigen::VectorXd q = from;
        for (int c = 0; c < m.nq(); ++c) {
            double least = 2.0;
            for (int f = 0; f < fingers; ++f)
                if (std::find(coords[f].begin(), coords[f].end(), c) != coords[f].end())
                    least = std::min(least, progress[f]);
            if (least <= 1.0)
                q[c] = from[c] + least * (to[c] - from[c]);
        }
        return q;
    };
    model::KinematicState state(m);
    state.base = handBase;
    auto distanceAt = [&](int f, const std::vector<double> &progress) {
        model::forwardKinematics(m, state, configuration(progress));
        return nearestLink(g, state, f, objectPose);
    };

    ClosingResult result;
    result.touched.assign(fingers, false);
    std::vector<bool> done(fingers, false);
    std::vector<double> span(fingers, 0.0), reach(fingers, 0.05);
    for (int f = 0; f < fingers; ++f) {
        for (int c : coords[f])
            span[f] = std::max(span[f], std::abs(to[c] - from[c]));
        done[f] = span[f] == 0.0;
        // How far a point of the finger can move per radian: its length from the palm, at most.
        model::forwardKinematics(m, state, from);
        const Eigen::Vector3d base = state.linkPoses[m.joints()[hand.fingers[f].chain.front()].childLink].translation();
        const Eigen::Vector3d tip = (state.linkPoses[hand.fingers[f].tipLink] * hand.fingers[f].contactPoint);
        reach[f] = std::max(0.02, 1.5 * (tip - base).norm());
        // A prismatic jaw's point moves a metre per metre of its joint, whatever the finger's length.
        for (int j : hand.fingers[f].chain)
            if (m.joints()[j].type == model::JointType::Prismatic)
                reach[f] = std::max(reach[f], 1.0);
    }
    // A finger that starts inside the object (a preshape that puts it through the object: the
    // Robonaut 2's ring finger 13.5 mm deep in a box) opens back along its closing path, past the
    // start as far as its joint limits allow, to where it just touches: pressed from inside, the
    // simulation pushes the object away with all of the finger's holding torque. One that cannot get
    // out within its limits stays, and its penetration counts against the grasp (closingScore).
    auto withinLimits
        = [&](const Eigen::VectorXd &q) { return (model::clampToLimits(m, q) - q).cwiseAbs().maxCoeff() < 1e-12; };
    // Finger f's progress between `apart` and `touching` (the others as in `probe`) where it just
    // touches: bisection to a tenth of the touch distance.
    auto bisectTouch = [&](int f, std::vector<double> probe, double apart, double touching) {
        for (int i = 0; i < 40 && (touching - apart) * span[f] * reach[f] > 0.1 * options.touchDistance; ++i) {
            probe[f] = 0.5 * (apart + touching);
            (distanceAt(f, probe).distance > options.touchDistance ? apart : touching) = probe[f];
        }
        return touching;
    };
    auto backOut = [&](int f, std::vector<double> &progress, std::vector<double> &gaps) {
        if (span[f] == 0.0)
            return;
        std::vector<double> probe = progress;
        double inside = progress[f];
        std::optional<double> outside;
        for (double back = 0.1; back < 1.0 + 1e-9 && !outside; back += 0.1) { // at most a whole closing back
            probe[f] = progress[f] - back;
            if (!withinLimits(configuration(probe)))
                return;
            if (distanceAt(f, probe).distance > options.touchDistance)
                outside = probe[f];
            else
                inside = probe[f];
        }
        if (!outside)
            return;
        progress[f] = bisectTouch(f, probe, *outside, inside); // touching, within the touch distance
        gaps[f] = distanceAt(f, progress).distance;
    };
    // All fingers move in lock step, so that a coordinate shared by two fingers moves with both.
    std::vector<double> gap(fingers, 0.0);
    for (int f = 0; f < fingers; ++f) {
        gap[f] = distanceAt(f, s).distance;
        if (gap[f] <= options.touchDistance) {
            result.touched[f] = done[f] = true;
            result.startedInContact = true;
            if (gap[f] < -options.touchDistance)
                backOut(f, s, gap);
        }
    }
    while (std::find(done.begin(), done.end(), false) != done.end()) {
        std::vector<double> next = s;
        for (int f = 0; f < fingers; ++f) {
            if (done[f])
                continue;
            // Conservative advancement: no point of the finger moves farther than its gap.
            const double step = std::clamp((gap[f] - 0.5 * options.touchDistance) / reach[f], 1e-4, options.maxStep);
            next[f] = std::min(1.0, s[f] + step / span[f]);
        }
        for (int f = 0; f < fingers; ++f) {
            if (done[f])
                continue;
            gap[f] = distanceAt(f, next).distance;
            if (gap[f] > options.touchDistance) {
                done[f] = next[f] >= 1.0;
                continue;
            }
            next[f] = bisectTouch(f, next, s[f], next[f]); // apart at s[f], touching at next[f]
            result.touched[f] = done[f] = true;
        }
        s = next;
    }
    result.q = configuration(s);
    result.contacts = findContacts(g, handBase, result.q, objectPose, options.touchDistance * 1.5);
    model::forwardKinematics(m, state, result.q);
    for (int l = 0; l < static_cast<int>(state.linkPoses.size()); ++l) {
        if (g.fingerOf(l) != -2 || !g.hasShape(l))
            continue;
        const double inside = -g.distance(l, model::linkWorldPose(state, l), objectPose);
        if (inside > result.linkagePenetration) {
            result.linkagePenetration = inside;
            result.linkageLink = l;
        }
    }
    return result;
}

std::vector<FoundContact> findContacts(const GraspGeometry &g, const Eigen::Isometry3d &handBase,
    const Eigen::VectorXd &q, const Eigen::Isometry3d &objectPose, double within)
{
    const model::KinematicModel &m = *g.hand().model;
    model::KinematicState state(m);
    state.base = handBase;
    model::forwardKinematics(m, state, q);
    std::vector<FoundContact> contacts;
    for (int f = 0; f <= static_cast<int>(g.hand().fingers.size()); ++f) {
        const int finger = f < static_cast<int>(g.hand().fingers.size()) ? f : -1;
        const Nearest n = nearestLink(g, state, finger, objectPose);
        if (n.link >= 0 && n.distance <= within)
            contacts.push_back({ finger, n.link, n.point, n.normal.normalized(), n.distance });
    }
    return contacts;
}

} // namespace gw::sim
