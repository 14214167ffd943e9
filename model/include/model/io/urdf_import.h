#pragma once

#include "model/io/package_path.h"
#include "model/kinematics/kinematic_model.h"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace gw::model {

/// One mesh a URDF names and the file it resolved to.
struct MeshReference {
    std::string link;
    std::string uri;
    std::string file;
    bool collision = false;
};

struct UrdfImport {
    std::shared_ptr<const KinematicModel> model;
    std::vector<MeshReference> meshes;
};

/// Reads a URDF file into a finalized KinematicModel, loading every visual and collision mesh it
/// names. Mesh URIs resolve through `packages` (see PackagePath). Throws LoadError naming the URDF
/// and, for a mesh that cannot be found or read, the link, the URI and every place searched.
UrdfImport importUrdf(const std::filesystem::path &file, const PackagePath &packages = {});

/// The same for URDF text held in memory; `file` names it in errors and anchors relative mesh
/// paths.
UrdfImport importUrdfText(std::string text, const std::filesystem::path &file, const PackagePath &packages = {});

} // namespace gw::model
