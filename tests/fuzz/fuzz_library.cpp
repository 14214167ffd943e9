// A library file (db export-lib) as a robot program maps it: opened, queried, an entry read.
#include "fuzz_support.h"

#include "model/database/grasp_library.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace gw;
    fuzz::expectAnswer([&] {
        const model::GraspLibrary lib = model::GraspLibrary::open(fuzz::asFile(data, size, "in.gwlib"));
        model::QueryOptions o;
        o.k = 2;
        lib.query(std::vector<float>(lib.dimensions(), 0.5f), o);
        lib.find("pen");
    });
    return 0;
}
