#include "link_inertia.h"

#include "collision_shapes.h"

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
    f.inertia = mass < 0.005 ? Eigen::Vector3d::Constant(floor) : Eigen::Vector3d(es.eigenvalues().cwiseMax(floor));
    return f;
}

Eigen::Matrix3d plausibleInertia(const model::Link &link)
{
    const model::Inertial &in = link.inertial;
    const std::vector<Eigen::Vector3d> points = linkPoints(link);
    if (points.empty() || !(in.mass > 0.0))
        return in.inertia;
    Eigen::AlignedBox3d box;
    double farthest = 0.0;
    for (const Eigen::Vector3d &p : points) {
        box.extend(p);
        farthest = std::max(farthest, (p - in.origin.translation()).squaredNorm());
    }
    if (in.inertia.allFinite() && in.inertia.trace() <= 2.0 * in.mass * farthest)
        return in.inertia;
    const Eigen::Vector3d e = box.sizes().cwiseAbs2();
    const Eigen::Matrix3d inLink = Eigen::Vector3d(e.y() + e.z(), e.x() + e.z(), e.x() + e.y()).asDiagonal();
    return in.origin.linear().transpose() * (in.mass / 12.0 * inLink) * in.origin.linear();
}

} // namespace gw::sim
