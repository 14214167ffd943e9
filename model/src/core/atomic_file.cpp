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

void StagedFiles::stageRemoval(const std::filesystem::path &file)
{
    m_removals.push_back(file.string());
}

namespace {

constexpr const char *kLogHeader = "graspwright commit 1";

/// fsync of each folder, so that the renames and removals in them are durable.
void syncFolders(const std::vector<std::string> &files)
{
    std::vector<std::string> folders;
    for (const std::string &f : files) {
        const std::filesystem::path file(f);
        const std::string dir = file.has_parent_path() ? file.parent_path().string() : std::string(".");
        if (std::find(folders.begin(), folders.end(), dir) == folders.end())
            folders.push_back(dir);
    }
    for (const std::string &dir : folders)
        if (const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC); dfd >= 0) {
            ::fsync(dfd);
            ::close(dfd);
        }
}

/// `file` relative to `folder` for the log; SaveError when it is not inside it.
std::string inFolder(const std::filesystem::path &folder, const std::string &file)
{
    const std::filesystem::path r = std::filesystem::path(file).lexically_relative(folder);
    if (r.empty() || r.is_absolute() || *r.begin() == "..")
        throw SaveError(file + ": a commit's log keeps only files of its own folder");
    return r.generic_string();
}

} // namespace

void StagedFiles::commit(const std::filesystem::path &log)
{
    std::vector<std::string> touched;
    if (!log.empty()) {
        const std::filesystem::path folder = log.parent_path();
        std::string plan = std::string(kLogHeader) + "\n";
        for (const Staged &f : m_files)
            plan += "rename\t" + inFolder(folder, f.temp) + "\t" + inFolder(folder, f.target) + "\n";
        for (const std::string &r : m_removals)
            plan += "remove\t" + inFolder(folder, r) + "\n";
        writeFileAtomically(log, plan); // the commit point: from here on, the new state
    }
    for (std::size_t i = 0; i < m_files.size(); ++i) {
        const Staged &f = m_files[i];
        if (::rename(f.temp.c_str(), f.target.c_str()) != 0) {
            const std::string reason = std::strerror(errno);
            if (!log.empty())
                m_files.clear(); // the log finishes it: the temporary files stay for it
            else
                m_files.erase(m_files.begin(), m_files.begin() + std::ptrdiff_t(i)); // those are in place
            throw SaveError(f.target + ": cannot replace the file: " + reason
                + (log.empty() ? "" : "; the next open finishes the save"));
        }
        touched.push_back(f.target);
    }
    m_files.clear();
    for (const std::string &r : m_removals) {
        ::unlink(r.c_str());
        touched.push_back(r);
    }
    m_removals.clear();
    syncFolders(touched); // the renames themselves durable
    if (!log.empty()) {
        ::unlink(log.c_str());
        syncFolders({ log.string() });
    }
}

void finishCommit(const std::filesystem::path &log)
{
    std::error_code ec;
    if (!std::filesystem::exists(log, ec))
        return;
    const std::filesystem::path folder = log.parent_path();
    std::istringstream in(readTextFile(log));
    std::string line;
    if (!std::getline(in, line) || line != kLogHeader)
        throw LoadError(log.string(), 1, 1, "this is no commit log of a save");
    auto local = [&](const std::string &name, int number) {
        const std::filesystem::path p(name);
        if (name.empty() || p.is_absolute() || p.lexically_normal().generic_string().starts_with(".."))
            throw LoadError(log.string(), number, 1, "'" + name + "' is not a file of the database's folder");
        return (folder / p).string();
    };
    struct Step {
        bool rename;
        std::string from, to;
    };
    std::vector<Step> steps;
    for (int number = 2; std::getline(in, line); ++number) {
        std::vector<std::string> f;
        for (std::size_t start = 0;;) {
            const std::size_t tab = line.find('\t', start);
            f.push_back(line.substr(start, tab == std::string::npos ? std::string::npos : tab - start));
            if (tab == std::string::npos)
                break;
            start = tab + 1;
        }
        if (f.size() == 3 && f[0] == "rename")
            steps.push_back({ true, local(f[1], number), local(f[2], number) });
        else if (f.size() == 2 && f[0] == "remove")
            steps.push_back({ false, local(f[1], number), {} });
        else
            throw LoadError(log.string(), number, 1, "a step of a commit is 'rename' or 'remove'");
    }
    std::vector<std::string> touched;
    for (const Step &s : steps) {
        if (s.rename) {
            if (!std::filesystem::exists(s.from, ec))
                continue; // renamed before the commit was cut short
            if (::rename(s.from.c_str(), s.to.c_str()) != 0)
                throw SaveError(
                    s.to + ": cannot finish the save that " + log.string() + " plans: " + std::strerror(errno));
            touched.push_back(s.to);
        } else {
            ::unlink(s.from.c_str());
            touched.push_back(s.from);
        }
    }
    syncFolders(touched);
    ::unlink(log.c_str());
    syncFolders({ log.string() });
}

void writeFileAtomically(const std::filesystem::path &file, std::string_view content)
{
    StagedFiles files;
    files.stage(file, content);
    files.commit();
}

} // namespace gw::model
