#pragma once

// Families of object meshes for retrieval tests and benchmarks: random size and proportions within
// each family, random rotation and mirroring, random tessellation and surface noise.

#include "model/bodies/object.h"

#include <random>
#include <string>
#include <vector>

namespace gw::testing {

/// sphere, cylinder, capsule, box, cone, torus, mug, barbell, pen, bowl, bottle.
const std::vector<std::string> &shapeFamilies();

struct FamilyMember {
    std::string family;
    model::GraspObject object; ///< one mesh link, density of water
};

struct MemberOptions {
    bool rotate = true;    ///< a random rotation and translation
    bool mirror = true;    ///< mirrored with probability 1/2
    bool remesh = true;    ///< a random tessellation (segments around, along)
    double noise = 0.003;  ///< surface noise, fraction of the longest extent (sigma)
    double sizeSpread = 1; ///< 0: the family's mean size and proportions

    /// The family's mean member as it is drawn: no pose, mirroring, remeshing, noise or spread.
    static MemberOptions exact() { return { false, false, false, 0.0, 0.0 }; }
};

/// One random member of a family. Throws std::invalid_argument for an unknown family.
FamilyMember makeMember(const std::string &family, std::mt19937 &rng, const MemberOptions &options = {});

/// A one-link object of a mesh (water density), as loadObject() would make of a mesh file.
model::GraspObject meshObject(std::shared_ptr<const model::TriangleMesh> mesh, const std::string &name);

} // namespace gw::testing
