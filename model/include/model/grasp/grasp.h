#pragma once

#include <Eigen/Geometry>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace gw::model {

/// Joint values by joint name (radians, metres): a grasp names its joints so it survives a hand
/// whose joint order changes.
using JointValues = std::map<std::string, double>;

/// One timed point of a finger path: the hand's joints and the wrist at a phase.
struct GraspWaypoint {
    std::string phase; ///< "approach", "preshape", "close", ...
    double time = 0.0; ///< seconds from the start of the path
    JointValues joints;
    Eigen::Isometry3d wrist = Eigen::Isometry3d::Identity(); ///< object frame

    bool operator==(const GraspWaypoint &o) const
    {
        return phase == o.phase && time == o.time && joints == o.joints && wrist.matrix() == o.wrist.matrix();
    }
};

/// One contact of a grasp: which finger (or "palm") touches where, the force it should apply and
/// whether it is active (force controlled) or passive (position held). Point and normal are in the
/// object frame; the normal points into the object.
struct GraspContact {
    std::string finger;
    std::string link; ///< the hand link that touches, empty when not known
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
    double force = 2.0; ///< desired normal force, newtons
    bool active = true;
    std::optional<Eigen::Vector3d> appliedForce; ///< from force refinement: on the object, object frame

    bool operator==(const GraspContact &o) const
    {
        return finger == o.finger && link == o.link && point == o.point && normal == o.normal && force == o.force
            && active == o.active && appliedForce == o.appliedForce;
    }
};

/// Grasp quality as last computed (sim::evaluateGrasp), stored with the grasp.
struct GraspQualityRecord {
    bool forceClosure = false;
    double epsilonL1 = 0.0;
    double volumeL1 = 0.0;
    std::optional<double> epsilonLinf;
    int graspMatrixRank = 0;
    double friction = 0.5; ///< the coefficient it was computed with
    int coneEdges = 8;

    bool operator==(const GraspQualityRecord &) const = default;
};

/// The object's drift from its pose in the hand at one time of a validation run.
struct DriftSample {
    double time = 0.0;        ///< seconds
    double translation = 0.0; ///< metres
    double rotation = 0.0;    ///< radians

    bool operator==(const DriftSample &) const = default;
};

/// One trial of a parametric study: how the object was perturbed from the grasp's nominal world and
/// whether the grasp held it.
struct StudyTrialRecord {
    Eigen::Vector3d offset = Eigen::Vector3d::Zero(); ///< metres, the object's frame (z up)
    double angle = 0.0;                               ///< radians, about `axis` through the centroid
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
    double frictionScale = 1.0;
    double massScale = 1.0;
    bool passed = false;
    double maxTranslation = 0.0; ///< metres, the object in the hand
    double maxRotation = 0.0;    ///< radians
    std::string reason;          ///< why it failed

    bool operator==(const StudyTrialRecord &) const = default;
};

/// A parametric study of the grasp (paper SV.B, TABLE I): its name ("paper", a grid file's, or
/// "monte-carlo"), when it ran, how the hand met the perturbed object, the palm offset of the
/// revision it ran on (0: the grasp as stored), the success rate with its Wilson 95 % interval and
/// every trial that ran.
struct StudyRecord {
    std::string name;
    std::string kind = "grid"; ///< "grid" (a TABLE I) or "monte-carlo"
    std::string time;          ///< ISO 8601, UTC
    bool handFollows = false;  ///< the hand re-aimed at the object's new place
    double palmOffset = 0.0;   ///< metres back along the approach
    int passed = 0;
    double low = 0.0, high = 1.0; ///< the success rate's 95 % interval
    std::vector<StudyTrialRecord> trials;

    bool operator==(const StudyRecord &) const = default;
    /// The same study of the same grasp: a rerun replaces it.
    bool sameStudy(const StudyRecord &o) const
    {
        return name == o.name && kind == o.kind && handFollows == o.handFollows && palmOffset == o.palmOffset;
    }
};

/// One direction of gravity of a validation: its verdict, largest drift and why it failed.
struct GravityVerdict {
    std::string direction; ///< "-z", "+z", "+x", "-x", "+y", "-y" (the object's axes)
    bool passed = false;
    double maxTranslation = 0.0; ///< metres
    double maxRotation = 0.0;    ///< radians
    std::string reason;          ///< empty when it held

    bool operator==(const GravityVerdict &) const = default;
};

/// A validation run: lift and hold under gravity, then shake; passed when the drift stayed within
/// the tolerances in every direction of gravity it ran in. The parametric studies of the grasp are
/// kept with it.
struct ValidationRecord {
    /// "six-directions" (gravity along each of the object's axes, the standard), or "down" (the
    /// paper's single lift; every file of format version 1).
    std::string gravity = "down";
    std::vector<GravityVerdict> directions; ///< with "six-directions": each that ran, in order
    bool passed = false;
    std::string reason;                             ///< why it failed, empty when it passed
    double translationTolerance = 0.01;             ///< metres
    double rotationTolerance = 0.17453292519943295; ///< radians (10 degrees)
    double shakeAcceleration = 0.0;                 ///< m/s^2, peak
    double duration = 0.0;                          ///< simulated seconds
    double maxTranslation = 0.0;
    double maxRotation = 0.0;
    std::vector<DriftSample> drift;
    std::vector<StudyRecord> studies;

    /// Keeps `study`, in place of an earlier run of the same study.
    void storeStudy(StudyRecord study)
    {
        for (StudyRecord &s : studies)
            if (s.sameStudy(study)) {
                s = std::move(study);
                return;
            }
        studies.push_back(std::move(study));
    }

    bool operator==(const ValidationRecord &) const = default;
};

/// Who made a grasp, when and how.
struct Provenance {
    std::string author;
    std::string time;                  ///< ISO 8601, UTC ("2026-12-13T14:05:00Z")
    std::string method = "supervised"; ///< "supervised", "retrieved", "refined", "generated", "template", "imported"
    std::string note;

    bool operator==(const Provenance &) const = default;
};

/// What the database returns for an object: the paper's grasp. The wrist pose, path and contacts are
/// in the object's frame so the grasp moves with the object.
struct Grasp {
    std::string name;
    std::string type = "fingertip";                          ///< "fingertip" (precision) or "whole-hand" (power)
    std::string hand;                                        ///< the hand's name
    Eigen::Isometry3d wrist = Eigen::Isometry3d::Identity(); ///< the hand's base in the object frame
    std::string preshape;            ///< the hand preshape it starts from, empty when none is named
    JointValues joints;              ///< the grasp's closed configuration
    std::vector<GraspWaypoint> path; ///< in time order
    std::vector<GraspContact> contacts;
    std::string algorithm = "fingertip-spherical"; ///< what turns the template into paths and forces
    std::map<std::string, std::string> parameters; ///< the algorithm's parameters
    std::optional<GraspQualityRecord> quality;
    std::optional<ValidationRecord> validation;
    Provenance provenance;

    bool operator==(const Grasp &o) const
    {
        return name == o.name && type == o.type && hand == o.hand && wrist.matrix() == o.wrist.matrix()
            && preshape == o.preshape && joints == o.joints && path == o.path && contacts == o.contacts
            && algorithm == o.algorithm && parameters == o.parameters && quality == o.quality
            && validation == o.validation && provenance == o.provenance;
    }
};

} // namespace gw::model
