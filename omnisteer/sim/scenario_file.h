#pragma once
/// @file
/// A scenario file: one open-loop run of the vehicle model (the design studies of §3.2). The
/// full format with examples is docs/scenario_files.md; in short:
/// @code
///   name: full_acceleration      # optional (default: the file name without .yaml);
///                                # letters, digits, '_', '-', '.'
///   description: "…"             # optional text
///   duration: 20                 # [s] (required, > 0, ≤ 1e5)
///   plant_step: 0.001            # [s] plant period (default 0.001; (0, 0.01])
///   output_step: 0.005           # [s] time-series decimation, a multiple of plant_step
///                                # (default 0.005); the metrics use every plant step
///   seed: 1                      # default seed of every random element (the road) [int ≥ 0]
///   output: {mat: true}          # also write timeseries.mat (MATLAB, io/mat_file.h)
///   vehicle: {…}                 # see omnisteer/scenario/vehicle_file.h (default: thesis robot)
///   road: {…}                    # see vehicle_file.h (default: flat, μ = 1)
///   initial: {x: 0, y: 0, yaw_deg: 0, speed_kmh: 0}   # start pose and speed (free rolling)
///   inputs:
///     drive:                     # one map (all wheels) or a list of maps, each with
///       type: torque             # torque | speed_servo | none
///       motor_torque_nm: 20      # torque: motor-side torque, a number or a profile
///       speed_kmh: 50            # speed_servo: target vehicle speed, a number or a profile
///       servo: {kp: 100, ki: 500, kinematic_targets: true}  # speed_servo (optional)
///       wheels: [fl, fr, rl, rr] # the wheels it applies to (default: all)
///     steer:
///       layout: front_ackermann  # none | all_wheels | per_wheel | front_ackermann
///       angle_deg: 2             # all_wheels, front_ackermann: a number or a profile
///       angles_deg: {fl: 0, …}   # per_wheel: a number or a profile per wheel name
///       servo: {bandwidth_hz: 8, damping_ratio: 1, max_torque_nm: 60}
///     brake:                     # one map or a list of maps
///       torque_nm: 0             # brake torque at the wheel, a number or a profile
///       wheels: [fl, fr]
/// @endcode
/// A profile is `{type: constant, value}`, `{type: step, value, final_value, start_time}`,
/// `{type: ramp, value, final_value, start_time, duration}` or
/// `{type: sine, value, amplitude, period, start_time}` (values in the unit of the key).
/// Unknown keys are errors at every level.
///
/// A closed-loop scenario has `trajectory:` instead of `inputs:` (both is an error), and may have
/// `controller:` (every parameter of Tab. B.1–B.3 by its key), `sensors:` and `goal_tolerance`;
/// see closed_loop_file.h and docs/closed_loop.md. Without `initial:` it starts on the first
/// point of the trajectory.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/plant/road/road.h"
#include "omnisteer/plant/vehicle_model.h"
#include "omnisteer/scenario/schema.h"
#include "omnisteer/sim/closed_loop_file.h"
#include "omnisteer/sim/open_loop.h"

namespace omnisteer::sim {

/// Start of the run.
struct InitialSpec {
  double x = 0.0, y = 0.0;  ///< CoG in W [m]
  double yaw = 0.0;         ///< [rad]
  double speed = 0.0;       ///< along body x [m/s], wheels free rolling
};

/// One scenario, SI.
/// The most plant steps one run may take (duration / plant_step): about ten minutes of computing
/// at half a microsecond a step. A scenario asking more is an input error at `plant_step`.
inline constexpr double kMaxPlantSteps = 1e9;

struct ScenarioSpec {
  std::string file;         ///< where it was read from ("" for a spec built in code)
  std::string name = "scenario";
  std::string description;
  /// What the reader accepted but a user should hear of (an unknown key of the tyre file, with
  /// the nearest known key): `run` and `validate` print them as warnings.
  std::vector<Problem> warnings;
  double duration = 10.0;   ///< [s]
  double plant_step = 0.001;   ///< [s]
  double output_step = 0.005;  ///< [s]
  std::uint64_t seed = 1;
  bool write_mat = false;  ///< `output: {mat: true}`: also timeseries.mat (io/mat_file.h)
  plant::VehicleParams vehicle;  ///< as read (before ApplySteerLayout)
  plant::RoadSpec road;
  InitialSpec initial;
  OpenLoopSpec inputs;
  bool has_initial = false;  ///< `initial:` was given
  /// Set for a closed-loop scenario (a `trajectory:` section).
  std::optional<ClosedLoopScenarioSpec> closed_loop;
};

/// Reads a scenario file; throws InputError listing every problem of it (and of the tyre file
/// it names).
[[nodiscard]] ScenarioSpec ReadScenarioFile(const std::string& path);

/// The keys of `initial:` (docs/scenario_keys.md).
[[nodiscard]] const SectionSchema<InitialSpec>& InitialSchema();
/// The keys of `output:`.
[[nodiscard]] const SectionSchema<ScenarioSpec>& OutputSchema();

/// Reads scenario YAML text; `name` stands for the file in messages, `base_dir` resolves a
/// relative tyre_file.
[[nodiscard]] ScenarioSpec ReadScenarioYaml(const std::string& text, const std::string& name,
                                            const std::filesystem::path& base_dir);

}  // namespace omnisteer::sim
