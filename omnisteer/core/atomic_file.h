#pragma once
/// @file
/// Writing a result file so that readers never see half of it: the text goes to `path.tmp`,
/// is flushed and closed, and only then renamed over `path`. On any failure the temporary file
/// is removed and an existing `path` stays as it was.

#include <filesystem>
#include <string>

namespace omnisteer {

/// Writes `text` to `path` atomically (see the file comment); throws std::runtime_error naming
/// the file when it cannot be created, written or renamed (e.g. a missing folder).
void WriteTextAtomically(const std::string& text, const std::filesystem::path& path);

}  // namespace omnisteer
