#include "model/io/package_path.h"

#include <cstdlib>

#include <sstream>

namespace gw::model {

namespace fs = std::filesystem;

PackagePath PackagePath::fromEnvironment()
{
    PackagePath path;
    for (const char *variable : { "GRASPWRIGHT_PACKAGE_PATH", "ROS_PACKAGE_PATH" })
        if (const char *value = std::getenv(variable))
            path.append(fromList(value));
    return path;
}

PackagePath PackagePath::fromList(const std::string &colonSeparated)
{
    std::vector<fs::path> roots;
    std::stringstream ss(colonSeparated);
    std::string part;
    while (std::getline(ss, part, ':'))
        if (!part.empty())
            roots.emplace_back(part);
    return PackagePath(std::move(roots));
}

void PackagePath::append(const PackagePath &other)
{
    m_roots.insert(m_roots.end(), other.m_roots.begin(), other.m_roots.end());
}

static bool isFile(const fs::path &p)
{
    std::error_code ec;
    return fs::is_regular_file(p, ec);
}

PackagePath::Resolution PackagePath::resolve(const std::string &uri, const fs::path &referrer) const
{
    Resolution r;
    auto tryPath = [&r](const fs::path &p) {
        r.searched.push_back(p);
        if (isFile(p))
            r.file = fs::absolute(p).lexically_normal();
        return r.file.has_value();
    };

    const std::string packageScheme = "package://";
    const std::string fileScheme = "file://";
    if (uri.rfind(packageScheme, 0) == 0) {
        const std::string rest = uri.substr(packageScheme.size());
        const auto slash = rest.find('/');
        const std::string package = rest.substr(0, slash);
        const std::string inside = slash == std::string::npos ? std::string() : rest.substr(slash + 1);
        for (const fs::path &root : m_roots)
            if (tryPath(root / package / inside) || (root.filename() == package && tryPath(root / inside)))
                return r;
        // The folders above the referring file: one that is the package, or one that holds it.
        for (fs::path dir = fs::absolute(referrer).parent_path();; dir = dir.parent_path()) {
            if ((dir.filename() == package && tryPath(dir / inside)) || tryPath(dir / package / inside))
                return r;
            if (dir == dir.root_path() || dir.empty())
                break;
        }
        return r;
    }
    if (uri.rfind(fileScheme, 0) == 0) {
        tryPath(fs::path(uri.substr(fileScheme.size())));
        return r;
    }
    const fs::path p(uri);
    tryPath(p.is_absolute() ? p : fs::absolute(referrer).parent_path() / p);
    return r;
}

} // namespace gw::model
