#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace gw::model {

/// Replaces `file` with `content` atomically: writes a temporary file beside it, flushes and fsyncs
/// it, then renames it over the original, so a crash leaves either the old or the new file, never
/// half of one. Throws SaveError naming the file; the original is untouched then.
void writeFileAtomically(const std::filesystem::path &file, std::string_view content);

/// Files replaced together: each is staged (written to a temporary file beside it, flushed and
/// fsynced), then commit() renames them over their originals in the order staged. A stage that
/// fails throws SaveError naming its file, and the temporary files go with the object: nothing was
/// replaced. A save that must write everything or nothing stages every file before it commits.
class StagedFiles {
public:
    StagedFiles() = default;
    StagedFiles(const StagedFiles &) = delete;
    StagedFiles &operator=(const StagedFiles &) = delete;
    ~StagedFiles();
    void stage(const std::filesystem::path &file, std::string_view content);
    void commit();
    bool empty() const { return m_files.empty(); }

private:
    struct Staged {
        std::string temp, target;
    };
    std::vector<Staged> m_files;
};

} // namespace gw::model
