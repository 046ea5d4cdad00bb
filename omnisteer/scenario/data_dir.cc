#include "omnisteer/scenario/data_dir.h"

#include <cstdlib>
#include <system_error>

namespace omnisteer {

std::vector<std::filesystem::path> DataSearchPaths() {
  namespace fs = std::filesystem;
  std::vector<fs::path> dirs;
  // a user override first
  if (const char* env = std::getenv("OMNISTEER_DATA_DIR"); env != nullptr && *env != '\0') {
    dirs.emplace_back(env);
  }
  // next to an installed executable: <prefix>/bin/omnisteer -> <prefix>/share/omnisteer
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec && !exe.empty()) dirs.push_back(exe.parent_path().parent_path() / "share" / "omnisteer");
#ifdef OMNISTEER_INSTALL_DATA_DIR
  dirs.emplace_back(OMNISTEER_INSTALL_DATA_DIR);
#endif
#ifdef OMNISTEER_DATA_DIR
  // the source tree: data/ holds the tyres, its parent the scenarios
  dirs.emplace_back(OMNISTEER_DATA_DIR);
  dirs.push_back(fs::path(OMNISTEER_DATA_DIR).parent_path());
#endif
  return dirs;
}

std::optional<std::filesystem::path> FindDataFile(std::string_view relative) {
  for (const std::filesystem::path& dir : DataSearchPaths()) {
    std::error_code ec;
    std::filesystem::path candidate = dir / relative;
    if (std::filesystem::is_regular_file(candidate, ec)) return candidate;
  }
  return std::nullopt;
}

}  // namespace omnisteer
