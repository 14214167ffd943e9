#pragma once

#include "model/grasp/grasp.h"
#include "model/io/xml_document.h"
#include "model/io/xml_writer.h"

#include <Eigen/Geometry>

#include <filesystem>
#include <string>

namespace gw::model {

/// A <grasp> element of a validated document (a standalone grasp file's root or a grasp inside a
/// database leaf) as a Grasp. Throws LoadError "FILE:LINE:COLUMN: sentence" for what the schema
/// cannot say: both rpy and rotation, a matrix that is not a rotation, a joint named twice, a path
/// whose times decrease.
Grasp readGrasp(const XmlElement &element, const std::string &file);

/// Writes `grasp` as a <grasp> element; `standalone` adds the namespace and version of a root.
/// Deterministic: fixed attribute and element order, joints sorted by name, shortest round-trip
/// numbers. Throws std::invalid_argument for a number that is not finite.
void writeGrasp(XmlWriter &writer, const Grasp &grasp, bool standalone = false);

/// A standalone grasp file as a document: the grasp, and the hand and the object it is for
/// (absolute, normal paths; empty where the file names none). In the file they are `<hand href>`
/// and `<object href>`, relative to its folder, so that a folder moved whole still opens.
struct GraspFile {
    Grasp grasp;
    std::filesystem::path hand, object;
};

/// Loads a standalone grasp file (.gwgrasp.xml) with the hand and object it names. Throws
/// LoadError with file, line and column.
GraspFile loadGraspFile(const std::filesystem::path &file);
/// The grasp of a standalone grasp file (loadGraspFile without the references).
Grasp loadGrasp(const std::filesystem::path &file);

/// The text of a standalone grasp file; the hand and object are written relative to `folder`
/// (where the file goes).
std::string writeGraspFile(const GraspFile &file, const std::filesystem::path &folder);
std::string writeGraspFile(const Grasp &grasp);

/// Saves a standalone grasp file atomically, its references relative to the file's folder. Throws
/// SaveError naming the file.
void saveGraspFile(const GraspFile &grasp, const std::filesystem::path &file);
void saveGrasp(const Grasp &grasp, const std::filesystem::path &file);

/// Reads a placement's xyz (metres) and rpy (radians) or rotation (row-major) attributes.
Eigen::Isometry3d readPlacement(const XmlElement &element, const std::string &file);

/// Writes a placement as xyz and rpy when rpy reads back to exactly the same matrix, else as xyz
/// and rotation, so that every pose survives a round trip bit for bit. Identity parts are left out.
void writePlacement(XmlWriter &writer, const Eigen::Isometry3d &pose);

} // namespace gw::model
