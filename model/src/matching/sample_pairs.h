#pragma once

#include <cstdint>
#include <span>

namespace gw::model {

/// The pairs of surface samples the shape distributions compare: `pairs` pairs of indices below
/// `points`, drawn from a Mersenne Twister seeded with 2 (first, second, first, second, ...). The
/// draw depends on nothing else, so it is made once per size and shared (thread-safe) instead of
/// drawn again for every object.
std::span<const std::uint32_t> samplePairs(std::size_t points, int pairs);

} // namespace gw::model
