#pragma once
/// @file
/// Test support: a file's whole text, and a file written from a text.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace omnisteer::test_support {

/// The bytes of the file at `path`; "" when it cannot be read.
inline std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Writes `text` to `path` as it is, replacing the file.
inline void WriteText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

}  // namespace omnisteer::test_support
