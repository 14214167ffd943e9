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

namespace gw::fuzz {

/// `data` written to a file of this process named `name` ("in.urdf"), whose path is returned.
inline std::filesystem::path asFile(const std::uint8_t *data, std::size_t size, const std::string &name)
{
    static const std::filesystem::path dir = [] {
        const auto d = std::filesystem::temp_directory_path() / ("graspwright-fuzz-" + std::to_string(::getpid()));
        std::filesystem::create_directories(d);
        return d;
    }();
    const std::filesystem::path file = dir / name;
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
