#pragma once
/// @file
/// The user's description of a reference trajectory (§4.3.1, the yellow columns of matrix M in
/// Fig. 4.4): points with speed v and body angle β, in one of three forms.
///
/// - Cartesian waypoints P_0 … P_{N−1}, each with the shape of the segment INTO it:
///   * `kLine`: a straight P_{j−1} → P_j; a kink at P_{j−1} is allowed (the corner manoeuvre,
///     §4.4.3);
///   * `kArc`: the arc from P_{j−1} to P_j of the circle through P_{j−2}, P_{j−1}, P_j (App. B.1);
///     into P_1 the circle through P_0, P_1, P_2. Needs non-collinear points (and j ≥ 2 or a
///     third point);
///   * `kAuto` (default), the rule of §4.3.2: the segment is straight when its direction equals
///     the direction of the previous segment, else it is the arc of the circle through P_{j−2},
///     P_{j−1}, P_j, i.e. the three points whose two directions were compared. The thesis leaves
///     open which three points define the circle; this choice makes a segment depend only on
///     points already given, and the circle passes through both ends of the segment, so the path
///     is continuous but may have a kink or a curvature jump at a user point. The first segment,
///     which has no previous direction, is the arc of the circle through P_0, P_1, P_2 when the
///     segment into P_2 is the arc of that circle (auto with a change of direction, or `kArc`),
///     else straight: both share one circle, so there is no kink at P_1, and points sampled from
///     one circle reproduce it. The last segment needs no rule of its own (its circle is the one
///     through its own three points).
/// - Polar form (eq. 4.2): a start point, then P_{i+1} = P_i + r·(cos φ, sin φ) per point;
///   converted to Cartesian waypoints by PolarToCartesian.
/// - Pieces (for clothoids, §4.4.5): a start pose, then line / clothoid / arc pieces placed end to
///   end; the end of each piece is a user point with its own v and β.
///
/// Speeds are along the path [m/s], ≥ 0, and 0 only at the first and last point; β is the body
/// angle relative to the path tangent [rad], linear in time between user points.

#include <string>
#include <vector>

#include "omnisteer/geometry/pose.h"

namespace omnisteer {

/// Where an entry came from, for messages about it (empty file / line 0 when not from a file).
struct SourceLocation {
  int line = 0;          ///< 1-based line, 0 when unknown
  int column = 0;        ///< 1-based column, 0 when unknown
  std::string key_path;  ///< e.g. `waypoints[3]`
};

/// Shape of the segment that ends at a waypoint (see the file comment).
enum class SegmentShape { kAuto, kLine, kArc };

/// A user point in Cartesian form.
struct Waypoint {
  Vector2 position_W = Vector2::Zero();      ///< [m], world frame
  double speed = 0.0;                        ///< v [m/s], ≥ 0
  double beta = 0.0;                         ///< β, body angle relative to the path [rad]
  SegmentShape shape = SegmentShape::kAuto;  ///< shape of the segment into this point (ignored
                                             ///< for the first point)
  SourceLocation source;                     ///< for messages
};

/// A point of the polar form (eq. 4.2).
struct PolarPoint {
  double distance = 0.0;   ///< r_{i,i+1} from the previous point [m], > 0
  double direction = 0.0;  ///< φ_{i,i+1} from the world x-axis [rad]
  double speed = 0.0;      ///< v [m/s]
  double beta = 0.0;       ///< β [rad]
  SegmentShape shape = SegmentShape::kAuto;
  SourceLocation source;
};

/// Converts the polar form to Cartesian waypoints: P_{i+1} = P_i + r·(cos φ, sin φ) (eq. 4.2).
[[nodiscard]] std::vector<Waypoint> PolarToCartesian(const Waypoint& start,
                                                     const std::vector<PolarPoint>& points);

/// Kind of a piece of the piece form.
enum class PieceSpecKind {
  kLine,      ///< straight of `length`; curvature 0 (a jump when the previous one was curved)
  kClothoid,  ///< κ linear from the previous piece's end curvature to `curvature_end`
  kArc,       ///< constant κ ≠ 0: `curvature` when `has_curvature`, else the current curvature
};

/// One piece of the piece form; its end is a user point with `speed` and `beta`.
struct PieceSpec {
  PieceSpecKind kind = PieceSpecKind::kLine;
  double length = 0.0;         ///< arc length [m], > 0
  double curvature_end = 0.0;  ///< clothoid: κ at the end [1/m]
  bool has_curvature = false;  ///< arc: `curvature` is set (from a radius), else the current κ
  double curvature = 0.0;      ///< arc: κ [1/m], positive turns left
  bool has_angle = false;      ///< arc: given by its turning angle instead of `length`
  double angle = 0.0;          ///< arc: signed turning angle [rad] (positive left); its sign
                               ///< must match the sign of κ; length = angle / κ
  double speed = 0.0;          ///< v at the end [m/s]
  double beta = 0.0;           ///< β at the end [rad]
  SourceLocation source;
};

/// Start of the piece form.
struct PieceStart {
  Vector2 position_W = Vector2::Zero();  ///< [m]
  double heading = 0.0;                  ///< path tangent direction ψ [rad]
  double speed = 0.0;                    ///< v [m/s]
  double beta = 0.0;                     ///< β [rad]
  SourceLocation source;
};

/// Which form a TrajectorySpec uses.
enum class TrajectoryForm { kWaypoints, kPieces };

/// How the body angle β of the table is obtained (docs/conventions.md, docs/trajectory.md).
enum class BodyMode {
  kWaypoints,  ///< β per user point, linear in time between them (the default)
  kCar,        ///< "car mode": β ≡ 0, the body turns with the path (φ = ψ)
  kRobot,      ///< "robot mode": the body yaw stays at its start value φ0 = ψ0 − β0, so
               ///< β = ψ − φ0 along the whole path (all wheels show the same angle: crab motion)
};

/// The speeds of the table (docs/trajectory.md, "The fastest speed profile").
enum class SpeedProfileKind {
  kGiven,    ///< the user points' speeds, linear in time between them (§4.3.2, the default)
  kFastest,  ///< the fastest the vehicle can drive (speed_profile.h); the user's speeds are caps
};

/// Everything needed to build a reference table. The polar form is stored as waypoints.
struct TrajectorySpec {
  std::string file;          ///< input file name for messages (may be empty)
  double time_step = 0.005;  ///< Δt_step of the intermediate points [s] (eq. 4.8), > 0
  double lateral_acceleration_limit_g = 0.5;  ///< feasibility limit [g] (§3.3)
  TrajectoryForm form = TrajectoryForm::kWaypoints;
  BodyMode body_mode = BodyMode::kWaypoints;  ///< source of β (top-level key `mode`)
  SpeedProfileKind speed_profile = SpeedProfileKind::kGiven;  ///< key `speed_profile`
  /// share of the force limits the fastest profile keeps for the controller, in [0, 1)
  /// (key `speed_profile_reserve`; SpeedProfileOptions::reserve)
  double speed_profile_reserve = 0.2;
  std::vector<Waypoint> waypoints;  ///< kWaypoints: at least two
  PieceStart start;                 ///< kPieces
  std::vector<PieceSpec> pieces;    ///< kPieces: at least one
};

}  // namespace omnisteer
