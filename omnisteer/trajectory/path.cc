#include "omnisteer/trajectory/path.h"

#include <cmath>

#include "omnisteer/core/check.h"
#include "omnisteer/core/fresnel.h"

namespace omnisteer {

namespace {
constexpr double kStraightCurvature = 1e-12;
}  // namespace

PathPiece MakeLine(const Vector2& start_W, double heading, double length) {
  PathPiece p;
  p.kind = PieceKind::kLine;
  p.start_W = start_W;
  p.start_heading = heading;
  p.length = length;
  return p;
}

PathPiece MakeArc(const Vector2& start_W, double heading, double curvature, double length) {
  OMNISTEER_CHECK(curvature != 0.0);
  PathPiece p;
  p.kind = PieceKind::kArc;
  p.start_W = start_W;
  p.start_heading = heading;
  p.length = length;
  p.curvature_start = curvature;
  p.curvature_end = curvature;
  // centre to the left for κ > 0, to the right for κ < 0
  p.centre_W = start_W + Vector2(-std::sin(heading), std::cos(heading)) / curvature;
  return p;
}

PathPiece MakeClothoid(const Vector2& start_W, double heading, double curvature_start,
                       double curvature_end, double length) {
  PathPiece p;
  p.kind = PieceKind::kClothoid;
  p.start_W = start_W;
  p.start_heading = heading;
  p.length = length;
  p.curvature_start = curvature_start;
  p.curvature_end = curvature_end;
  return p;
}

PathSample Evaluate(const PathPiece& piece, double s) {
  switch (piece.kind) {
    case PieceKind::kLine:
      return {piece.start_W + s * UnitVector(piece.start_heading), piece.start_heading, 0.0};
    case PieceKind::kArc: {
      // rotate the radius vector about the centre by α = s·κ (eq. 4.12–4.14)
      const double alpha = s * piece.curvature_start;
      return {piece.centre_W + Rotate(piece.start_W - piece.centre_W, alpha),
              piece.start_heading + alpha, piece.curvature_start};
    }
    case PieceKind::kClothoid: {
      const double rate =
          piece.length > 0.0 ? (piece.curvature_end - piece.curvature_start) / piece.length : 0.0;
      const CurvePoint c = EvaluateClothoid(
          {piece.start_W.x(), piece.start_W.y(), piece.start_heading, piece.curvature_start, rate},
          s);
      return {{c.x, c.y}, c.heading, piece.curvature_start + rate * s};
    }
  }
  return {};
}

PathSample EndOf(const PathPiece& piece) { return Evaluate(piece, piece.length); }

std::optional<Vector2> CurvatureCentre(const PathSample& sample) {
  if (std::abs(sample.curvature) <= kStraightCurvature) return std::nullopt;
  return sample.position_W +
         Vector2(-std::sin(sample.heading), std::cos(sample.heading)) / sample.curvature;
}

std::optional<Circle> CircleThroughPoints(const Vector2& p0, const Vector2& p1, const Vector2& p2) {
  // eq. B.8–B.10 minus B.8 removes A: B·(x_k − x_0) + C·(y_k − y_0) = x_k² + y_k² − x_0² − y_0².
  // with coordinates relative to p0 (u_k = p_k − p0) the right side is |u_k|², and the centre
  // relative to p0 solves 2·[u1ᵀ; u2ᵀ]·m = [|u1|²; |u2|²].
  const Vector2 u1 = p1 - p0;
  const Vector2 u2 = p2 - p0;
  const double det = 2.0 * Cross(u1, u2);
  const double n1 = u1.norm();
  const double n2 = u2.norm();
  const double n12 = (p2 - p1).norm();
  if (n1 == 0.0 || n2 == 0.0 || n12 == 0.0) return std::nullopt;
  // sine of the angle between the chords p0→p1 and p1→p2
  if (std::abs(Cross(u1, p2 - p1)) <= 1e-9 * n1 * n12) return std::nullopt;
  const double b1 = u1.squaredNorm();
  const double b2 = u2.squaredNorm();
  const Vector2 m((b1 * u2.y() - b2 * u1.y()) / det, (u1.x() * b2 - u2.x() * b1) / det);
  Circle c;
  c.centre_W = p0 + m;
  // A = x_m² + y_m² − r² with p0 on the circle: r = |m|
  c.radius = m.norm();
  return c;
}

PathPiece ArcOnCircle(const Circle& circle, const Vector2& from_W, const Vector2& to_W,
                      double sense) {
  OMNISTEER_CHECK(circle.radius > 0.0 && (sense == 1.0 || sense == -1.0));
  const Vector2 from = from_W - circle.centre_W;
  const Vector2 to = to_W - circle.centre_W;
  // angle swept in the direction of travel, in (0, 2π)
  double alpha = std::atan2(sense * Cross(from, to), from.dot(to));
  if (alpha <= 0.0) alpha += 2.0 * kPi;
  const Vector2 tangent = sense * Vector2(-from.y(), from.x()) / circle.radius;
  PathPiece piece = MakeArc(from_W, std::atan2(tangent.y(), tangent.x()), sense / circle.radius,
                            circle.radius * alpha);  // b = r·α (eq. 4.4)
  piece.centre_W = circle.centre_W;
  return piece;
}

}  // namespace omnisteer
