// URDF import as hands, objects and environments go through it: the depth and number checks,
// urdfdom, then the model built from what it parsed (meshes resolve in the scratch folder).
#include "fuzz_support.h"

#include "model/bodies/hand.h"
#include "model/io/urdf_import.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace gw;
    fuzz::expectAnswer([&] {
        model::UrdfImport import
            = model::importUrdfText(std::string(reinterpret_cast<const char *>(data), size), "in.urdf");
        model::detectHand(std::move(import), "in.urdf");
    });
    return 0;
}
