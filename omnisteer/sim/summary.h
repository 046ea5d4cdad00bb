#pragma once
/// @file
/// The summary of a run (Ceres-style: how it ended and what it measured), the report of the
/// run loop (run_loop.h) as summary.json writes it; the figures come from `RunMetrics`
/// (metrics.h), which accumulates them every plant step in SI units and converts them to the
/// units of the field names here (`_g` over standard gravity, `_deg` degrees) at the end.

#include <limits>
#include <string>

#include "omnisteer/plant/vehicle_model.h"

namespace omnisteer::sim {

/// How a run ended, for every driver of the run loop (run_loop.h). Which ones a run can end
/// with depends on its driver: the open-loop rig ends kCompleted, kNonFinite or kWallTimeLimit;
/// the closed loop any but kCompleted (closed_loop.h).
enum class Termination {
  kCompleted,        ///< open loop: reached the scenario's duration
  kGoalReached,      ///< closed loop: at the goal and standing (closed_loop.h)
  kMonitorFault,     ///< closed loop: a fault monitor fired (the controlled stop followed)
  kDuration,         ///< closed loop: the scenario's duration was reached first
  kNonFinite,        ///< the plant state became non-finite (the time series up to it is kept)
  kWallTimeLimit,    ///< the wall-clock limit of the run was reached
  kFaultUndetected,  ///< closed loop: an injected fault was never detected (closed_loop.h)
};

/// Text of a termination (summary.json): "completed", "goal_reached", "monitor_fault",
/// "duration", "non_finite_state", "wall_time_limit", "fault_undetected".
[[nodiscard]] const char* TerminationName(Termination termination) noexcept;

/// Everything a run reports (summary.json).
struct RunSummary {
  std::string scenario;  ///< scenario name
  Termination termination = Termination::kCompleted;
  std::string termination_detail;  ///< e.g. which value became non-finite, and when
  double simulated_time_s = 0.0;   ///< [s]
  long long step_count = 0;        ///< plant steps
  double wall_time_s = 0.0;        ///< wall-clock time of the loop [s]
  double real_time_factor = 0.0;   ///< simulated / wall-clock time
  /// what the plant's steps had to correct in their inputs, in wheel-steps
  /// (plant::VehicleWarnings: tyre inputs taken at the .tir file's range end, non-finite
  /// torques applied as 0, wheels lifted)
  plant::VehicleWarnings plant_warnings;

  double max_longitudinal_acceleration_g = 0.0;           ///< max a_x (driving) [g]
  double min_longitudinal_acceleration_g = 0.0;           ///< min a_x (braking) [g]
  double max_longitudinal_acceleration_filtered_g = 0.0;  ///< max of PT1(a_x) [g]
  double max_lateral_acceleration_g = 0.0;                ///< max |a_y| [g]
  double max_lateral_acceleration_filtered_g = 0.0;       ///< max |PT1(a_y)| [g]
  double max_vertical_acceleration_g = 0.0;               ///< max |a_z| [g] (ride)

  double min_wheel_load_n = 0.0;       ///< min Fz over all wheels and steps [N]
  double min_wheel_load_time_s = 0.0;  ///< when [s]
  std::string min_wheel_load_wheel;    ///< which wheel
  double max_wheel_load_n = 0.0;       ///< max Fz [N]
  double wheel_lift_time_s = 0.0;      ///< time with any wheel at Fz = 0 [s]
  int wheel_lift_events = 0;           ///< lift-offs (a wheel leaving the ground)
  std::string first_lift_wheel;        ///< the first wheel to lift ("" if none: JSON null)
  double first_lift_time_s = std::numeric_limits<double>::quiet_NaN();  ///< [s], NaN if none

  double max_abs_slip_ratio = 0.0;        ///< all wheels [-]
  double max_abs_slip_ratio_front = 0.0;  ///< [-]
  double max_abs_slip_ratio_rear = 0.0;   ///< [-]
  double max_abs_slip_angle_deg = 0.0;    ///< all wheels [deg]

  double max_abs_steering_torque_nm = 0.0;         ///< applied (after the servo limit) [N m]
  double max_abs_steering_torque_demand_nm = 0.0;  ///< the servo's demand before the limit
  double max_abs_tyre_steering_moment_nm = 0.0;    ///< max |Mz + bore torque| at a steered
                                                   ///< wheel: what the steering must overcome
  double steering_saturation_time_s = 0.0;         ///< time with any steering servo at its limit
  double max_abs_steering_error_deg = 0.0;         ///< max |δ* − δ| of the steered wheels
  double max_abs_drive_torque_nm = 0.0;            ///< at the wheel [N m]
  double motor_saturation_time_s = 0.0;            ///< time with any motor at its torque limit

  double max_speed_mps = 0.0;    ///< [m/s]
  double final_speed_mps = 0.0;  ///< [m/s]
  double distance_m = 0.0;       ///< path length of the CoG [m]
  double final_x_m = 0.0, final_y_m = 0.0, final_yaw_deg = 0.0;
  double max_abs_yaw_rate_deg_s = 0.0;  ///< [deg/s]
  double max_abs_roll_deg = 0.0, max_abs_pitch_deg = 0.0;

  /// Mechanical energy of the drive motors at the wheels, Σ_i T_i·Ω_i (drive torque at the wheel
  /// times its spin rate) integrated over the plant steps: what the motors put in where positive,
  /// what they took back where negative (regenerative braking, or a wheel braking against the
  /// others) [Wh]. The friction brakes are not motors and count in neither.
  double drive_energy_wh = 0.0;
  double regenerated_energy_wh = 0.0;
  /// ∫ min(P₊, P₋) dt with P₊ = Σ positive T_i·Ω_i and P₋ = −Σ negative T_i·Ω_i: power that
  /// flows from the driving wheels' motors through the road into the braking ones [Wh] ...
  double circulating_energy_wh = 0.0;
  /// ... and its share of drive_energy_wh [-] (NaN, JSON null, when no energy was put in)
  double circulating_energy_share = std::numeric_limits<double>::quiet_NaN();
};

/// A short table for the terminal (one metric a line).
[[nodiscard]] std::string FormatSummaryTable(const RunSummary& summary);

/// "none", or the non-zero counters: "tyre input at the .tir range end 120, wheel lifted 4".
[[nodiscard]] std::string FormatPlantWarnings(const plant::VehicleWarnings& warnings);

}  // namespace omnisteer::sim
