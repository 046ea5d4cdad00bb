#pragma once
/// @file
/// What a run folder needs besides the time series to be drawn: `DIR/run.json` (the vehicle's
/// geometry and, for an ISO 3888-2 run, the cones and lanes) and, for a closed-loop run,
/// `DIR/reference.csv` (the reference table, matrix M). Both are written by `omnisteer run` next
/// to timeseries.csv and summary.json and read by `omnisteer report` (omnisteer/report/).
///
/// `run.json` (SI, radians, body axes B = ISO 8855 at the CoG):
///   {"format": "omnisteer-run", "format_version": 1,
///    "kind": "closed_loop" | "open_loop", "scenario": <name>,
///    "vehicle": {"wheels": [{"name", "x_m", "y_m", "min_steer_rad", "max_steer_rad"}, …],
///                "tyre_radius_m" (R0), "tyre_width_m" (WIDTH),
///                "footprint": {"front_m", "rear_m", "left_m", "right_m"} (sim::VehicleFootprint),
///                "motor": {"peak_torque_nm" (motor side), "gear_ratio", "gear_efficiency",
///                          "base_wheel_speed_rads", "max_wheel_speed_rads", "regenerative"}
///                         (plant::MotorParams: the torque at the wheel is at most
///                         T(Ω)·gear_ratio·η driving and T(Ω)·gear_ratio/η braking, T(Ω) the
///                         peak torque up to the base speed, peak·base/|Ω| above, 0 beyond the
///                         top speed: plant::MotorTorqueLimit),
///                "brake_max_torque_nm", "gravity_mps2"},
///    "limits": {"steering_torque_nm": {"min", "max"} | null (the steering controller's or the
///                                      servo's torque limit at the steering axis),
///               "lateral_acceleration_g": <g> | null (trajectory.lateral_acceleration_limit_g
///                                                    of a closed-loop run),
///               "goal_tolerance_m": <m> | null (a closed-loop run's goal_tolerance: the goal
///                                              is reached within it)},
///    "reference_file": "reference.csv" | null,
///    "speed_profile_file": "speed_profile.csv"  (only with `trajectory.speed_profile: fastest`),
///    "track": null | {"cones": [{"x_m", "y_m"}, …],
///                     "lanes": [{"x_start_m", "x_end_m", "y_left_m", "y_right_m"}, …]}}
///
/// `reference.csv` has the header of `omnisteer trajectory --csv`:
///   x,y,s,beta,v,t,tx,ty,curvature,cx,cy,a,user_point
/// (user_point 1 for the user's points, 0 for intermediate and padding rows).
/// Both files are written via a temporary file and a rename.

#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "omnisteer/plant/vehicle_model.h"
#include "omnisteer/sim/closed_loop.h"
#include "omnisteer/trajectory/generators.h"
#include "omnisteer/trajectory/reference_table.h"
#include "omnisteer/trajectory/speed_profile.h"

namespace omnisteer::io {

/// What run.json describes; pointers may be null (open loop: no table, no track).
struct RunDescription {
  std::string kind = "open_loop";  ///< "closed_loop" or "open_loop"
  std::string scenario;            ///< the scenario's name
  std::string run_id;              ///< the run's id (run_files.h); empty: none written
  std::vector<std::string> overrides;  ///< the `--set KEY=VALUE` of the run, in order
  const plant::VehicleParams* vehicle = nullptr;
  const ReferenceTable* reference = nullptr;
  /// the fastest speed profile of the reference; null or without samples: the given speeds
  const SpeedProfile* speed_profile = nullptr;
  const Iso3888Track* track = nullptr;
  /// the torque limits at the steering axis [N m] (the steering controller's, or the open-loop
  /// servo's); NaN: not known (written as null)
  double steering_torque_min = std::numeric_limits<double>::quiet_NaN();
  double steering_torque_max = std::numeric_limits<double>::quiet_NaN();
  /// the lateral-acceleration limit of the trajectory [g]; NaN: none (an open-loop run)
  double lateral_acceleration_limit_g = std::numeric_limits<double>::quiet_NaN();
  /// the distance to the last user point within which the goal counts as reached [m]; NaN: none
  double goal_tolerance_m = std::numeric_limits<double>::quiet_NaN();
};

/// The description of the closed-loop run of `setup` (named `scenario`): its vehicle, its
/// reference table and, for an ISO 3888-2 manoeuvre, its track; it points into `setup`.
[[nodiscard]] RunDescription ClosedLoopRunDescription(const std::string& scenario,
                                                      const sim::ClosedLoopSetup& setup);

/// The run.json object of `description` (`vehicle` must not be null).
[[nodiscard]] nlohmann::json RunDescriptionToJson(const RunDescription& description);

/// The reference table as CSV text: the header and one line per row, each number the
/// shortest text that reads back as the same double (`omnisteer trajectory --csv`).
[[nodiscard]] std::string ReferenceTableCsv(const ReferenceTable& table);

/// The same table as `path`, numbers with 9 significant digits as the time series
/// (number_text.h), streamed through csv_file.h (a .tmp renamed when complete); throws
/// std::runtime_error when the file cannot be written.
void WriteReferenceCsv(const ReferenceTable& table, const std::filesystem::path& path);

/// The speed profile as CSV text, one line per grid point (SI; `limit` names what sets the
/// speed there, SpeedLimitName):  s,v,v_given,v_max,a,t,limit
[[nodiscard]] std::string SpeedProfileCsv(const SpeedProfile& profile);

/// Writes `dir/run.json`, `dir/speed_profile.csv` when the reference has a fastest profile,
/// and, when `description.reference` is set, `dir/reference.csv` (9
/// significant digits, for the report's plots);
/// throws std::runtime_error when a file cannot be written.
void WriteRunDescription(const RunDescription& description, const std::filesystem::path& dir);

}  // namespace omnisteer::io
