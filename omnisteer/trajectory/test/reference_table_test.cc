#include "omnisteer/trajectory/reference_table.h"

#include <gtest/gtest.h>

#include <cmath>

#include "omnisteer/trajectory/reference_builder.h"

namespace omnisteer {
namespace {

TrajectorySpec Straight(double v0, double v1, double length) {
  TrajectorySpec spec;
  spec.waypoints.resize(2);
  spec.waypoints[0].speed = v0;
  spec.waypoints[1].position_W = {length, 0.0};
  spec.waypoints[1].speed = v1;
  return spec;
}

TEST(ReferenceTableTest, QueryByTimeAtConstantSpeed) {
  const ReferenceTable table = BuildReference(Straight(2.0, 2.0, 10.0));
  const ReferenceSample q = table.AtTime(1.2345);
  EXPECT_NEAR(q.x, 2.469, 1e-12);
  EXPECT_NEAR(q.s, 2.469, 1e-12);
  EXPECT_NEAR(q.t, 1.2345, 1e-12);
  EXPECT_NEAR(q.v, 2.0, 1e-15);
  EXPECT_FALSE(q.user_point);
  EXPECT_NEAR(table.length(), 10.0, 1e-15);
  EXPECT_NEAR(table.duration(), 5.0, 1e-15);
}

TEST(ReferenceTableTest, QueryByArcLengthAtConstantSpeed) {
  const ReferenceTable table = BuildReference(Straight(2.0, 2.0, 10.0));
  const ReferenceSample q = table.AtArcLength(3.3333);
  EXPECT_NEAR(q.x, 3.3333, 1e-12);
  EXPECT_NEAR(q.t, 1.66665, 1e-12);
}

TEST(ReferenceTableTest, QueriesInterpolateLinearlyBetweenRows) {
  // 1 → 5 m/s over 30 m: a = 0.4 m/s², rows at t_k = k·5 ms with s_k = t_k + 0.2·t_k²
  const ReferenceTable table = BuildReference(Straight(1.0, 5.0, 30.0));
  auto s_of = [](double t) { return t + 0.2 * t * t; };
  const double t0 = 2.5;
  const double t1 = 2.505;
  const double t = 2.503;
  const double f = (t - t0) / (t1 - t0);
  const double s = s_of(t0) + f * (s_of(t1) - s_of(t0));
  const ReferenceSample by_t = table.AtTime(t);
  EXPECT_NEAR(by_t.s, s, 1e-12);
  EXPECT_NEAR(by_t.x, s, 1e-12);
  EXPECT_NEAR(by_t.v, 1.0 + 0.4 * t, 1e-12);  // v is linear in t: interpolation is exact
  EXPECT_NEAR(by_t.a, 0.4, 1e-12);
  const ReferenceSample by_s = table.AtArcLength(s);
  EXPECT_NEAR(by_s.t, t, 1e-12);
  EXPECT_EQ(table.RowAtOrBeforeTime(t), table.user_rows()[0] + 500);
  EXPECT_EQ(table.RowAtOrBeforeArcLength(s), table.user_rows()[0] + 500);
}

TEST(ReferenceTableTest, QueriesOnAnArcRecomputeTheCentre) {
  TrajectorySpec spec;
  spec.form = TrajectoryForm::kPieces;
  spec.start.speed = 1.0;
  PieceSpec arc;
  arc.kind = PieceSpecKind::kArc;
  arc.has_curvature = true;
  arc.curvature = 0.2;  // r = 5 about (0, 5)
  arc.has_angle = true;
  arc.angle = kPi / 2.0;
  arc.speed = 1.0;
  spec.pieces.push_back(arc);
  const ReferenceTable table = BuildReference(spec);
  const ReferenceSample q = table.AtTime(1.2321);
  EXPECT_NEAR(q.curvature, 0.2, 1e-15);
  // chord interpolation: the point lies inside the circle by at most r·(1 − cos(Δα/2))
  EXPECT_NEAR(std::hypot(q.x, q.y - 5.0), 5.0, 5.0 * (1.0 - std::cos(0.001 / 2.0)) + 1e-12);
  EXPECT_NEAR(std::hypot(q.tx, q.ty), 1.0, 1e-15);
  // centre = p + n/κ with the normalised tangent: within the same chord error of (0, 5)
  EXPECT_NEAR(q.cx, 0.0, 1e-6);
  EXPECT_NEAR(q.cy, 5.0, 1e-6);
}

TEST(ReferenceTableTest, QueriesClampOutsideTheTable) {
  const ReferenceTable table = BuildReference(Straight(2.0, 2.0, 10.0));
  EXPECT_EQ(table.AtTime(-100.0).t, table.rows().front().t);
  EXPECT_EQ(table.AtTime(100.0).t, table.rows().back().t);
  EXPECT_EQ(table.AtArcLength(-100.0).s, table.rows().front().s);
  EXPECT_EQ(table.AtArcLength(100.0).s, table.rows().back().s);
  // exact hit on a user point
  EXPECT_TRUE(table.AtTime(0.0).user_point);
  EXPECT_TRUE(table.AtArcLength(10.0).user_point);
}

}  // namespace
}  // namespace omnisteer
