#pragma once
/// @file
/// The fastest feasible speed along a path (`trajectory.speed_profile: fastest`): the
/// minimum-time speed v(s) within the limits of the vehicle, for the user's path and body angle.
///
/// Method: the numerical integration of time-optimal path parameterisation (Bobrow, Dubowsky &
/// Gibson 1985; Shin & McKay 1985; for a vehicle on a fixed path e.g. Velenis & Tsiotras 2008,
/// Lipp & Boyd 2014). On a grid in arc length s (user points on the grid):
/// 1. the max-velocity curve v_max(s): the highest speed at which some acceleration along the
///    path satisfies every limit below, capped by each user point's v and fixed to the start
///    and goal speeds;
/// 2. a forward pass from the start speed with the largest acceleration the limits allow,
///    v_{k+1}² = v_k² + 2·a_max·Δs (the limits held at both ends of the interval), never above
///    v_max;
/// 3. a backward pass from the goal speed with the largest deceleration, the same way;
/// 4. v(s) = min(forward, backward). Between grid points a is constant (v² linear in s), the
///    time of an interval 2Δs/(v_k + v_{k+1}).
///
/// The body motion for the path: the body twist is v·u(s) with u = (cos β, sin β, κ − dβ/ds)
/// per unit path speed, the same at any speed. β follows the path in car mode (β = 0) and in
/// robot mode (β = ψ − φ0, the body does not turn); with β per waypoint it is linear in arc
/// length between user points (with the given speeds it is linear in time, which depends on the
/// speeds). So every wheel's heading δ_i(s) is a function of s alone, its steering rate
/// v·|dδ_i/ds|.
///
/// The limits, quasi-static on a flat road, the model of the feasibility report
/// (feasibility.h), so that the fastest table passes it:
/// - the lateral-acceleration limit: v²·|κ| ≤ a_lat (|κ| taken at its largest over each grid
///   interval, exact between the grid points);
/// - the top speed: v/Re ≤ Ω_max (the motors' top wheel speed);
/// - the steering rate of every wheel inside a segment, v·|Δδ_i/Δs| ≤ η_rate·δ̇_max (a flip at a
///   steering stop is a re-orientation and a kink at a user point a re-steer, as in the report);
/// - the motors: (m + ΣJ/Re²)·a + F_roll + F_air ≤ (1 − reserve)·Σ T(Ω_i)·gear·η/Re on the
///   torque–speed curve at each wheel's rate Ω_i = v·|u_i|/Re;
/// - the brakes: −((m + ΣJ/Re²)·a + F_roll + F_air) ≤ (1 − reserve)·Σ (T_brake + T(Ω_i)·gear/η)/Re;
/// - the wheel loads with the load transfer of the body force F_B = m·(a·t + v²κ·n) + F_air·t
///   (t, n the path tangent and normal in B): Fz_i ≥ reserve·m·g/n_wheels;
/// - the friction ellipse of every wheel with its share F_B·Fz_i/(m·g) of the body force, along
///   and across its rolling direction: ‖(F_long/μx, F_lat/μy)‖ ≤ (1 − reserve)·μ_road·Fz_i,
///   i.e. ‖(F_B·e_i/μx, F_B × e_i/μy)‖ ≤ (1 − reserve)·μ_road·m·g (the load cancels), μ_road
///   at the wheel's contact point (the lowest over the grid point and its neighbours).
/// `reserve` is the share of each force limit kept for the controller to correct errors with.

#include <string>
#include <vector>

#include "omnisteer/trajectory/feasibility.h"
#include "omnisteer/trajectory/waypoints.h"

namespace omnisteer {

/// What sets the speed at a point of the profile.
enum class SpeedLimit {
  kUserPoint,      ///< a user point's v (the start and goal speeds too)
  kLateral,        ///< the lateral-acceleration limit
  kTopSpeed,       ///< the motors' top wheel speed
  kSteeringRate,   ///< a wheel's steering rate
  kMotor,          ///< the motors' drive force (accelerating)
  kBrake,          ///< the brakes' and regenerating motors' force (braking)
  kFriction,       ///< a wheel's friction ellipse
  kWheelLoad,      ///< a wheel's load would drop below its reserve
};

/// "user_point", "lateral", "top_speed", "steering_rate", "motor", "brake", "friction",
/// "wheel_load".
[[nodiscard]] const char* SpeedLimitName(SpeedLimit limit) noexcept;

/// Settings of the profile.
struct SpeedProfileOptions {
  /// The vehicle, its wheels and the lateral-acceleration and steering-rate limits.
  FeasibilityOptions limits;
  /// Largest grid step in arc length [m]; each segment between user points is divided evenly.
  double grid_step = 0.05;
  /// Share of the force limits (friction, motors, brakes, wheel load) kept in reserve, in [0, 1).
  double reserve = 0.2;
  /// Share of the steering-rate limit used (the rows of the table sample the rate between the
  /// grid points), in (0, 1].
  double steering_rate_use = 0.95;
  /// Lowest speed of the max-velocity curve [m/s], > 0: where a limit leaves no speed at all
  /// (e.g. an ICR on a wheel) the profile crawls instead of stopping.
  double min_speed = 0.05;
};

/// Problems of `options` ("speed_profile.<field>: found …, expected …").
[[nodiscard]] std::vector<std::string> ValidateSpeedProfileOptions(
    const SpeedProfileOptions& options);

/// One grid point of the profile.
struct SpeedProfileSample {
  double s = 0.0;      ///< arc length from the start [m]
  double v = 0.0;      ///< the fastest speed [m/s]
  double v_max = 0.0;  ///< the max-velocity curve [m/s]
  double v_given = 0.0;  ///< the given speeds' profile here (BuildReference of the spec) [m/s]
  double a = 0.0;      ///< acceleration along the path to the next sample [m/s²] (0 at the goal)
  double t = 0.0;      ///< time from the start [s]
  SpeedLimit limit = SpeedLimit::kUserPoint;  ///< what sets v here
  int segment = 0;     ///< user point at which its segment starts (the goal: the last segment)
};

/// The fastest speed along a path.
struct SpeedProfile {
  std::vector<SpeedProfileSample> samples;  ///< from the start to the goal, s ascending
  /// Index into `samples` of each user point, in input order.
  std::vector<std::size_t> user_samples;
  /// Time from the start to the goal [s].
  [[nodiscard]] double duration() const { return samples.empty() ? 0.0 : samples.back().t; }
};

/// The fastest profile of `spec`'s path. The user points' speeds are caps, the first's and the
/// last's the start and goal speeds. Throws InputError listing every problem of `spec`
/// (CheckSpec), of the options, of `options.limits` (the layout and vehicle as CheckFeasibility
/// validates them), or when the path cannot be driven at all (no speed satisfies the limits at
/// a grid point with a standstill on both sides).
[[nodiscard]] SpeedProfile FastestSpeedProfile(const TrajectorySpec& spec,
                                               const SpeedProfileOptions& options = {});

}  // namespace omnisteer
