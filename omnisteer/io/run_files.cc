#include "omnisteer/io/run_files.h"

#include <cstdio>
#include <ctime>
#include <random>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/files/read_file.h"

namespace omnisteer::io {

std::string NewRunId() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &utc);
  std::random_device random;
  char id[48];
  std::snprintf(id, sizeof id, "%s-%08x", stamp, static_cast<unsigned>(random()));
  return id;
}

std::string Fnv1a64Hex(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

nlohmann::json FileStamp(std::string_view text) {
  return {{"bytes", text.size()}, {"fnv1a64", Fnv1a64Hex(text)}};
}

nlohmann::json StampFiles(const std::filesystem::path& dir, const std::vector<std::string>& names) {
  nlohmann::json files = nlohmann::json::object();
  for (const std::string& name : names) {
    const std::filesystem::path path = dir / name;
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) continue;
    const FileContents file = ReadWholeFile(path);
    if (file.failure != ReadFailure::kNone) {
      throw OutputError(path.string(), "cannot read back " + path.string() + ": " + file.reason);
    }
    files[name] = FileStamp(file.text);
  }
  return files;
}

}  // namespace omnisteer::io
