#pragma once
/// @file
/// The closed-loop sections of a scenario file (see docs/closed_loop.md for the full list):
/// @code
///   trajectory:                 # the reference (scenario/trajectory_generator_file.h forms:
///     generator: iso3888_2      # waypoints / polar / pieces, or a generator with its keys)
///     speed_kmh: 30
///     mode: robot
///   controller:                 # every key optional; defaults Tab. B.1–B.3
///     period_s: 0.005           # T_csim, controller period (a multiple of plant_step)
///     steering_law: equivalent_control   # thesis | equivalent_control
///     look_ahead_points: 250    # … all keys of twist_controller.h
///     t_steering_angle_s: 0.05  # T_steering_angle; t_current_angle_s, t_current_rotation_s
///     steering: {U_s: 0.409, p: 1, epsilon: 0.01, max_torque_nm: 60, min_torque_nm: -60,
///                max_angle_error_deg: 30, inertia_kgm2: 3.2674, observer_poles: [-5, -5, -5]}
///     wheel: {P_motion: 2, I_motion: 0.5, a_w_motion: 0.05, motor_max_torque_nm: 20,
///             motor_min_torque_nm: -20, inertia_kgm2: 1.3154, observer_poles: [-25, -25],
///             max_speed_error_rad_s: 23.26, warning_delay_s: 0.2}
///     monitors: {stop_on_fault: true, steering_saturation_time_s: 0.3,
///                stop_deceleration_mps2: 3, standstill_speed_mps: 0.05, stop_brake_torque_nm: 100,
///                max_reorientation_time_s: 2, arrival_distance_m: 0.1}
///     flips: {staggered: false, first_angle_deg: 100, last_angle_deg: 125, diagonal_pairs: true}
///     body_angle_feed_forward: false   # add the target's rate to the body-angle sliding mode
///   sensors:                    # all off by default
///     position: {noise_m: 0.01, quantum_m: 0.001}
///     yaw: {noise_deg: 0.1, quantum_deg: 0}
///     velocity: {noise_mps: 0.02}
///     steer_angle: {noise_deg: 0.1, quantum_deg: 0.05}
///     wheel_speed: {noise_rad_s: 0.1, quantum_rad_s: 0}
///     delay_periods: 1
///     seed: 7
///   goal_tolerance: 0.1         # [m] goal reached within this distance, standing
///   faults:                     # injected by the simulation (faults.h), none by default
///     - {type: steering_motor_blocked, wheel: 0, at_s: 4.0}
///     - {type: pose_dropout, at_s: 3.0, duration_s: 0.5}
///     - {type: mu_drop, at_s: 2.0, value: 0.2}          # wheel optional: all wheels
/// @endcode
/// Each key of `controller:` and `sensors:` is declared once, in ControllerSchema() and
/// SensorsSchema() (their reference: docs/scenario_keys.md); a value outside its range is a problem
/// at its line. The blocks' own Validate functions then check the rest (a right-half-plane
/// observer pole, a flip threshold beyond the steering stop, a period off the plant step), each
/// reported with its key and what was expected, together with every other problem of the file.

#include <optional>

#include "omnisteer/motion_control/motion_controller.h"
#include "omnisteer/plant/vehicle_model.h"
#include "omnisteer/sim/closed_loop.h"
#include "omnisteer/sim/faults.h"
#include "omnisteer/scenario/schema.h"
#include "omnisteer/scenario/yaml_reader.h"
#include "omnisteer/sim/sensors.h"
#include "omnisteer/trajectory/generators.h"
#include "omnisteer/trajectory/waypoints.h"

namespace omnisteer::sim {

/// The closed-loop part of a scenario.
struct ClosedLoopScenarioSpec {
  TrajectorySpec trajectory;  ///< unused with `command`
  /// `command:` instead of `trajectory:` — a commanded twist (closed_loop.h, TwistCommandSpec):
  /// @code
  ///   command:
  ///     speed_kmh: {type: step, value: 0, final_value: 10, start_time: 0.5}   # a profile
  ///     direction_deg: {type: step, value: 0, final_value: 10, start_time: 5}  # in B
  ///     yaw_rate_deg_s: 0
  ///     speed_filter_s: 0.5      # PT1 on the speed (0: none)
  /// @endcode
  std::optional<TwistCommandSpec> command;
  std::optional<Iso3888Track> track;  ///< the cone track of an `iso3888_2` trajectory
  motion_control::MotionControllerParams controller;
  SensorParams sensors;
  double goal_tolerance = 0.1;  ///< [m]
  std::vector<FaultSpec> faults;  ///< `faults:` (ReadFaults)
};

/// Reads the list `faults:` (faults.h) of a scenario of `duration` [s] on `wheel_count` wheels:
/// each element a map {type, wheel, at_s, duration_s, value}; every problem (an unknown type, a
/// wheel outside [0, wheel_count − 1] or where the type takes none, at_s outside [0, duration), a
/// value outside [0, 2] or where the type takes none, a missing key) goes to the reader's
/// diagnostics at its key and line.
[[nodiscard]] std::vector<FaultSpec> ReadFaults(YamlReader& reader, const YAML::Node& node,
                                                double duration, int wheel_count);

/// The keys of `controller:` (docs/scenario_keys.md): its reading, unknown-key and range
/// problems and its reference rows.
[[nodiscard]] const SectionSchema<motion_control::MotionControllerParams>& ControllerSchema();
/// The keys of `sensors:`.
[[nodiscard]] const SectionSchema<SensorParams>& SensorsSchema();

/// Reads `trajectory`, `controller`, `sensors` and `goal_tolerance` of the scenario map `root`;
/// problems go to the reader's diagnostics.
[[nodiscard]] ClosedLoopScenarioSpec ReadClosedLoopSections(YamlReader& reader,
                                                            const YAML::Node& root,
                                                            const plant::VehicleParams& vehicle);

}  // namespace omnisteer::sim
