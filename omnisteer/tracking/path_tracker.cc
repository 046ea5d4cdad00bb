#include "omnisteer/tracking/path_tracker.h"

#include <algorithm>
#include <cmath>

namespace omnisteer {

namespace {

// the smallest half-width of the window the path's direction is taken over [m]
constexpr double kMinHalfWindow = 0.05;

// The path over the window [s_c − h, s_c + h]: its mean direction (the chord's), its mean
// curvature, the reference yaw φ = θ − β at the window's middle and its change per metre. On a
// line or an arc the tangent and the curvature at s_c exactly; across a kink a smooth turn.
struct PathWindow {
  double tangent = 0.0;    // [rad], W
  double curvature = 0.0;  // [1/m]
  double phi = 0.0;        // [rad], W
  double phi_rate = 0.0;   // dφ/ds [rad/m]
};

PathWindow WindowAt(const ReferenceTable& table, double s_c, double half_width) noexcept {
  const double h = half_width;
  const ReferenceSample a = table.AtArcLength(s_c - h);
  const ReferenceSample b = table.AtArcLength(s_c + h);
  const double ds = b.s - a.s;
  const double tangent_a = std::atan2(a.ty, a.tx);
  const double tangent_b = std::atan2(b.ty, b.tx);
  const double phi_a = tangent_a - a.beta;
  const double phi_change = AngleDifference(tangent_b - b.beta, phi_a);
  PathWindow w;
  w.phi = phi_a + 0.5 * phi_change;
  if (ds > 0.0) {
    w.tangent = std::atan2(b.y - a.y, b.x - a.x);
    w.curvature = AngleDifference(tangent_b, tangent_a) / ds;
    w.phi_rate = phi_change / ds;
  } else {  // the window lies wholly beyond an end of the table
    const ReferenceSample c = table.AtArcLength(s_c);
    w.tangent = std::atan2(c.ty, c.tx);
    w.curvature = c.curvature;
  }
  return w;
}

}  // namespace

PathTrackerOutput Step(const PathTrackerParams& params, const ReferenceTable& table,
                       const PathTrackerInput& input, double dt,
                       PathTrackerState* state) noexcept {
  PathTrackerOutput out;
  const LocatorOutput& where = input.location;
  const double v = input.target_speed;
  const double v_measured = input.velocity_W.norm();

  // the preview points, distances along the path that depend on the speed only
  out.look_ahead_distance = std::max(params.look_ahead_min, params.look_ahead_time * v_measured);
  out.preview_arc_length = where.arc_length + out.look_ahead_distance;
  const ReferenceSample p = table.AtArcLength(out.preview_arc_length);
  out.look_ahead_point_W = {p.x, p.y};
  const double window = std::max({out.look_ahead_distance, params.path_window, kMinHalfWindow});
  const PathWindow direction = WindowAt(table, out.preview_arc_length, window);
  out.preview_tangent = direction.tangent;
  out.preview_curvature = direction.curvature;
  out.heading_look_ahead_distance =
      std::max(params.look_ahead_min, params.heading_look_ahead_time * v_measured);
  const PathWindow heading =
      WindowAt(table, where.arc_length + out.heading_look_ahead_distance,
               std::max({out.heading_look_ahead_distance, params.path_window, kMinHalfWindow}));

  // the body rate: the reference yaw's rate fed forward, plus heading feedback
  out.phi_reference = heading.phi;
  out.omega_feed_forward = v * heading.phi_rate;
  out.heading_error = AngleDifference(out.phi_reference, input.pose_W.theta);
  out.omega = out.omega_feed_forward + params.heading_gain * out.heading_error;

  // the velocity direction: the preview tangent, the tyres' slip and the hold fed forward,
  // cross-track feedback
  // (the rate across the path's mean direction around s, so that it does not jump at a kink)
  const double here = WindowAt(table, where.arc_length, window).tangent;
  out.cross_track_rate =
      std::cos(here) * input.velocity_W.y() - std::sin(here) * input.velocity_W.x();
  out.correction = -std::atan(params.cross_track_gain *
                              (where.cross_track_error +
                               params.cross_track_damping * out.cross_track_rate));
  out.slip_feed_forward = params.slip_gain * v * v * out.preview_curvature;
  double chi = out.preview_tangent + out.slip_feed_forward + out.correction;
  if (params.hold_compensation) chi += 0.5 * (v * out.preview_curvature - out.omega) * dt;
  out.direction_W = chi;
  double alpha = AngleDifference(chi, input.pose_W.theta);
  if (state->initialised && std::isfinite(params.max_direction_rate)) {
    const double step = params.max_direction_rate * dt;
    const double change = AngleDifference(alpha, state->direction);
    if (std::abs(change) > step) {
      alpha = WrapToPi(state->direction + std::copysign(step, change));
      out.rate_limited = true;
    }
  }
  state->initialised = true;
  state->direction = alpha;
  out.direction = alpha;
  return out;
}

}  // namespace omnisteer
