// Hand-aware templates (issue: grasps that hold): the configuration in which a hand closes around a
// sphere, found from the hand's own kinematics. A five-finger hand closed joint by joint toward its
// limits makes a fist beside the object; here the thumb is brought opposite the fingers because the
// solution must put every fingertip on the sphere and the thumb across the centre from the others.
#include "model/grasp/enclosure.h"

#include "model/bodies/hand.h"
#include "model/kinematics/kinematics.h"
#include "model/kinematics/link_bounds.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

namespace gw::model {

std::vector<int> opposingFingers(const Hand &hand)
{
    std::vector<int> thumbs;
    for (int f = 0; f < static_cast<int>(hand.fingers.size()); ++f)
        if (hand.fingers[f].thumb)
            thumbs.push_back(f);
    if (thumbs.empty() && hand.fingers.size() == 2)
        thumbs.push_back(0);
    if (thumbs.size() == hand.fingers.size())
        thumbs.clear();
    return thumbs;
}

std::vector<int> pinchFingers(const Hand &hand, int count)
{
    const std::vector<int> thumbs = opposingFingers(hand);
    if (thumbs.empty())
        return {};
    KinematicState s(*hand.model);
    forwardKinematics(*hand.model, s, hand.model->neutralConfiguration());
    const std::vector<Eigen::Vector3d> tips = fingertipPoints(hand, s);
    std::vector<std::pair<double, int>> others;
    for (int f = 0; f < static_cast<int>(tips.size()); ++f)
        if (std::find(thumbs.begin(), thumbs.end(), f) == thumbs.end())
            others.push_back({ (tips[f] - tips[thumbs.front()]).norm(), f });
    std::sort(others.begin(), others.end());
    std::vector<int> out = thumbs;
    for (int i = 0; i < std::min<int>(count, static_cast<int>(others.size())); ++i)
        out.push_back(others[i].second);
    std::sort(out.begin(), out.end());
    return out;
}

namespace {

/// The mean of the tips of `fingers`.
Eigen::Vector3d meanTip(const std::vector<Eigen::Vector3d> &tips, const std::vector<int> &fingers)
{
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    for (int f : fingers)
        m += tips[static_cast<std::size_t>(f)] / double(fingers.size());
    return m;
}

constexpr double kPalmClearance = 0.003; // metres between the sphere and the palm's bounds
constexpr double kStay = 0.01;           // metres of residual per radian away from the start

struct Problem {
    const Hand &hand;
    double radius;
    Eigen::VectorXd start;
    std::vector<int> thumbs, others;
    Eigen::AlignedBox3d palm; ///< palm link frame; empty without geometry
    mutable KinematicState state;

    std::vector<int> fingers;            ///< on the sphere
    std::optional<Eigen::Vector3d> axis; ///< a cylinder's, unit; none: a sphere
    /// The phalanges that must stay out of a cylinder: every moving link of a finger on it but the
    /// one that carries its tip, with its bounds' centre (link frame) and half its thinnest extent.
    /// (Not for a sphere: a pinch's phalanges curl past a small ball without reaching into it,
    /// and the penalty only pulled its fingertips off the sphere.)
    struct Phalanx {
        int link;
        Eigen::Vector3d centre;
        double thickness;
    };
    std::vector<Phalanx> phalanges;

    Problem(const Hand &h, double r, const Eigen::VectorXd &q0, const std::vector<int> &on,
        const std::optional<Eigen::Vector3d> &along)
        : hand(h)
        , radius(r)
        , start(q0)
        , state(*h.model)
        , axis(along)
    {
        for (int f = 0; f < static_cast<int>(h.fingers.size()); ++f)
            if (on.empty() || std::find(on.begin(), on.end(), f) != on.end())
                fingers.push_back(f);
        const std::vector<int> opposing = opposingFingers(h);
        for (int f : fingers)
            (std::find(opposing.begin(), opposing.end(), f) != opposing.end() ? thumbs : others).push_back(f);
        if (others.empty())
            std::swap(thumbs, others);
        if (h.palmLink >= 0)
            visualBounds(h.model->links()[h.palmLink], palm);
        const KinematicModel &m = *h.model;
        for (int f : axis ? fingers : std::vector<int>{}) {
            const Finger &finger = h.fingers[static_cast<std::size_t>(f)];
            const int tipBody = m.bodyOf(finger.tipLink); // the tip and the links fixed to it are one body
            for (int j : finger.chain) {
                const int link = m.joints()[j].childLink;
                Eigen::AlignedBox3d b;
                if (m.joints()[j].type == JointType::Fixed || link == tipBody || !visualBounds(m.links()[link], b))
                    continue;
                phalanges.push_back({ link, b.center(), 0.5 * b.sizes().minCoeff() });
            }
        }
    }

    int size() const { return static_cast<int>(fingers.size() + phalanges.size()) + 4 + hand.model->nq(); }

    /// `v` without its part along the cylinder's axis (all of it for a sphere).
    Eigen::Vector3d across(const Eigen::Vector3d &v) const
    {
        return axis ? Eigen::Vector3d(v - v.dot(*axis) * *axis) : v;
    }

    /// The point of the centre (a sphere's) or of the axis (a cylinder's) nearest `p`.
    Eigen::Vector3d nearest(const Eigen::Vector3d &c, const Eigen::Vector3d &p) const { return p - across(p - c); }

    /// The palm's centre in the hand's base frame (its bounds' centre, or its origin).
    Eigen::Vector3d palmCentre() const
    {
        const Eigen::Isometry3d &pose = state.linkPoses[std::max(0, hand.palmLink)];
        return palm.isEmpty() ? pose.translation() : Eigen::Vector3d(pose * palm.center());
    }

    /// The residuals at x = (q, centre).
    Eigen::VectorXd residuals(const Eigen::VectorXd &x) const
    {
        const int nq = hand.model->nq();
        const Eigen::Vector3d c = x.tail<3>();
        forwardKinematics(*hand.model, state, x.head(nq));
        const std::vector<Eigen::Vector3d> tips = fingertipPoints(hand, state);
        Eigen::VectorXd r(size());
        int k = 0;
        for (int f : fingers)
            r[k++] = across(tips[static_cast<std::size_t>(f)] - c).norm() - radius;
        // The thumb across the centre (the axis) from the other fingers; without a thumb, all around it.
        const Eigen::Vector3d middle = thumbs.empty()
            ? meanTip(tips, others)
            : Eigen::Vector3d(0.5 * (meanTip(tips, thumbs) + meanTip(tips, others)));
        r.segment<3>(k) = across(middle - c);
        k += 3;
        double clearance = 0.0;
        if (!palm.isEmpty()) {
            const Eigen::Vector3d inPalm = state.linkPoses[hand.palmLink].inverse() * nearest(c, palmCentre());
            clearance = std::max(0.0, radius + kPalmClearance - palm.exteriorDistance(inPalm));
        }
        r[k++] = 10.0 * clearance; // a hard limit, nearly
        // No phalanx through the cylinder (a wrap's fingertips on it with its middle phalanges
        // inside it): half a phalanx deep at most, the closing does the rest.
        for (const Phalanx &p : phalanges) {
            const double away = across(state.linkPoses[p.link] * p.centre - c).norm();
            r[k++] = 10.0 * std::max(0.0, radius + 0.5 * p.thickness - away);
        }
        r.segment(k, nq) = kStay * (x.head(nq) - start);
        return r;
    }
};

Enclosure enclose(const Hand &hand, double radius, const std::optional<Eigen::Vector3d> &axis,
    const Eigen::VectorXd &start, const std::vector<int> &fingers, const std::optional<Eigen::Vector3d> &centre)
{
    const KinematicModel &m = *hand.model;
    const int nq = m.nq();
    const Problem problem(hand, radius, clampToLimits(m, start), fingers, axis);
    forwardKinematics(m, problem.state, problem.start);
    Eigen::VectorXd x(nq + 3);
    x.head(nq) = problem.start;
    // The centre starts where the fingertips are, unless it is given.
    x.tail<3>() = centre ? *centre : meanTip(fingertipPoints(hand, problem.state), problem.fingers);

    Eigen::VectorXd r = problem.residuals(x);
    double cost = r.squaredNorm(), lambda = 1e-4;
    const double h = 1e-6;
    for (int it = 0; it < 150; ++it) {
        Eigen::MatrixXd J(r.size(), x.size());
        for (int i = 0; i < x.size(); ++i) {
            Eigen::VectorXd xh = x;
            xh[i] += h;
            J.col(i) = (problem.residuals(xh) - r) / h;
        }
        const Eigen::MatrixXd JtJ = J.transpose() * J;
        const Eigen::VectorXd g = J.transpose() * r;
        bool stepped = false;
        for (int tries = 0; tries < 8 && !stepped; ++tries) {
            Eigen::MatrixXd A = JtJ;
            A.diagonal() += lambda * (JtJ.diagonal().array() + 1e-9).matrix();
            if (centre)
                A.bottomRightCorner<3, 3>() += Eigen::Matrix3d::Identity(); // no step: the centre is given
            Eigen::VectorXd next = x - A.ldlt().solve(g);
            next.head(nq) = clampToLimits(m, next.head(nq));
            if (centre)
                next.tail<3>() = *centre;
            const Eigen::VectorXd rn = problem.residuals(next);
            if (rn.squaredNorm() < cost) {
                stepped = (cost - rn.squaredNorm()) > 1e-14;
                x = next;
                r = rn;
                cost = rn.squaredNorm();
                lambda = std::max(1e-7, lambda * 0.3);
                if (!stepped)
                    break;
            } else {
                lambda *= 10.0;
            }
        }
        if (!stepped)
            break;
    }

    Enclosure e;
    e.q = x.head(nq);
    problem.residuals(x); // leaves the problem's state at the solution
    const std::vector<Eigen::Vector3d> at = fingertipPoints(hand, problem.state);
    // A cylinder's centre: the point of its axis amid the fingertips.
    e.centre = centre ? *centre : problem.nearest(x.tail<3>(), meanTip(at, problem.fingers));
    double sum = 0.0;
    for (int f : problem.fingers)
        sum += std::pow(problem.across(at[static_cast<std::size_t>(f)] - e.centre).norm() - radius, 2);
    e.residual = std::sqrt(sum / double(std::max<std::size_t>(1, problem.fingers.size())));
    const Eigen::Vector3d toCentre = problem.across(e.centre - problem.palmCentre());
    if (toCentre.norm() > 1e-9)
        e.approach = toCentre.normalized();
    const std::vector<int> across
        = problem.thumbs.empty() ? std::vector<int>{ problem.others.front() } : problem.thumbs;
    Eigen::Vector3d o = meanTip(at, across) - (problem.thumbs.empty() ? e.centre : meanTip(at, problem.others));
    o -= o.dot(e.approach) * e.approach;
    e.opposition = o.norm() > 1e-9 ? Eigen::Vector3d(o.normalized()) : Eigen::Vector3d(e.approach.unitOrthogonal());
    return e;
}

} // namespace

Enclosure encloseSphere(const Hand &hand, double radius, const Eigen::VectorXd &start, const std::vector<int> &fingers,
    const std::optional<Eigen::Vector3d> &centre)
{
    return enclose(hand, radius, std::nullopt, start, fingers, centre);
}

Enclosure encloseCylinder(const Hand &hand, double radius, const Eigen::Vector3d &axis, const Eigen::VectorXd &start,
    const std::vector<int> &fingers, const std::optional<Eigen::Vector3d> &centre)
{
    Enclosure best = enclose(hand, radius, axis.normalized(), start, fingers, centre);
    if (centre)
        return best;
    // The Dexter from straight fingers over the bundled capsule: every fingertip 9.5 mm from the
    // surface on the same side of it; from fingers part-way curled, 0.1 mm, around it.
    Eigen::VectorXd upper = hand.model->upperLimits();
    for (Eigen::Index c = 0; c < upper.size(); ++c)
        if (!std::isfinite(upper[c]))
            upper[c] = start[c];
    for (double t : { 0.35, 0.6 }) {
        Enclosure e = enclose(hand, radius, axis.normalized(), start + t * (upper - start), fingers, centre);
        if (e.residual < best.residual)
            best = std::move(e);
    }
    return best;
}

std::optional<Eigen::Vector3d> axisAcrossFingers(const Hand &hand, const Eigen::VectorXd &q)
{
    const std::vector<int> thumbs = opposingFingers(hand);
    std::vector<Eigen::Vector3d> knuckles;
    KinematicState s(*hand.model);
    forwardKinematics(*hand.model, s, q);
    for (int f = 0; f < static_cast<int>(hand.fingers.size()); ++f) {
        if (std::find(thumbs.begin(), thumbs.end(), f) != thumbs.end())
            continue;
        for (int j : hand.fingers[f].chain) // the first joint that moves: where the finger starts
            if (hand.model->joints()[j].type != JointType::Fixed) {
                knuckles.push_back(s.linkPoses[hand.model->joints()[j].childLink].translation());
                break;
            }
    }
    if (knuckles.size() < 2)
        return std::nullopt;
    // the widest pair of knuckles
    Eigen::Vector3d best = Eigen::Vector3d::Zero();
    for (std::size_t a = 0; a < knuckles.size(); ++a)
        for (std::size_t b = a + 1; b < knuckles.size(); ++b)
            if ((knuckles[b] - knuckles[a]).norm() > best.norm())
                best = knuckles[b] - knuckles[a];
    if (best.norm() < 1e-6)
        return std::nullopt;
    return Eigen::Vector3d(best.normalized());
}

} // namespace gw::model
