#pragma once

#include "model/bodies/hand.h"
#include "model/database/database.h"
#include "model/io/package_path.h"
#include "sim/refinement/refinement.h"

#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace gw::app {

/// How one grasp of a batch refinement went.
struct BatchOutcome {
    std::string entry;
    std::string grasp;     ///< its name, "grasp N" (1-based) when it has none
    std::size_t index = 0; ///< among its entry's grasps
    bool done = false;     ///< refined; false when cancelled before it started, or when it failed
    bool passed = false;   ///< the validation's verdict
    std::string reason;    ///< why the validation failed; empty when it passed
    std::string error;     ///< the exception's message when refining it failed
    double epsilonBefore = 0.0, epsilonAfter = 0.0; ///< L1, as closed and after refinement
    bool forceClosureBefore = false, forceClosureAfter = false;
    int evaluations = 0;  ///< closings tried
    double seconds = 0.0; ///< wall-clock
    model::Grasp refined; ///< the grasp with the refinement stored in it (when done)
};

/// Refines and validates many stored grasps of a database, each on its entry's object
/// (refineStoredGrasp), on worker threads. The database itself is not touched: results() says
/// what to write back, and the caller writes it on its own thread in one edit.
class BatchRefinement {
public:
    /// Loads every entry's object now (model::entryObject: relative to `folder`). Throws
    /// model::LoadError for an object that does not load.
    BatchRefinement(std::shared_ptr<const model::Hand> hand, std::vector<model::DatabaseEntry> entries,
        const std::filesystem::path &folder, const model::PackagePath &packages, sim::RefinementOptions options = {});

    /// Grasps to refine.
    std::size_t size() const { return m_tasks.size(); }
    const std::vector<model::DatabaseEntry> &entries() const { return m_entries; }

    /// Called as each grasp ends, on the thread that refined it, one call at a time, with how many
    /// have ended so far.
    using Report = std::function<void(const BatchOutcome &, std::size_t ended)>;

    /// Refines every grasp, `jobs` at once, each on a fresh thread of its own, and returns the
    /// outcomes in the order of the entries and their grasps, whatever the order they ended in.
    /// Once `cancel` is set, or a grasp fails, no more start; those that run finish. A grasp's
    /// result depends on nothing but the grasp, so the outcomes do not depend on `jobs` (but for
    /// the seconds), and each is what `graspwright refine` gives for that grasp.
    std::vector<BatchOutcome> run(int jobs, const Report &report = {}, const std::atomic<bool> *cancel = nullptr);

    /// The entries with a refined grasp, each with all its grasps (refined ones replaced), in order.
    std::vector<std::pair<std::string, std::vector<model::Grasp>>> results(
        const std::vector<BatchOutcome> &outcomes) const;

private:
    struct Task {
        std::size_t entry, grasp;
    };
    BatchOutcome refine(const Task &task) const;

    std::shared_ptr<const model::Hand> m_hand;
    std::vector<model::DatabaseEntry> m_entries;
    std::vector<std::shared_ptr<const model::GraspObject>> m_objects;
    std::vector<Task> m_tasks;
    sim::RefinementOptions m_options;
};

/// Every entry of a database in the tree's order, depth first (reads every subtree).
std::vector<model::DatabaseEntry> allEntries(const model::Database &database);

/// "pen / template: passed (1.23 s)", or the validation's reason, or the error.
std::string outcomeLine(const BatchOutcome &outcome);

} // namespace gw::app
