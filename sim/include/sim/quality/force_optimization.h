#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace gw::sim {

/// One fingertip contact of a force refinement: where, its unit normal into the object, the paper's
/// weight w_i and maximum normal force f_imax (newtons).
struct ForceContact {
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
    double weight = 1.0;
    double maxForce = 10.0;
};

/// The paper's force refinement (eq. 3-6): minimise mu = -sum w_i f_iz / f_imax subject to
/// G f_h + F_e = 0, friction cones linearised with k edges, 0 <= f_iz <= f_imax, and forces within
/// `maxAngle` of the normal (the cone's half-angle is min(atan(friction), maxAngle)).
struct ForceProblem {
    std::vector<ForceContact> contacts;
    double friction = 0.5;
    int coneEdges = 8;
    double maxAngle = 1.5707963267948966; ///< radians from the normal
    /// Soft-finger contacts: a contact may also twist the object about its normal with up to
    /// torsion times its normal force (metres; 0: point contacts), as in QualityOptions.
    double torsion = 0.0;
    /// The external wrench on the object: force (N) and torque about the world origin (N m).
    Eigen::Matrix<double, 6, 1> externalWrench = Eigen::Matrix<double, 6, 1>::Zero();
    /// When not empty, in place of externalWrench: wrenches the same contacts must each balance
    /// within their cones and limits (the object's weight with gravity along each of its axes).
    /// Each gets forces of its own in one programme; the answer's `forces` are their mean, the
    /// squeeze that the fingers hold in all of them.
    struct NamedWrench {
        std::string name; ///< for the reason when one cannot be balanced ("gravity along +x")
        Eigen::Matrix<double, 6, 1> wrench = Eigen::Matrix<double, 6, 1>::Zero();
    };
    std::vector<NamedWrench> externalWrenches;
};

struct ForceSolution {
    bool feasible = false;
    std::vector<Eigen::Vector3d> forces; ///< per contact, world frame, newtons (on the object)
    std::vector<double> moments;         ///< per contact, about its normal, N m (0 for point contacts)
    /// With several external wrenches: per wrench, per contact, the forces that balance it.
    std::vector<std::vector<Eigen::Vector3d>> wrenchForces;
    double objective = 0.0; ///< mu at the optimum (summed over the wrenches)
    double residual = 0.0;  ///< |G f + F_e|, N and N m (the largest over the wrenches)
    std::string reason;     ///< when infeasible: which constraint binds
    /// The fraction of the external wrench(es) the forces balance: 1 when feasible, 0 when
    /// infeasible; from optimizeLargestShare, the largest it found (0: a squeeze whose forces cancel).
    double share = 1.0;
};

/// The external wrench of gravity on a mass (kg) whose centre of mass is `centre` (world frame, z up).
Eigen::Matrix<double, 6, 1> gravityWrench(double mass, const Eigen::Vector3d &centre, double g = 9.81);

/// The same for gravity `gravity` (world frame, m/s^2) in any direction.
Eigen::Matrix<double, 6, 1> gravityWrench(double mass, const Eigen::Vector3d &centre, const Eigen::Vector3d &gravity);

/// Solves the force refinement with COIN-OR Clp. Throws std::invalid_argument on bad input (no
/// contacts, a normal that is not unit length, a non-positive maximum force, fewer than 3 edges).
ForceSolution optimizeForces(const ForceProblem &problem);

/// optimizeForces, and when no forces balance the whole external wrench(es): the forces that
/// balance the largest share of them (to 1/128, by bisection), `feasible` false and the reason
/// kept. Share 0 is the strongest squeeze whose forces cancel. The fingers then press with forces
/// that do not throw the object when it is let go, unlike their maximum forces along the normals.
ForceSolution optimizeLargestShare(const ForceProblem &problem);

} // namespace gw::sim
