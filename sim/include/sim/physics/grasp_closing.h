#pragma once

#include <Eigen/Geometry>

#include <memory>
#include <vector>

namespace gw::model {
struct GraspObject;
struct Hand;
} // namespace gw::model

namespace gw::sim {

/// A contact between the hand and the object: the finger (its index in Hand::fingers, -1 for the
/// palm), the hand link, the point on the object's surface and the normal into the object (world
/// frame), and the signed distance between them (negative: they overlap).
struct FoundContact {
    int finger = -1;
    int link = -1;
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
    double distance = 0.0;
};

/// The collision geometry of a hand's links and of an object (Bullet shapes: primitives, meshes as
/// convex hulls), built once and queried for distances as the fingers move.
class GraspGeometry {
public:
    GraspGeometry(const model::Hand &hand, const model::GraspObject &object);
    ~GraspGeometry();
    GraspGeometry(const GraspGeometry &) = delete;
    GraspGeometry &operator=(const GraspGeometry &) = delete;

    const model::Hand &hand() const;
    const model::GraspObject &object() const;
    /// Which finger a hand link belongs to: its index, -1 for the palm, -2 for neither (an arm link).
    int fingerOf(int link) const;
    bool hasShape(int link) const;
    /// The signed distance from link `link` at `linkPose` to the object at `objectPose` (world), with
    /// the nearest point on the object and the normal into it there. Infinity for a link without a
    /// shape.
    double distance(int link, const Eigen::Isometry3d &linkPose, const Eigen::Isometry3d &objectPose,
        Eigen::Vector3d *point = nullptr, Eigen::Vector3d *normal = nullptr) const;

private:
    struct Private;
    std::unique_ptr<Private> d;
};

struct ClosingOptions {
    double touchDistance = 5e-4; ///< a finger stops when it is this close to the object, metres
    double maxStep = 0.05;       ///< the largest step of any joint, radians or metres
};

struct ClosingResult {
    Eigen::VectorXd q;                  ///< where every finger stopped
    std::vector<FoundContact> contacts; ///< one per finger that touched, then the palm if it does
    std::vector<bool> touched;          ///< per finger
    bool startedInContact = false;      ///< some finger touched the object before moving
    /// The deepest a link of no finger and not the palm reaches into the object at q, metres (0:
    /// none inside), and which: a four-bar's knuckle that moves with the fingers but that no
    /// finger's closing stops at (the Robotiq 2F-85's inner knuckles 10 mm inside a can), an arm's link.
    double linkagePenetration = 0.0;
    int linkageLink = -1;
};

/// Closes the fingers from `from` toward `to` (configurations of the hand's model) with the hand's
/// base at `handBase` and the object fixed at `objectPose`: every finger moves until it touches,
/// the others go on (GraspIt!'s auto-grasp). Steps are conservative (no finger passes through a thin
/// object) and the touch is found by bisection to within a tenth of the touch distance.
ClosingResult closeFingers(const GraspGeometry &geometry, const Eigen::Isometry3d &handBase,
    const Eigen::VectorXd &from, const Eigen::VectorXd &to, const Eigen::Isometry3d &objectPose,
    const ClosingOptions &options = {});

/// The contacts of a configuration as it stands: per finger its nearest link within `within`
/// metres, then the palm.
std::vector<FoundContact> findContacts(const GraspGeometry &geometry, const Eigen::Isometry3d &handBase,
    const Eigen::VectorXd &q, const Eigen::Isometry3d &objectPose, double within);

} // namespace gw::sim
