#include "omnisteer/tracking/twist_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "omnisteer/core/units.h"
#include "omnisteer/tracking/test/tables.h"

namespace omnisteer {
namespace {

using testing::kDt;

bool HasProblem(const std::vector<std::string>& problems, const std::string& start) {
  for (const std::string& p : problems) {
    if (p.rfind(start, 0) == 0) return true;
  }
  return false;
}

TEST(TwistControllerTest, DefaultsAreTablesB1AndB2) {
  const TwistControllerParams p;
  EXPECT_EQ(p.speed.max_velocity_deviation_error, 5.0);
  EXPECT_EQ(p.speed.p_v, -0.8);
  EXPECT_EQ(p.speed.k_v, 0.5);
  EXPECT_EQ(p.speed.t_pt1_v, 0.1);
  EXPECT_EQ(p.speed.t_pt2_v, 0.1);
  EXPECT_EQ(p.direction.look_ahead_points, 250);
  EXPECT_EQ(p.direction.number_of_user_points_ahead, 4);
  EXPECT_EQ(p.body_angle.max_phi_error, 0.5);
  EXPECT_EQ(p.body_angle.epsilon, 0.01);
  EXPECT_EQ(p.body_angle.u, 0.65);
  EXPECT_EQ(p.body_angle.t_csim, 0.005);
  EXPECT_EQ(p.direction.p_table.breakpoints, (std::vector<double>{0.0, 2.0}));
  EXPECT_EQ(p.direction.p_table.values, (std::vector<double>{0.0, 4.0}));
  EXPECT_EQ(p.direction.ratio_table.breakpoints, (std::vector<double>{0.0, 1.0}));
  EXPECT_EQ(p.direction.ratio_table.values, (std::vector<double>{0.3, 1.0}));
  EXPECT_TRUE(Validate(p).empty());
}

TEST(TwistControllerTest, OnThePathAtReferenceSpeedTheTwistIsAlongBodyX) {
  const ReferenceTable table = testing::Straight(0.0, 0.0, 20.0, 0.0, 2.0);
  TwistControllerState state;
  const TwistControllerOutput out =
      Step(TwistControllerParams{}, table, {{3.005, 0.0, 0.0}, {2.0, 0.0}, 1.5}, kDt, &state);
  EXPECT_TRUE(IsNear(out.twist_B, Twist2{2.0, 0.0, 0.0}, 1e-12));
  EXPECT_FALSE(out.any_error());
  EXPECT_NEAR(out.location.cross_track_error, 0.0, 1e-15);
}

TEST(TwistControllerTest, CrabModeBodyYawedAgainstThePath) {
  // β = −0.5: the target yaw is ψ − β = 0.5; the body there sees the path 0.5 rad to its right
  const ReferenceTable table = testing::Straight(0.0, 0.0, 20.0, 0.0, 2.0, -0.5, -0.5);
  TwistControllerState state;
  const TwistControllerOutput out =
      Step(TwistControllerParams{}, table, {{3.005, 0.0, 0.5}, {2.0, 0.0}, 1.5}, kDt, &state);
  EXPECT_TRUE(IsNear(out.twist_B, Twist2{2.0 * std::cos(0.5), -2.0 * std::sin(0.5), 0.0}, 1e-12));
  EXPECT_NEAR(out.body_angle.phi_target, 0.5, 1e-12);
}

TEST(TwistControllerTest, SpeedFromLocatedRowOrFromTime) {
  // 1 → 3 m/s over 20 m: t = 2·20/4 = 10 s, a = 0.2 m/s²; at s = 5 m: v = √(1 + 2·0.2·5) = √3
  TrajectorySpec spec;
  spec.waypoints.resize(2);
  spec.waypoints[0].speed = 1.0;
  spec.waypoints[1].position_W = {20.0, 0.0};
  spec.waypoints[1].speed = 3.0;
  const ReferenceTable table = BuildReference(spec);
  TwistControllerParams params;
  params.speed.p_v = 0.0;
  params.speed.reference_lead = 0.0;  // v at the located row itself
  TwistControllerState by_row;
  const TwistControllerOutput a =
      Step(params, table, {{5.0, 0.0, 0.0}, {1.0, 0.0}, 0.0}, kDt, &by_row);
  EXPECT_NEAR(a.speed.target_speed, std::sqrt(3.0), 1e-4);
  params.speed.reference_lead = 0.1;  // default: 0.1 s of table time ahead, v + a·0.1
  TwistControllerState led;
  const TwistControllerOutput a2 =
      Step(params, table, {{5.0, 0.0, 0.0}, {1.0, 0.0}, 0.0}, kDt, &led);
  EXPECT_NEAR(a2.speed.target_speed, std::sqrt(3.0) + 0.2 * 0.1, 1e-4);
  params.speed.reference = SpeedReference::kTime;
  TwistControllerState by_time;
  const TwistControllerOutput b =
      Step(params, table, {{5.0, 0.0, 0.0}, {1.0, 0.0}, 4.0}, kDt, &by_time);
  EXPECT_NEAR(b.speed.target_speed, 1.0 + 0.2 * 4.0, 1e-9);
}

// A point-mass robot that follows its twist exactly, from rest: 0 → 2 m/s over 10 m (10 s,
// a = 0.2 m/s²) then 10 m at 2 m/s to a stop. Returns the time the goal is reached (-1: never).
double DriveFromRest(const TwistControllerParams& params) {
  TrajectorySpec spec;
  spec.waypoints.resize(3);
  spec.waypoints[0].speed = 0.0;
  spec.waypoints[1].position_W = {10.0, 0.0};
  spec.waypoints[1].speed = 2.0;
  spec.waypoints[2].position_W = {20.0, 0.0};
  spec.waypoints[2].speed = 2.0;
  const ReferenceTable table = BuildReference(spec);
  TwistControllerState state;
  Pose2 pose{0.0, 0.0, 0.0};
  Vector2 v_W = Vector2::Zero();
  for (int k = 0; k < 8000; ++k) {
    const TwistControllerOutput out = Step(params, table, {pose, v_W, k * kDt}, kDt, &state);
    const Twist2 t_W = BodyToWorld(out.twist_B, pose.theta);
    v_W = {t_W.vx, t_W.vy};
    pose = {pose.x + kDt * t_W.vx, pose.y + kDt * t_W.vy, pose.theta + kDt * t_W.omega};
    if (out.location.distance_to_goal < 0.05 && v_W.norm() < 0.05) return k * kDt;
  }
  return -1.0;
}

TEST(TwistControllerTest, StartsFromRestWithTheReferenceLead) {
  TwistControllerParams params;
  params.speed.p_v = 0.0;
  params.speed.reference_lead = 0.0;
  // at the located row of a v = 0 start the robot waits for a speed it only gets by moving
  EXPECT_LT(DriveFromRest(params), 0.0);
  params.speed.reference_lead = 0.1;
  const double t_goal = DriveFromRest(params);
  // scheduled 10 s + 5 s; the stop controller's approach k_v·d from 1 m to 0.05 m adds
  // ln(20)/k_v ≈ 6 s at most, the PT1 lags a few tenths
  EXPECT_GT(t_goal, 15.0);
  EXPECT_LT(t_goal, 22.0);
}

TEST(TwistControllerTest, KinematicLoopConvergesToThePath) {
  // a point-mass robot that follows its twist exactly, started 0.3 m right of an S-bend
  const ReferenceTable table = testing::SBend(2.0, 0.0);
  TwistControllerParams params;
  params.direction.look_ahead_points = 100;
  TwistControllerState state;
  Pose2 pose{0.0, -0.3, 0.0};
  Vector2 v_W = Vector2::Zero();
  double worst_late = 0.0;
  TwistControllerOutput out;
  for (int k = 0; k < 8000; ++k) {
    out = Step(params, table, {pose, v_W, k * kDt}, kDt, &state);
    ASSERT_FALSE(out.any_error()) << k;
    const Twist2 t_W = BodyToWorld(out.twist_B, pose.theta);
    v_W = {t_W.vx, t_W.vy};
    pose = {pose.x + kDt * t_W.vx, pose.y + kDt * t_W.vy, pose.theta + kDt * t_W.omega};
    if (k > 1000) worst_late = std::max(worst_late, std::abs(out.location.cross_track_error));
  }
  // the 0.3 m start offset is gone after 5 s; on an arc of radius R a robot aiming at a point
  // L ahead on the path settles inside it where its radius r satisfies r² + L² = R², an offset
  // of R − √(R² − L²) ≈ L²/(2R) = 1²/20 m for L = 100 rows = 1 m; the P correction only
  // reduces that
  EXPECT_LT(worst_late, 1.0 / 20.0);
  EXPECT_LT(std::abs(out.location.distance_to_goal), 0.05);
  EXPECT_LT(out.speed.target_speed, 0.03);
}

TEST(TwistControllerTest, ValidateRejectsEveryBadParameterWithItsKey) {
  TwistControllerParams p;
  p.speed.max_velocity_deviation_error = 0.0;
  p.speed.p_v = std::numeric_limits<double>::quiet_NaN();
  p.speed.k_v = -1.0;
  p.speed.t_pt1_v = 0.0;
  p.speed.t_pt2_v = -0.1;
  p.speed.stop_distance = -1.0;
  p.direction.look_ahead_points = 0;
  p.direction.number_of_user_points_ahead = 0;
  p.direction.p_table.breakpoints = {2.0, 0.0};
  p.direction.ratio_table.values = {0.3, -1.0};
  p.direction.max_direction_correction = 4.0;
  p.body_angle.u = 0.0;
  p.body_angle.epsilon = 0.0;
  p.body_angle.max_phi_error = -0.5;
  p.body_angle.t_csim = 0.0;
  p.locator.backward_window_rows = 0;
  const std::vector<std::string> problems = Validate(p);
  for (const char* key :
       {"controller.max_velocity_deviation_error: found 0 m/s, expected",
        "controller.p_v: found nan", "controller.k_v: found -1 1/s, expected a finite value > 0",
        "controller.t_pt1_v: found 0 s", "controller.t_pt2_v: found -0.1",
        "controller.stop_distance: found -1",
        "controller.look_ahead_points: found 0, expected an integer ≥ 1",
        "controller.number_of_user_points_ahead: found 0",
        "controller.p_table.breakpoints[1]: found 0 after 2, expected strictly increasing",
        "controller.ratio_table.values[1]: found -1, expected ratio ≥ 0",
        "controller.max_direction_correction: found 4", "controller.u: found 0",
        "controller.epsilon: found 0", "controller.max_phi_error: found -0.5",
        "controller.t_csim: found 0", "controller.backward_window_rows: found 0"}) {
    EXPECT_TRUE(HasProblem(problems, key)) << key;
  }
  EXPECT_EQ(problems.size(), 16u);
}

TEST(TwistControllerTest, EmptyTableGivesZeroTwistAndAFlag) {
  TwistControllerState state;
  const TwistControllerOutput out = Step(TwistControllerParams{}, ReferenceTable{},
                                         {{0.0, 0.0, 0.0}, {0.0, 0.0}, 0.0}, kDt, &state);
  EXPECT_TRUE(out.table_invalid);
  EXPECT_TRUE(out.any_error());
  EXPECT_TRUE(IsNear(out.twist_B, Twist2{}, 0.0));
}

}  // namespace
}  // namespace omnisteer
