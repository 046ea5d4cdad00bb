#pragma once
/// @file
/// Feasibility report of a reference trajectory before anything drives (§4.3, §2.2.2, §3.3).
///
/// Checks, per segment between user points i → i+1 (findings name the user point index i, counted
/// from 0 as in the input file):
/// - lateral acceleration a_y = v²·|κ| (eq. 4.1) at every row and at the segment end, against
///   `lateral_acceleration_limit` → infeasible when exceeded;
/// - inverse kinematics along the table with the user's body angle: the body yaw is φ = ψ − β, so
///   the body twist is v_B = v·(cos β, sin β), ω = dφ/dt = v·κ − dβ/dt (robot mode: β compensates
///   the path direction and φ stays constant; car mode: β = 0 and ω = v·κ). InverseKinematics runs
///   row by row with the previous angles carried over (short-way rule, steering stops):
///   * a wheel whose heading is unreachable within the stops → infeasible;
///   * a steering travel between consecutive rows faster than `max_steering_rate` inside a
///     segment → infeasible; at a user point, where the piecewise path may have a kink or a
///     curvature jump by construction, the same is a warning (the wheels must re-steer there,
///     the tracking controller slows down or deviates briefly);
///   * a wheel whose IK setting reverses between two rows (travel over 90°: the heading ran
///     into a steering stop and the wheel turns to the other setting, δ ∓ π, driving the other
///     way — a body that keeps turning against its path, §4.4.5.2) → warning, one per segment
///     with the number of flips; the motion controller slews it as a re-orientation
///     (motion_controller.h), so its travel does not count towards the steering rate;
/// - the instantaneous centre of rotation (TwistIcr) closer than `min_icr_distance` to a wheel
///   centre → warning, with the steering rates it implies (SteeringRates, eq. 2.33–2.36).
/// - a jump of the body yaw φ = ψ − β at a user point (the path kinks while β is continuous, see
///   reference_builder.h) → warning: the body would have to turn on the spot there.
/// Each check reports at most one finding per segment (its worst row).

#include <string>
#include <vector>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/core/units.h"
#include "omnisteer/kinematics/wheel_layout.h"
#include "omnisteer/trajectory/reference_table.h"

namespace omnisteer {

/// Limits of the feasibility report, with documented defaults.
struct FeasibilityOptions {
  /// Largest lateral acceleration [m/s²]; default 0.5 g, the stable limit of the pre-study (§3.3).
  double lateral_acceleration_limit = 0.5 * kGravity;
  /// Wheel geometry and steering stops; default the thesis robot (Tab. B.4, ±135°).
  WheelLayout layout = ThesisRobotLayout();
  /// Largest steering rate [rad/s]; default 2π rad/s (one turn per second), an assumption: the
  /// thesis gives the steering torque (±60 Nm) and inertia (3.27 kg m²), not a rate limit.
  double max_steering_rate = 2.0 * kPi;
  /// Smallest distance [m] of the ICR to a wheel centre before a warning; default 0.1 m.
  double min_icr_distance = 0.1;
  /// Run the kinematic checks (IK, rates, ICR); the lateral acceleration is always checked.
  bool check_kinematics = true;
};

/// How serious a finding is.
enum class Severity {
  kWarning,     ///< worth knowing; the trajectory can still be driven
  kInfeasible,  ///< a limit is exceeded
};

/// What a finding is about.
enum class FindingKind {
  kLateralAcceleration,  ///< v²|κ| over the limit
  kSteeringRange,        ///< a wheel heading unreachable within the steering stops
  kSteeringRate,         ///< steering travel per time over the rate limit inside a segment
  kSteeringJump,         ///< the same at a user point (kink or curvature jump of the path)
  kIcrNearWheel,         ///< the ICR close to a wheel centre
  kBodyYawJump,  ///< the body yaw φ = ψ − β jumps at a user point (a kink with β continuous)
  kWheelFlip,    ///< a wheel reverses its setting at a steering stop (travel over 90°)
};

/// One finding of the report.
struct Finding {
  Severity severity = Severity::kWarning;
  FindingKind kind = FindingKind::kLateralAcceleration;
  int waypoint = 0;     ///< user point where the segment starts (0-based, as in the input)
  double value = 0.0;   ///< the worst value found (SI: m/s², rad, rad/s, m)
  double limit = 0.0;   ///< the limit it was compared with (same unit)
  double time = 0.0;    ///< time of the worst row [s]
  int wheel = -1;       ///< wheel concerned (index into the layout), −1 when not wheel-specific
  std::string message;  ///< one line with the numbers and the limit
};

/// The result of CheckFeasibility.
struct FeasibilityReport {
  std::vector<Finding> findings;
  double peak_lateral_acceleration = 0.0;  ///< max v²|κ| over the trajectory [m/s²]
  int peak_lateral_waypoint = -1;          ///< segment of that peak
  double max_abs_steer_angle = 0.0;        ///< max |δ| over wheels and rows [rad]
  double max_steering_rate = 0.0;          ///< max |Δδ|/Δt inside segments, flips aside [rad/s]
  int wheel_flips = 0;                     ///< flips of all wheels over the trajectory
  double min_icr_distance = -1.0;          ///< closest ICR to a wheel centre [m]; −1 when the
                                           ///< body never rotates
  /// No finding of severity kInfeasible.
  [[nodiscard]] bool feasible() const;
  /// The findings, one per line, then a line with the peaks.
  [[nodiscard]] std::string ToString() const;
};

/// Runs every check on `table`. Throws InputError when `options.layout` is invalid
/// (ValidateLayout) and the kinematic checks are on.
[[nodiscard]] FeasibilityReport CheckFeasibility(const ReferenceTable& table,
                                                 const FeasibilityOptions& options = {});

}  // namespace omnisteer
