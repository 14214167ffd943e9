#include "model/database/database_generator.h"

#include "database/database_impl.h"
#include "model/grasp/grasp_template.h"
#include "model/kinematics/kinematics.h"
#include "model/kinematics/pose.h"
#include "model/matching/descriptor.h"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <mutex>
#include <numbers>
#include <thread>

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

namespace {

/// Runs f(0) .. f(n - 1) on `threads` threads (0: one per core), each index once.
template <typename F> void parallelFor(std::size_t n, unsigned threads, F &&f)
{
    if (threads == 0)
        threads = std::max(1u, std::thread::hardware_concurrency());
    threads = unsigned(std::min<std::size_t>(threads, std::max<std::size_t>(n, 1)));
    std::atomic<std::size_t> next{ 0 };
    std::mutex mutex;
    std::exception_ptr failure; // the first thrown; the others stop taking work
    auto work = [&] {
        try {
            for (std::size_t i; (i = next.fetch_add(1)) < n;)
                f(i);
        } catch (...) {
            next = n;
            std::lock_guard lock(mutex);
            if (!failure)
                failure = std::current_exception();
        }
    };
    {
        std::vector<std::jthread> pool;
        for (unsigned t = 1; t < threads; ++t)
            pool.emplace_back(work);
        work();
    }
    if (failure)
        std::rethrow_exception(failure);
}

} // namespace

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
    const std::size_t base = std::max<std::size_t>(1, std::min(options.entries, options.computedShapes));
    std::vector<Computed> computed;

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

    // Everything random is drawn in entry order from the one generator, so the same seed gives the
    // same database on any number of threads; the computed shapes' descriptors, which draw nothing
    // from it, are then computed on all cores.
    struct Drawn {
        SurfaceProperties surface;
        double density = 0; ///< of a uniform 0..1, drawn after the descriptor's variant
    };
    std::vector<Drawn> drawn(base);
    auto drawSurface = [&](SurfaceProperties &s) {
        s.friction = std::round((0.3 + 0.7 * u(rng)) * 100) / 100;
        s.soft = u(rng) < 0.2;
        s.stiffness = s.soft ? std::round(5000 + 45000 * u(rng)) : 0.0;
        s.fragile = u(rng) < 0.1;
    };
    computed.resize(base);
    for (std::size_t i = 0; i < base; ++i) {
        drawSurface(drawn[i].surface);
        computed[i].shape = randomShape(rng);
        drawn[i].density = u(rng);
    }
    parallelFor(base, options.threads, [&](std::size_t i) {
        Computed &c = computed[i];
        const auto model = shapeModel(c.shape);
        KinematicState state(*model);
        forwardKinematics(*model, state, model->neutralConfiguration());
        c.descriptor = method.compute(*model, state, drawn[i].surface);
        c.measures = measureShape(*model, state);
    });

    char name[64];
    for (std::size_t i = 0; i < options.entries; ++i) {
        DatabaseEntry e;
        ShapeMeasures measures;
        double density = 0;
        if (i < base) {
            const Computed &c = computed[i];
            e.surface = drawn[i].surface;
            e.shape = c.shape;
            e.descriptor = c.descriptor;
            measures = c.measures;
            density = drawn[i].density;
        } else {
            drawSurface(e.surface);
            const Computed &c = computed[std::uniform_int_distribution<std::size_t>(0, base - 1)(rng)];
            const double scale = 0.97 + 0.06 * u(rng);
            e.shape = c.shape;
            for (double &s : e.shape->size)
                s *= scale;
            e.descriptor = method.variant(c.descriptor, scale, e.surface, rng);
            measures = c.measures;
            measures.extents *= scale;
            measures.volume *= scale * scale * scale;
            density = u(rng);
        }
        const std::string_view family = shapeKindName(e.shape->kind);
        std::snprintf(name, sizeof name, "%.*s-%07zu", int(family.size()), family.data(), i);
        e.name = name;
        while (impl.names.count(e.name)) // a database that holds generated entries already
            e.name += "+";
        e.family = std::string(family);
        e.mass = std::round(measures.volume * (500 + 1000 * density) * 1e5) / 1e5 + 1e-5;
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
