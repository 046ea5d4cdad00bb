#include "omnisteer/tracking/speed_controller.h"

#include <gtest/gtest.h>

#include <cmath>

#include "omnisteer/tracking/test/tables.h"

namespace omnisteer {
namespace {

using testing::kDt;

TEST(SpeedControllerTest, Eq421AtSteadyStateWithThesisGain) {
  SpeedControllerParams params;  // p_v = −0.8
  SpeedControllerState state;
  SpeedControllerOutput out;
  for (int k = 0; k < 500; ++k) out = Step(params, {2.0, 1.5, 100.0}, kDt, &state);
  // 2 − (−0.8)·(2 − 1.5) = 2.4
  EXPECT_NEAR(out.target_speed, 2.4, 1e-12);
  EXPECT_NEAR(out.reference_filtered, 2.0, 1e-12);
  EXPECT_NEAR(out.measured_filtered, 1.5, 1e-12);
  EXPECT_FALSE(out.stopping);
  EXPECT_FALSE(out.deviation_error);
}

TEST(SpeedControllerTest, PositiveGainPullsTowardsMeasuredSpeed) {
  SpeedControllerParams params;
  params.p_v = 0.25;
  SpeedControllerState state;
  const SpeedControllerOutput out = Step(params, {3.0, 1.0, 100.0}, kDt, &state);
  EXPECT_NEAR(out.target_speed, 3.0 - 0.25 * 2.0, 1e-12);
}

TEST(SpeedControllerTest, FiltersFollowThePt1StepResponse) {
  SpeedControllerParams params;
  SpeedControllerState state;
  (void)Step(params, {2.0, 2.0, 100.0}, kDt, &state);
  // v(t) steps to 3 m/s: after n steps v_f = 3 − e^{−n·Δt/T}, T = 0.1 s
  SpeedControllerOutput out;
  for (int n = 1; n <= 20; ++n) out = Step(params, {3.0, 2.0, 100.0}, kDt, &state);
  const double v_f = 3.0 - std::exp(-20.0 * kDt / 0.1);
  EXPECT_NEAR(out.reference_filtered, v_f, 1e-12);
  EXPECT_NEAR(out.target_speed, v_f + 0.8 * (v_f - 2.0), 1e-12);
}

TEST(SpeedControllerTest, StopControllerIsKvTimesDistanceCappedAtReference) {
  SpeedControllerParams params;  // k_v = 0.5, stop_distance = 1 m
  {
    SpeedControllerState state;
    const SpeedControllerOutput out = Step(params, {2.0, 2.0, 0.6}, kDt, &state);
    EXPECT_TRUE(out.stopping);
    EXPECT_NEAR(out.target_speed, 0.3, 1e-15);  // 0.5 · 0.6
  }
  {
    SpeedControllerState state;  // 0.5 · 0.9 = 0.45 > v(t) = 0.4
    EXPECT_NEAR(Step(params, {0.4, 0.1, 0.9}, kDt, &state).target_speed, 0.4, 1e-15);
  }
  {
    SpeedControllerState state;  // past the goal
    EXPECT_EQ(Step(params, {0.4, 0.4, -0.2}, kDt, &state).target_speed, 0.0);
  }
  {
    SpeedControllerState state;  // farther than stop_distance: eq. 4.21
    const SpeedControllerOutput out = Step(params, {0.4, 0.4, 1.2}, kDt, &state);
    EXPECT_FALSE(out.stopping);
    EXPECT_NEAR(out.target_speed, 0.4, 1e-15);
  }
  params.stop_controller = false;
  SpeedControllerState state;
  EXPECT_NEAR(Step(params, {2.0, 2.0, 0.1}, kDt, &state).target_speed, 2.0, 1e-15);
}

TEST(SpeedControllerTest, StopHandOverFallsAtMostAtTheStopDeceleration) {
  SpeedControllerParams params;  // k_v = 0.5, stop_distance = 1 m, 3 m/s²
  SpeedControllerState state;
  // cruising at v(t) = 2 m/s (filters settled), then within 1 m of the goal
  for (int i = 0; i < 400; ++i) (void)Step(params, {2.0, 2.0, 5.0}, kDt, &state);
  ASSERT_NEAR(state.previous_target, 2.0, 1e-9);
  double previous = state.previous_target;
  double d = 0.99;
  for (int i = 0; i < 200; ++i) {
    const SpeedControllerOutput out = Step(params, {2.0, 2.0, d}, kDt, &state);
    EXPECT_TRUE(out.stopping);
    // never faster than 3 m/s² and never above eq. 4.22's value once that is reached
    EXPECT_GE(out.target_speed, previous - 3.0 * kDt - 1e-12);
    EXPECT_LE(out.target_speed, previous + 1e-12);
    previous = out.target_speed;
    d -= out.target_speed * kDt;
  }
  // 1 s later the ramp (2 − 3·t) has met k_v·d: the law of eq. 4.22 holds again
  EXPECT_NEAR(previous, 0.5 * (d + previous * kDt), 0.02);
}

TEST(SpeedControllerTest, DeviationFlagAndNoReverse) {
  SpeedControllerParams params;  // bound 5 m/s
  SpeedControllerState state;
  EXPECT_TRUE(Step(params, {10.0, 4.9, 100.0}, kDt, &state).deviation_error);
  SpeedControllerState slow;
  EXPECT_FALSE(Step(params, {10.0, 5.1, 100.0}, kDt, &slow).deviation_error);
  // far too fast: 1 + 0.8·(1 − 4) < 0 is clamped to a standstill target
  SpeedControllerState fast;
  EXPECT_EQ(Step(params, {1.0, 4.0, 100.0}, kDt, &fast).target_speed, 0.0);
}

}  // namespace
}  // namespace omnisteer
