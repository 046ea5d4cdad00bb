#pragma once
/// @file
/// The reference trajectory as a typed table: the thesis's matrix M (Fig. 4.4, §4.3.2), one row
/// per user point, intermediate point and padding point, ordered by time.
///
/// Columns (the CSV header is exactly `x,y,s,beta,v,t,tx,ty,curvature,cx,cy,a,user_point`):
///   x, y       position in W [m]                                         (M columns 1–2)
///   s          arc length from the start point [m]; negative on the leading padding (3)
///   beta       β, body angle relative to the path tangent [rad] (radians, not degrees)  (4)
///   v          speed along the path [m/s]                                (5)
///   t          time from the start point [s]; negative on the leading padding (6)
///   tx, ty     unit tangent (direction of travel) in W                   (7–8)
///   curvature  κ [1/m], signed, positive turns left                      (9)
///   cx, cy     centre of curvature in W [m]; only meaningful when κ ≠ 0: on straight rows
///              (κ = 0) both are written as 0                             (10–11)
///   a          dv/dt of the segment [m/s²] (eq. 4.7)                     (12)
///   user_point 1 for a user point, 0 for intermediate and padding rows   (13)
///
/// Conventions at user points, where piecewise quantities may jump (curvature and centre at an
/// arc/line change, the tangent at a kink, a between segments): a user-point row carries the values
/// of the segment that starts there, the goal row those of the last segment. (The thesis stores
/// a_{i+1} = Δv/Δt at the segment's end point P_{i+1}; here a row's a holds from that row to the
/// next, which is what a time query needs.)
///
/// Padding (§4.3.3: the locator needs two points behind and two ahead of any position): two rows
/// before the start point and two after the goal, on the straight extension of the start and end
/// tangents, spaced d = max(v·Δt_step, 0.05 m) with v the speed of the adjacent user point, one
/// Δt_step apart in time, with κ = 0, a = 0 and v, β of the adjacent user point. When
/// v·Δt_step < 0.05 m (e.g. v = 0 at a standstill goal) their s and t are therefore not linked by
/// v.

#include <cstddef>
#include <vector>

#include "omnisteer/trajectory/path.h"

namespace omnisteer {

/// One row of matrix M.
struct ReferenceRow {
  double x = 0.0;           ///< [m], W
  double y = 0.0;           ///< [m], W
  double s = 0.0;           ///< arc length from the start [m]
  double beta = 0.0;        ///< β [rad]
  double v = 0.0;           ///< speed [m/s]
  double t = 0.0;           ///< time [s]
  double tx = 1.0;          ///< unit tangent x in W
  double ty = 0.0;          ///< unit tangent y in W
  double curvature = 0.0;   ///< κ [1/m], positive left
  double cx = 0.0;          ///< centre of curvature x [m]; 0 when κ = 0
  double cy = 0.0;          ///< centre of curvature y [m]; 0 when κ = 0
  double a = 0.0;           ///< dv/dt [m/s²]
  bool user_point = false;  ///< a point the user gave (column 13)
  bool padding = false;     ///< one of the two padding rows at either end (not in M's column 13)
  /// Index of the user point at which the segment holding this row starts (user points are
  /// numbered from 0 as in the input); −1 on the leading padding, N−1 at the goal and after it.
  int segment = 0;
};

/// Timing and geometry of one segment between user points i and i+1 (M_u of §4.3.2).
struct ReferenceSegment {
  PathPiece piece;            ///< the geometry from P_i to P_{i+1}
  double s_start = 0.0;       ///< s_i [m]
  double t_start = 0.0;       ///< t_i [s]
  double duration = 0.0;      ///< Δt = 2Δs/(v_i + v_{i+1}) [s] (eq. 4.6)
  double v_start = 0.0;       ///< v_i [m/s]
  double v_end = 0.0;         ///< v_{i+1} [m/s]
  double acceleration = 0.0;  ///< a = Δv/Δt [m/s²] (eq. 4.7)
  double beta_start = 0.0;    ///< β_i [rad]
  double beta_end = 0.0;      ///< β_{i+1} [rad]
};

/// A sample of the table between rows (linear interpolation; see AtTime / AtArcLength).
using ReferenceSample = ReferenceRow;

/// The reference trajectory: rows of matrix M plus the segments they were built from.
class ReferenceTable {
 public:
  ReferenceTable() = default;
  ReferenceTable(std::vector<ReferenceRow> rows, std::vector<ReferenceSegment> segments,
                 std::vector<std::size_t> user_rows, double time_step);

  [[nodiscard]] const std::vector<ReferenceRow>& rows() const { return rows_; }
  [[nodiscard]] const std::vector<ReferenceSegment>& segments() const { return segments_; }
  /// Row index of each user point, in input order.
  [[nodiscard]] const std::vector<std::size_t>& user_rows() const { return user_rows_; }
  [[nodiscard]] std::size_t size() const { return rows_.size(); }
  [[nodiscard]] std::size_t user_point_count() const { return user_rows_.size(); }
  [[nodiscard]] double time_step() const { return time_step_; }
  /// Arc length from the start point to the goal [m].
  [[nodiscard]] double length() const;
  /// Time from the start point to the goal [s].
  [[nodiscard]] double duration() const;

  /// The table at time `t`, linearly interpolated between the two rows around it (x, y, s, β, v,
  /// tangent re-normalised, curvature); the centre is recomputed from the interpolated position,
  /// tangent and curvature; a, segment and padding are those of the earlier row; user_point is set
  /// only on an exact hit. Clamped to the first / last row outside the table.
  [[nodiscard]] ReferenceSample AtTime(double t) const;
  /// The table at arc length `s`, interpolated like AtTime. Where several rows share one s (a
  /// standstill), the first of them is used.
  [[nodiscard]] ReferenceSample AtArcLength(double s) const;
  /// Index of the last row with t ≤ `t` (0 when `t` precedes the table).
  [[nodiscard]] std::size_t RowAtOrBeforeTime(double t) const;
  /// Index of the last row with s ≤ `s` (0 when `s` precedes the table).
  [[nodiscard]] std::size_t RowAtOrBeforeArcLength(double s) const;

 private:
  [[nodiscard]] ReferenceSample Interpolate(std::size_t i, double fraction) const;

  std::vector<ReferenceRow> rows_;
  std::vector<ReferenceSegment> segments_;
  std::vector<std::size_t> user_rows_;
  double time_step_ = 0.005;
};

}  // namespace omnisteer
