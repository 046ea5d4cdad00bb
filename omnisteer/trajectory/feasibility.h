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
/// - the vehicle (`VehicleLimits`, quasi-static on a flat road, every row; `check_vehicle`):
///   * top speed: the speed over the radius Re, v/Re, against the motors' top wheel speed →
///     infeasible when above; a single wheel rolling faster than that, |v_i|/Re with
///     v_i = v_B + ω × r_i (the outer wheels in a turn) → warning: its motor gives no torque
///     there and the other wheels drive;
///   * drive force: the tractive force along the path F = (m + ΣJ/Re²)·a + My/Re + ½ρ·c_wA·v²
///     (J: spin inertia of each wheel with its rotor, the wheels spin up at a/Re; My = arm·Fz the
///     rolling resistance) against the motors' Σ T(Ω_i)·gear·η/Re on the torque–speed curve of
///     plant::MotorTorqueLimit at each wheel's rate Ω_i = |v_i|/Re → infeasible when F is larger;
///   * braking force: −F (when F < 0) against the brakes and the regenerating motors,
///     Σ (T_brake + T(Ω_i)·gear/η)/Re (the plant's gear loses η both ways; no motor part when
///     not regenerative) → infeasible when larger;
///   * wheel loads: the body force m·a_B + drag (a_B: a along the path, v²κ across it, turned
///     into the body by β) at the CoG height h shifts load between the wheels by the plant's
///     rigid-plane statics Fz_i = a + b·x_i + c·y_i with ΣFz = m·g, Σx_i·Fz_i = −h·F_x,
///     Σy_i·Fz_i = −h·F_y (4 wheels at ±l/2, ±w/2: Fz_i = m·g/4 ∓ h·F_x/(2l) ∓ h·F_y/(2w))
///     → a wheel whose load drops to 0 or below lifts off: infeasible;
///   * combined friction: the body force shared in proportion to the wheel loads (as a 4WD
///     vehicle that uses every tyre alike), each share split along and across the wheel's rolling
///     direction, within the friction ellipse (F_long/μx)² + (F_lat/μy)² ≤ (μ_road·Fz_i)²
///     (μx, μy: the tyre's peak friction at its nominal load, μ_road at the wheel's contact
///     point) → infeasible when a wheel needs more.
/// Each check reports at most one finding per segment (its worst row).

#include <functional>
#include <string>
#include <vector>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/core/units.h"
#include "omnisteer/kinematics/wheel_layout.h"
#include "omnisteer/trajectory/reference_table.h"

namespace omnisteer {

/// The vehicle as the longitudinal and friction checks see it: a plain description, SI units,
/// the same for every wheel. The wheel positions are those of FeasibilityOptions::layout (body
/// frame B at the CoG, ISO 8855). The defaults are the thesis robot (Tab. B.3, B.4, Fig. 3.5)
/// on the shipped tyre tyres/robot_10in.tir at its static load on a road with μ = 1, as
/// sim::VehicleLimitsOf builds them from plant::ThesisRobotParams (a test holds the two equal).
struct VehicleLimits {
  double mass = 296.09;        ///< total mass [kg] (Tab. B.4)
  double cog_height = 0.2536;  ///< CoG height above the road [m] (Fig. 3.5)
  double gravity = 9.80665;    ///< [m/s²]
  /// effective rolling radius Re [m] at the mean static wheel load (the plant's
  /// EffectiveRollingRadius: R0 = 0.215 m, 7.26 mm static deflection)
  double wheel_radius = 0.21233398708723958;
  /// Σ over the wheels of the spin inertia J_wheel + gear²·J_rotor [kg m²] (4 × 1.3154, Tab. B.4)
  double spin_inertia = 4.0 * 1.3154;
  double motor_peak_torque = 20.0;  ///< motor side [N m] (Tab. B.3), up to the base speed
  double gear_ratio = 7.0;          ///< wheel speed = motor speed / gear_ratio
  double gear_efficiency = 0.95;    ///< torque at the wheel: ·ratio·η driving, ·ratio/η braking
  double base_wheel_speed = 40.0;   ///< wheel rate where constant power begins [rad/s]
  double max_wheel_speed = 66.0;    ///< wheel rate at top speed, no torque beyond [rad/s]
  bool regenerative = true;         ///< the motors brake too
  double brake_torque = 400.0;      ///< friction brake, per wheel, at the wheel [N m]
  /// rolling resistance My = arm·Fz [m]: R0·QSY1·LMY of the tyre (0.215 m · 0.013)
  double rolling_resistance_arm = 0.215 * 0.013;
  double air_drag_area = 0.0;  ///< c_w·A [m²]
  double air_density = 1.2;    ///< [kg/m³]
  double tyre_friction_x = 1.09;     ///< peak |Fx|/(μ_road·Fz) of the tyre (PDX1·LMUX)
  double tyre_friction_y = 0.94002;  ///< peak |Fy|/(μ_road·Fz) of the tyre (PDY1·LMUY)
  double road_mu = 1.0;              ///< road friction where `road_mu_at` is not set
  /// road friction at a world point (x, y) [m]; empty: `road_mu` everywhere
  std::function<double(double x, double y)> road_mu_at;
};

/// Largest motor-side torque [N m] at wheel rate `wheel_rate` [rad/s]: the peak torque up to the
/// base speed, constant power above it, none beyond the top speed (the curve of
/// plant::MotorTorqueLimit; a test holds the two equal).
[[nodiscard]] double MotorTorqueAt(const VehicleLimits& vehicle, double wheel_rate) noexcept;

/// Problems of `vehicle` ("vehicle.<field>: found …, expected …"): a non-positive mass, radius,
/// gear ratio or gravity, a CoG height or torque below 0, an efficiency outside (0, 1], a top
/// wheel speed below the base speed, a non-finite value.
[[nodiscard]] std::vector<std::string> ValidateVehicleLimits(const VehicleLimits& vehicle);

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
  /// The vehicle of the top-speed, drive, braking, wheel-load and friction checks; default the
  /// thesis robot.
  VehicleLimits vehicle;
  /// Run the vehicle checks.
  bool check_vehicle = true;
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
  kTopSpeed,     ///< the speed over the radius, v/Re, above the motors' top wheel speed
  kWheelTopSpeed,  ///< one wheel's rate |v_i|/Re above it (its motor gives nothing there)
  kDriveForce,   ///< the tractive force over what the motors give at that speed
  kBrakeForce,   ///< the braking force over what the brakes and motors give
  kWheelLift,    ///< a wheel's load drops to 0 under the load transfer
  kFriction,     ///< a wheel's share of the body force outside its friction ellipse
};

/// One finding of the report.
struct Finding {
  Severity severity = Severity::kWarning;
  FindingKind kind = FindingKind::kLateralAcceleration;
  int waypoint = 0;     ///< user point where the segment starts (0-based, as in the input)
  double value = 0.0;   ///< the worst value found (SI: m/s², rad, rad/s, m, N; friction: the
                        ///< used share of the ellipse)
  double limit = 0.0;   ///< the limit it was compared with (same unit)
  double time = 0.0;    ///< time of the worst row [s]
  int wheel = -1;       ///< wheel concerned (index into the layout), −1 when not wheel-specific
  std::string message;  ///< one line with the numbers and the limit
  double s = 0.0;       ///< arc length of the worst row [m] (vehicle checks; else 0)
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
  // the vehicle checks (0 when they did not run)
  bool vehicle_checked = false;   ///< the vehicle checks ran on at least one row
  double peak_wheel_speed = 0.0;  ///< max |v_i|/Re over wheels and rows [rad/s]
  double peak_drive_use = 0.0;    ///< max drive force needed / the motors' [-]
  double peak_brake_use = 0.0;    ///< max braking force needed / the brakes' and motors' [-]
  double peak_friction_use = 0.0;  ///< max share of a friction ellipse used [-]
  double min_wheel_load = 0.0;     ///< lowest wheel load over the rows [N]
  /// No finding of severity kInfeasible.
  [[nodiscard]] bool feasible() const;
  /// The findings, one per line, then a line with the peaks.
  [[nodiscard]] std::string ToString() const;
};

/// Runs every check on `table`. Throws InputError when `options.layout` is invalid
/// (ValidateLayout) and the kinematic or vehicle checks are on, or `options.vehicle` is invalid
/// (ValidateVehicleLimits) and the vehicle checks are on.
[[nodiscard]] FeasibilityReport CheckFeasibility(const ReferenceTable& table,
                                                 const FeasibilityOptions& options = {});

}  // namespace omnisteer
