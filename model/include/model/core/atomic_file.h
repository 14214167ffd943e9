#pragma once

#include <filesystem>
#include <string_view>

namespace gw::model {

/// Replaces `file` with `content` atomically: writes a temporary file beside it, flushes and fsyncs
/// it, then renames it over the original, so a crash leaves either the old or the new file, never
/// half of one. Throws SaveError naming the file; the original is untouched then.
void writeFileAtomically(const std::filesystem::path &file, std::string_view content);

} // namespace gw::model
