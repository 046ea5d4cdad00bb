#include "omnisteer/trajectory/path.h"

#include <gtest/gtest.h>

#include <cmath>

namespace omnisteer {
namespace {

TEST(PathTest, CircleThroughThreePointsUnitCircle) {
  const std::optional<Circle> c = CircleThroughPoints({1.0, 0.0}, {0.0, 1.0}, {-1.0, 0.0});
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->centre_W.x(), 0.0, 1e-15);
  EXPECT_NEAR(c->centre_W.y(), 0.0, 1e-15);
  EXPECT_NEAR(c->radius, 1.0, 1e-15);
}

TEST(PathTest, CircleThroughThreePointsShiftedAndScaled) {
  // centre (3, −2), radius 5: (8, −2), (3, 3) and (0, −6) since 3² + 4² = 5²
  const std::optional<Circle> c = CircleThroughPoints({8.0, -2.0}, {3.0, 3.0}, {0.0, -6.0});
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->centre_W.x(), 3.0, 1e-13);
  EXPECT_NEAR(c->centre_W.y(), -2.0, 1e-13);
  EXPECT_NEAR(c->radius, 5.0, 1e-13);
}

TEST(PathTest, CircleThroughThreePointsFarFromOrigin) {
  // the same circle shifted by 1e5 m keeps its accuracy (the system is solved relative to p0)
  const Vector2 o(1e5, -1e5);
  const std::optional<Circle> c =
      CircleThroughPoints(o + Vector2(8.0, -2.0), o + Vector2(3.0, 3.0), o + Vector2(0.0, -6.0));
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->centre_W.x() - o.x(), 3.0, 1e-9);
  EXPECT_NEAR(c->centre_W.y() - o.y(), -2.0, 1e-9);
  EXPECT_NEAR(c->radius, 5.0, 1e-9);
}

TEST(PathTest, CircleThroughCollinearOrCoincidentPointsDoesNotExist) {
  EXPECT_FALSE(CircleThroughPoints({0.0, 0.0}, {1.0, 1.0}, {3.0, 3.0}).has_value());
  EXPECT_FALSE(CircleThroughPoints({0.0, 0.0}, {0.0, 0.0}, {3.0, 1.0}).has_value());
  EXPECT_FALSE(CircleThroughPoints({0.0, 0.0}, {2.0, 1.0}, {0.0, 0.0}).has_value());
}

TEST(PathTest, ArcOnCircleLeftQuarter) {
  // circle r = 2 about (1, 1): from (3, 1) counter-clockwise to (1, 3) is a quarter, b = π
  const PathPiece arc = ArcOnCircle({{1.0, 1.0}, 2.0}, {3.0, 1.0}, {1.0, 3.0}, 1.0);
  ASSERT_EQ(arc.kind, PieceKind::kArc);
  EXPECT_EQ(arc.start_W, Vector2(3.0, 1.0));
  EXPECT_EQ(arc.centre_W, Vector2(1.0, 1.0));
  EXPECT_NEAR(arc.start_heading, kPi / 2.0, 1e-15);
  EXPECT_EQ(arc.curvature_start, 0.5);
  EXPECT_NEAR(arc.length, kPi, 1e-15);
  const PathSample end = EndOf(arc);
  EXPECT_NEAR(end.position_W.x(), 1.0, 1e-15);
  EXPECT_NEAR(end.position_W.y(), 3.0, 1e-15);
  EXPECT_NEAR(end.heading, kPi, 1e-15);
}

TEST(PathTest, ArcOnCircleRightTakesTheOtherWayRound) {
  // the same two points clockwise: three quarters, b = 3π, κ = −1/2, heading −90° at the start
  const PathPiece arc = ArcOnCircle({{1.0, 1.0}, 2.0}, {3.0, 1.0}, {1.0, 3.0}, -1.0);
  EXPECT_NEAR(arc.start_heading, -kPi / 2.0, 1e-15);
  EXPECT_EQ(arc.curvature_start, -0.5);
  EXPECT_NEAR(arc.length, 3.0 * kPi, 1e-14);
  const PathSample end = EndOf(arc);
  EXPECT_NEAR(end.position_W.x(), 1.0, 1e-14);
  EXPECT_NEAR(end.position_W.y(), 3.0, 1e-14);
  // passes (1, −1), a quarter turn clockwise from the start, at s = r·π/2 = π
  const PathSample quarter = Evaluate(arc, kPi);
  EXPECT_NEAR(quarter.position_W.x(), 1.0, 1e-14);
  EXPECT_NEAR(quarter.position_W.y(), -1.0, 1e-14);
  EXPECT_NEAR(quarter.heading, -kPi, 1e-15);
}

TEST(PathTest, ArcOnCircleNearlyAFullTurn) {
  // from 0° to −1° counter-clockwise on the unit circle: α = 359° = 2π − π/180
  const Vector2 to = UnitVector(-kPi / 180.0);
  const PathPiece arc = ArcOnCircle({{0.0, 0.0}, 1.0}, {1.0, 0.0}, to, 1.0);
  EXPECT_NEAR(arc.length, 2.0 * kPi - kPi / 180.0, 1e-14);
  EXPECT_NEAR((EndOf(arc).position_W - to).norm(), 0.0, 1e-14);
}

TEST(PathTest, LineEvaluation) {
  const PathPiece line = MakeLine({1.0, 2.0}, kPi / 2.0, 4.0);
  const PathSample p = Evaluate(line, 3.0);
  EXPECT_NEAR(p.position_W.x(), 1.0, 1e-15);
  EXPECT_NEAR(p.position_W.y(), 5.0, 1e-15);
  EXPECT_EQ(p.curvature, 0.0);
  EXPECT_FALSE(CurvatureCentre(p).has_value());
}

TEST(PathTest, ArcPointsLieOnTheCircle) {
  // from (10, 0) heading +y, turning left with r = 10: centre at the origin
  const PathPiece arc = MakeArc({10.0, 0.0}, kPi / 2.0, 0.1, 5.0 * kPi);
  EXPECT_NEAR(arc.centre_W.x(), 0.0, 1e-15);
  EXPECT_NEAR(arc.centre_W.y(), 0.0, 1e-15);
  for (double s = 0.0; s <= 5.0 * kPi; s += 0.37) {
    const PathSample p = Evaluate(arc, s);
    EXPECT_NEAR(p.position_W.norm(), 10.0, 1e-12);
    EXPECT_NEAR(std::atan2(p.position_W.y(), p.position_W.x()), s / 10.0, 1e-12);
    EXPECT_NEAR(p.heading, kPi / 2.0 + s / 10.0, 1e-15);
    const Vector2 c = CurvatureCentre(p).value();
    EXPECT_NEAR(c.norm(), 0.0, 1e-12);
  }
  const PathSample end = EndOf(arc);
  EXPECT_NEAR(end.position_W.x(), 0.0, 1e-12);
  EXPECT_NEAR(end.position_W.y(), 10.0, 1e-12);
}

TEST(PathTest, RightTurnArcHasNegativeCurvatureAndCentreOnTheRight) {
  const PathPiece arc = MakeArc({0.0, 0.0}, 0.0, -0.5, 2.0 * kPi);  // half circle, r = 2, right
  EXPECT_NEAR(arc.centre_W.y(), -2.0, 1e-15);
  const PathSample end = EndOf(arc);
  EXPECT_NEAR(end.position_W.x(), 0.0, 1e-12);
  EXPECT_NEAR(end.position_W.y(), -4.0, 1e-12);
  EXPECT_NEAR(end.heading, -kPi, 1e-15);
}

TEST(PathTest, ClothoidCurvatureIsLinearInArcLength) {
  const PathPiece c = MakeClothoid({0.0, 0.0}, 0.0, 0.01, 0.05, 20.0);
  EXPECT_NEAR(Evaluate(c, 5.0).curvature, 0.02, 1e-15);
  // heading θ(s) = κ₀ s + c s²/2 with c = 0.002
  EXPECT_NEAR(Evaluate(c, 10.0).heading, 0.01 * 10.0 + 0.001 * 100.0, 1e-15);
}

}  // namespace
}  // namespace omnisteer
