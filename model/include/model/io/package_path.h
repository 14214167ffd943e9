#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace gw::model {

/// Where `package://NAME/...` mesh URIs are looked for: first the folders given (the way ROS uses
/// its package path), then the folders above the file that names the mesh.
class PackagePath {
public:
    PackagePath() = default;
    explicit PackagePath(std::vector<std::filesystem::path> roots)
        : m_roots(std::move(roots))
    {
    }

    /// Splits a colon-separated list such as the value of GRASPWRIGHT_PACKAGE_PATH; empty parts are
    /// skipped.
    static PackagePath fromList(const std::string &colonSeparated);
    /// GRASPWRIGHT_PACKAGE_PATH, then ROS_PACKAGE_PATH: where the command line, the application and
    /// the Python module look.
    static PackagePath fromEnvironment();
    void append(const PackagePath &other);
    const std::vector<std::filesystem::path> &roots() const { return m_roots; }

    struct Resolution {
        std::optional<std::filesystem::path> file;   ///< set when found
        std::vector<std::filesystem::path> searched; ///< every place looked at, in order
    };
    /// Resolves a URI (package://, file://, absolute or relative to `referrer`'s folder) to an
    /// existing file.
    Resolution resolve(const std::string &uri, const std::filesystem::path &referrer) const;

private:
    std::vector<std::filesystem::path> m_roots;
};

} // namespace gw::model
