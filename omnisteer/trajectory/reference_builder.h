#pragma once
/// @file
/// User points → path pieces → the reference table (matrix M), §4.3.2, eq. 4.3–4.14.
///
/// Steps:
/// 1. Geometry: one piece per segment between consecutive user points (see waypoints.h for the
///    shape rule). Arc length of an arc b = r·α (eq. 4.4), with α the angle swept from P_i to
///    P_{i+1} in the direction of travel; α = 2·asin(chord/(2r)) (eq. 4.3) whenever α ≤ π.
/// 2. Timing, speed linear in time between user points: Δt = 2Δs/(v_i + v_{i+1}) (eq. 4.5–4.6),
///    a = (v_{i+1} − v_i)/Δt (eq. 4.7).
/// 3. Intermediate points at τ = k·Δt_step after each user point while τ < Δt (eq. 4.8; the last
///    interval of a segment is the remainder, rows closer than 1e-6·Δt_step to the next user point
///    are left out): s = s_i + v_i τ + a τ²/2 (eq. 4.9), v = v_i + a τ (eq. 4.11), β linear in
///    time; the position is the piece evaluated at s − s_i: along the line (eq. 4.10), rotated
///    about the arc centre (eq. 4.12–4.14), or on the clothoid (Fresnel integrals). At a corner,
///    i.e. a kink (the tangent direction jumps by Δψ at user point i) into a segment of explicit
///    shape `line`, the body yaw φ = ψ − β is kept continuous: the segment leaving P_i starts at
///    β_i + Δψ and reaches β_{i+1} linearly in time. The user's β_i is the value on arrival; the
///    user-point row carries the leaving value. So a corner with β = 0 before and β = 90° after a
///    90° left turn keeps the body yaw fixed (robot mode, §4.4.3), and β = 0 on both sides turns
///    the body over the second leg instead of on the spot. Elsewhere (e.g. the small kinks where
///    the three-point arcs of the `auto` rule meet) β is exactly the user's, linear in time, and
///    the body yaw jumps with the tangent; the feasibility report warns.
/// 4. Padding: two rows before the start and two after the goal (reference_table.h).

#include <vector>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/trajectory/reference_table.h"
#include "omnisteer/trajectory/waypoints.h"

namespace omnisteer {

/// The path pieces of `spec`, one per segment. Appends a problem (with the spec's file and the
/// entry's line and key path) for each geometric defect: coincident consecutive points, an `arc`
/// into waypoint 1 of a two-point path or an `arc` through collinear points, an `auto` segment that
/// reverses the previous direction, an arc piece with zero curvature or a turning angle against its
/// curvature. Defective segments are left out of the result.
[[nodiscard]] std::vector<PathPiece> BuildPieces(const TrajectorySpec& spec,
                                                 Diagnostics& diagnostics);

/// Every problem of `spec` that needs its geometry or its timing (BuildPieces, plus fewer than two
/// user points, a non-positive time step, a negative speed, v = 0 at an interior point, or a
/// segment with v_i + v_{i+1} = 0). The file reader runs it too, so that a file's problems are
/// all reported at once.
void CheckSpec(const TrajectorySpec& spec, Diagnostics& diagnostics);

/// The reference table of `spec` (pure). Throws InputError listing every problem CheckSpec finds,
/// or when the table would exceed 2·10⁷ rows (a tiny time step or a crawling speed).
[[nodiscard]] ReferenceTable BuildReference(const TrajectorySpec& spec);

struct SpeedProfile;

/// The reference table of `spec` driven at `profile` (FastestSpeedProfile of the same spec,
/// speed_profile.h): the user points' speeds and every row's speed, time and acceleration from
/// the profile (a constant between its grid points); β linear in arc length between the user
/// points (car and robot mode as in BuildReference). Throws InputError as BuildReference does,
/// and when `profile` has not the user points of `spec`.
[[nodiscard]] ReferenceTable BuildReference(const TrajectorySpec& spec,
                                            const SpeedProfile& profile);

}  // namespace omnisteer
