#include "omnisteer/kinematics/inverse_kinematics.h"

#include <algorithm>
#include <cmath>

#include "omnisteer/core/check.h"

namespace omnisteer {

namespace {

// two stop choices closer than this [rad] count as equally good
constexpr double kTieTolerance = 1e-12;

// angle between the stop direction and the line of the heading, in [0, pi/2]
double LineMisalignment(double stop, double heading) {
  const double d = std::abs(AngleDifference(stop, heading));
  return std::min(d, kPi - d);
}

// command for one wheel whose centre moves at v_B (eq. 4.36-4.37, fig. 4.23)
WheelCommand SolveWheel(const WheelLayout& layout, const Vector2& v_B, double previous,
                        bool* non_finite) {
  WheelCommand command;
  const double lo = layout.min_steer_angle;
  const double hi = layout.max_steer_angle;
  const double magnitude = v_B.norm();  // a speed: no overflow to guard against (hypot)
  // a non-finite previous angle (a broken measurement) is taken as straight ahead
  const bool bad_velocity = !std::isfinite(magnitude);
  *non_finite = bad_velocity || !std::isfinite(previous);
  if (!std::isfinite(previous)) previous = std::clamp(0.0, lo, hi);

  // no usable direction: keep the last angle (within the stops), stand still ("trigger2")
  if (bad_velocity || !(magnitude > layout.hold_speed)) {
    command.steer_angle = std::clamp(previous, lo, hi);
    command.held = true;
    command.travel = command.steer_angle - previous;
    return command;
  }

  // the two settings of the heading: (h, +|v|) and (h +- pi, -|v|), both in (-pi, pi]
  double forward = std::atan2(v_B.y(), v_B.x());
  if (forward <= -kPi) forward = kPi;
  const double backward = forward > 0.0 ? forward - kPi : forward + kPi;
  const bool forward_ok = forward >= lo && forward <= hi;
  const bool backward_ok = backward >= lo && backward <= hi;

  if (forward_ok || backward_ok) {
    // smallest travel inside the range; the wheel cannot cross the excluded sector,
    // so the travel is not wrapped. on a tie drive forwards.
    bool use_backward = !forward_ok;
    if (forward_ok && backward_ok) {
      use_backward = std::abs(backward - previous) < std::abs(forward - previous);
    }
    command.steer_angle = use_backward ? backward : forward;
    command.speed = use_backward ? -magnitude : magnitude;
    command.reversed = use_backward;
  } else {
    // neither setting fits (range < 180 deg): the stop closest to the heading line,
    // then the one closer to the previous angle, then the one that rolls forwards
    const double lo_error = LineMisalignment(lo, forward);
    const double hi_error = LineMisalignment(hi, forward);
    double stop = lo_error < hi_error ? lo : hi;
    if (std::abs(lo_error - hi_error) <= kTieTolerance) {
      const double lo_travel = std::abs(lo - previous);
      const double hi_travel = std::abs(hi - previous);
      stop = lo_travel < hi_travel ? lo : hi;
      if (std::abs(lo_travel - hi_travel) <= kTieTolerance) {
        stop = v_B.dot(UnitVector(lo)) > v_B.dot(UnitVector(hi)) ? lo : hi;
      }
    }
    command.steer_angle = stop;
    // the part of the wheel velocity along the clamped heading
    command.speed = v_B.dot(UnitVector(stop));
    command.reversed = command.speed < 0.0;
    command.unreachable = true;
  }
  command.wheel_rate = command.speed / layout.wheel_radius;
  command.travel = command.steer_angle - previous;
  return command;
}

// v_i = v + omega x (r_i - c) for every wheel
InverseKinematicsStatus Solve(const WheelLayout& layout, const Twist2& twist,
                              const Vector2& centre_B, std::span<const double> previous_angles,
                              std::span<WheelCommand> commands) {
  const std::size_t n = layout.positions_B.size();
  OMNISTEER_CHECK(previous_angles.size() == n);
  OMNISTEER_CHECK(commands.size() == n);

  InverseKinematicsStatus status;
  for (std::size_t i = 0; i < n; ++i) {
    const Vector2 arm = layout.positions_B[i] - centre_B;
    const Vector2 v_B{twist.vx - twist.omega * arm.y(), twist.vy + twist.omega * arm.x()};
    bool non_finite = false;
    commands[i] = SolveWheel(layout, v_B, previous_angles[i], &non_finite);
    const WheelCommand& c = commands[i];
    status.held_wheels += c.held ? 1 : 0;
    status.reversed_wheels += c.reversed ? 1 : 0;
    status.unreachable_wheels += c.unreachable ? 1 : 0;
    status.non_finite_wheels += non_finite ? 1 : 0;
    status.max_abs_travel = std::max(status.max_abs_travel, std::abs(c.travel));
  }
  return status;
}

}  // namespace

InverseKinematicsStatus InverseKinematics(const WheelLayout& layout, const Twist2& twist_B,
                                          std::span<const double> previous_angles,
                                          std::span<WheelCommand> commands) noexcept {
  return Solve(layout, twist_B, Vector2::Zero(), previous_angles, commands);
}

InverseKinematicsStatus InverseKinematicsAbout(const WheelLayout& layout, const Twist2& twist,
                                               const Vector2& centre_B,
                                               std::span<const double> previous_angles,
                                               std::span<WheelCommand> commands) noexcept {
  return Solve(layout, twist, centre_B, previous_angles, commands);
}

Vector2 WheelVelocity(const Twist2& twist_B, const Vector2& position_B) noexcept {
  return {twist_B.vx - twist_B.omega * position_B.y(), twist_B.vy + twist_B.omega * position_B.x()};
}

Twist2 TwistAboutCog(const Twist2& twist, const Vector2& centre_B) noexcept {
  // the CoG sits at -c from the centre: v_cog = v + omega x (0 - c)
  return {twist.vx + twist.omega * centre_B.y(), twist.vy - twist.omega * centre_B.x(),
          twist.omega};
}

int SteeringRates(const WheelLayout& layout, const Twist2& twist_B, const Twist2& twist_rate_B,
                  std::span<double> rates) noexcept {
  const std::size_t n = layout.positions_B.size();
  OMNISTEER_CHECK(rates.size() == n);
  int undetermined = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vector2& r = layout.positions_B[i];
    // wheel-centre velocity (x', y') and its body-frame rate (x'', y'')
    const double xd = twist_B.vx - twist_B.omega * r.y();
    const double yd = twist_B.vy + twist_B.omega * r.x();
    const double xdd = twist_rate_B.vx - twist_rate_B.omega * r.y();
    const double ydd = twist_rate_B.vy + twist_rate_B.omega * r.x();
    const double speed_squared = xd * xd + yd * yd;
    if (!(std::sqrt(speed_squared) > layout.hold_speed)) {
      rates[i] = 0.0;
      ++undetermined;
      continue;
    }
    // eq. 2.36
    rates[i] = (xd * ydd - xdd * yd) / speed_squared;
  }
  return undetermined;
}

}  // namespace omnisteer
