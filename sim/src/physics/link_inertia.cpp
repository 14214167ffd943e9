#include "physics/link_inertia.h"

#include "physics/collision_shapes.h"

#include <Eigen/Eigenvalues>

#include <algorithm>

namespace gw::sim {

InertialFrame principal(double mass, const Eigen::Isometry3d &origin, const Eigen::Matrix3d &inertia)
{
    InertialFrame f;
    f.mass = std::max(mass, 0.005);
    const Eigen::Matrix3d world = origin.linear() * inertia * origin.linear().transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(world);
    Eigen::Matrix3d r = es.eigenvectors();
    if (r.determinant() < 0)
        r.col(2) = -r.col(2);
    f.frame = Eigen::Isometry3d::Identity();
    f.frame.translation() = origin.translation();
    f.frame.linear() = r;
    const double floor = f.mass * 1e-5; // a 3 mm radius of gyration at least
    // A mass raised to the floor keeps its distribution: its inertia grows with it.
    f.inertia = mass > 0.0 ? Eigen::Vector3d((es.eigenvalues() * (f.mass / mass)).cwiseMax(floor))
                           : Eigen::Vector3d::Constant(floor);
    return f;
}

model::Inertial plausibleInertial(const model::Link &link)
{
    model::Inertial in = link.inertial;
    const std::vector<Eigen::Vector3d> points = linkPoints(link);
    if (points.empty() || !(in.mass > 0.0))
        return in;
    Eigen::AlignedBox3d box;
    for (const Eigen::Vector3d &p : points)
        box.extend(p);
    // The centre of mass lies within the geometry's bounds, with a margin of a tenth of their size
    // (1 mm at least).
    const Eigen::Vector3d margin = (0.1 * box.sizes()).cwiseMax(0.001);
    const Eigen::AlignedBox3d around(box.min() - margin, box.max() + margin);
    const bool outside = !in.origin.translation().allFinite() || !around.contains(in.origin.translation());
    double farthest = 0.0;
    for (const Eigen::Vector3d &p : points)
        farthest = std::max(farthest, (p - in.origin.translation()).squaredNorm());
    const Eigen::Vector3d e = box.sizes().cwiseAbs2();
    const Eigen::Vector3d solid = in.mass / 12.0 * Eigen::Vector3d(e.y() + e.z(), e.x() + e.z(), e.x() + e.y());
    // The file's inertia unless no mass within the geometry could have it: more than all of it at
    // the farthest point, or less than a tenth of a solid box of the bounds (a link's mass gathered
    // in a point). Such a placeholder's centre of mass is one too.
    const double trace = in.inertia.trace();
    if (outside || !in.inertia.allFinite() || trace > 2.0 * in.mass * farthest || trace < 0.1 * solid.sum()) {
        in.origin = Eigen::Isometry3d(Eigen::Translation3d(box.center()));
        in.inertia = solid.asDiagonal();
    }
    return in;
}

} // namespace gw::sim
