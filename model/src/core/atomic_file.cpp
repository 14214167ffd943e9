#include "model/core/atomic_file.h"

#include "core/text_file.h"
#include "model/core/errors.h"
#include "model/core/limits.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace gw::model {

namespace {

std::string sizeText(std::size_t bytes)
{
    return bytes >= (std::size_t(1) << 30) ? std::to_string(bytes >> 30) + " GiB"
                                           : std::to_string(bytes >> 20) + " MiB";
}

/// What kind of file that is not a regular file `mode` says, for the sentence.
const char *kindOf(mode_t mode)
{
    return S_ISDIR(mode)                 ? "a folder"
        : S_ISFIFO(mode)                 ? "a FIFO"
        : S_ISCHR(mode) || S_ISBLK(mode) ? "a device"
        : S_ISSOCK(mode)                 ? "a socket"
                                         : "not a regular file";
}

} // namespace

void limits::checkRegularFile(const std::filesystem::path &file, std::size_t maxBytes)
{
    struct stat st { };
    if (::stat(file.c_str(), &st) != 0)
        throw LoadError(file.string(), std::string("cannot open the file: ") + std::strerror(errno));
    if (!S_ISREG(st.st_mode))
        throw LoadError(file.string(), std::string("is ") + kindOf(st.st_mode) + ", not a file");
    if (std::size_t(st.st_size) > maxBytes)
        throw LoadError(file.string(),
            "is " + sizeText(std::size_t(st.st_size)) + ", more than the " + sizeText(maxBytes)
                + " a file may have (docs/file-formats.md, Limits)");
}

std::string readTextFile(const std::filesystem::path &file)
{
    // Opened without blocking (a FIFO would wait for a writer forever), then checked: a regular
    // file, within the limit, read no further than the limit even if it grows meanwhile.
    const int fd = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0)
        throw LoadError(file.string(), std::string("cannot open the file: ") + std::strerror(errno));
    struct stat st { };
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(fd);
        throw LoadError(file.string(), std::string("is ") + kindOf(st.st_mode) + ", not a file");
    }
    const std::size_t limit = limits::kTextFileBytes;
    if (std::size_t(st.st_size) > limit) {
        ::close(fd);
        throw LoadError(file.string(),
            "is " + sizeText(std::size_t(st.st_size)) + ", more than the " + sizeText(limit)
                + " a file may have (docs/file-formats.md, Limits)");
    }
    std::string out(std::size_t(st.st_size), '\0');
    std::size_t have = 0;
    for (;;) {
        if (have == out.size())
            out.resize(std::min(limit + 1, std::max<std::size_t>(out.size() * 2, 4096)));
        const ssize_t n = ::read(fd, out.data() + have, out.size() - have);
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0) {
            const std::string reason = std::strerror(errno);
            ::close(fd);
            throw LoadError(file.string(), "cannot read the file: " + reason);
        }
        if (n == 0)
            break;
        have += std::size_t(n);
        if (have > limit) {
            ::close(fd);
            throw LoadError(file.string(), "grows past the " + sizeText(limit) + " a file may have");
        }
    }
    ::close(fd);
    out.resize(have);
    return out;
}

StagedFiles::~StagedFiles()
{
    for (const Staged &f : m_files)
        ::unlink(f.temp.c_str()); // not committed: the originals stay
}

void StagedFiles::stage(const std::filesystem::path &file, std::string_view content)
{
    const std::string target = file.string();
    const std::string temp = target + ".tmp-" + std::to_string(::getpid());
    auto fail = [&](const std::string &what) {
        const std::string reason = std::strerror(errno);
        ::unlink(temp.c_str());
        throw SaveError(target + ": " + what + ": " + reason);
    };
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) {
        const std::string reason = std::strerror(errno);
        throw SaveError(target + ": cannot create a temporary file beside it: " + reason);
    }
    const char *p = content.data();
    std::size_t left = content.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            ::close(fd);
            fail("cannot write");
        }
        p += n;
        left -= static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0) {
        ::close(fd);
        fail("cannot flush to disk");
    }
    if (::close(fd) != 0)
        fail("cannot close");
    m_files.push_back({ temp, target });
}

void StagedFiles::commit()
{
    std::vector<std::string> folders;
    for (std::size_t i = 0; i < m_files.size(); ++i) {
        const Staged &f = m_files[i];
        if (::rename(f.temp.c_str(), f.target.c_str()) != 0) {
            const std::string reason = std::strerror(errno);
            m_files.erase(m_files.begin(), m_files.begin() + std::ptrdiff_t(i)); // those are in place
            throw SaveError(f.target + ": cannot replace the file: " + reason);
        }
        const std::filesystem::path file(f.target);
        const std::string dir = file.has_parent_path() ? file.parent_path().string() : std::string(".");
        if (std::find(folders.begin(), folders.end(), dir) == folders.end())
            folders.push_back(dir);
    }
    m_files.clear();
    // Make the renames themselves durable.
    for (const std::string &dir : folders)
        if (const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC); dfd >= 0) {
            ::fsync(dfd);
            ::close(dfd);
        }
}

void writeFileAtomically(const std::filesystem::path &file, std::string_view content)
{
    StagedFiles files;
    files.stage(file, content);
    files.commit();
}

} // namespace gw::model
