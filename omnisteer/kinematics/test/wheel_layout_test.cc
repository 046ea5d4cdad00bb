#include "omnisteer/kinematics/wheel_layout.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

namespace omnisteer {
namespace {

using ::testing::ElementsAre;
using ::testing::IsEmpty;

WheelLayout TwoWheels() {
  WheelLayout layout;
  layout.positions_B = {{0.0, 0.5}, {0.0, -0.5}};
  layout.names = {"left", "right"};
  return layout;
}

TEST(WheelLayoutTest, ThesisRobotMatchesTableB4InIsoAxes) {
  const WheelLayout layout = ThesisRobotLayout();
  ASSERT_EQ(layout.positions_B.size(), 4u);
  EXPECT_THAT(layout.names, ElementsAre("fl", "fr", "rl", "rr"));
  // front axle 502.1 mm ahead of the CoG, rear 497.9 mm behind, track 1.0 m
  EXPECT_EQ(layout.positions_B[0], Vector2(0.5021, 0.5));
  EXPECT_EQ(layout.positions_B[1], Vector2(0.5021, -0.5));
  EXPECT_EQ(layout.positions_B[2], Vector2(-0.4979, 0.5));
  EXPECT_EQ(layout.positions_B[3], Vector2(-0.4979, -0.5));
  EXPECT_DOUBLE_EQ(layout.wheel_radius, 0.215);
  EXPECT_NEAR(layout.min_steer_angle, -3.0 * kPi / 4.0, 1e-15);
  EXPECT_NEAR(layout.max_steer_angle, 3.0 * kPi / 4.0, 1e-15);
  EXPECT_THAT(ValidateLayout(layout), IsEmpty());
}

TEST(WheelLayoutTest, ValidateAcceptsTwoWheels) {
  EXPECT_THAT(ValidateLayout(TwoWheels()), IsEmpty());
}

TEST(WheelLayoutTest, ValidateRejectsFewerThanTwoWheels) {
  WheelLayout layout;
  layout.positions_B = {{0.5, 0.5}};
  layout.names = {"only"};
  EXPECT_THAT(ValidateLayout(layout), ElementsAre("positions: found 1 wheel, expected at least 2"));
}

TEST(WheelLayoutTest, ValidateRejectsMoreThanMaxWheels) {
  WheelLayout layout;
  for (std::size_t i = 0; i <= kMaxWheels; ++i) {
    layout.positions_B.emplace_back(static_cast<double>(i), 0.0);
    layout.names.push_back("w" + std::to_string(i));
  }
  EXPECT_THAT(ValidateLayout(layout),
              ElementsAre("positions: found 17 wheels, expected at most 16"));
}

TEST(WheelLayoutTest, ValidateNamesCoincidentWheelsWithBothIndices) {
  WheelLayout layout;
  layout.positions_B = {{0.5, 0.5}, {-0.5, 0.5}, {0.5, 0.5}};
  layout.names = {"a", "b", "c"};
  EXPECT_THAT(ValidateLayout(layout),
              ElementsAre("positions[2]: found (0.5, 0.5), coincident with positions[0]; "
                          "expected distinct wheel centres"));
}

TEST(WheelLayoutTest, ValidateRejectsNonFinitePositions) {
  WheelLayout layout = TwoWheels();
  layout.positions_B[1].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(ValidateLayout(layout),
              ElementsAre("positions[1]: found (nan, -0.5), expected finite coordinates [m]"));
}

TEST(WheelLayoutTest, ValidateCollectsEveryProblemAtOnce) {
  WheelLayout layout = TwoWheels();
  layout.names = {"left"};
  layout.wheel_radius = 0.0;
  layout.min_steer_angle = 1.0;
  layout.max_steer_angle = -1.0;
  layout.hold_speed = -1e-3;
  EXPECT_THAT(
      ValidateLayout(layout),
      ElementsAre("names: found 1 names, expected 2 (one per wheel)",
                  "wheel_radius: found 0, expected a finite value > 0 [m]",
                  "max_steer_angle: found -1 rad, expected greater than min_steer_angle 1 rad "
                  "(an empty or inverted range)",
                  "hold_speed: found -0.001, expected a finite value >= 0 [m/s]"));
}

TEST(WheelLayoutTest, ValidateRejectsStopsBeyondHalfTurn) {
  WheelLayout layout = TwoWheels();
  layout.min_steer_angle = -4.0;
  layout.max_steer_angle = std::numeric_limits<double>::infinity();
  EXPECT_THAT(
      ValidateLayout(layout),
      ElementsAre("min_steer_angle: found -4 rad, expected a finite value within [-pi, pi]",
                  "max_steer_angle: found inf rad, expected a finite value within [-pi, pi]"));
}

TEST(WheelLayoutTest, ValidateAcceptsAFullHalfTurnEachWay) {
  WheelLayout layout = TwoWheels();
  layout.min_steer_angle = -kPi;
  layout.max_steer_angle = kPi;
  EXPECT_THAT(ValidateLayout(layout), IsEmpty());
}

}  // namespace
}  // namespace omnisteer
