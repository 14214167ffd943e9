#pragma once

#include "model/bodies/hand.h"
#include "model/bodies/parametric_shape.h"
#include "model/database/database.h"

#include <cstdint>
#include <functional>
#include <limits>
#include <random>

namespace gw::model {

/// What a synthetic database holds.
struct GenerateOptions {
    std::size_t entries = 1000;
    std::uint32_t seed = 1;
    /// Shapes whose descriptors the descriptor code computes (by default all of them); past this
    /// count, entries are copies of computed shapes scaled by up to ±3% (extents scale with them,
    /// D2 is scale-free) with the D2 bins jittered by the sampling noise of the descriptor (sigma
    /// 0.003). A copy is about three times cheaper, but a database of copies is harder to search:
    /// the copies of one shape are a ball of noise whose members an exact search must tell apart.
    std::size_t computedShapes = std::numeric_limits<std::size_t>::max();
    /// An empty database is built in one go (full nodes, tight balls: faster queries); false builds
    /// it by insertion, one entry at a time, as `db add` grows a database.
    bool bulk = true;
    /// Threads that compute the descriptors (0: one per core); the database does not depend on it.
    unsigned threads = 0;
};

/// A random shape of a random family (sphere, cylinder, box, capsule, torus) with sizes a hand can
/// hold (1.5 to 15 cm) and a random orientation about its own centre.
ParametricShape randomShape(std::mt19937 &rng);

/// Adds `options.entries` reproducible synthetic entries to `database` (the same seed gives the
/// same entries, byte for byte once saved): objects of parametric shape families with random
/// sizes, orientations and surface properties, described by the database's descriptor method, each
/// with the hand's template grasp (compact: preshape and wrist). Entry names are
/// "<family>-<number>". `progress` (optional) is told how many entries are in.
void generateEntries(Database &database, const Hand &hand, const GenerateOptions &options,
    const std::function<void(std::size_t)> &progress = {});

} // namespace gw::model
