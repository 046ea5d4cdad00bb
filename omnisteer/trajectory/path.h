#pragma once
/// @file
/// Geometric pieces of a reference path: straight line, circular arc and clothoid (§4.3.2,
/// §4.4.5). A piece is parameterised by its arc length s ∈ [0, length] from its start.
///
/// Signs: headings are measured from the world x-axis, counter-clockwise positive; the
/// curvature κ is signed, positive when the path turns left (its centre lies to the left of the
/// direction of travel).

#include <optional>

#include "omnisteer/geometry/pose.h"

namespace omnisteer {

/// The kind of a path piece.
enum class PieceKind {
  kLine,      ///< κ ≡ 0 (eq. 4.10)
  kArc,       ///< κ constant ≠ 0, points rotated about the centre (eq. 4.12–4.14)
  kClothoid,  ///< κ linear in s from curvature_start to curvature_end (Fresnel integrals)
};

/// One piece of the path. Immutable value; build it with MakeLine / MakeArc / MakeClothoid.
struct PathPiece {
  PieceKind kind = PieceKind::kLine;
  Vector2 start_W = Vector2::Zero();   ///< start point in W [m]
  double start_heading = 0.0;          ///< tangent direction at the start [rad]
  double length = 0.0;                 ///< arc length [m], > 0
  double curvature_start = 0.0;        ///< κ at s = 0 [1/m]
  double curvature_end = 0.0;          ///< κ at s = length [1/m]
  Vector2 centre_W = Vector2::Zero();  ///< centre of an arc in W [m]; unused for other kinds
};

/// A point on a piece.
struct PathSample {
  Vector2 position_W = Vector2::Zero();  ///< [m]
  double heading = 0.0;                  ///< tangent direction [rad], not wrapped
  double curvature = 0.0;                ///< κ [1/m], positive turns left
};

/// A straight piece of `length` from `start_W` in direction `heading`.
[[nodiscard]] PathPiece MakeLine(const Vector2& start_W, double heading, double length);
/// An arc from `start_W` with start tangent `heading`, signed `curvature` (≠ 0) and `length`.
[[nodiscard]] PathPiece MakeArc(const Vector2& start_W, double heading, double curvature,
                                double length);
/// A clothoid whose curvature goes linearly from `curvature_start` to `curvature_end` over
/// `length`.
[[nodiscard]] PathPiece MakeClothoid(const Vector2& start_W, double heading, double curvature_start,
                                     double curvature_end, double length);

/// Position, heading and curvature at arc length `s` from the start of `piece` (s is not clamped;
/// values outside [0, length] extend the piece's own formula).
[[nodiscard]] PathSample Evaluate(const PathPiece& piece, double s);

/// The end of `piece` (Evaluate at its length).
[[nodiscard]] PathSample EndOf(const PathPiece& piece);

/// Centre of curvature of a sample: position + n/κ with n the left normal; nullopt on a
/// straight (|κ| ≤ 1e-12 1/m).
[[nodiscard]] std::optional<Vector2> CurvatureCentre(const PathSample& sample);

/// A circle in the plane.
struct Circle {
  Vector2 centre_W = Vector2::Zero();  ///< [m]
  double radius = 0.0;                 ///< [m]
};

/// The circle through three points (App. B.1, eq. B.1–B.10): A − B·x − C·y = −(x² + y²) with
/// A = x_m² + y_m² − r², B = 2x_m, C = 2y_m, solved for the three points. The linear system is
/// solved relative to the first point for accuracy. Returns nullopt when the points are collinear
/// (|sin| of the angle at p1 ≤ 1e-9) or two of them coincide.
[[nodiscard]] std::optional<Circle> CircleThroughPoints(const Vector2& p0, const Vector2& p1,
                                                        const Vector2& p2);

/// The arc of `circle` from `from_W` to `to_W` (both on the circle), travelled counter-clockwise
/// (`sense` = +1, turning left) or clockwise (`sense` = −1). The angle α is swept in the direction
/// of travel, α ∈ (0, 2π), and the length is b = r·α (eq. 4.4; α = 2·asin(chord/2r), eq. 4.3,
/// whenever α ≤ π). The piece starts exactly at `from_W`, its tangent is the radius vector
/// turned by 90° towards the travel (§4.3.2), κ = sense/r, and its centre is `circle.centre_W`.
/// Requires r > 0 and sense = ±1.
[[nodiscard]] PathPiece ArcOnCircle(const Circle& circle, const Vector2& from_W,
                                    const Vector2& to_W, double sense);

}  // namespace omnisteer
