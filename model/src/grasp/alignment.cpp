#include "model/grasp/alignment.h"

#include <Eigen/SVD>

#include <stdexcept>
#include <string>

namespace gw::model {

Eigen::Isometry3d graspFrame(const Eigen::Vector3d &p1, const Eigen::Vector3d &p2, const Eigen::Vector3d &palm)
{
    const Eigen::Vector3d x = p2 - p1;
    if (x.norm() < 1e-12)
        throw std::invalid_argument("graspFrame: P1 and P2 coincide");
    const Eigen::Vector3d xu = x.normalized();
    const Eigen::Vector3d toPalm = palm - p1;
    const Eigen::Vector3d y = toPalm - toPalm.dot(xu) * xu;
    if (y.norm() < 1e-12)
        throw std::invalid_argument("graspFrame: the palm lies on the line through P1 and P2");
    Eigen::Isometry3d f = Eigen::Isometry3d::Identity();
    f.linear().col(0) = xu;
    f.linear().col(1) = y.normalized();
    f.linear().col(2) = xu.cross(y.normalized());
    f.translation() = p1;
    return f;
}

Eigen::Vector3d cylindricalCentre(const Eigen::Vector3d &p1, const Eigen::Vector3d &p2, const Eigen::Vector3d &p3)
{
    return 0.25 * p1 + 0.25 * p2 + 0.5 * p3;
}

Eigen::Vector3d sphericalCentre(const Eigen::Vector3d &p1, const Eigen::Vector3d &p2, const Eigen::Vector3d &p3)
{
    return (p1 + p2 + p3) / 3.0;
}

Eigen::Isometry3d alignPoints(std::span<const Eigen::Vector3d> from, std::span<const Eigen::Vector3d> to)
{
    if (from.size() != to.size())
        throw std::invalid_argument("alignPoints: point counts: expected " + std::to_string(from.size()) + ", got "
            + std::to_string(to.size()));
    if (from.empty())
        throw std::invalid_argument("alignPoints: no points");
    Eigen::Vector3d cf = Eigen::Vector3d::Zero(), ct = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < from.size(); ++i) {
        cf += from[i];
        ct += to[i];
    }
    cf /= double(from.size());
    ct /= double(to.size());
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    for (std::size_t i = 0; i < from.size(); ++i)
        h += (from[i] - cf) * (to[i] - ct).transpose();
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
    d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = svd.matrixV() * d * svd.matrixU().transpose();
    t.translation() = ct - t.linear() * cf;
    return t;
}

Eigen::Isometry3d alignHandBase(AlignmentKind kind, const Eigen::Isometry3d &base, const Eigen::Vector3d &p1,
    const Eigen::Vector3d &p2, const Eigen::Vector3d &p3, const Eigen::Vector3d &palm,
    const Eigen::Vector3d &objectCentre, const Eigen::Matrix3d &objectAxes)
{
    const Eigen::Vector3d centre
        = kind == AlignmentKind::Cylindrical ? cylindricalCentre(p1, p2, p3) : sphericalCentre(p1, p2, p3);
    Eigen::Matrix3d turn = Eigen::Matrix3d::Identity();
    if (kind == AlignmentKind::Cylindrical) {
        const Eigen::Isometry3d frame = graspFrame(p1, p2, palm);
        const Eigen::Vector3d x = frame.linear().col(0), y = frame.linear().col(1);
        Eigen::Vector3d axis = objectAxes.col(0).normalized();
        if (axis.dot(x) < 0)
            axis = -axis;
        Eigen::Vector3d y2 = y - y.dot(axis) * axis;
        if (y2.norm() < 1e-9) // Y along the object's axis: any perpendicular will do
            y2 = axis.unitOrthogonal();
        y2.normalize();
        Eigen::Matrix3d target;
        target << axis, y2, axis.cross(y2);
        turn = target * frame.linear().transpose();
    }
    // Rotate the hand about C_h, then move C_h onto the object's centre.
    Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
    out.linear() = turn * base.linear();
    out.translation() = objectCentre + turn * (base.translation() - centre);
    return out;
}

} // namespace gw::model
