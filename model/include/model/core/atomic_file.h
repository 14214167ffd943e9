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
/// fsynced), then commit() renames them over their originals in the order staged and removes the
/// files staged for removal. A stage that fails throws SaveError naming its file, and the temporary
/// files go with the object: nothing was replaced. A save that must write everything or nothing
/// stages every file before it commits.
///
/// A commit given a log is one step even across a kill: the plan (each rename and removal) goes to
/// the log first, atomically, and the log goes when the plan is done. A commit cut short leaves the
/// log, and finishCommit() at the next open does the rest; before the log is written, nothing was
/// replaced. So the files are those before the commit or those after it, never a mix.
class StagedFiles {
public:
    StagedFiles() = default;
    StagedFiles(const StagedFiles &) = delete;
    StagedFiles &operator=(const StagedFiles &) = delete;
    ~StagedFiles();
    void stage(const std::filesystem::path &file, std::string_view content);
    /// `file` goes at the commit (a file the new state no longer has); nothing when it is not there.
    void stageRemoval(const std::filesystem::path &file);
    /// `log`: a file in the folder of every file staged (empty: no log, each rename atomic alone).
    /// Throws SaveError; with a log, a rename that fails leaves the log for finishCommit().
    void commit(const std::filesystem::path &log = {});
    bool empty() const { return m_files.empty() && m_removals.empty(); }

private:
    struct Staged {
        std::string temp, target;
    };
    std::vector<Staged> m_files;
    std::vector<std::string> m_removals;
};

/// Finishes the commit whose plan `log` holds (StagedFiles::commit), if there is one: each rename
/// whose temporary file is still there, each removal, then the log goes. Throws LoadError naming the
/// log when it is not one, or names a file outside its folder; SaveError when a step fails.
void finishCommit(const std::filesystem::path &log);

} // namespace gw::model
