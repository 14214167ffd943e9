#pragma once

#include <Eigen/Core>

#include <array>
#include <optional>
#include <span>
#include <vector>

namespace gw::sim {

/// A point contact with friction: where it is and its unit normal pointing into the object
/// (metres).
struct Contact {
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

/// What evaluateGrasp computes and how.
struct QualityOptions {
    double friction = 0.5; ///< Coulomb coefficient mu
    int coneEdges = 8;     ///< k: edges of the linearised friction cone
    /// Soft-finger contacts: the moment about its normal a contact resists per newton of normal
    /// force (metres; 0: point contacts with friction). It adds two primitive wrenches a contact,
    /// a unit normal force with a moment of +-torsion about the normal (see torsionalFriction()).
    double torsion = 0.0;
    std::optional<Eigen::Vector3d> center; ///< torque reference; default: the contacts' centroid
    /// r; default: the largest distance from the centre to a contact (metres)
    std::optional<double> torqueScale;
    /// Also the 6-D volume of the L1 wrench space. It needs the full hull of all m k wrenches
    /// (milliseconds for 8 contacts, against a fraction of one for epsilon alone), so loops that
    /// only want epsilon, such as refinement, switch it off; volumeL1 is then 0.
    bool volume = true;
    bool linf = true;        ///< also epsilon over the L-infinity wrench space ...
    int linfMaxContacts = 6; ///< ... for grasps of up to this many contacts
};

/// Grasp quality in the Ferrari-Canny sense over unit-normal-force contact wrenches.
struct GraspQuality {
    int graspMatrixRank = 0;   ///< of the 6 x 3m grasp matrix
    bool forceClosure = false; ///< the origin is strictly inside the primitive wrenches' hull
    /// Radius of the largest ball about the origin inside the L1 wrench space.
    double epsilonL1 = 0.0;
    double volumeL1 = 0.0; ///< 6-D volume of the L1 wrench space, when QualityOptions::volume
    /// The same over the L-infinity space: the Minkowski sum over contacts of the hull of 0 and
    /// the contact's cone edges (each contact pushes with a normal force of at most 1).
    std::optional<double> epsilonLinf;
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    double torqueScale = 1.0;
};

/// What one evaluation leaves for the next one of a slightly moved grasp (refinement), for each
/// space: the directions, in the scaled wrench space, whose support points made its last inner hull
/// and that hull's facets as indices into them. The next search first checks that hull on the
/// moved wrenches, which needs no qhull call when its shape has not changed. Any content is safe;
/// a stale one only costs time.
struct QualityWarmStart {
    std::vector<Eigen::Matrix<double, 6, 1>> l1;   ///< for epsilonL1
    std::vector<std::array<int, 6>> l1Facets;      ///< indices into l1
    std::vector<Eigen::Matrix<double, 6, 1>> linf; ///< for epsilonLinf
    std::vector<std::array<int, 6>> linfFacets;    ///< indices into linf
};

/// The primitive wrenches (6 x mk): edge j of contact i is the force n_i + mu (cos a_j t1 +
/// sin a_j t2), a_j = 2 pi j / k, t1 = n x e normalised (e the coordinate axis with the smallest
/// |n| component, the first on a tie), t2 = n x t1, with torque (p_i - center) x f / r below it.
/// With `torsion` > 0 each contact has two more (6 x m(k+2)): the force n_i with the torque
/// ((p_i - center) x n_i +- torsion n_i) / r, the linearised soft finger.
Eigen::Matrix<double, 6, Eigen::Dynamic> primitiveWrenches(std::span<const Contact> contacts, double friction,
    int coneEdges, const Eigen::Vector3d &center, double torqueScale, double torsion = 0.0);

/// The soft-finger torsion coefficient (metres) of a pad pressed into a patch of radius `radius`
/// with Coulomb friction `friction`: 3 pi / 16 mu a, the largest moment about the normal of a
/// Hertzian pressure distribution per newton of normal force.
double torsionalFriction(double friction, double radius);

/// The grasp matrix (6 x 3m) of point contacts with friction, torques divided by `torqueScale`.
Eigen::MatrixXd graspMatrix(std::span<const Contact> contacts, const Eigen::Vector3d &center, double torqueScale);

/// Whether the origin lies strictly inside the convex hull of the wrenches, by a linear programme
/// (COIN-OR Clp): the largest t with sum lambda_j w_j = 0, sum lambda_j = 1, lambda_j >= t. With
/// rank 6 that is force closure. `margin` gets t.
bool originStrictlyInside(const Eigen::Matrix<double, 6, Eigen::Dynamic> &wrenches, double *margin = nullptr);

/// Everything above for a set of contacts. Epsilon comes from a nearest-facet search over small
/// inner hulls that is exact (it ends when a facet of the inner hull also bounds the whole space)
/// and needs no full hull; the volume alone does. Throws std::invalid_argument for no contacts, a
/// normal that is not unit length within 1e-6, a non-finite value, fewer than 3 cone edges or a
/// negative friction.
GraspQuality evaluateGrasp(std::span<const Contact> contacts, const QualityOptions &options = {});

/// The same, starting from what the previous evaluation of a nearby grasp left in `warm` and
/// leaving there what the next one can use.
GraspQuality evaluateGrasp(std::span<const Contact> contacts, const QualityOptions &options, QualityWarmStart &warm);

} // namespace gw::sim
