#include "omnisteer/tracking/locator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "omnisteer/core/units.h"
#include "omnisteer/tracking/test/tables.h"

namespace omnisteer {
namespace {

using testing::RowPoint;

LocatorOutput LocateOnce(const ReferenceTable& table, const Vector2& p) {
  LocatorState state;
  return Step(LocatorParams{}, table, p, &state);
}

TEST(LocatorTest, StraightOffsetGivesSignedDistanceLeftPositive) {
  // along (6, 8)/10; the left normal is (−0.8, 0.6)
  const ReferenceTable table = testing::Straight(0.0, 0.0, 6.0, 8.0, 2.0);
  const Vector2 foot{0.6 * 3.3, 0.8 * 3.3};  // s = 3.3 m
  const Vector2 left{-0.8, 0.6};
  for (double offset : {0.4, -0.4, 1.5, -1.5}) {
    const LocatorOutput out = LocateOnce(table, foot + offset * left);
    ASSERT_TRUE(out.valid);
    EXPECT_NEAR(out.cross_track_error, offset, 1e-9) << offset;
    EXPECT_EQ(out.side, PathSide::kStraight);
    EXPECT_NEAR(out.arc_length, 3.3, 1e-9);
    EXPECT_NEAR(out.distance_to_goal, 10.0 - 3.3, 1e-9);
    // the located segment brackets the foot point: s of S1 ≤ 3.3 < s of S2
    EXPECT_LE(table.rows()[out.index].s, 3.3 + 1e-12);
    EXPECT_GT(table.rows()[out.index + 1].s, 3.3 - 1e-12);
  }
}

TEST(LocatorTest, StraightDotProductTestsHoldAtTheLocatedSegment) {
  const ReferenceTable table = testing::Straight(0.0, 0.0, 10.0, 0.0, 2.0);
  const Vector2 p{4.567, -0.3};
  const LocatorOutput out = LocateOnce(table, p);
  const std::size_t i = out.index;
  // eq. 4.15 and 4.16 written out
  EXPECT_GE((p - RowPoint(table, i)).dot(RowPoint(table, i + 1) - RowPoint(table, i - 1)), 0.0);
  EXPECT_LT((p - RowPoint(table, i + 1)).dot(RowPoint(table, i + 2) - RowPoint(table, i)), 0.0);
  // rows are 0.01 m apart: S1 at x = 4.56, S2 at 4.57
  EXPECT_NEAR(table.rows()[i].x, 4.56, 1e-9);
  EXPECT_NEAR(out.fraction, 0.7, 1e-6);
}

// a point at distance `offset` left of the chord between rows k and k+1, from its middle
Vector2 OffChord(const ReferenceTable& t, std::size_t k, double offset) {
  const Vector2 a = RowPoint(t, k), b = RowPoint(t, k + 1);
  const Vector2 u = (b - a).normalized();
  return 0.5 * (a + b) + offset * Vector2{-u.y(), u.x()};
}

TEST(LocatorTest, LeftArcSignFromCurvatureCentre) {
  // R = 10 m, centre (0, 10); inside (left) is positive
  const ReferenceTable table = testing::ArcThenLine(0.1, kPi / 2.0, 5.0, 2.0);
  const std::size_t k = table.user_rows()[0] + 300;  // on the arc
  ASSERT_NE(table.rows()[k].curvature, 0.0);
  for (double offset : {0.25, -0.25, 0.8, -0.8}) {
    const LocatorOutput out = LocateOnce(table, OffChord(table, k, offset));
    EXPECT_EQ(out.index, k);
    EXPECT_NEAR(out.fraction, 0.5, 1e-9);
    EXPECT_NEAR(out.cross_track_error, offset, 1e-9) << offset;
    EXPECT_EQ(out.side, offset > 0.0 ? PathSide::kInside : PathSide::kOutside);
  }
}

TEST(LocatorTest, RightArcSignFromCurvatureCentre) {
  // R = 5 m turning right: the centre is on the right, inside is negative
  const ReferenceTable table = testing::ArcThenLine(-0.2, -kPi / 2.0, 5.0, 2.0);
  const std::size_t k = table.user_rows()[0] + 150;
  for (double offset : {0.3, -0.3}) {
    const LocatorOutput out = LocateOnce(table, OffChord(table, k, offset));
    EXPECT_EQ(out.index, k);
    EXPECT_NEAR(out.cross_track_error, offset, 1e-9) << offset;
    EXPECT_EQ(out.side, offset < 0.0 ? PathSide::kInside : PathSide::kOutside);
  }
}

TEST(LocatorTest, ArcRadialOffsetWithinOneSagitta) {
  // a point at radial offset δ from the circle: the chord distance differs by at most the
  // sagitta Δs²/(8R) of one row spacing Δs = v·Δt = 0.01 m
  const double r = 10.0, ds = 0.01;
  const ReferenceTable table = testing::ArcThenLine(1.0 / r, kPi / 2.0, 5.0, 2.0);
  const Vector2 c{0.0, r};
  for (double theta : {0.3, 0.777, 1.2}) {
    const Vector2 outward{std::sin(theta), -std::cos(theta)};
    for (double delta : {0.2, -0.2}) {
      const LocatorOutput out = LocateOnce(table, c + (r - delta) * outward);
      EXPECT_NEAR(out.cross_track_error, delta, ds * ds / (8.0 * r) + 1e-12);
      // the projection onto a chord tilted by up to Δs/(2R) against the normal moves s by up
      // to |δ|·Δs/(2R); chord and arc differ by Δs³/(24R²) < 1e-9
      EXPECT_NEAR(out.arc_length, r * theta, std::abs(delta) * ds / (2.0 * r) + 1e-9);
    }
  }
}

TEST(LocatorTest, IndexAdvancesMonotonicallyWithBoundedSearch) {
  const ReferenceTable table = testing::Straight(0.0, 0.0, 10.0, 0.0, 2.0);
  LocatorState state;
  LocatorParams params;
  std::size_t previous = 0;
  // 0.8 rows per step, wobbling sideways
  for (int k = 0; k < 1200; ++k) {
    const double x = 0.003 + 0.008 * k;
    const LocatorOutput out = Step(params, table, {x, 0.2 * std::sin(0.05 * k)}, &state);
    if (k == 0) {
      EXPECT_TRUE(out.rescanned);
      EXPECT_GE(out.iterations, static_cast<int>(table.size()) - 4);
    } else {
      EXPECT_FALSE(out.rescanned);
      EXPECT_GE(out.index, previous);
      // at most one row passed: one test per row moved plus the failing one, or two when still
      EXPECT_LE(out.iterations, 3);
    }
    if (x <= 10.0) {
      EXPECT_NEAR(out.arc_length, x, 1e-9);
    }
    previous = out.index;
  }
}

TEST(LocatorTest, BackwardStepsWithinWindowAndRescanBeyondIt) {
  const ReferenceTable table = testing::Straight(0.0, 0.0, 10.0, 0.0, 2.0);
  LocatorParams params;
  params.backward_window_rows = 20;
  LocatorState state;
  (void)Step(params, table, {5.005, 0.0}, &state);
  const LocatorOutput back = Step(params, table, {4.905, 0.0}, &state);  // 10 rows back
  EXPECT_FALSE(back.rescanned);
  EXPECT_NEAR(back.arc_length, 4.905, 1e-9);
  EXPECT_LE(back.iterations, 12);
  const LocatorOutput jump = Step(params, table, {1.005, 0.0}, &state);  // 390 rows back
  EXPECT_TRUE(jump.rescanned);
  EXPECT_NEAR(jump.arc_length, 1.005, 1e-9);
}

TEST(LocatorTest, StartAndGoalPaddingStillGiveASegment) {
  const ReferenceTable table = testing::Straight(0.0, 0.0, 10.0, 0.0, 2.0);
  // 2 cm before the start: the segment from the padding row at x = −0.05 to the start
  const LocatorOutput before = LocateOnce(table, {-0.02, 0.1});
  EXPECT_EQ(before.index, 1u);
  EXPECT_FALSE(before.before_start);
  EXPECT_NEAR(before.cross_track_error, 0.1, 1e-12);
  EXPECT_NEAR(before.distance_to_goal, 10.02, 1e-12);
  // at the goal and 3 cm past it
  const LocatorOutput goal = LocateOnce(table, {10.0, -0.1});
  EXPECT_NEAR(goal.distance_to_goal, 0.0, 1e-12);
  EXPECT_NEAR(goal.cross_track_error, -0.1, 1e-12);
  const LocatorOutput past = LocateOnce(table, {10.03, 0.0});
  EXPECT_NEAR(past.distance_to_goal, -0.03, 1e-12);
  EXPECT_FALSE(past.beyond_end);
  // beyond the last padding row (x = 10.1): clamped to the last segment
  const LocatorOutput far = LocateOnce(table, {10.5, 0.0});
  EXPECT_TRUE(far.beyond_end);
  EXPECT_EQ(far.index, table.size() - 3);
  const LocatorOutput early = LocateOnce(table, {-0.5, 0.0});
  EXPECT_TRUE(early.before_start);
  EXPECT_EQ(early.index, 1u);
}

TEST(LocatorTest, TooShortTableIsInvalid) {
  LocatorState state;
  EXPECT_FALSE(Step(LocatorParams{}, ReferenceTable{}, {0.0, 0.0}, &state).valid);
}

}  // namespace
}  // namespace omnisteer
