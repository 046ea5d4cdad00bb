#include "omnisteer/tracking/direction_controller.h"

#include <gtest/gtest.h>

#include <cmath>

#include "omnisteer/core/units.h"
#include "omnisteer/tracking/test/tables.h"

namespace omnisteer {
namespace {

struct Result {
  LocatorOutput location;
  DirectionControllerOutput direction;
};

Result Drive(const DirectionControllerParams& params, const ReferenceTable& table,
             const Pose2& pose, DirectionControllerState* state) {
  LocatorState locator;
  Result r;
  r.location = Step(LocatorParams{}, table, {pose.x, pose.y}, &locator);
  r.direction = Step(params, table, {pose, r.location}, state);
  return r;
}

TEST(DirectionControllerTest, OnThePathHeadingAlongItTheDirectionIsZero) {
  const ReferenceTable table = testing::Straight(0.0, 0.0, 10.0, 0.0, 2.0);
  DirectionControllerState state;
  const Result r = Drive(DirectionControllerParams{}, table, {3.005, 0.0, 0.0}, &state);
  EXPECT_EQ(r.direction.target_direction, 0.0);
  EXPECT_EQ(r.direction.correction, 0.0);
  EXPECT_EQ(r.direction.direction, 0.0);
  // 250 rows of 0.01 m ahead of S1 at x = 3.00
  EXPECT_EQ(r.direction.look_ahead_row, r.location.index + 250);
  EXPECT_NEAR(r.direction.look_ahead_distance, 2.495, 1e-9);
  EXPECT_NEAR(r.direction.look_ahead_point_W.x(), 5.5, 1e-9);
}

TEST(DirectionControllerTest, DirectionIsInTheBodyFrame) {
  const ReferenceTable table = testing::Straight(0.0, 0.0, 10.0, 0.0, 2.0);
  DirectionControllerState state;
  // body yawed 0.3 rad left of the path: the path direction is 0.3 rad to the right in B
  const Result r = Drive(DirectionControllerParams{}, table, {3.005, 0.0, 0.3}, &state);
  EXPECT_NEAR(r.direction.target_direction, -0.3, 1e-12);
}

TEST(DirectionControllerTest, CorrectionSteersBackWithRatioTimesPTimesSe) {
  const ReferenceTable table = testing::Straight(0.0, 0.0, 10.0, 0.0, 2.0);
  const DirectionControllerParams params;
  for (double se : {0.5, -0.5, 0.8}) {  // 2·S_e² stays below the π/2 cap
    DirectionControllerState state;
    const Result r = Drive(params, table, {3.005, se, 0.0}, &state);
    ASSERT_NEAR(r.location.cross_track_error, se, 1e-12);
    // no curve on the path: omega_ratio = 1, ratio = 1; p(|S_e|) = 2·|S_e| (Tab. B.2)
    EXPECT_EQ(r.direction.ratio, 1.0);
    EXPECT_NEAR(r.direction.gain_p, 2.0 * std::abs(se), 1e-15);
    const double size = 2.0 * se * se;
    EXPECT_NEAR(r.direction.correction, se > 0.0 ? -size : size, 1e-12);  // towards the path
    // the look-ahead point is on the path at x = 5.5
    const double alpha = std::atan2(-se, 5.5 - 3.005);
    EXPECT_NEAR(r.direction.target_direction, alpha, 1e-12);
    EXPECT_NEAR(r.direction.direction, alpha + r.direction.correction, 1e-12);
  }
}

TEST(DirectionControllerTest, CorrectionIsCappedAtMaxDirectionCorrection) {
  const ReferenceTable table = testing::Straight(0.0, 0.0, 10.0, 0.0, 2.0);
  DirectionControllerState state;
  // 2·1.5² = 4.5 rad would point backwards
  const Result r = Drive(DirectionControllerParams{}, table, {3.005, -1.5, 0.0}, &state);
  EXPECT_NEAR(r.direction.correction, kPi / 2.0, 1e-15);
}

TEST(DirectionControllerTest, OmegaRatioFromCarAndRobotModeHeldOnStraight) {
  // car mode: ω_b = ω_traj → omega_ratio 1, ratio 1
  const ReferenceTable car = testing::ArcThenLine(0.1, kPi / 2.0, 10.0, 2.0, BodyMode::kCar);
  // robot mode: β = ψ − φ0, so ω_c = dβ/dt = v·κ = 0.2 rad/s → omega_ratio 0, ratio 0.3
  const ReferenceTable robot = testing::ArcThenLine(0.1, kPi / 2.0, 10.0, 2.0, BodyMode::kRobot);
  double ratio = -1.0;
  const std::size_t on_arc = car.user_rows()[0] + 200;
  ASSERT_TRUE(OmegaRatioAt(car, on_arc, &ratio));
  EXPECT_NEAR(ratio, 1.0, 1e-12);
  ASSERT_TRUE(OmegaRatioAt(robot, robot.user_rows()[0] + 200, &ratio));
  EXPECT_NEAR(ratio, 0.0, 1e-9);
  EXPECT_NEAR(BetaRateAt(robot, robot.user_rows()[0] + 200), 0.2, 1e-9);

  // drive robot mode from the arc onto the straight: the value of the curve is held
  DirectionControllerParams params;
  DirectionControllerState state;
  const Vector2 arc_point = testing::RowPoint(robot, robot.user_rows()[0] + 200);
  const Result a = Drive(params, robot, {arc_point.x(), arc_point.y(), 0.0}, &state);
  EXPECT_NEAR(a.direction.omega_ratio, 0.0, 1e-9);
  EXPECT_NEAR(a.direction.ratio, 0.3, 1e-9);
  const Vector2 line_point = testing::RowPoint(robot, robot.user_rows()[1] + 300);
  const Result b = Drive(params, robot, {line_point.x(), line_point.y(), 0.0}, &state);
  ASSERT_EQ(robot.rows()[b.location.index].curvature, 0.0);
  EXPECT_NEAR(b.direction.omega_ratio, 0.0, 1e-9);
  EXPECT_NEAR(b.direction.ratio, 0.3, 1e-9);

  // starting on the straight before a curve takes the curve's value
  DirectionControllerState fresh;
  const ReferenceTable later = [] {
    TrajectorySpec spec;
    spec.form = TrajectoryForm::kPieces;
    spec.body_mode = BodyMode::kRobot;
    spec.start.speed = 2.0;
    PieceSpec line;
    line.kind = PieceSpecKind::kLine;
    line.length = 5.0;
    line.speed = 2.0;
    PieceSpec arc;
    arc.kind = PieceSpecKind::kArc;
    arc.has_curvature = true;
    arc.curvature = 0.1;
    arc.has_angle = true;
    arc.angle = 1.0;
    arc.speed = 2.0;
    spec.pieces = {line, arc};
    return BuildReference(spec);
  }();
  const Result c = Drive(params, later, {1.005, 0.0, 0.0}, &fresh);
  EXPECT_NEAR(c.direction.omega_ratio, 0.0, 1e-9);
}

TEST(DirectionControllerTest, UserPointCapLimitsTheLookAhead) {
  // user points every 1 m at 2 m/s: 100 rows per segment; 250 rows would pass two user points
  const ReferenceTable table = testing::DenseUserPoints(12, 1.0, 2.0);
  ASSERT_EQ(table.user_rows()[3] - table.user_rows()[2], 100u);
  DirectionControllerParams params;
  params.number_of_user_points_ahead = 1;
  params.smooth_user_point_cap = false;
  DirectionControllerState state;
  // robot at x = 2.305 (segment 2, S1 at x = 2.30): at most user point 3 (x = 3) ahead
  const Result r = Drive(params, table, {2.305, 0.0, 0.0}, &state);
  EXPECT_TRUE(r.direction.cap_active);
  EXPECT_EQ(r.direction.look_ahead_row, table.user_rows()[3]);
  EXPECT_NEAR(r.direction.look_ahead_distance, 0.695, 1e-9);
  // two user points allowed: x = 4 is beyond 250 rows from 2.30, so the cap does not bind
  params.number_of_user_points_ahead = 2;
  const Result r2 = Drive(params, table, {2.305, 0.0, 0.0}, &state);
  EXPECT_EQ(r2.direction.look_ahead_row, table.user_rows()[4]);
  params.number_of_user_points_ahead = 3;
  const Result r3 = Drive(params, table, {2.305, 0.0, 0.0}, &state);
  EXPECT_FALSE(r3.direction.cap_active);
  EXPECT_EQ(r3.direction.look_ahead_row, r3.location.index + 250);
}

TEST(DirectionControllerTest, SmoothCapCarriesTheSegmentFractionForward) {
  const ReferenceTable table = testing::DenseUserPoints(12, 1.0, 2.0);
  DirectionControllerParams params;
  params.number_of_user_points_ahead = 1;
  DirectionControllerState state;
  // 30 % of segment 2 travelled: the cap moves 30 rows into segment 3, to x = 3.30
  const Result r = Drive(params, table, {2.305, 0.0, 0.0}, &state);
  EXPECT_EQ(r.direction.look_ahead_row, table.user_rows()[3] + 30);
  EXPECT_NEAR(r.direction.look_ahead_distance, 0.995, 1e-9);
}

TEST(DirectionControllerTest, SmoothCapHasNoJumpsAtUserPoints) {
  const ReferenceTable table = testing::DenseUserPoints(12, 1.0, 2.0);
  for (bool smooth : {false, true}) {
    DirectionControllerParams params;
    params.number_of_user_points_ahead = 1;
    params.smooth_user_point_cap = smooth;
    DirectionControllerState state;
    LocatorState locator;
    std::size_t previous = 0;
    std::size_t largest_jump = 0;
    for (int k = 0; k < 700; ++k) {  // x from 1.005 to 7.995, one row per step
      const Pose2 pose{1.005 + 0.01 * k, 0.0, 0.0};
      const LocatorOutput loc = Step(LocatorParams{}, table, {pose.x, pose.y}, &locator);
      const DirectionControllerOutput out = Step(params, table, {pose, loc}, &state);
      if (k > 0) largest_jump = std::max(largest_jump, out.look_ahead_row - previous);
      previous = out.look_ahead_row;
    }
    // without the remedy the cap jumps a whole segment (100 rows) at each user point; with it
    // the look-ahead row moves by one row per row travelled
    if (smooth) {
      EXPECT_LE(largest_jump, 1u);
    } else {
      EXPECT_EQ(largest_jump, 100u);
    }
  }
}

TEST(DirectionControllerTest, CapRowFormula) {
  const ReferenceTable table = testing::DenseUserPoints(6, 1.0, 2.0);
  const std::vector<std::size_t>& u = table.user_rows();
  EXPECT_EQ(UserPointCapRow(table, u[1] + 50, 2, false), u[3]);
  EXPECT_EQ(UserPointCapRow(table, u[1] + 50, 2, true), u[3] + 50);
  // the goal within N user points: the end of the table
  EXPECT_EQ(UserPointCapRow(table, u[3] + 10, 2, false), table.size() - 1);
  // leading padding (segment −1): the N-th user point is u[N − 1]
  EXPECT_EQ(UserPointCapRow(table, 0, 2, true), u[1]);
}

}  // namespace
}  // namespace omnisteer
