#include "database/similar_grasps.h"

#include "model/database/entry_object.h"
#include "model/grasp/grasp_template.h"
#include "model/kinematics/kinematics.h"
#include "model/matching/descriptor.h"

#include <map>
#include <mutex>
#include <stdexcept>

namespace gw::app {

model::QueryResult findSimilar(
    const model::Database &database, const model::GraspObject &object, int k, const std::string &type)
{
    model::QueryOptions options;
    options.k = k;
    options.type = type;
    return database.query(
        model::describeObject(object, model::descriptorMethod(database.options().descriptor)), options);
}

namespace {

/// Points on the object's surface for fitting and projecting contacts.
model::TransferTarget targetOf(const model::GraspObject &object)
{
    model::TransferTarget t;
    t.measures = object.measures;
    model::KinematicState state(*object.model);
    model::forwardKinematics(*object.model, state, object.model->neutralConfiguration());
    t.surface = model::sampleSurfacePoints(*object.model, state, 4096, 7u);
    return t;
}

/// The hand's aperture (GraspTemplate::aperture(): 2,000 configurations of forward kinematics),
/// computed once per hand model while the model lives.
double apertureOf(const model::Hand &hand)
{
    static std::mutex mutex;
    static std::map<const model::KinematicModel *, std::pair<std::weak_ptr<const model::KinematicModel>, double>> known;
    std::lock_guard lock(mutex);
    auto it = known.find(hand.model.get());
    if (it != known.end() && !it->second.first.expired())
        return it->second.second;
    std::erase_if(known, [](const auto &k) { return k.second.first.expired(); });
    const double aperture = model::GraspTemplate(hand).aperture();
    known[hand.model.get()] = { hand.model, aperture };
    return aperture;
}

} // namespace

model::TransferResult transferFromHits(const model::Database &database, std::span<const model::QueryHit> hits,
    const TransferRequest &request, const model::Hand &hand, const model::GraspObject &object,
    const model::PackagePath &packages)
{
    if (request.hit >= hits.size())
        throw std::out_of_range("there is no match " + std::to_string(request.hit + 1) + " (the query found "
            + std::to_string(hits.size()) + ")");
    const model::QueryHit &chosen = hits[request.hit];
    if (request.grasp >= chosen.entry.grasps.size())
        throw std::out_of_range("entry '" + chosen.entry.name + "' has no grasp " + std::to_string(request.grasp + 1)
            + " (it has " + std::to_string(chosen.entry.grasps.size()) + ")");
    std::vector<model::TransferSource> sources;
    auto source = [&](const model::QueryHit &h, const model::Grasp &g) {
        sources.push_back({ g, model::entryMeasures(h.entry, database.folder(), packages), h.distance, h.entry.name });
    };
    const model::Grasp &grasp = chosen.entry.grasps[request.grasp];
    source(chosen, grasp);
    if (request.interpolate)
        for (std::size_t i = request.hit + 1; i < hits.size(); ++i) {
            if (hits[i].distance > 1.25 * chosen.distance)
                break;
            for (const model::Grasp &g : hits[i].entry.grasps)
                if (g.type == grasp.type) {
                    source(hits[i], g);
                    break;
                }
        }
    model::TransferOptions options;
    options.aperture = apertureOf(hand);
    return model::transferGrasp(sources, targetOf(object), options);
}

ProposedGrasp proposeGrasp(const model::Database &database, std::span<const model::QueryHit> hits,
    const TransferRequest &request, const model::Hand &hand, const model::GraspObject &object, bool refine,
    const sim::RefinementOptions &options, const model::PackagePath &packages, const sim::RefinementProgress &progress)
{
    ProposedGrasp p;
    p.transfer = transferFromHits(database, hits, request, hand, object, packages);
    p.grasp = p.transfer.grasp;
    if (!refine)
        return p;
    const std::string note = p.grasp.provenance.note;
    p.refinement = refineStoredGrasp(hand, object, p.grasp, options, progress);
    p.grasp.provenance.note = "retrieved " + note + "; refined";
    return p;
}

} // namespace gw::app
