#pragma once
// The binary formats' writers and readers, behind exportGrasps and importGrasps.

#include "model/exchange/exchange.h"

#include <filesystem>
#include <string>

namespace gw::model {
struct Hand;
}

namespace gw::model::exchange::detail {

/// DexGraspBench: the bytes of a .npy holding one dict (np.load(f, allow_pickle=True).item()).
std::string writeDexGraspBench(const ObjectGrasps &object, const ExchangeHand &hand);
ObjectGrasps readDexGraspBench(const std::filesystem::path &file, const ExchangeHand &hand);

/// Throws std::invalid_argument unless the hand has two fingers (jaws), as ACRONYM's grippers.
void checkTwoJaws(const Hand &hand);
/// ACRONYM: an HDF5 file, written to a temporary file beside `file` and renamed over it.
void writeAcronym(const ObjectGrasps &object, const ExchangeHand &hand, const std::filesystem::path &file);
ObjectGrasps readAcronym(const std::filesystem::path &file, const ExchangeHand &hand);

} // namespace gw::model::exchange::detail
