#pragma once
/// @file
/// The output directory of a sweep, safe to kill at any moment and to resume:
///   DIR/sweep.json               what the directory holds: the sweep's fingerprint, run count,
///                                table header, name and sweep file (`sweep_file`, the path as
///                                given to `omnisteer sweep`, for the report's rerun commands;
///                                absent in folders of earlier versions) (written once,
///                                atomically)
///   DIR/runs/<k>/<id>.json       one record per finished run (variant_run.h), written to a
///                                .tmp file and renamed, so a file either is complete or does
///                                not exist; <k> = id / 1000 keeps a folder at 1000 files
///   DIR/results.csv              the table, rebuilt (via .tmp and a rename) from the finished
///                                runs, sorted by run id
/// A rerun of the same sweep into DIR skips the run ids whose record exists (resume); a DIR
/// holding another sweep (a different fingerprint) is refused with InputError.

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace omnisteer::sweep {

/// The path of run `run_id`'s record under `dir`.
[[nodiscard]] std::filesystem::path RunRecordPath(const std::filesystem::path& dir,
                                                  long long run_id);

/// Creates DIR and its manifest, or checks that an existing DIR holds the same sweep
/// (fingerprint and header); throws InputError naming `option` (e.g. "-o") otherwise. `name`, the
/// sweep's name, is written to a new manifest for the report's title, `sweep_file` (the sweep
/// file's path as given) for its rerun commands (neither compared; empty: not written).
void OpenResultsDir(const std::filesystem::path& dir, const std::string& fingerprint,
                    long long run_count, const std::vector<std::string>& header,
                    const std::string& option, const std::string& name = "",
                    const std::string& sweep_file = "");

/// Writes a run's record atomically (creating its folder).
void WriteRunRecord(const std::filesystem::path& dir, const nlohmann::json& record);

/// Every complete record under DIR/runs with a run id below `run_count`, by run id. Leftover
/// .tmp files (runs killed while their record was written) are removed when `remove_partial`
/// (a sweep resuming); a reader of a folder that may still be written (the report) keeps them.
/// A record that does not parse is skipped (its run is redone).
[[nodiscard]] std::map<long long, nlohmann::json> LoadRunRecords(const std::filesystem::path& dir,
                                                                 long long run_count,
                                                                 bool remove_partial = true);

/// Writes DIR/results.csv atomically: the header line, then `rows` (one CSV line each, no
/// newline) in run-id order.
void WriteResultsTable(const std::filesystem::path& dir, const std::vector<std::string>& header,
                       const std::map<long long, std::string>& rows);

}  // namespace omnisteer::sweep
