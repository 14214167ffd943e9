#include "database/database_refinement.h"

#include "refinement/grasp_refinement.h"

#include "model/database/entry_object.h"
#include "model/grasp/grasp_template.h"

#include <chrono>
#include <cstdio>
#include <mutex>
#include <thread>

namespace gw::app {

BatchRefinement::BatchRefinement(std::shared_ptr<const model::Hand> hand, std::vector<model::DatabaseEntry> entries,
    const std::filesystem::path &folder, const model::PackagePath &packages, sim::RefinementOptions options)
    : m_hand(std::move(hand))
    , m_entries(std::move(entries))
    , m_options(std::move(options))
{
    for (std::size_t e = 0; e < m_entries.size(); ++e) {
        m_objects.push_back(
            std::make_shared<const model::GraspObject>(model::entryObject(m_entries[e], folder, packages)));
        for (std::size_t g = 0; g < m_entries[e].grasps.size(); ++g)
            m_tasks.push_back({ e, g });
    }
}

BatchOutcome BatchRefinement::refine(const Task &task) const
{
    const model::DatabaseEntry &entry = m_entries[task.entry];
    BatchOutcome out;
    out.entry = entry.name;
    out.index = task.grasp;
    out.refined = entry.grasps[task.grasp];
    out.grasp = out.refined.name.empty() ? "grasp " + std::to_string(task.grasp + 1) : out.refined.name;
    const auto t0 = std::chrono::steady_clock::now();
    try {
        out.refined.validation.reset(); // a stale record must not outlive a refinement without one
        const RefinedGrasp r = refineStoredGrasp(*m_hand, *m_objects[task.entry], out.refined, m_options);
        const sim::RefinementResult &result = r.result;
        out.done = true;
        out.epsilonBefore = result.before.epsilonL1;
        out.epsilonAfter = result.after.epsilonL1;
        out.forceClosureBefore = result.before.forceClosure;
        out.forceClosureAfter = result.after.forceClosure;
        out.evaluations = result.evaluations;
        if (result.validation) {
            out.passed = result.validation->passed;
            out.reason = result.validation->reason;
        } else {
            out.reason = "no finger touches the object";
        }
    } catch (const std::exception &e) {
        out.done = false;
        out.error = e.what();
    }
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

std::vector<BatchOutcome> BatchRefinement::run(int jobs, const Report &report, const std::atomic<bool> *cancel)
{
    std::vector<BatchOutcome> outcomes(m_tasks.size());
    for (std::size_t i = 0; i < m_tasks.size(); ++i) { // what a grasp that never starts reports
        const Task &t = m_tasks[i];
        outcomes[i].entry = m_entries[t.entry].name;
        outcomes[i].index = t.grasp;
        const std::string &name = m_entries[t.entry].grasps[t.grasp].name;
        outcomes[i].grasp = name.empty() ? "grasp " + std::to_string(t.grasp + 1) : name;
    }
    std::atomic<std::size_t> next{ 0 };
    std::atomic<bool> failed{ false };
    std::mutex reporting;
    std::size_t ended = 0;
    auto work = [&] {
        for (;;) {
            if (failed.load() || (cancel && cancel->load()))
                return;
            const std::size_t i = next.fetch_add(1);
            if (i >= m_tasks.size())
                return;
            // sim::refineGrasp refines on threads of its own, so a grasp's result does not depend
            // on which grasps this worker refined before it.
            BatchOutcome out = refine(m_tasks[i]);
            if (!out.error.empty())
                failed = true;
            std::lock_guard lock(reporting);
            outcomes[i] = std::move(out);
            ++ended;
            if (report)
                report(outcomes[i], ended);
        }
    };
    const std::size_t workers = std::min<std::size_t>(std::size_t(std::max(jobs, 1)), m_tasks.size());
    if (workers <= 1) {
        work();
    } else {
        std::vector<std::thread> threads;
        for (std::size_t w = 0; w < workers; ++w)
            threads.emplace_back(work);
        for (std::thread &t : threads)
            t.join();
    }
    return outcomes;
}

std::vector<std::pair<std::string, std::vector<model::Grasp>>> BatchRefinement::results(
    const std::vector<BatchOutcome> &outcomes) const
{
    std::vector<std::pair<std::string, std::vector<model::Grasp>>> out;
    for (std::size_t i = 0; i < outcomes.size() && i < m_tasks.size(); ++i) {
        if (!outcomes[i].done)
            continue;
        const model::DatabaseEntry &entry = m_entries[m_tasks[i].entry];
        if (out.empty() || out.back().first != entry.name)
            out.emplace_back(entry.name, entry.grasps);
        out.back().second[m_tasks[i].grasp] = outcomes[i].refined;
    }
    return out;
}

std::vector<model::DatabaseEntry> allEntries(const model::Database &database)
{
    std::vector<model::DatabaseEntry> out;
    const std::optional<model::NodeInfo> root = database.root();
    if (!root)
        return out;
    std::vector<model::NodeInfo> stack{ *root };
    while (!stack.empty()) {
        const model::NodeInfo node = stack.back();
        stack.pop_back();
        if (node.leaf) {
            for (model::DatabaseEntry &e : database.entries(node.path))
                out.push_back(std::move(e));
            continue;
        }
        std::vector<model::NodeInfo> kids = database.children(node.path);
        stack.insert(stack.end(), kids.rbegin(), kids.rend());
    }
    return out;
}

std::string outcomeLine(const BatchOutcome &o)
{
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, " (%.2f s)", o.seconds);
    const std::string verdict = !o.error.empty() ? "failed to refine: " + o.error
        : !o.done                                ? "not refined"
        : o.passed                               ? "passed"
                                                 : o.reason;
    return o.entry + " / " + o.grasp + ": " + verdict + seconds;
}

} // namespace gw::app
