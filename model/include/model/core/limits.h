#pragma once
// The limits on what Graspwright reads, in one place (docs/file-formats.md, "Limits"): a file past
// them is refused with a sentence that names it and the limit, before anything is allocated for it.

#include <cstddef>
#include <filesystem>

namespace gw::model::limits {

/// Any text file Graspwright reads (XML, URDF, YAML, JSON): 512 MiB. A database keeps its entries in
/// subtree files of a few megabytes, so only a hostile or broken file comes near it.
inline constexpr std::size_t kTextFileBytes = std::size_t(512) << 20;
/// A mesh file handed to assimp: 1 GiB.
inline constexpr std::size_t kMeshFileBytes = std::size_t(1) << 30;
/// Vertices of one mesh after assimp has read it (its triangles come to about twice as many):
/// 2^24, sixteen million, a hundred times a fine scan's.
inline constexpr std::size_t kMeshVertices = std::size_t(1) << 24;
/// Elements nested in one XML document, URDFs included (checked before urdfdom, whose parser
/// recurses, sees the text): 256. Graspwright's own files nest fewer than 12, a URDF 4.
inline constexpr int kXmlDepth = 256;

/// Contacts of one grasp quality (`quality --contacts`): a hand's links and palm come to about 20.
inline constexpr std::size_t kContacts = 64;
/// Edges of a friction cone's pyramid.
inline constexpr int kConeEdges = 32;
/// Contact wrenches (contacts times cone edges) whose hull a quality computes: 384 keeps qhull's
/// six-dimensional hull under a second (measured: 384 in 0.8 s, 512 in 1.2 s, 1024 in 5 to 6 s).
inline constexpr std::size_t kContactWrenches = 384;

/// Throws LoadError naming `file` unless it is a regular file (after symbolic links) of at most
/// `maxBytes`: a folder, a FIFO, a device or a socket is refused before it is opened.
void checkRegularFile(const std::filesystem::path &file, std::size_t maxBytes);

} // namespace gw::model::limits
