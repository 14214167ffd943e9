// Default names of database entries.
#include "model/database.h"
#include "model/object.h"

#include <algorithm>
#include <array>
#include <cctype>

namespace gw::model {

bool isGenericObjectName(std::string_view name)
{
    std::string n(name);
    std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    for (const char *extension : { ".urdf", ".obj", ".stl", ".dae", ".ply", ".gwobject.xml", ".xml" })
        if (n.size() > std::string_view(extension).size() && n.ends_with(extension))
            n.resize(n.size() - std::string_view(extension).size());
    static constexpr std::array<std::string_view, 22> kGeneric{ "textured", "textured_modified", "textured_simple",
        "textured_simple_reoriented", "nontextured", "model", "models", "mesh", "meshes", "collision",
        "collision_vhacd", "visual", "google_16k", "google_64k", "google_512k", "poisson", "tsdf", "object", "base",
        "urdf", "obj", "" };
    return std::find(kGeneric.begin(), kGeneric.end(), n) != kGeneric.end();
}

std::string meaningfulObjectName(const std::string &name, const std::filesystem::path &file)
{
    if (!isGenericObjectName(name))
        return name;
    const std::filesystem::path absolute = std::filesystem::absolute(file).lexically_normal();
    for (std::filesystem::path dir = absolute.parent_path(); !dir.empty() && dir != dir.parent_path();
         dir = dir.parent_path())
        if (!isGenericObjectName(dir.filename().string()))
            return dir.filename().string();
    return name;
}

std::string defaultEntryName(const Database &database, const std::string &objectName, const std::filesystem::path &file)
{
    std::string base = meaningfulObjectName(objectName, file);
    if (base.empty())
        base = "object";
    std::string name = base;
    for (int n = 2; database.find(name); ++n)
        name = base + "-" + std::to_string(n);
    return name;
}

} // namespace gw::model
