#include "model/core/atomic_file.h"

#include "core/text_file.h"
#include "model/core/errors.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <unistd.h>

namespace gw::model {

std::string readTextFile(const std::filesystem::path &file)
{
    std::error_code ec;
    if (std::filesystem::is_directory(file, ec))
        throw LoadError(file.string(), "is a folder, not a file");
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw LoadError(file.string(), std::string("cannot open the file: ") + std::strerror(errno));
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

void writeFileAtomically(const std::filesystem::path &file, std::string_view content)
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
    if (::rename(temp.c_str(), target.c_str()) != 0)
        fail("cannot replace the file");
    // Make the rename itself durable.
    const std::string dir = file.has_parent_path() ? file.parent_path().string() : std::string(".");
    if (const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC); dfd >= 0) {
        ::fsync(dfd);
        ::close(dfd);
    }
}

} // namespace gw::model
