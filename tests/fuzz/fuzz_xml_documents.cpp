// Graspwright's own XML documents as the GUI and the command line read them: a grasp file, a
// world, a hand description and an object description (their hrefs resolve inside the scratch
// folder, where nothing else is), all through Xerces-C with the compiled-in schema.
#include "fuzz_support.h"

#include "model/bodies/hand.h"
#include "model/bodies/object.h"
#include "model/bodies/world.h"
#include "model/grasp/grasp_xml.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace gw;
    const std::string_view text(reinterpret_cast<const char *>(data), size);
    if (text.find("<grasp") != std::string_view::npos)
        fuzz::expectAnswer([&] { model::loadGraspFile(fuzz::asFile(data, size, "in.gwgrasp.xml")); });
    else if (text.find("<world") != std::string_view::npos)
        fuzz::expectAnswer([&] {
            const auto file = fuzz::asFile(data, size, "in.gwworld.xml");
            model::instantiateWorld(model::readWorld(file), file.string());
        });
    else if (text.find("<objectDescription") != std::string_view::npos)
        fuzz::expectAnswer([&] { model::loadObject(fuzz::asFile(data, size, "in.gwobject.xml")); });
    else
        fuzz::expectAnswer([&] { model::loadHand(fuzz::asFile(data, size, "in.gwhand.xml")); });
    return 0;
}
