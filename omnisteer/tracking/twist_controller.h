#pragma once
/// @file
/// The block "Twist des Roboters bestimmen" (§4.3.3–4.3.4, Fig. 4.10): the locator, the speed,
/// direction and body angle controllers composed into one step that turns the measured pose and
/// velocity into the body twist the motion controller (§4.3.5) follows.
///
///   input   TwistControllerInput: measured pose (x, y, yaw) and CoG velocity in W, time
///   params  TwistControllerParams (all of Tab. B.1–B.2); the reference table by const reference
///   state   TwistControllerState: the states of the four blocks
///   output  TwistControllerOutput: the body twist (vx, vy, ω) in B (geometry_msgs/Twist) and
///           the signals the thesis plots (S_e, located index, look-ahead distance and point,
///           v_target, φ_target) with the error flags
///
/// Order in a step: locate (eq. 4.15–4.20), body angle (eq. 4.28–4.35), direction
/// (eq. 4.23–4.27, B.11), speed (eq. 4.21–4.22); then
///   v_B = v_target·(cos α, sin α), ω = ω_b,
/// with α the corrected direction in the body frame (positive left of the body x-axis).
///
/// Tab. B.1 (Roboter-Twist bestimmen, Teil 1), the defaults:
///   | name                          | meaning                           | value | unit |
///   | max_velocity_deviation_error  | max. speed deviation              | 5     | m/s  |
///   | p_v                           | gain of the speed control         | −0.8  | -    |
///   | k_v                           | gain of the stop controller       | 0.5   | 1/s  |
///   | T_pt1_v                       | PT1 time constant on v(t)         | 0.1   | s    |
///   | T_pt2_v                       | PT1 time constant on v_current    | 0.1   | s    |
///   | look_ahead_points             | rows to look ahead                | 250   | -    |
///   | number_of_user_points_ahead   | user points in the look-ahead     | 4     | -    |
///   | max_phi_error                 | max. body angle error             | 0.5   | rad  |
///   | epsilon                       | boundary layer of the sliding mode | 0.01 | rad  |
///   | U                             | gain of the sliding mode          | 0.65  | rad/s |
/// Tab. B.2 (Teil 2), linear between the rows (p extrapolated beyond 2 m, ratio clamped):
///   | S_e [m] | p [-] |   | omega_ratio [-] | ratio [-] |
///   | 0       | 0     |   | 0               | 0.3       |
///   | 2       | 4     |   | 1               | 1         |
/// T_csim = 0.005 s (Tab. B.3) is the PT1 time constant on both body angles (§4.3.4.4).
///
/// Scenario keys (section `controller`), one per field:
///   controller.max_velocity_deviation_error, controller.p_v, controller.k_v,
///   controller.t_pt1_v, controller.t_pt2_v, controller.stop_controller,
///   controller.stop_distance, controller.speed_reference (located_row | time),
///   controller.look_ahead_points, controller.number_of_user_points_ahead,
///   controller.smooth_user_point_cap, controller.p_table (breakpoints = |S_e|, values = p),
///   controller.ratio_table (breakpoints = omega_ratio, values = ratio),
///   controller.max_direction_correction, controller.body_angle_target (geometric | integrated),
///   controller.max_phi_error, controller.epsilon, controller.u, controller.t_csim,
///   controller.backward_window_rows.
/// Not in the thesis (documented defaults): stop_distance 1 m, max_direction_correction π/2,
/// backward_window_rows 50, smooth_user_point_cap on, speed_reference located_row.
///
/// Tracker (controller.tracker, not in the thesis): `thesis` (TrackerLaw::kThesis) is the order
/// above. `improved` (TrackerLaw::kImproved, path_tracker.h, docs/tracker.md) keeps the locator
/// and the speed controller and takes the direction α and the body rate ω from the path
/// tracker instead: v_B = v_target·(cos α, sin α), ω = ω_path. The direction and body-angle
/// blocks still run for their diagnostics and the body-angle monitor (e against the located
/// row's φ); their outputs' look-ahead distance and point, direction and ω_b are overwritten
/// with the path tracker's. Keys: controller.look_ahead_time_s, controller.look_ahead_min_m,
/// controller.path_window_m, controller.cross_track_gain_per_m, controller.cross_track_damping_s,
/// controller.heading_gain_per_s, controller.heading_look_ahead_time_s,
/// controller.slip_gain_rad_per_mps2, controller.max_direction_rate_rad_s (a number or `off`),
/// controller.hold_compensation. The `thesis` and `default` presets both select `thesis`.

#include <limits>
#include <string>
#include <vector>

#include "omnisteer/geometry/pose.h"
#include "omnisteer/tracking/body_angle_controller.h"
#include "omnisteer/tracking/direction_controller.h"
#include "omnisteer/tracking/locator.h"
#include "omnisteer/tracking/path_tracker.h"
#include "omnisteer/tracking/speed_controller.h"
#include "omnisteer/trajectory/reference_table.h"

namespace omnisteer {

/// All parameters of the twist block.
struct TwistControllerParams {
  LocatorParams locator;
  SpeedControllerParams speed;
  DirectionControllerParams direction;
  BodyAngleControllerParams body_angle;
  /// While the stop controller acts (the last stop_distance to the goal), |ω_b| ≤
  /// stop_turn_rate·v_target [1/m]: a robot creeping to its goal at a few cm/s does not turn its
  /// body faster than it drives, where the inverse kinematics would swing the wheels towards a
  /// spin on the spot. ∞ (the thesis): no limit. Not in the thesis.
  double stop_turn_rate = std::numeric_limits<double>::infinity();
  /// which law gives the direction and the body rate (see the file comment)
  TrackerLaw tracker = TrackerLaw::kThesis;
  PathTrackerParams path;  ///< the improved tracker's gains (used with TrackerLaw::kImproved)
};

/// State of the twist block: one per run, all of it here (nothing hidden in the blocks).
struct TwistControllerState {
  LocatorState locator;
  SpeedControllerState speed;
  DirectionControllerState direction;
  BodyAngleControllerState body_angle;
  PathTrackerState path;  ///< the improved tracker's (TrackerLaw::kImproved only)
};

/// What the robot measures (thesis Sec. 4; docs/closed_loop.md).
struct TwistControllerInput {
  Pose2 pose_W;                          ///< CoG position [m] and yaw φ [rad] in W
  Vector2 velocity_W = Vector2::Zero();  ///< CoG velocity in W [m/s]
  double time = 0.0;                     ///< controller clock, the table's t [s]
};

/// Result of one step.
struct TwistControllerOutput {
  Twist2 twist_B;  ///< commanded body twist in B: vx, vy [m/s], ω [rad/s] (CCW positive)
  LocatorOutput location;
  SpeedControllerOutput speed;
  DirectionControllerOutput direction;
  BodyAngleControllerOutput body_angle;
  PathTrackerOutput path;  ///< the improved tracker's signals (TrackerLaw::kImproved only)
  bool table_invalid = false;  ///< fewer than 4 rows: the twist is zero
  /// A monitor of the thesis fired (speed deviation or body angle error).
  [[nodiscard]] bool any_error() const {
    return table_invalid || speed.deviation_error || body_angle.error_flag;
  }
};

/// One step over the controller period `dt` [s]. `noexcept`, allocation-free, deterministic.
[[nodiscard]] TwistControllerOutput Step(const TwistControllerParams& params,
                                         const ReferenceTable& table,
                                         const TwistControllerInput& input, double dt,
                                         TwistControllerState* state) noexcept;

/// Every problem of `params`, each as "controller.key: found …, expected …"; empty when valid.
[[nodiscard]] std::vector<std::string> Validate(const TwistControllerParams& params);

}  // namespace omnisteer
