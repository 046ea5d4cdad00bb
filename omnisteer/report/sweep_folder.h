#pragma once
/// @file
/// Reading a sweep results folder written by `omnisteer sweep` (docs/sweeps.md, "Sweep reports"
/// in docs/report.md):
///   sweep.json    required — the manifest: `fingerprint`, `run_count`, `header` (the columns
///                 of results.csv), `name` (optional: the sweep's name);
///   results.csv   the header line, then one row per finished run (RFC 4180 cells: run_id, the
///                 varied keys, status, reason, seed, the summary fields); absent in a sweep
///                 killed before it first wrote it;
///   runs/         the per-run records: a run finished after the table was last written (it is
///                 rewritten every 10 s or so) has its row built from its record, as the sweep
///                 would write it. A damaged record is left out (a resume runs it again).
///
/// Every problem is an InputError naming the file, the line where it is known, what was found
/// and what was expected: a missing file, a manifest that is not JSON or lacks its keys, a
/// header that differs from the manifest's, a row with another number of cells than the header,
/// a run id that is not an integer in [0, run_count) or appears twice.

#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "omnisteer/io/csv_table.h"

namespace omnisteer::report {

/// The column index that stands for "no such column".
inline constexpr std::size_t kNoColumn = static_cast<std::size_t>(-1);

/// True when `dir` looks like a sweep results folder: it holds sweep.json or results.csv.
[[nodiscard]] bool IsSweepFolder(const std::filesystem::path& dir);

/// What a column of results.csv is.
enum class SweepColumnRole { kRunId, kVaried, kStatus, kReason, kSeed, kSummary };

/// One column of results.csv.
struct SweepColumn {
  std::string name;
  std::string unit;  ///< from the name (SweepColumnUnit), empty when it carries none
  SweepColumnRole role = SweepColumnRole::kSummary;
  bool numeric = false;  ///< every non-empty cell is a finite number, and at least one is set
};

/// A sweep results folder as read.
struct SweepFolder {
  std::filesystem::path dir;
  std::string name;                            ///< the folder's name
  nlohmann::json manifest;                     ///< sweep.json as read
  long long run_count = 0;                     ///< runs of the sweep (manifest)
  std::vector<SweepColumn> columns;            ///< in the order of results.csv
  std::vector<std::vector<std::string>> rows;  ///< the cells of every row, by run id
  long long rows_from_records = 0;  ///< rows built from runs/ (not yet in results.csv)
  [[nodiscard]] std::size_t Column(std::string_view name) const;  ///< index, kNoColumn when absent
  [[nodiscard]] std::vector<std::string> VariedKeys() const;
  [[nodiscard]] std::size_t Failed() const;  ///< rows whose status is not `passed`
};

/// The unit a column name carries: the suffixes `_m` (m), `_s` (s), `_g` (g), `_n` (N), `_nm`
/// (N m), `_mps` (m/s), `_mps2` (m/s²), `_rad` (rad), `_rads` and `_rad_s` (rad/s), `_deg` (deg),
/// `_deg_s` (deg/s), `_kmh` (km/h), `_kg` (kg), `_pct` (%), of the last part of a dotted key
/// (`trajectory.speed_kmh` is in km/h); an unsuffixed scenario key in SI units by the project's
/// convention (`vehicle.mass`: kg); empty otherwise.
[[nodiscard]] std::string SweepColumnUnit(std::string_view name);

/// The RFC 4180 row reader of results.csv (io/csv_table.h).
using io::ParseCsvRows;

/// Reads the sweep folder `dir`; throws InputError (see the file comment).
[[nodiscard]] SweepFolder ReadSweepFolder(const std::filesystem::path& dir);

/// The default axes of the scatter plot: x the first numeric varied key (else the first numeric
/// column after run_id), y `max_abs_cross_track_error_m` when numeric, else the first numeric
/// summary column; kNoColumn when there is none.
struct ScatterDefaults {
  std::size_t x = kNoColumn;
  std::size_t y = kNoColumn;
};
[[nodiscard]] ScatterDefaults DefaultScatterAxes(const SweepFolder& sweep);

}  // namespace omnisteer::report
