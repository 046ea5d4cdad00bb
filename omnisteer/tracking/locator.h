#pragma once
/// @file
/// Locating the robot on the reference path (§4.3.3, Fig. 4.8–4.9, 4.14–4.15, App. B.6).
///
/// Block "Abweichung zur Soll-Trajektorie bestimmen".
///   input   p_W: measured position of the CoG in the world frame [m]
///   params  LocatorParams; the reference table (matrix M) by const reference
///   state   LocatorState: the segment found in the previous step
///   output  LocatorOutput: segment index, fraction along it, signed cross-track error S_e,
///           arc length and distance to the goal along the path
///
/// Segment test (eq. 4.15–4.16): with rows S0 = i−1, S1 = i, S2 = i+1, S3 = i+2 the robot P is
/// on segment i (between S1 and S2) when
///   g_i = (P − S1)·(S2 − S0) ≥ 0   and   g_{i+1} = (P − S2)·(S3 − S1) < 0.
/// The second test of segment i is the negated first test of segment i+1, so the planes tile
/// the path and a search only moves i until g_i ≥ 0 > g_{i+1}. Segments i = 1 … N−3 exist; the
/// padding rows of the table (two before the start, two after the goal) give them their
/// neighbours.
///
/// Search cost: the first step scans all segments (the nearest one passing both tests wins);
/// later steps start at the previous segment, walk forward while g_{i+1} ≥ 0 and otherwise
/// backward within `backward_window_rows`. The index follows the robot, so a run costs O(1)
/// amortised per step. Only when the backward window is exhausted (the robot jumped back) does
/// a step scan again (`rescanned`).
///
/// Cross-track error (eq. 4.17–4.20, App. B.6), sign convention: S_e > 0 when the robot is LEFT
/// of the path in the direction of travel, S_e < 0 when it is right of it.
///   |S_e| = |(P − S1) × u| / |u|, u = S2 − S1 (eq. 4.20, the point-to-line distance).
///   On straight rows (κ = 0) the sign is that of the Hesse normal form n0·(P − S1) − 0 with
///   n0 = (−u_y, u_x)/|u|, the normal pointing left of the travel direction (eq. B.49–B.52; the
///   thesis orients n0 by a reference system at the neighbouring curvature centre, Fig. 4.15,
///   the left normal makes the sign independent of what follows).
///   On curved rows the sign comes from the curvature centre C (Fig. 4.14): the robot is inside
///   when |P − C| < ½(|S1 − C| + |S2 − C|), and inside is left for κ > 0, right for κ < 0.
///   On an arc the chord distance differs from the radial offset by at most the sagitta
///   Δs²/(8R) of one row spacing Δs.

#include <cstddef>

#include "omnisteer/geometry/pose.h"
#include "omnisteer/trajectory/reference_table.h"

namespace omnisteer {

/// Parameters of the locator.
struct LocatorParams {
  /// How many segments a step may search backward before it rescans the whole table
  /// (key `controller.backward_window_rows`), ≥ 1.
  int backward_window_rows = 50;
};

/// State of the locator (one per run).
struct LocatorState {
  std::size_t index = 0;     ///< segment found last step (row S1)
  bool initialised = false;  ///< false until the first step (that one scans the whole table)
};

/// Which side of the path the robot is on (the thesis's `flag_in_out`).
enum class PathSide {
  kStraight,  ///< on a straight row: side only from the sign of S_e
  kInside,    ///< on a curved row, nearer the curvature centre than the path
  kOutside,   ///< on a curved row, farther from the curvature centre than the path
};

/// Result of one locator step.
struct LocatorOutput {
  bool valid = false;              ///< false when the table has fewer than 4 rows
  std::size_t index = 0;           ///< row S1 of the segment the robot is on (position index)
  double fraction = 0.0;           ///< projection of P onto S1→S2, clamped to [0, 1]
  double cross_track_error = 0.0;  ///< S_e [m], positive left of the path (see file comment)
  PathSide side = PathSide::kStraight;
  double arc_length = 0.0;        ///< s at the projection of P [m]
  double distance_to_goal = 0.0;  ///< s_goal − s [m] along the path; negative past the goal
  bool before_start = false;      ///< P lies before the first segment (clamped to it)
  bool beyond_end = false;        ///< P lies beyond the last segment (clamped to it)
  bool rescanned = false;         ///< this step scanned the whole table
  int iterations = 0;             ///< segment tests g_j evaluated in this step (search cost)
};

/// One locator step (eq. 4.15–4.20). `noexcept`, allocation-free.
[[nodiscard]] LocatorOutput Step(const LocatorParams& params, const ReferenceTable& table,
                                 const Vector2& p_W, LocatorState* state) noexcept;

/// The signed distance of `p_W` from the line through `a_W` along `u_W` (eq. 4.20, App. B.6),
/// positive left of `u_W`. `u_W` must not be zero.
[[nodiscard]] inline double SignedLineDistance(const Vector2& a_W, const Vector2& u_W,
                                               const Vector2& p_W) noexcept {
  return Cross(u_W, p_W - a_W) / u_W.norm();
}

}  // namespace omnisteer
