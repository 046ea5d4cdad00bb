#include "omnisteer/kinematics/inverse_kinematics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace omnisteer {
namespace {

constexpr double kTol = 1e-12;

struct Solution {
  std::vector<WheelCommand> commands;
  InverseKinematicsStatus status;
};

Solution Solve(const WheelLayout& layout, const Twist2& twist, std::vector<double> previous) {
  Solution out;
  out.commands.resize(layout.positions_B.size());
  out.status = InverseKinematics(layout, twist, previous, out.commands);
  return out;
}

Solution Solve(const WheelLayout& layout, const Twist2& twist, double previous = 0.0) {
  return Solve(layout, twist, std::vector<double>(layout.positions_B.size(), previous));
}

// a pure translation at `heading` [rad] with speed `v` [m/s]
Twist2 Translation(double heading, double v) {
  return {v * std::cos(heading), v * std::sin(heading), 0.0};
}

TEST(InverseKinematicsTest, StraightDriveKeepsEveryWheelStraightAhead) {
  const WheelLayout layout = ThesisRobotLayout();
  const Solution s = Solve(layout, {1.5, 0.0, 0.0});
  for (const WheelCommand& c : s.commands) {
    EXPECT_EQ(c.steer_angle, 0.0);
    EXPECT_NEAR(c.speed, 1.5, kTol);
    EXPECT_NEAR(c.wheel_rate, 1.5 / 0.215, kTol);
    EXPECT_FALSE(c.reversed || c.held || c.unreachable);
  }
  EXPECT_EQ(s.status.reversed_wheels, 0);
  EXPECT_EQ(s.status.max_abs_travel, 0.0);
}

TEST(InverseKinematicsTest, StrafeLeftTurnsEveryWheelToPlusNinetyDegrees) {
  const WheelLayout layout = ThesisRobotLayout();
  // +90 and -90 are equally far from 0: the forward setting wins the tie
  const Solution s = Solve(layout, {0.0, 0.8, 0.0});
  for (const WheelCommand& c : s.commands) {
    EXPECT_NEAR(c.steer_angle, kPi / 2.0, kTol);
    EXPECT_NEAR(c.speed, 0.8, kTol);
    EXPECT_FALSE(c.reversed);
    EXPECT_NEAR(c.travel, kPi / 2.0, kTol);
  }
}

TEST(InverseKinematicsTest, SpinInPlaceTakesTheShortWayFromZero) {
  const WheelLayout layout = ThesisRobotLayout();
  const double omega = 2.0;
  const Solution s = Solve(layout, {0.0, 0.0, omega});
  // v_i = omega x r_i = omega (-y_i, x_i): the tangent of the circle about the CoG
  // fl (0.5021, 0.5): tangent heading atan2(0.5021, -0.5) = 134.88 deg, a travel of more than
  //   90 deg, so the wheel flips to 134.88 - 180 = -atan2(0.5021, 0.5) and reverses
  const double front = std::atan2(0.5021, 0.5);
  const double rear = std::atan2(0.4979, 0.5);
  const double front_radius = std::hypot(0.5021, 0.5);
  const double rear_radius = std::hypot(0.4979, 0.5);
  EXPECT_NEAR(s.commands[0].steer_angle, -front, kTol);
  EXPECT_NEAR(s.commands[0].speed, -omega * front_radius, kTol);
  EXPECT_TRUE(s.commands[0].reversed);
  // fr (0.5021, -0.5): heading atan2(0.5021, 0.5) = 45.12 deg, forwards
  EXPECT_NEAR(s.commands[1].steer_angle, front, kTol);
  EXPECT_NEAR(s.commands[1].speed, omega * front_radius, kTol);
  EXPECT_FALSE(s.commands[1].reversed);
  // rl (-0.4979, 0.5): heading -180 + 44.88 = -135.12 deg lies beyond the stop; flip to 44.88
  EXPECT_NEAR(s.commands[2].steer_angle, rear, kTol);
  EXPECT_NEAR(s.commands[2].speed, -omega * rear_radius, kTol);
  EXPECT_TRUE(s.commands[2].reversed);
  // rr (-0.4979, -0.5): heading -44.88 deg, forwards
  EXPECT_NEAR(s.commands[3].steer_angle, -rear, kTol);
  EXPECT_NEAR(s.commands[3].speed, omega * rear_radius, kTol);
  EXPECT_FALSE(s.commands[3].reversed);
  EXPECT_EQ(s.status.reversed_wheels, 2);
  EXPECT_NEAR(s.status.max_abs_travel, front, kTol);
  // every wheel rolls perpendicular to its radius
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(UnitVector(s.commands[i].steer_angle).dot(layout.positions_B[i]), 0.0, kTol);
  }
}

TEST(InverseKinematicsTest, RotationAboutAWheelCentreHoldsThatWheel) {
  const WheelLayout layout = ThesisRobotLayout();
  const Vector2 fl = layout.positions_B[0];
  const std::vector<double> previous(4, 0.3);
  std::vector<WheelCommand> commands(4);
  const InverseKinematicsStatus status =
      InverseKinematicsAbout(layout, {0.0, 0.0, 1.0}, fl, previous, commands);
  // fl sits on the ICR: no velocity, the angle stays where it was
  EXPECT_TRUE(commands[0].held);
  EXPECT_EQ(commands[0].steer_angle, 0.3);
  EXPECT_EQ(commands[0].speed, 0.0);
  EXPECT_EQ(commands[0].travel, 0.0);
  EXPECT_EQ(status.held_wheels, 1);
  // fr: arm (0, -1) from fl, velocity (1, 0): straight ahead
  EXPECT_NEAR(commands[1].steer_angle, 0.0, kTol);
  EXPECT_NEAR(commands[1].speed, 1.0, kTol);
  // rl: arm (-1, 0), velocity (0, -1): heading -90 deg is 117 deg from 0.3 rad, +90 reversed
  //   only 73 deg
  EXPECT_NEAR(commands[2].steer_angle, kPi / 2.0, kTol);
  EXPECT_NEAR(commands[2].speed, -1.0, kTol);
  // rr: arm (-1, -1), velocity (1, -1): heading -45 deg
  EXPECT_NEAR(commands[3].steer_angle, -kPi / 4.0, kTol);
  EXPECT_NEAR(commands[3].speed, std::sqrt(2.0), kTol);
  for (std::size_t i = 1; i < 4; ++i) {
    EXPECT_NEAR(UnitVector(commands[i].steer_angle).dot(layout.positions_B[i] - fl), 0.0, kTol);
  }
}

TEST(InverseKinematicsTest, TwistAboutAPointEqualsTheTwistMovedToTheCog) {
  const WheelLayout layout = ThesisRobotLayout();
  const Twist2 twist{0.4, -0.3, 0.7};
  const Vector2 centre{1.2, -0.8};
  // v_cog = v + omega x (0 - c) = (0.4 + 0.7 * -0.8, -0.3 - 0.7 * 1.2)
  const Twist2 at_cog = TwistAboutCog(twist, centre);
  EXPECT_NEAR(at_cog.vx, 0.4 - 0.56, kTol);
  EXPECT_NEAR(at_cog.vy, -0.3 - 0.84, kTol);
  EXPECT_EQ(at_cog.omega, 0.7);
  const std::vector<double> previous(4, 0.0);
  std::vector<WheelCommand> about(4);
  InverseKinematicsAbout(layout, twist, centre, previous, about);
  const Solution direct = Solve(layout, at_cog);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(about[i].steer_angle, direct.commands[i].steer_angle, kTol);
    EXPECT_NEAR(about[i].speed, direct.commands[i].speed, kTol);
  }
}

TEST(InverseKinematicsTest, FlipsAndReversesBeyondNinetyDegreesBothWays) {
  const WheelLayout layout = ThesisRobotLayout();
  // heading 100 deg from 0: turning 100 deg is longer than turning -80 deg and reversing
  const Solution left = Solve(layout, Translation(DegToRad(100.0), 2.0));
  // heading -100 deg from 0: 80 deg reversed
  const Solution right = Solve(layout, Translation(DegToRad(-100.0), 2.0));
  // heading 89 deg: the short way is forwards
  const Solution under = Solve(layout, Translation(DegToRad(89.0), 2.0));
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(left.commands[i].steer_angle, DegToRad(-80.0), kTol);
    EXPECT_NEAR(left.commands[i].speed, -2.0, kTol);
    EXPECT_NEAR(left.commands[i].wheel_rate, -2.0 / 0.215, 1e-11);
    EXPECT_TRUE(left.commands[i].reversed);
    EXPECT_NEAR(right.commands[i].steer_angle, DegToRad(80.0), kTol);
    EXPECT_NEAR(right.commands[i].speed, -2.0, kTol);
    EXPECT_TRUE(right.commands[i].reversed);
    EXPECT_NEAR(under.commands[i].steer_angle, DegToRad(89.0), kTol);
    EXPECT_NEAR(under.commands[i].speed, 2.0, kTol);
    EXPECT_FALSE(under.commands[i].reversed);
  }
  EXPECT_EQ(left.status.reversed_wheels, 4);
  EXPECT_NEAR(left.status.max_abs_travel, DegToRad(80.0), kTol);
}

TEST(InverseKinematicsTest, ReversedWheelTurnsBackWhenTheHeadingReturns) {
  const WheelLayout layout = ThesisRobotLayout();
  // from -80 deg (reversed), heading 0: 0 deg forwards is 80 deg away, 180 deg is beyond the stop
  const Solution s = Solve(layout, Translation(0.0, 1.0), DegToRad(-80.0));
  for (const WheelCommand& c : s.commands) {
    EXPECT_NEAR(c.steer_angle, 0.0, kTol);
    EXPECT_NEAR(c.speed, 1.0, kTol);
    EXPECT_NEAR(c.travel, DegToRad(80.0), kTol);
  }
}

TEST(InverseKinematicsTest, HoldsEveryAngleAtZeroTwist) {
  const WheelLayout layout = ThesisRobotLayout();
  const std::vector<double> previous{0.1, -0.2, 1.0, -2.0};
  const Solution s = Solve(layout, {0.0, 0.0, 0.0}, previous);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(s.commands[i].steer_angle, previous[i]);
    EXPECT_EQ(s.commands[i].speed, 0.0);
    EXPECT_EQ(s.commands[i].wheel_rate, 0.0);
    EXPECT_EQ(s.commands[i].travel, 0.0);
    EXPECT_TRUE(s.commands[i].held);
  }
  EXPECT_EQ(s.status.held_wheels, 4);
  EXPECT_EQ(s.status.max_abs_travel, 0.0);
}

TEST(InverseKinematicsTest, CannotPassTheStopBehindTheWheel) {
  const WheelLayout layout = ThesisRobotLayout();
  // from 130 deg, heading 170 deg lies in the excluded sector beyond 135 deg; wrapped, -10 deg
  // reversed would be 140 deg the other way, and that is the only reachable setting
  const Solution s = Solve(layout, Translation(DegToRad(170.0), 1.0), DegToRad(130.0));
  for (const WheelCommand& c : s.commands) {
    EXPECT_NEAR(c.steer_angle, DegToRad(-10.0), kTol);
    EXPECT_NEAR(c.speed, -1.0, kTol);
    EXPECT_TRUE(c.reversed);
    EXPECT_FALSE(c.unreachable);
    EXPECT_NEAR(c.travel, DegToRad(-140.0), kTol);
  }
  EXPECT_NEAR(s.status.max_abs_travel, DegToRad(140.0), kTol);
}

TEST(InverseKinematicsTest, NarrowRangeClampsToTheStopNearestTheHeadingLine) {
  WheelLayout layout = ThesisRobotLayout();
  layout.min_steer_angle = DegToRad(-60.0);
  layout.max_steer_angle = DegToRad(60.0);
  // heading 90 deg: +60 and -60 are both 30 deg off the line and 60 deg from 0; +60 rolls
  // forwards with cos 30 of the speed
  const Solution strafe = Solve(layout, Translation(DegToRad(90.0), 1.0));
  for (const WheelCommand& c : strafe.commands) {
    EXPECT_TRUE(c.unreachable);
    EXPECT_NEAR(c.steer_angle, DegToRad(60.0), kTol);
    EXPECT_NEAR(c.speed, std::cos(DegToRad(30.0)), kTol);
    EXPECT_FALSE(c.reversed);
  }
  EXPECT_EQ(strafe.status.unreachable_wheels, 4);
  // heading 100 deg: -60 is 20 deg off the line (reversed), +60 is 40 deg off
  const Solution back = Solve(layout, Translation(DegToRad(100.0), 1.0));
  for (const WheelCommand& c : back.commands) {
    EXPECT_TRUE(c.unreachable);
    EXPECT_NEAR(c.steer_angle, DegToRad(-60.0), kTol);
    EXPECT_NEAR(c.speed, -std::cos(DegToRad(20.0)), kTol);
    EXPECT_TRUE(c.reversed);
  }
}

TEST(InverseKinematicsTest, AnglesStayWithinTheStopsAndReproduceTheWheelVelocity) {
  const WheelLayout layout = ThesisRobotLayout();
  for (int h = -180; h <= 180; h += 5) {
    for (double previous : {-2.3, -1.0, 0.0, 1.5, 2.3}) {
      const Twist2 twist{std::cos(DegToRad(h)), std::sin(DegToRad(h)),
                         0.3 * std::sin(DegToRad(3 * h))};
      const Solution s = Solve(layout, twist, previous);
      for (std::size_t i = 0; i < 4; ++i) {
        const WheelCommand& c = s.commands[i];
        EXPECT_GE(c.steer_angle, layout.min_steer_angle);
        EXPECT_LE(c.steer_angle, layout.max_steer_angle);
        EXPECT_GT(c.steer_angle, -kPi);
        EXPECT_LE(c.steer_angle, kPi);
        // with +-135 deg stops a single reachable setting is less than 45 deg from 0
        EXPECT_LE(std::abs(c.travel), kPi + kTol);
        const Vector2 v = WheelVelocity(twist, layout.positions_B[i]);
        EXPECT_NEAR((c.speed * UnitVector(c.steer_angle) - v).norm(), 0.0, kTol);
      }
    }
  }
}

TEST(InverseKinematicsTest, NonFiniteTwistHoldsTheAnglesAndIsCounted) {
  const WheelLayout layout = ThesisRobotLayout();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Solution s = Solve(layout, {nan, 0.0, 0.0}, 0.5);
  EXPECT_EQ(s.status.non_finite_wheels, 4);
  EXPECT_EQ(s.status.held_wheels, 4);
  for (const WheelCommand& c : s.commands) {
    EXPECT_EQ(c.steer_angle, 0.5);
    EXPECT_EQ(c.speed, 0.0);
  }
}

TEST(InverseKinematicsTest, NonFinitePreviousAngleIsTakenAsStraightAhead) {
  const WheelLayout layout = ThesisRobotLayout();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Solution held = Solve(layout, {0.0, 0.0, 0.0}, nan);
  const Solution moving = Solve(layout, Translation(DegToRad(100.0), 1.0), nan);
  EXPECT_EQ(held.status.non_finite_wheels, 4);
  EXPECT_EQ(moving.status.non_finite_wheels, 4);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(held.commands[i].steer_angle, 0.0);
    EXPECT_EQ(held.commands[i].travel, 0.0);
    // from 0 the short way to 100 deg is -80 deg reversed
    EXPECT_NEAR(moving.commands[i].steer_angle, DegToRad(-80.0), kTol);
    EXPECT_NEAR(moving.commands[i].travel, DegToRad(-80.0), kTol);
  }
}

TEST(InverseKinematicsTest, WheelVelocityIsVPlusOmegaCrossR) {
  // (1, 2) + 3 z x (0.5, -0.25) = (1 + 0.75, 2 + 1.5)
  const Vector2 v = WheelVelocity({1.0, 2.0, 3.0}, {0.5, -0.25});
  EXPECT_NEAR(v.x(), 1.75, kTol);
  EXPECT_NEAR(v.y(), 3.5, kTol);
}

TEST(SteeringRatesTest, PureSidewaysAccelerationTurnsEveryWheelAtOneRadianPerSecond) {
  const WheelLayout layout = ThesisRobotLayout();
  std::vector<double> rates(4);
  // x' = 1, y' = 0, x'' = 0, y'' = 1: (1 * 1 - 0 * 0) / 1 = 1
  EXPECT_EQ(SteeringRates(layout, {1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, rates), 0);
  for (double r : rates) EXPECT_NEAR(r, 1.0, kTol);
}

TEST(SteeringRatesTest, MatchesAFiniteDifferenceOfTheHeadings) {
  const WheelLayout layout = ThesisRobotLayout();
  const Twist2 twist{0.8, -0.3, 0.6};
  const Twist2 rate{-0.5, 0.7, 1.1};
  std::vector<double> rates(4);
  ASSERT_EQ(SteeringRates(layout, twist, rate, rates), 0);

  // central difference of the IK angles along twist + tau * rate (previous = current heading,
  // so the setting does not switch inside the stencil)
  const double h = 1e-5;
  const Solution centre = Solve(layout, twist);
  std::vector<double> previous(4);
  for (std::size_t i = 0; i < 4; ++i) previous[i] = centre.commands[i].steer_angle;
  auto angles = [&](double tau) {
    const Twist2 t{twist.vx + tau * rate.vx, twist.vy + tau * rate.vy,
                   twist.omega + tau * rate.omega};
    return Solve(layout, t, previous);
  };
  const Solution plus = angles(h);
  const Solution minus = angles(-h);
  for (std::size_t i = 0; i < 4; ++i) {
    ASSERT_EQ(plus.commands[i].reversed, minus.commands[i].reversed);
    const double difference =
        (plus.commands[i].steer_angle - minus.commands[i].steer_angle) / (2.0 * h);
    EXPECT_NEAR(rates[i], difference, 1e-8) << "wheel " << i;
  }
}

TEST(SteeringRatesTest, WheelOnTheIcrGetsZeroAndIsCounted) {
  const WheelLayout layout = ThesisRobotLayout();
  // rotation about fl moved to the CoG: fl stands still
  const Twist2 twist = TwistAboutCog({0.0, 0.0, 1.0}, layout.positions_B[0]);
  std::vector<double> rates(4, 99.0);
  EXPECT_EQ(SteeringRates(layout, twist, {0.1, 0.2, 0.3}, rates), 1);
  EXPECT_EQ(rates[0], 0.0);
}

}  // namespace
}  // namespace omnisteer
