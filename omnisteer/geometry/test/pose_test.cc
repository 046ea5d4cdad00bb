#include "omnisteer/geometry/pose.h"

#include <gtest/gtest.h>

namespace omnisteer {
namespace {

TEST(WrapToPiTest, MapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(WrapToPi(kPi), kPi);
  EXPECT_DOUBLE_EQ(WrapToPi(-kPi), kPi);
  EXPECT_NEAR(WrapToPi(3.0 * kPi / 2.0), -kPi / 2.0, 1e-15);
  EXPECT_NEAR(WrapToPi(-5.0 * kPi / 2.0), -kPi / 2.0, 1e-15);
  EXPECT_NEAR(WrapToPi(0.1 + 20.0 * kPi), 0.1, 1e-13);
}

TEST(AngleDifferenceTest, TakesTheShortWayAcrossPi) {
  EXPECT_NEAR(AngleDifference(DegToRad(-170), DegToRad(170)), DegToRad(20), 1e-14);
  EXPECT_NEAR(AngleDifference(DegToRad(170), DegToRad(-170)), DegToRad(-20), 1e-14);
}

TEST(FrameTest, BodyWorldRoundTrip) {
  const Twist2 t_B{1.0, 0.0, 0.3};
  const Twist2 t_W = BodyToWorld(t_B, kPi / 2.0);
  EXPECT_NEAR(t_W.vx, 0.0, 1e-15);
  EXPECT_NEAR(t_W.vy, 1.0, 1e-15);
  EXPECT_TRUE(IsNear(WorldToBody(t_W, kPi / 2.0), t_B, 1e-15));
}

TEST(CrossTest, RightHanded) {
  EXPECT_DOUBLE_EQ(Cross({1, 0}, {0, 1}), 1.0);
  EXPECT_DOUBLE_EQ(Cross({0, 1}, {1, 0}), -1.0);
}

}  // namespace
}  // namespace omnisteer
