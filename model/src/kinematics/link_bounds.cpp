#include "model/kinematics/link_bounds.h"

#include "model/kinematics/kinematic_model.h"

namespace gw::model {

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

} // namespace gw::model
