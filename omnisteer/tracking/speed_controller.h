#pragma once
/// @file
/// Speed control of the twist block (§4.3.4.1, eq. 4.21–4.22, Fig. 4.11, Tab. B.1).
///
/// Block "Velocity_Control".
///   input   reference speed v(t) [m/s], measured speed v_current [m/s], distance to the goal
///           along the path [m]
///   params  SpeedControllerParams (Tab. B.1)
///   state   SpeedControllerState: the two PT1 filters
///   output  SpeedControllerOutput: target speed (magnitude of the body velocity) and flags
///
/// Both speeds pass a PT1 filter (T_pt1_v on v(t), T_pt2_v on v_current), then (eq. 4.21)
///   v_target = v_f − p_v·(v_f − v_current,f).
/// With the thesis's p_v = −0.8 this adds 0.8 of the shortfall: the robot runs slower than its
/// wheel speeds suggest because the wheel speed is computed with the unloaded tyre radius.
/// Within `stop_distance` of the goal the stop controller takes over (eq. 4.22, after Corke):
///   v_target = min(k_v·max(distance, 0), v_f).
/// Braking curve (not in the thesis): with a finite braking_deceleration a_b the target is at
/// most √(2·a_b·max(distance − v_current,f·braking_lag, 0)) (the curve begun the loops'
/// response time early; it also bounds the stop controller's hand-over), so a reference that brakes harder than the vehicle can
/// (thesis §4.4.8 asks 1 g) is met with braking the vehicle can give, begun early enough to stop
/// at the goal, instead of a late stop beyond it. The closed loop sets a_b to 80 % of the
/// deceleration the drive motors give the vehicle (n·gear_ratio·motor_max_torque/(r·m)) unless
/// the scenario sets controller.braking_deceleration_mps2 (a number, or `off`); here NaN or ∞
/// switches it off.
/// The target is never negative (the robot does not reverse to slow down). While the stop
/// controller acts, the target falls no faster than `stop_deceleration` or v_f (a continuous
/// hand-over:
/// eq. 4.22 alone steps from v_f to k_v·stop_distance when it takes over, a braking spike). The
/// deviation flag is raised when |v_f − v_current,f| > max_velocity_deviation_error.
///
/// Which v(t): the thesis builds v(t) from the time-parametrised table but expressly does not
/// demand that the path be finished in its scheduled time, only that the speeds be kept
/// (§4.3.4.1). So the twist controller by default takes v at the located row
/// (SpeedReference::kLocatedRow); kTime samples the table at the clock time instead. With
/// kLocatedRow, v is read `reference_lead` seconds of the table's time ahead of the located row:
/// this compensates the lag of the PT1 on v(t) (a PT1 delays a ramp by exactly T_pt1_v, the
/// default lead) and lets a trajectory start at v = 0 (at the located row itself the robot would
/// wait for a speed it only gets by moving).

#include <limits>

#include "omnisteer/core/pt1.h"

namespace omnisteer {

/// Where the twist controller samples v(t).
enum class SpeedReference {
  kLocatedRow,  ///< v of the table at the robot's located position (default)
  kTime,        ///< v of the table at the current time
};

/// Parameters of the speed controller (Tab. B.1 names in snake_case).
struct SpeedControllerParams {
  double max_velocity_deviation_error = 5.0;  ///< bound on |v_f − v_current,f| [m/s]
  double p_v = -0.8;                          ///< gain of eq. 4.21 [-]
  double k_v = 0.5;                           ///< gain of the stop controller, eq. 4.22 [1/s]
  double t_pt1_v = 0.1;                       ///< PT1 time constant on v(t) [s]
  double t_pt2_v = 0.1;                       ///< PT1 time constant on v_current [s]
  bool stop_controller = true;                ///< use eq. 4.22 near the goal
  double stop_distance = 1.0;  ///< distance to the goal below which eq. 4.22 acts [m] (the thesis
                               ///< gives no value)
  SpeedReference reference = SpeedReference::kLocatedRow;  ///< where v(t) is sampled
  double reference_lead = 0.1;     ///< kLocatedRow: v is read this far ahead in table time [s]
  double stop_deceleration = 3.0;  ///< fastest fall of the target while stopping [m/s²]
  /// a_b of the braking curve [m/s²]; NaN or ∞: no braking curve
  double braking_deceleration = std::numeric_limits<double>::quiet_NaN();
  double braking_lag = 0.2;  ///< response time the braking curve is begun early by [s]
};

/// State of the speed controller.
struct SpeedControllerState {
  Pt1State reference_filter;  ///< PT1 on v(t)
  Pt1State measured_filter;   ///< PT1 on v_current
  double previous_target = 0.0;  ///< v_target of the last step [m/s]
  bool stopping = false;         ///< the stop controller acted in the last step
};

/// Inputs of one step.
struct SpeedControllerInput {
  double reference_speed = 0.0;   ///< v(t) [m/s]
  double measured_speed = 0.0;    ///< v_current, magnitude of the CoG velocity [m/s]
  double distance_to_goal = 0.0;  ///< along the path [m]
};

/// Outputs of one step.
struct SpeedControllerOutput {
  double target_speed = 0.0;        ///< v_target [m/s], ≥ 0
  double reference_filtered = 0.0;  ///< v_f [m/s]
  double measured_filtered = 0.0;   ///< v_current,f [m/s]
  bool stopping = false;            ///< eq. 4.22 is active
  bool deviation_error = false;     ///< |v_f − v_current,f| > max_velocity_deviation_error
};

/// One step over `dt` [s] (eq. 4.21–4.22). `noexcept`, allocation-free.
[[nodiscard]] SpeedControllerOutput Step(const SpeedControllerParams& params,
                                         const SpeedControllerInput& input, double dt,
                                         SpeedControllerState* state) noexcept;

}  // namespace omnisteer
