#pragma once
// A database entry as bytes (little-endian, every field of DatabaseEntry and its grasps), for the
// compact read-only library file (grasp_library.cpp). Reading checks every length against the
// bytes there are and throws std::runtime_error for a record that does not fit.

#include "model/database/database.h"

#include <cstddef>
#include <string>
#include <string_view>

namespace gw::model::binary {

/// Appends `entry` (without its descriptor, which the library keeps in a block of its own).
void writeEntry(std::string &out, const DatabaseEntry &entry);

/// Reads an entry written by writeEntry from `bytes`; the descriptor is left empty.
DatabaseEntry readEntry(std::string_view bytes);

} // namespace gw::model::binary
