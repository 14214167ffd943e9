#pragma once

#include "model/bodies/object.h"
#include "model/database/database.h"

#include <filesystem>

namespace gw::model {

/// The shape measures of an entry's geometry: its parametric shape, or its file (relative to the
/// database folder). Throws LoadError when the file does not load.
ShapeMeasures entryMeasures(
    const DatabaseEntry &entry, const std::filesystem::path &databaseFolder, const PackagePath &packages = {});

/// The object of an entry, to refine its grasps on: its parametric shape, or its file (relative
/// to the database folder), with the entry's surface and, when it records one, its mass (kg);
/// a shape without a mass gets the density of water. Throws LoadError when the file does not
/// load, std::invalid_argument for a shape with bad sizes.
GraspObject entryObject(
    const DatabaseEntry &entry, const std::filesystem::path &databaseFolder, const PackagePath &packages = {});

} // namespace gw::model
