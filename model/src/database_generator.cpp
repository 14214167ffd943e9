#include "model/database_generator.h"

#include "database_impl.h"
#include "model/descriptor.h"
#include "model/grasp_template.h"
#include "model/kinematics.h"
#include "model/pose.h"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace gw::model {

ParametricShape randomShape(std::mt19937 &rng)
{
    std::uniform_real_distribution<double> u(0.0, 1.0);
    auto between = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
    ParametricShape s;
    s.kind = static_cast<ParametricShape::Kind>(std::uniform_int_distribution<int>(0, 4)(rng));
    switch (s.kind) {
    case ParametricShape::Kind::Sphere:
        s.size = { between(0.01, 0.06) };
        break;
    case ParametricShape::Kind::Cylinder:
        s.size = { between(0.004, 0.04), between(0.03, 0.15) };
        break;
    case ParametricShape::Kind::Box:
        s.size = { between(0.015, 0.12), between(0.015, 0.12), between(0.015, 0.12) };
        break;
    case ParametricShape::Kind::Capsule:
        s.size = { between(0.005, 0.03), between(0.02, 0.1) };
        break;
    case ParametricShape::Kind::Torus: {
        const double major = between(0.015, 0.06);
        s.size = { major, major * between(0.15, 0.5) };
        break;
    }
    }
    const double pi = std::numbers::pi;
    s.pose.linear() = rotationFromRpy({ between(-pi, pi), between(-pi / 2, pi / 2), between(-pi, pi) });
    return s;
}

void generateEntries(Database &database, const Hand &hand, const GenerateOptions &options,
    const std::function<void(std::size_t)> &progress)
{
    const DescriptorMethod &method = descriptorMethod(database.options().descriptor);
    const GraspTemplate grasps(hand);
    std::mt19937 rng(options.seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);

    struct Computed {
        ParametricShape shape;
        std::vector<float> descriptor;
        ShapeMeasures measures;
    };
    std::vector<Computed> computed;
    const std::size_t base = std::max<std::size_t>(1, std::min(options.entries, options.computedShapes));

    Database::Impl &impl = database.implementation();
    WriteLock lock(impl);
    impl.noEvict = true;
    impl.loadNames();
    // An empty database is built in one go (full nodes, tight balls); one that holds entries
    // already takes the new ones by insertion.
    const bool bulk = options.bulk && !impl.root;
    std::vector<DatabaseEntry> built;
    if (bulk)
        built.reserve(options.entries);
    char name[64];
    for (std::size_t i = 0; i < options.entries; ++i) {
        DatabaseEntry e;
        ShapeMeasures measures;
        e.surface.friction = std::round((0.3 + 0.7 * u(rng)) * 100) / 100;
        e.surface.soft = u(rng) < 0.2;
        e.surface.stiffness = e.surface.soft ? std::round(5000 + 45000 * u(rng)) : 0.0;
        e.surface.fragile = u(rng) < 0.1;
        if (i < base) {
            Computed c;
            c.shape = randomShape(rng);
            const auto model = shapeModel(c.shape);
            KinematicState state(*model);
            forwardKinematics(*model, state, model->neutralConfiguration());
            c.descriptor = method.compute(*model, state, e.surface);
            c.measures = measureShape(*model, state);
            e.shape = c.shape;
            e.descriptor = c.descriptor;
            measures = c.measures;
            computed.push_back(std::move(c));
        } else {
            const Computed &c = computed[std::uniform_int_distribution<std::size_t>(0, base - 1)(rng)];
            const double scale = 0.97 + 0.06 * u(rng);
            e.shape = c.shape;
            for (double &s : e.shape->size)
                s *= scale;
            e.descriptor = method.variant(c.descriptor, scale, e.surface, rng);
            measures = c.measures;
            measures.extents *= scale;
            measures.volume *= scale * scale * scale;
        }
        const std::string_view family = shapeKindName(e.shape->kind);
        std::snprintf(name, sizeof name, "%.*s-%07zu", int(family.size()), family.data(), i);
        e.name = name;
        while (impl.names.count(e.name)) // a database that holds generated entries already
            e.name += "+";
        e.family = std::string(family);
        e.mass = std::round(measures.volume * (500 + 1000 * u(rng)) * 1e5) / 1e5 + 1e-5;
        const std::string type = measures.extents[1] > 0.05 ? "whole-hand" : "fingertip";
        Grasp g = grasps.placeCompact(measures, type);
        g.name = "generated";
        g.provenance.method = "generated";
        e.grasps.push_back(std::move(g));
        impl.names.insert(e.name);
        if (bulk)
            built.push_back(std::move(e));
        else
            impl.insert(std::move(e));
        if (progress && (i + 1) % 10000 == 0)
            progress(i + 1);
    }
    if (bulk)
        impl.bulkLoad(std::move(built));
    impl.noEvict = false;
}

} // namespace gw::model
