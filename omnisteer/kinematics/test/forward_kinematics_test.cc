#include "omnisteer/kinematics/forward_kinematics.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "omnisteer/kinematics/inverse_kinematics.h"

namespace omnisteer {
namespace {

constexpr double kRoundoff = 1e-12;

// square layout with wheels at (+-0.5, +-0.5), order fl, fr, rl, rr
WheelLayout Square() {
  WheelLayout layout;
  layout.positions_B = {{0.5, 0.5}, {0.5, -0.5}, {-0.5, 0.5}, {-0.5, -0.5}};
  layout.names = {"fl", "fr", "rl", "rr"};
  return layout;
}

// eight wheels on a circle of radius 0.6 m, with full +-180 deg steering
WheelLayout Octagon() {
  WheelLayout layout;
  for (int i = 0; i < 8; ++i) {
    layout.positions_B.push_back(0.6 * UnitVector(kPi / 4.0 * i + 0.1));
    layout.names.push_back("w" + std::to_string(i));
  }
  layout.min_steer_angle = -kPi;
  layout.max_steer_angle = kPi;
  return layout;
}

struct Measurement {
  std::vector<double> angles;
  std::vector<double> speeds;
};

Measurement FromInverse(const WheelLayout& layout, const Twist2& twist, double previous = 0.0) {
  const std::size_t n = layout.positions_B.size();
  std::vector<WheelCommand> commands(n);
  const std::vector<double> prev(n, previous);
  InverseKinematics(layout, twist, prev, commands);
  Measurement m;
  for (const WheelCommand& c : commands) {
    m.angles.push_back(c.steer_angle);
    m.speeds.push_back(c.speed);
  }
  return m;
}

TEST(ForwardKinematicsTest, StraightDriveFromMeasurements) {
  const std::vector<double> angles(4, 0.0), speeds(4, 1.25);
  const ForwardKinematicsResult r = ForwardKinematics(ThesisRobotLayout(), angles, speeds);
  EXPECT_TRUE(r.well_posed);
  EXPECT_NEAR(r.twist_B.vx, 1.25, kRoundoff);
  EXPECT_NEAR(r.twist_B.vy, 0.0, kRoundoff);
  EXPECT_NEAR(r.twist_B.omega, 0.0, kRoundoff);
  EXPECT_NEAR(r.residual_rms, 0.0, kRoundoff);
}

TEST(ForwardKinematicsTest, ForwardOfInverseReturnsTheTwist) {
  const WheelLayout robot = ThesisRobotLayout();
  const WheelLayout octagon = Octagon();
  // includes spins and turns where wheels flip and reverse
  const std::array<Twist2, 7> twists{{{1.0, 0.0, 0.0},
                                      {0.0, 1.0, 0.0},
                                      {0.3, -0.7, 0.9},
                                      {-1.0, 0.2, -2.0},
                                      {0.0, 0.0, 1.5},
                                      {2.0, 1.0, 0.3},
                                      {-0.4, -1.1, 0.05}}};
  for (const WheelLayout* layout : {&robot, &octagon}) {
    for (const Twist2& twist : twists) {
      for (double previous : {0.0, 2.0, -2.0}) {
        const Measurement m = FromInverse(*layout, twist, previous);
        const ForwardKinematicsResult r = ForwardKinematics(*layout, m.angles, m.speeds);
        EXPECT_TRUE(r.well_posed);
        EXPECT_TRUE(IsNear(r.twist_B, twist, kRoundoff))
            << twist.vx << " " << twist.vy << " " << twist.omega << " -> " << r.twist_B.vx << " "
            << r.twist_B.vy << " " << r.twist_B.omega;
        EXPECT_NEAR(r.residual_rms, 0.0, kRoundoff);
      }
    }
  }
}

TEST(ForwardKinematicsTest, InconsistentAnglesLeaveAResidual) {
  // square layout, fl at 90 deg, the others at 0, all at 1 m/s: w = (0, 1), (1, 0), (1, 0), (1, 0)
  // normal equations about the centroid (0, 0): v = mean w = (0.75, 0.25),
  // omega = sum r_i x w_i / sum |r_i|^2 = (0.5 + 0.5 - 0.5 + 0.5) / 2 = 0.5
  // residuals: fl (0.5, -0.5), fr (0, 0.5), rl (-0.5, 0), rr (0, 0): sum of squares 1, 8 rows
  const std::vector<double> angles{kPi / 2.0, 0.0, 0.0, 0.0}, speeds(4, 1.0);
  const ForwardKinematicsResult r = ForwardKinematics(Square(), angles, speeds);
  EXPECT_TRUE(r.well_posed);
  EXPECT_NEAR(r.twist_B.vx, 0.75, kRoundoff);
  EXPECT_NEAR(r.twist_B.vy, 0.25, kRoundoff);
  EXPECT_NEAR(r.twist_B.omega, 0.5, kRoundoff);
  EXPECT_NEAR(r.residual_rms, std::sqrt(1.0 / 8.0), kRoundoff);
}

TEST(ForwardKinematicsTest, OffCentreLayoutRefersTheTwistToTheCog) {
  // two wheels at x = 1, y = +-0.5 spinning the body about the CoG at omega = 2:
  // w = omega (-y, x) = (-1, 2) and (1, 2)
  WheelLayout layout;
  layout.positions_B = {{1.0, 0.5}, {1.0, -0.5}};
  layout.names = {"l", "r"};
  const std::vector<double> angles{std::atan2(2.0, -1.0), std::atan2(2.0, 1.0)};
  const std::vector<double> speeds(2, std::sqrt(5.0));
  const ForwardKinematicsResult r = ForwardKinematics(layout, angles, speeds);
  EXPECT_TRUE(r.well_posed);
  EXPECT_NEAR(r.twist_B.vx, 0.0, kRoundoff);
  EXPECT_NEAR(r.twist_B.vy, 0.0, kRoundoff);
  EXPECT_NEAR(r.twist_B.omega, 2.0, kRoundoff);
  EXPECT_NEAR(r.residual_rms, 0.0, kRoundoff);
}

TEST(ForwardKinematicsTest, CoincidentWheelsAreNotWellPosed) {
  WheelLayout layout;
  layout.positions_B = {{0.3, 0.2}, {0.3, 0.2}};
  layout.names = {"a", "b"};
  const std::vector<double> angles(2, 0.0), speeds(2, 1.0);
  const ForwardKinematicsResult r = ForwardKinematics(layout, angles, speeds);
  EXPECT_FALSE(r.well_posed);
  EXPECT_NEAR(r.twist_B.vx, 1.0, kRoundoff);
  EXPECT_EQ(r.twist_B.omega, 0.0);
}

TEST(MobilityTest, ConstraintMatrixRowsFollowEquation2_10) {
  const WheelLayout layout = ThesisRobotLayout();
  const std::vector<double> angles{kPi / 2.0, 0.0, kPi, -kPi / 4.0};
  std::vector<double> c1(12);
  ConstraintMatrix(layout, angles, c1);
  const double h = std::sqrt(0.5);
  // fl at 90 deg: (-1, 0, y) ; fr at 0: (0, 1, x) ; rl at 180: (0, -1, -x) ;
  // rr at -45 deg: (h, h, h x - h y)
  const std::array<double, 12> expected{-1.0, 0.0,  0.5,    0.0, 1.0, 0.5021,
                                        0.0,  -1.0, 0.4979, h,   h,   h * (-0.4979 + 0.5)};
  for (std::size_t k = 0; k < 12; ++k) EXPECT_NEAR(c1[k], expected[k], kRoundoff) << k;
}

TEST(MobilityTest, RegularConfigurationHasRankTwoAndTheIcr) {
  const WheelLayout layout = ThesisRobotLayout();
  // wheels perpendicular to the lines to the ICR (0, 2): heading of (2 - y, x) rotated,
  // i.e. atan2(x, 2 - y) for a left turn
  std::vector<double> angles;
  for (const Vector2& r : layout.positions_B) angles.push_back(std::atan2(r.x(), 2.0 - r.y()));
  const MobilityResult m = AnalyseMobility(layout, angles);
  EXPECT_EQ(m.rank, 2);
  EXPECT_EQ(m.degree_of_mobility, 1);
  EXPECT_EQ(m.degree_of_steerability, 2);
  EXPECT_TRUE(m.has_icr);
  EXPECT_FALSE(m.translation_only);
  EXPECT_NEAR(m.icr_B.x(), 0.0, kRoundoff);
  EXPECT_NEAR(m.icr_B.y(), 2.0, kRoundoff);
  // rl (-0.4979, 0.5) is nearer to (0, 2) than fl (0.5021, 0.5)
  EXPECT_EQ(m.nearest_wheel, 2);
  EXPECT_NEAR(m.icr_to_wheel_distance, std::hypot(0.4979, 1.5), kRoundoff);
  EXPECT_FALSE(m.singular);
  EXPECT_NEAR(m.smallest_singular_value, 0.0, kRoundoff);
}

TEST(MobilityTest, FlippedWheelsDoNotChangeTheIcr) {
  const WheelLayout layout = ThesisRobotLayout();
  std::vector<double> angles;
  for (const Vector2& r : layout.positions_B) angles.push_back(std::atan2(r.x(), 2.0 - r.y()));
  angles[0] -= kPi;  // fl reversed
  const MobilityResult m = AnalyseMobility(layout, angles);
  EXPECT_EQ(m.rank, 2);
  EXPECT_NEAR(m.icr_B.y(), 2.0, kRoundoff);
}

TEST(MobilityTest, ParallelWheelsTranslate) {
  const std::vector<double> angles(4, 0.3);
  const MobilityResult m = AnalyseMobility(ThesisRobotLayout(), angles);
  EXPECT_EQ(m.rank, 2);
  EXPECT_TRUE(m.translation_only);
  EXPECT_FALSE(m.has_icr);
  EXPECT_EQ(m.nearest_wheel, -1);
  EXPECT_FALSE(m.singular);
}

TEST(MobilityTest, InconsistentAnglesHaveRankThree) {
  // fr, rl, rr at 0 give rows (0, 1, x_i), spanning a plane; fl at 0.3 has a first entry
  // -sin 0.3 != 0 and leaves that plane: no slip-free motion
  const std::vector<double> angles{0.3, 0.0, 0.0, 0.0};
  const MobilityResult m = AnalyseMobility(ThesisRobotLayout(), angles);
  EXPECT_EQ(m.rank, 3);
  EXPECT_EQ(m.degree_of_mobility, 0);
  EXPECT_FALSE(m.has_icr);
  EXPECT_FALSE(m.translation_only);
  EXPECT_FALSE(m.singular);
  EXPECT_GT(m.smallest_singular_value, 1e-3);
}

TEST(MobilityTest, TwoWheelsWithTheIcrOnTheirAxisLineLoseRank) {
  // wheels at (0, +-0.5) rolling along x: both rows (0, 1, 0), the ICR may be anywhere on the
  // y-axis (differential drive): rank 1, delta_m = 2 (section 2.2.2, fig. 2.13)
  WheelLayout layout;
  layout.positions_B = {{0.0, 0.5}, {0.0, -0.5}};
  layout.names = {"l", "r"};
  const std::vector<double> angles{0.0, 0.0};
  const MobilityResult m = AnalyseMobility(layout, angles);
  EXPECT_EQ(m.rank, 1);
  EXPECT_EQ(m.degree_of_mobility, 2);
  EXPECT_EQ(m.degree_of_steerability, 1);
  EXPECT_FALSE(m.has_icr);
  EXPECT_TRUE(m.singular);
  EXPECT_NEAR(m.singular_values[0], std::sqrt(2.0), kRoundoff);
  EXPECT_NEAR(m.singular_values[1], 0.0, kRoundoff);
}

TEST(MobilityTest, TwoWheelsOffTheirAxisLineKeepRankTwo) {
  // both at 0.4 rad: rows (-s, c, 0.5 s) and (-s, c, -0.5 s) are independent; their null
  // vector has omega = 0
  WheelLayout layout;
  layout.positions_B = {{0.0, 0.5}, {0.0, -0.5}};
  layout.names = {"l", "r"};
  const std::vector<double> angles{0.4, 0.4};
  const MobilityResult m = AnalyseMobility(layout, angles);
  EXPECT_EQ(m.rank, 2);
  EXPECT_TRUE(m.translation_only);
  EXPECT_FALSE(m.singular);
}

TEST(MobilityTest, IcrAtAWheelCentreIsSingular) {
  const WheelLayout layout = ThesisRobotLayout();
  // rotation about fl: fl's angle is free, the others perpendicular to their arm from fl:
  // fr arm (0, -1) -> 0, rl arm (-1, 0) -> 90 deg, rr arm (-1, -1) -> -45 deg
  const std::vector<double> angles{0.3, 0.0, kPi / 2.0, -kPi / 4.0};
  const MobilityResult m = AnalyseMobility(layout, angles);
  EXPECT_EQ(m.rank, 2);
  EXPECT_TRUE(m.has_icr);
  EXPECT_NEAR(m.icr_B.x(), 0.5021, kRoundoff);
  EXPECT_NEAR(m.icr_B.y(), 0.5, kRoundoff);
  EXPECT_EQ(m.nearest_wheel, 0);
  EXPECT_NEAR(m.icr_to_wheel_distance, 0.0, kRoundoff);
  EXPECT_TRUE(m.singular);
}

TEST(MobilityTest, IcrJustOutsideTheSingularDistanceIsRegular) {
  const WheelLayout layout = ThesisRobotLayout();
  // ICR at (0.5021, 0.5 + 0.1): 0.1 m from fl
  const Vector2 icr{0.5021, 0.6};
  std::vector<double> angles;
  for (const Vector2& r : layout.positions_B) {
    const Vector2 arm = r - icr;
    angles.push_back(std::atan2(arm.x(), -arm.y()));
  }
  EXPECT_FALSE(AnalyseMobility(layout, angles, 0.05).singular);
  EXPECT_TRUE(AnalyseMobility(layout, angles, 0.15).singular);
}

TEST(MobilityTest, TwistIcrIsWhereTheVelocityVanishes) {
  Vector2 icr;
  ASSERT_TRUE(TwistIcr({1.0, 0.0, 0.5}, &icr));
  EXPECT_NEAR(icr.x(), 0.0, kRoundoff);
  EXPECT_NEAR(icr.y(), 2.0, kRoundoff);
  ASSERT_TRUE(TwistIcr({0.0, 1.0, -0.5}, &icr));
  EXPECT_NEAR(icr.x(), 2.0, kRoundoff);
  EXPECT_NEAR(icr.y(), 0.0, kRoundoff);
  EXPECT_FALSE(TwistIcr({1.0, 0.0, 0.0}, &icr));
  EXPECT_FALSE(TwistIcr({0.0, 0.0, 0.0}, &icr));
}

}  // namespace
}  // namespace omnisteer
