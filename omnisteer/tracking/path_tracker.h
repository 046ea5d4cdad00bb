#pragma once
/// @file
/// The improved path tracker (`controller.tracker: improved`, not in the thesis): the direction
/// of the body velocity and the body rate from the path's tangent and curvature, with a
/// look-ahead given as a distance that grows with the speed, and cross-track and heading
/// feedback whose gains do not depend on the look-ahead (docs/tracker.md).
///
/// Block "path tracker" (replaces the direction and body-angle laws of the twist block; the
/// locator and the speed controller are the thesis's).
///   input   PathTrackerInput: measured pose (x, y, yaw φ) and CoG velocity in W; the locator's
///           output (located arc length s, S_e positive left); the speed controller's target
///   params  PathTrackerParams; the reference table by const reference
///   state   PathTrackerState: the last direction in B (its rate limit)
///   output  PathTrackerOutput: the look-ahead distance and point, the velocity direction in W
///           and in B, the body rate, and their feed-forward and feedback parts
///
/// The law, with v = target speed [m/s], v_m = measured speed [m/s], s = located arc length:
///   L      = max(L_min, T_la·v_m)                      look-ahead distance [m]
///   s_p    = s + L                                     the preview point on the path
///   h      = max(L, W, 5 cm)                           half-width of the path window
///   θ_p    = direction of the chord P(s_p + h) − P(s_p − h)      (ReferenceTable::AtArcLength)
///   κ_p    = (tangent(s_p + h) − tangent(s_p − h))/(2h)          the window's mean curvature
///   Ṡ_e    = n × v_W, n the chord's direction around s   rate of S_e
///   χ      = θ_p + K_s·v²·κ_p + ½·(v·κ_p − ω)·Δt − atan(k_y·(S_e + T_d·Ṡ_e))
///                                                      velocity direction in W
///   L_h    = max(L_min, T_h·v_m)                       the body yaw's preview
///   φ_h    = mean of φ = θ − β over the window around s + L_h, dφ/ds its change per metre
///   ω      = v·dφ/ds + k_φ·wrap(φ_h − φ)                body rate [rad/s]
///   α      = χ − φ, changing by at most r_α·Δt per step  the direction in B
///   v_B    = v·(cos α, sin α)                          the twist's translation in B
/// On a line or an arc the window's chord is the tangent at s_p and κ_p the curvature, exactly;
/// across a kink (a corner driven as it is) the chord turns smoothly over 2h, and r_α keeps the
/// turn within what the steering can follow.
/// K_s·v²·κ_p feeds forward the angle by which the tyres' slip turns the actual velocity out of
/// the commanded one at the lateral acceleration v²·κ (the inverse of the tyres' cornering
/// stiffness per unit mass; tuned for the thesis robot).
/// The term ½·(v·κ_p − ω)·Δt is the curvature feed-forward over the controller's hold: the
/// twist is held for one period Δt, during which a body-fixed velocity turns with ω while the
/// path's tangent turns with v·κ; half the difference, added once, puts the held chord on the
/// arc (in robot mode, ω = 0, the chord of a circle leaves at half its turning angle). With
/// L = W = 0, K_s = 0 and k_y = k_φ = 0 (the feed-forward alone) a kinematic body that starts on
/// a constant-curvature arc stays on it (tracking/test/path_tracker_test.cc).
/// L depends on the speed only, not on the controller period or the table's row spacing (the
/// thesis's look-ahead is a number of rows). The preview turns the velocity in κ·L early: it
/// takes back the lag between the commanded and the actual direction (steering targets' PT1,
/// the steering loops, the tyres); on a body without lag it leaves the tracker inside an arc by
/// tan(κ·L)/k_y. On arcs tighter than the tyres allow it turns the vehicle in early, inside the
/// reference.
/// Past the goal the preview is clamped to the table's last row (its straight padding).

#include <cmath>

#include "omnisteer/geometry/pose.h"
#include "omnisteer/tracking/locator.h"
#include "omnisteer/trajectory/reference_table.h"

namespace omnisteer {

/// Which tracking law turns the located row into the direction and the body rate
/// (scenario key controller.tracker).
enum class TrackerLaw {
  kThesis,    ///< eq. 4.23–4.35: look-ahead in rows, Tab. B.2 correction, sliding mode
  kImproved,  ///< PathTracker (this file)
};

/// Parameters of the improved path tracker (scenario keys in brackets, docs/tracker.md).
struct PathTrackerParams {
  double look_ahead_time = 0.1;    ///< T_la [s], ≥ 0 (look_ahead_time_s)
  double look_ahead_min = 0.05;    ///< L_min [m], ≥ 0 (look_ahead_min_m)
  /// W [m], ≥ 0: the path's direction and turning are taken over [s_p − h, s_p + h] with the
  /// half-width h = max(L, W, 5 cm), so that a kink turns the velocity over 2·h (path_window_m)
  double path_window = 0.5;
  double cross_track_gain = 1.0;   ///< k_y [1/m], ≥ 0 (cross_track_gain_per_m)
  double cross_track_damping = 0.2;  ///< T_d [s], ≥ 0 (cross_track_damping_s)
  double heading_gain = 2.0;       ///< k_φ [1/s], ≥ 0 (heading_gain_per_s)
  /// T_h [s], ≥ 0: the body yaw's preview L_h = max(L_min, T_h·v_m) (heading_look_ahead_time_s)
  double heading_look_ahead_time = 0.05;
  /// K_s [rad/(m/s²)], ≥ 0: the tyres' slip fed forward, K_s·v²·κ_p (slip_gain_rad_per_mps2)
  double slip_gain = 0.008;
  /// the hold term ½·(v·κ_p − ω)·Δt (see the file comment) (hold_compensation)
  bool hold_compensation = true;
  /// r_α [rad/s], > 0, ∞ for none: the fastest change of the direction χ − φ in B, so that
  /// the wheels can steer where a kink turns the path faster (max_direction_rate_rad_s)
  double max_direction_rate = 4.0;
};

/// State of the improved path tracker (the direction of the last step, for r_α).
struct PathTrackerState {
  bool initialised = false;
  double direction = 0.0;  ///< χ − φ of the last step [rad], B
};

/// Inputs of one step.
struct PathTrackerInput {
  Pose2 pose_W;                          ///< measured CoG position [m] and yaw φ [rad] in W
  Vector2 velocity_W = Vector2::Zero();  ///< measured CoG velocity in W [m/s]
  LocatorOutput location;                ///< this step's locator output (valid)
  double target_speed = 0.0;             ///< v, the speed controller's target [m/s], ≥ 0
};

/// Outputs of one step.
struct PathTrackerOutput {
  double look_ahead_distance = 0.0;              ///< L [m], along the path
  double preview_arc_length = 0.0;               ///< s_p = s + L [m]
  Vector2 look_ahead_point_W = Vector2::Zero();  ///< the table at s_p [m], W
  double preview_tangent = 0.0;                  ///< θ_p [rad], W, CCW from x
  double preview_curvature = 0.0;                ///< κ_p [1/m], positive left
  double heading_look_ahead_distance = 0.0;      ///< L_h [m], along the path
  double slip_feed_forward = 0.0;                ///< K_s·v²·κ_p [rad]
  double cross_track_rate = 0.0;                 ///< Ṡ_e [m/s], positive moving left
  double correction = 0.0;                       ///< −atan(k_y·(S_e + T_d·Ṡ_e)) [rad]
  double direction_W = 0.0;                      ///< χ [rad], W, CCW from x
  double direction = 0.0;  ///< α = χ − φ after the rate limit [rad], B, positive left
  bool rate_limited = false;  ///< r_α held the direction back in this step
  double phi_reference = 0.0;                    ///< φ_p [rad], W
  double heading_error = 0.0;                    ///< wrap(φ_p − φ) [rad]
  double omega_feed_forward = 0.0;               ///< v·(κ_p − dβ/ds) [rad/s]
  double omega = 0.0;                            ///< body rate command [rad/s], CCW positive
};

/// One step over the controller period `dt` [s] (see the file comment). `noexcept`,
/// allocation-free, deterministic.
[[nodiscard]] PathTrackerOutput Step(const PathTrackerParams& params, const ReferenceTable& table,
                                     const PathTrackerInput& input, double dt,
                                     PathTrackerState* state) noexcept;

}  // namespace omnisteer
