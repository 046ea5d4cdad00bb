#pragma once
// Test support for the end-to-end tests: runs the omnisteer tool (path OMNISTEER_CLI, set by
// CMake) with arguments and captures its exit code and its stdout and stderr together, and makes
// fresh temporary folders.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "omnisteer/core/test/temp_dir.h"

namespace omnisteer::cli_test {

struct Result {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// `shell` runs before the tool in the same shell (e.g. limits: "ulimit -f 32; exec ").
inline Result RunCli(const std::string& args, const std::string& shell = "") {
  const std::string cmd = shell + std::string(OMNISTEER_CLI) + " " + args + " 2>&1";
  Result r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// An empty folder `omnisteer_<prefix>_<name>` in the system's temporary directory.
inline std::filesystem::path TempDir(const std::string& prefix, const std::string& name) {
  return test_support::FreshTempDir(prefix + "_" + name);
}

}  // namespace omnisteer::cli_test
