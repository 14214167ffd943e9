#pragma once

#include <filesystem>
#include <string_view>

namespace gw::model::detail {

/// Checks every number of a URDF's links and joints as written, before urdfdom reads them (it
/// takes "abc" and "" for 0, "1,5" for 1, and passes NaN and infinity on): origins, masses,
/// inertias, geometry sizes, mesh scales, axes, limits, dynamics, mimics. Each must be a finite
/// number (sizes and lengths above 0, a mass not below 0). Throws LoadError with the file, the
/// element's line and column and the value at fault.
void checkUrdfNumbers(std::string_view text, const std::filesystem::path &file);

} // namespace gw::model::detail
