#pragma once

// Files a test writes go into a folder of its process's own under the system's temporary folder,
// removed when the process ends, so that runs leave nothing behind (ctest runs each test in a
// process of its own, so the folder is the test's too).

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

namespace gw::test {

/// This process's scratch folder, made at the first call and removed at exit.
inline std::filesystem::path scratchRoot()
{
    // Never destroyed (the exit handler runs after the statics are gone), and so never a leak.
    static const std::filesystem::path *root = [] {
        auto *p = new std::filesystem::path(
            std::filesystem::temp_directory_path() / ("graspwright-test-" + std::to_string(::getpid())));
        std::filesystem::create_directories(*p);
        std::atexit([] {
            std::error_code ignored;
            std::filesystem::remove_all(*root, ignored);
        });
        return p;
    }();
    return *root;
}

/// A fresh, empty folder `name` in the scratch folder.
inline std::filesystem::path scratchFolder(const std::string &name)
{
    const std::filesystem::path dir = scratchRoot() / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

} // namespace gw::test
