#pragma once

#include "model/grasp/grasp.h"

#include <QString>
#include <QStringList>

#include <Eigen/Geometry>

#include <optional>
#include <vector>

namespace gw::model {
struct Hand;
}
namespace gw::sim {
struct RefinementResult;
}

namespace gw::app {

/// What the refinement manager left on the grasp: the refined contacts with their forces (object
/// frame), the quality before and after, the validation and a log for people.
struct RefinementRecord {
    std::vector<model::GraspContact> contacts;
    std::optional<model::GraspQualityRecord> before;
    std::optional<model::GraspQualityRecord> quality;
    std::optional<model::ValidationRecord> validation;
    int contactsBefore = 0;
    QString wholeHand; ///< a whole-hand grasp's force control, in a sentence ("" for fingertip grasps)
    QStringList log;
    /// The configuration and wrist (world, column-major) the record describes: once the hand
    /// moves, the grasp no longer carries it.
    std::vector<double> q;
    std::vector<double> wrist;

    bool operator==(const RefinementRecord &) const = default;

    /// Whether the record describes the hand at `q` with its wrist at `wrist`.
    bool describes(const Eigen::VectorXd &q, const Eigen::Isometry3d &wrist) const;
    /// Marks the record as describing the hand at `q` and `wrist`.
    void stamp(const Eigen::VectorXd &q, const Eigen::Isometry3d &wrist);
    /// The record's contacts, quality and validation into a grasp.
    void storeInto(model::Grasp &grasp) const;
};

/// The record a stored grasp carries (none when it was never refined), describing the hand at `q`
/// and `wrist`.
RefinementRecord recordOfGrasp(const model::Grasp &grasp, const Eigen::VectorXd &q, const Eigen::Isometry3d &wrist);

/// The record of a refinement, from its result and the grasp sim::storeRefinement made of it: the
/// contacts, the quality before (at `friction` and `coneEdges`) and after, the validation, the log
/// and a whole-hand grasp's force control in a sentence.
RefinementRecord recordOfRefinement(const sim::RefinementResult &result, const model::Grasp &stored,
    const model::Hand &hand, double friction, int coneEdges);

} // namespace gw::app
