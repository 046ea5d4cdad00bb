#pragma once
/// @file
/// Test support: a scratch folder of one's own. ctest runs every test in its own process and
/// several at once, and a machine may run two test trees at the same time, so a folder shared by
/// name is a race. The folder is named after the caller's tag and the process id, emptied and
/// created.
///
/// @code
///   const std::filesystem::path dir = omnisteer::test_support::FreshTempDir("csv_header");
/// @endcode

#include <unistd.h>

#include <filesystem>
#include <string>

namespace omnisteer::test_support {

/// `<temp>/omnisteer_<tag>_<pid>`, empty. With `create == false` it is only removed, for a
/// test of code that makes the folder itself.
inline std::filesystem::path FreshTempDir(const std::string& tag, bool create = true) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("omnisteer_" + tag + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  if (create) std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace omnisteer::test_support
