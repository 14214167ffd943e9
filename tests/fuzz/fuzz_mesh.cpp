// Meshes through assimp with Graspwright's checks (finite vertices, an area, the vertex limit),
// as OBJ, STL (ASCII and binary) or PLY by the input's first byte, then measured as an object.
#include "fuzz_support.h"

#include "model/bodies/object.h"
#include "model/geometry/mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace gw;
    if (size < 1)
        return 0;
    static const char *kinds[] = { "in.obj", "in.stl", "in.ply", "in.obj" };
    const auto file = fuzz::asFile(data + 1, size - 1, kinds[data[0] % 4]);
    fuzz::expectAnswer([&] { model::loadObject(file); });
    return 0;
}
