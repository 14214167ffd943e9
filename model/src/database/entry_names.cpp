// Default names of database entries.
#include "model/bodies/object.h"
#include "model/database/database.h"

namespace gw::model {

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
