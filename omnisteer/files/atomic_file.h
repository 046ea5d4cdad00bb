#pragma once
/// @file
/// Writing a result file so that readers never see half of it: the text goes to `path.tmp`,
/// is flushed and closed, and only then renamed over `path`. On any failure the temporary file
/// is removed and an existing `path` stays as it was.

#include <filesystem>
#include <string>
#include <system_error>

namespace omnisteer {

/// Moves the complete file `from` to `to`, replacing a `to` that exists so that a reader sees
/// either the old or the new file, never neither or half. Where the system can, the two are
/// exchanged in one step and the old file is then removed: a plain rename over an existing
/// file makes ext4 write the new file's data out at once (its `auto_da_alloc` guard against
/// an unsynced replace), which costs about 1 ms per MB. On failure `to` stays as it was and
/// `ec` says why.
void ReplaceFile(const std::filesystem::path& from, const std::filesystem::path& to,
                 std::error_code& ec) noexcept;

/// Moves the complete folder `from` to `to`, replacing a folder `to` that exists as a whole, so
/// that `to` holds either the old or the new files, never a mix of both. Where the system can,
/// the two are exchanged in one step and the old folder (now under `from`) is then removed;
/// elsewhere the old folder is renamed to `from` + ".old" first, the new one moved in, and the
/// old removed (a reader may then find no `to` for that moment). On failure `to` stays as it
/// was, `from` keeps the new files and `ec` says why.
void ReplaceFolder(const std::filesystem::path& from, const std::filesystem::path& to,
                   std::error_code& ec) noexcept;

/// Creates the folder `dir` and its parents for output. A path through something that is not a
/// folder (a file where a folder should be) is bad input: InputError at `option`, naming it. A
/// folder the system refuses (no permission, a full disk) is OutputError naming the folder.
void CreateOutputFolder(const std::filesystem::path& dir, const std::string& option);

/// Writes `text` to `path` atomically (see the file comment); throws OutputError
/// (core/diagnostics.h) naming the file and the system's reason when it cannot be created,
/// written or renamed (a missing folder, no permission, a full disk).
void WriteTextAtomically(const std::string& text, const std::filesystem::path& path);

}  // namespace omnisteer
