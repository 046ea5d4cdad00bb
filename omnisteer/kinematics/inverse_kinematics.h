#pragma once
/// @file
/// N-wheel inverse kinematics with angle hold, the short-way rule and steering
/// stops (§2.2.1.4, §4.3.5.1, eq. 4.36–4.37, Fig. 4.23).
///
/// Ports: input  — body twist t_B (about the CoG or about a given point), the
///                 previous steering angles (explicit state, never a member);
///        output — per wheel steering angle δ_i [rad] within the steering range,
///                 signed wheel-centre speed [m/s] and wheel rate [rad/s].
///
/// Maths: v_i = v + ω × (r_i − c) (eq. 4.36); the desired heading is atan2(v_iy, v_ix)
/// and |v_i| / r_wheel the wheel rate (eq. 4.37). Each heading has two wheel
/// settings (δ, +|v|) and (δ ± π, −|v|); within the stops [δ_min, δ_max] the one with the
/// smallest travel |δ − δ_prev| is taken. The wheel cannot pass through the excluded
/// sector, so the travel is measured inside the range, not wrapped. For a range of
/// at least 180° one of the two is always reachable, and the rule is the thesis's:
/// flip and reverse when the change would exceed 90°.

#include <cmath>
#include <span>

#include "omnisteer/kinematics/wheel_layout.h"

namespace omnisteer {

/// Command for one wheel (a SwerveModuleState with the sign convention written down).
struct WheelCommand {
  double steer_angle = 0.0;  ///< δ from the body x-axis, CCW positive [rad], within the stops
  double speed = 0.0;        ///< wheel-centre speed along the wheel heading, signed [m/s]
  double wheel_rate = 0.0;   ///< speed / wheel_radius, positive rolls forward [rad/s]
  bool reversed = false;     ///< the wheel drives backwards (δ = heading ± π)
  bool held = false;         ///< angle held from the previous step (wheel speed below hold_speed)
  bool unreachable = false;  ///< neither setting lies within the stops; angle clamped to the
                             ///< nearest stop and reported (possible only for ranges < 180°)
  double travel = 0.0;       ///< δ − δ_prev, the steering motion this command asks for [rad]
};

/// True when the command turns the wheel by more than 90° from its previous angle: it took the
/// other setting (δ ∓ π, driving the other way) after a steering stop — a flip, which the
/// motion controller slews as a re-orientation and the feasibility report counts apart.
[[nodiscard]] inline bool IsFlip(const WheelCommand& command) noexcept {
  return std::abs(command.travel) > 0.5 * 3.14159265358979323846;
}

/// Summary of one inverse-kinematics evaluation.
struct InverseKinematicsStatus {
  int held_wheels = 0;          ///< wheels whose angle was held
  int reversed_wheels = 0;      ///< wheels driving backwards
  int unreachable_wheels = 0;   ///< wheels whose heading is not reachable within the stops
  double max_abs_travel = 0.0;  ///< largest |δ − δ_prev| over the wheels [rad]
  /// Wheels with a non-finite velocity (NaN/inf twist: angle held, speed 0) or a non-finite
  /// previous angle (taken as 0, clamped into the stops).
  int non_finite_wheels = 0;
};

/// Inverse kinematics of a twist given about the CoG.
/// `previous_angles` and `commands` must have layout.positions_B.size() elements
/// (checked: an always-on check aborts otherwise). The previous angles are those the wheels hold
/// now, within the stops; a held angle is the previous one clamped into the stops. When neither
/// setting fits, the stop nearest the heading line is taken (ties: the one nearer the previous
/// angle, then the one rolling forwards) and the speed is v_i projected on it.
/// Allocation-free, noexcept.
InverseKinematicsStatus InverseKinematics(const WheelLayout& layout, const Twist2& twist_B,
                                          std::span<const double> previous_angles,
                                          std::span<WheelCommand> commands) noexcept;

/// Inverse kinematics of a twist given about the point `centre_B` of the body: the velocity
/// (vx, vy) is that of `centre_B`, the rotation ω is about it.
InverseKinematicsStatus InverseKinematicsAbout(const WheelLayout& layout, const Twist2& twist,
                                               const Vector2& centre_B,
                                               std::span<const double> previous_angles,
                                               std::span<WheelCommand> commands) noexcept;

/// The same motion as a twist about the CoG: v_cog = v + ω × (0 − c), ω unchanged [m/s, rad/s, B].
[[nodiscard]] Twist2 TwistAboutCog(const Twist2& twist, const Vector2& centre_B) noexcept;

/// Velocity of wheel centre i for a twist about the CoG: v + ω × r_i (eq. 4.36) [m/s, B].
[[nodiscard]] Vector2 WheelVelocity(const Twist2& twist_B, const Vector2& position_B) noexcept;

/// Steering rates δ̇_i [rad/s] needed to follow a twist that changes at `twist_rate_B`
/// (d/dt of vx, vy, ω in B), eq. 2.33–2.36: δ̇ = (ẋ·ÿ − ẍ·ẏ)/(ẋ² + ẏ²) with (ẋ, ẏ) the wheel-centre
/// velocity and (ẍ, ÿ) its rate. A wheel whose speed is below hold_speed gets 0 and is counted in
/// the return value (those rates are unbounded: the ICR sits on the wheel).
int SteeringRates(const WheelLayout& layout, const Twist2& twist_B, const Twist2& twist_rate_B,
                  std::span<double> rates) noexcept;

}  // namespace omnisteer
