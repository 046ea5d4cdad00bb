#pragma once
/// @file
/// Reading a run folder written by `omnisteer run` (docs/report.md):
///   summary.json   required — how the run ended and its metrics (io/json_summary.h,
///                  io/closed_loop_output.h);
///   timeseries.csv required — one header row `name[unit],…` whose first column is `t[s]`, then
///                  one row of numbers per sample (io/csv_writer.h, either kind of run);
///   run.json       optional — the vehicle's geometry, cones and lanes (io/run_description.h);
///   reference.csv  the reference table `x,y,s,beta,v,t,…,user_point`: required when run.json
///                  names it (`reference_file`), ignored with a note when run.json says the run
///                  has none (null), optional without run.json or without that key;
///   speed_profile.csv the fastest speed profile `s,v,v_given,v_max,a,t,limit` of a run with
///                  `trajectory.speed_profile: fastest` (io::SpeedProfileCsv): read when run.json
///                  names it (`speed_profile_file`), a note when that file is missing.
/// summary.json and run.json must be of the same scenario (a folder mixing two runs' files is
/// refused).
///
/// Every problem is an InputError naming the file, the line and column where it is known, what
/// was found and what was expected: a missing file, a number that does not parse, a row with
/// another number of cells than the header, a non-finite value, time not increasing. The one
/// exception: a run that ended on `non_finite_state` (summary.json) legitimately ends with
/// non-finite values; its rows from the first non-finite one on are dropped and a note says so.

#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "omnisteer/io/csv_table.h"

namespace omnisteer::report {

/// One column of a time series: `fz_fl[N]` is name `fz_fl`, unit `N` (io/csv_table.h).
using Channel = io::CsvChannel;

/// A table of channels of equal length; the first channel is time `t` [s], strictly increasing.
using TimeSeries = io::CsvTable;

/// The reference trajectory's points (reference.csv): every row, with the user-point flag.
struct ReferencePoints {
  std::vector<double> x;         ///< [m], world frame
  std::vector<double> y;         ///< [m]
  std::vector<double> t;         ///< [s]
  std::vector<char> user_point;  ///< 1 for a user point, 0 for intermediate and padding rows
};

/// The fastest speed profile of a run (speed_profile.csv): one entry per arc-length grid point,
/// s ascending.
struct SpeedProfilePoints {
  std::vector<double> s;        ///< arc length from the start [m]
  std::vector<double> v;        ///< the fastest speed [m/s]
  std::vector<double> v_given;  ///< the user's given speeds there [m/s]
  std::vector<double> v_max;    ///< the max-velocity curve [m/s]
  std::vector<double> a;        ///< acceleration along the path to the next point [m/s²]
  std::vector<double> t;        ///< time from the start on the fastest profile [s]
  /// what sets the speed there, an index into `names` (SpeedLimitName, in SpeedLimit's order)
  std::vector<int> limit;
  /// the limit names: "user_point", "lateral", "top_speed", "steering_rate", "motor", "brake",
  /// "friction", "wheel_load"
  static const std::vector<std::string>& names();
};

/// Everything a report shows of one run.
struct RunFolder {
  std::filesystem::path dir;
  std::string name;            ///< the scenario's name (summary.json), else the folder name
  std::string kind;            ///< "closed_loop" or "open_loop"
  nlohmann::json summary;      ///< summary.json as read
  nlohmann::json description;  ///< run.json, null when absent
  TimeSeries series;
  std::optional<ReferencePoints> reference;
  std::optional<SpeedProfilePoints> speed_profile;  ///< a run with a fastest profile
  std::vector<std::string> notes;  ///< what the reader had to leave out or could not find
};

/// Parses the CSV text of a time series; `file` names it in messages. With
/// `cut_at_non_finite` the rows from the first one holding a non-finite value on are dropped
/// (and `*cut_row` set to its 1-based line) instead of being an error.
[[nodiscard]] TimeSeries ParseTimeSeriesCsv(std::string_view text, const std::string& file,
                                            bool cut_at_non_finite = false,
                                            std::size_t* cut_row = nullptr);

/// Parses reference.csv text (header of `omnisteer trajectory --csv`, at least x, y, t and
/// user_point).
[[nodiscard]] ReferencePoints ParseReferenceCsv(std::string_view text, const std::string& file);

/// Parses speed_profile.csv text: the header `s,v,v_given,v_max,a,t,limit` (the columns in any
/// order), finite numbers, s not decreasing, a limit name per row; `file` names it in messages.
[[nodiscard]] SpeedProfilePoints ParseSpeedProfileCsv(std::string_view text,
                                                      const std::string& file);

/// Reads the run folder `dir`; throws InputError (see the file comment).
[[nodiscard]] RunFolder ReadRunFolder(const std::filesystem::path& dir);

}  // namespace omnisteer::report
