#include "omnisteer/tracking/path_tracker.h"

#include <algorithm>
#include <cmath>

namespace omnisteer {

namespace {

// half the baseline of the dβ/ds difference [m]
constexpr double kBetaBaseline = 0.05;

}  // namespace

PathTrackerOutput Step(const PathTrackerParams& params, const ReferenceTable& table,
                       const PathTrackerInput& input, double dt) noexcept {
  PathTrackerOutput out;
  const LocatorOutput& where = input.location;
  const double v = input.target_speed;
  const double v_measured = input.velocity_W.norm();

  // the preview point, a distance along the path that depends on the speed only
  out.look_ahead_distance = std::max(params.look_ahead_min, params.look_ahead_time * v_measured);
  out.preview_arc_length = where.arc_length + out.look_ahead_distance;
  const ReferenceSample p = table.AtArcLength(out.preview_arc_length);
  out.look_ahead_point_W = {p.x, p.y};
  out.preview_tangent = std::atan2(p.ty, p.tx);
  out.preview_curvature = p.curvature;

  // the body rate: the reference's rate at the preview point plus heading feedback
  const ReferenceSample behind = table.AtArcLength(out.preview_arc_length - kBetaBaseline);
  const ReferenceSample ahead = table.AtArcLength(out.preview_arc_length + kBetaBaseline);
  const double ds = ahead.s - behind.s;
  const double beta_rate = ds > 0.0 ? AngleDifference(ahead.beta, behind.beta) / ds : 0.0;
  out.omega_feed_forward = v * (p.curvature - beta_rate);
  out.phi_reference = out.preview_tangent - p.beta;
  out.heading_error = AngleDifference(out.phi_reference, input.pose_W.theta);
  out.omega = out.omega_feed_forward + params.heading_gain * out.heading_error;

  // the velocity direction: the preview tangent, the hold term, cross-track feedback
  const ReferenceSample here = table.AtArcLength(where.arc_length);
  out.cross_track_rate = here.tx * input.velocity_W.y() - here.ty * input.velocity_W.x();
  out.correction = -std::atan(params.cross_track_gain *
                              (where.cross_track_error +
                               params.cross_track_damping * out.cross_track_rate));
  double chi = out.preview_tangent + out.correction;
  if (params.hold_compensation) chi += 0.5 * (v * p.curvature - out.omega) * dt;
  out.direction_W = chi;
  out.direction = AngleDifference(chi, input.pose_W.theta);
  return out;
}

}  // namespace omnisteer
