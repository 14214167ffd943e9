#pragma once
// What the fuzz targets share (libFuzzer, docs/testing.md): a scratch file per process that an
// input is written to for the readers that take a path, and the one answer a reader may give to
// bad input, an exception that says why. Anything else (a crash, a sanitizer report, a hang
// past -timeout, memory past -rss_limit_mb) is a bug, and libFuzzer stops on it.

#include "model/core/errors.h"

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>

namespace gw::fuzz {

/// `data` written to a file of this process named `name` ("in.urdf"), whose path is returned.
inline std::filesystem::path asFile(const std::uint8_t *data, std::size_t size, const std::string &name)
{
    // The folder goes when the process exits (libFuzzer ends with exit(), which runs this destructor).
    struct ScratchDir {
        std::filesystem::path path
            = std::filesystem::temp_directory_path() / ("graspwright-fuzz-" + std::to_string(::getpid()));
        ScratchDir() { std::filesystem::create_directories(path); }
        ~ScratchDir()
        {
            std::error_code ignored;
            std::filesystem::remove_all(path, ignored);
        }
    };
    static const ScratchDir dir;
    const std::filesystem::path file = dir.path / name;
    std::ofstream(file, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char *>(data), std::streamsize(size));
    return file;
}

/// Runs `read`; the exceptions that report bad input are its answer, any other escapes to libFuzzer.
template <class Read> void expectAnswer(Read &&read)
{
    try {
        read();
    } catch (const model::LoadError &) {
    } catch (const model::SaveError &) {
    } catch (const std::invalid_argument &) {
    } catch (const std::runtime_error &) {
    }
}

} // namespace gw::fuzz
