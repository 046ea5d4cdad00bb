#pragma once
/// @file
/// The files of one run belong together: `omnisteer run` gives each run an id, writes it into
/// run.json and summary.json, and lists in summary.json (written last) the size and FNV-1a
/// 64-bit hash of every other file of the run (run.json, reference.csv, timeseries.csv):
///
///   "run_id": "20261224T041900Z-5f3a9c1e",
///   "files": {"run.json": {"bytes": 2210, "fnv1a64": "9c4e…"}, "timeseries.csv": {…}, …}
///
/// The report refuses a folder whose files disagree with that list (report/run_folder.h).

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace omnisteer::io {

/// A new run id: the UTC time to the second and 32 random bits, "20261224T041900Z-5f3a9c1e".
[[nodiscard]] std::string NewRunId();

/// FNV-1a 64 of `bytes`, as 16 lower-case hex digits.
[[nodiscard]] std::string Fnv1a64Hex(std::string_view bytes);

/// {"bytes": size, "fnv1a64": hash} of `text`.
[[nodiscard]] nlohmann::json FileStamp(std::string_view text);

/// The `files` object of summary.json: the stamp of each of `names` that exists in `dir` (read
/// back from the disk: what a reader will find). Throws OutputError when one cannot be read.
[[nodiscard]] nlohmann::json StampFiles(const std::filesystem::path& dir,
                                        const std::vector<std::string>& names);

}  // namespace omnisteer::io
