#pragma once
/// @file
/// Reading a whole file in one go, with the reason when it cannot be read, for the readers of
/// run and sweep folders and of the report's assets (each turns the reason into its own error).

#include <filesystem>
#include <string>

namespace omnisteer {

/// Why `ReadWholeFile` could not read a file.
enum class ReadFailure { kNone, kMissing, kDirectory, kCannotOpen, kCannotRead };

/// A file's bytes, or why there are none.
struct FileContents {
  std::string text;                          ///< the whole file, byte for byte
  ReadFailure failure = ReadFailure::kNone;  ///< kNone: `text` is the file
  /// for a message after the path: "missing", "is a directory, expected a file", "cannot be
  /// opened for reading", "cannot be read: …"; empty when read
  std::string reason;
};

/// The whole of `path`: its size first, then one read into one allocation (a long run's
/// time series is ~100 MB). Never throws for a file that is missing or unreadable.
[[nodiscard]] FileContents ReadWholeFile(const std::filesystem::path& path);

}  // namespace omnisteer
