#pragma once

#include "refinement/grasp_refinement.h"

#include "model/bodies/hand.h"
#include "model/bodies/object.h"
#include "model/database/database.h"
#include "model/grasp/grasp_transfer.h"
#include "model/io/package_path.h"

#include <optional>
#include <span>
#include <string>

namespace gw::app {

/// The k entries most similar to an object that have a grasp (of `type`, when given), nearest
/// first, with the distance per descriptor component (paper SIII.E, "Find Similar").
model::QueryResult findSimilar(
    const model::Database &database, const model::GraspObject &object, int k, const std::string &type = {});

/// What a transfer is asked to do.
struct TransferRequest {
    std::size_t hit = 0;     ///< which of the hits to transfer from
    std::size_t grasp = 0;   ///< which of its entry's grasps
    bool interpolate = true; ///< with the hits after it that are about as near (same type)
};

/// The chosen hit's grasp carried to the object (model::transferGrasp), each source's object
/// measured from the database's folder. Throws std::out_of_range for a hit or grasp that is not
/// there, model::LoadError for an entry's object that does not load.
model::TransferResult transferFromHits(const model::Database &database, std::span<const model::QueryHit> hits,
    const TransferRequest &request, const model::Hand &hand, const model::GraspObject &object,
    const model::PackagePath &packages = {});

/// A transferred grasp after the refinement search and validation of "Grasps that hold".
struct ProposedGrasp {
    model::TransferResult transfer;
    std::optional<RefinedGrasp> refinement; ///< empty when not refined
    model::Grasp grasp;                     ///< transferred, refined when asked; provenance says from where
    bool passed() const { return refinement && refinement->result.validation && refinement->result.validation->passed; }
};

/// transferFromHits(), then refineStoredGrasp() unless `refine` is false.
ProposedGrasp proposeGrasp(const model::Database &database, std::span<const model::QueryHit> hits,
    const TransferRequest &request, const model::Hand &hand, const model::GraspObject &object, bool refine,
    const sim::RefinementOptions &options = {}, const model::PackagePath &packages = {},
    const sim::RefinementProgress &progress = {});

} // namespace gw::app
