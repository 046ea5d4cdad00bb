#include "omnisteer/tracking/body_angle_controller.h"

#include <gtest/gtest.h>

#include <cmath>

#include "omnisteer/core/units.h"
#include "omnisteer/geometry/pose.h"
#include "omnisteer/tracking/test/tables.h"

namespace omnisteer {
namespace {

using testing::kDt;

BodyAngleControllerOutput Once(const BodyAngleControllerParams& params, const ReferenceTable& table,
                               const Vector2& p, double yaw) {
  LocatorState locator;
  BodyAngleControllerState state;
  const LocatorOutput loc = Step(LocatorParams{}, table, p, &locator);
  return Step(params, table, {yaw, loc}, kDt, &state);
}

TEST(BodyAngleControllerTest, GeometricTargetIsPsiMinusBeta) {
  // ψ = atan2(8, 6), β = 0.2 throughout
  const ReferenceTable table = testing::Straight(0.0, 0.0, 6.0, 8.0, 2.0, 0.2, 0.2);
  const BodyAngleControllerOutput out =
      Once(BodyAngleControllerParams{}, table, {0.6 * 4.0, 0.8 * 4.0}, 0.0);
  EXPECT_NEAR(out.psi, std::atan2(8.0, 6.0), 1e-12);
  EXPECT_NEAR(out.beta, 0.2, 1e-12);
  EXPECT_NEAR(out.phi_target, std::atan2(8.0, 6.0) - 0.2, 1e-12);
}

TEST(BodyAngleControllerTest, GeometricTargetInterpolatesBeta) {
  // β from 0 to 0.5 linearly in time at constant speed: 0.25 half way (s = 5 m)
  const ReferenceTable table = testing::Straight(0.0, 0.0, 10.0, 0.0, 2.0, 0.0, 0.5);
  const BodyAngleControllerOutput out = Once(BodyAngleControllerParams{}, table, {5.0, 0.1}, 0.0);
  EXPECT_NEAR(out.beta, 0.25, 1e-9);
  EXPECT_NEAR(out.phi_target, -0.25, 1e-9);
  // ω_c = Δβ/Δt = 0.5 / 5 s (eq. 4.30)
  EXPECT_NEAR(out.omega_c, 0.1, 1e-12);
}

TEST(BodyAngleControllerTest, SlidingModeOutputByHand) {
  // U·e/(|e| + ε) with U = 0.65, ε = 0.01
  EXPECT_NEAR(SlidingModeRate(0.65, 0.01, 0.1), 0.065 / 0.11, 1e-15);
  EXPECT_NEAR(SlidingModeRate(0.65, 0.01, -0.02), -0.013 / 0.03, 1e-15);
  EXPECT_EQ(SlidingModeRate(0.65, 0.01, 0.0), 0.0);
  // through the block: first step, both filters start at their inputs, e = φ_target − φ
  const ReferenceTable table = testing::Straight(0.0, 0.0, 10.0, 0.0, 2.0);
  const BodyAngleControllerOutput out =
      Once(BodyAngleControllerParams{}, table, {2.005, 0.0}, -0.1);
  EXPECT_NEAR(out.error, 0.1, 1e-15);
  EXPECT_NEAR(out.omega_b, 0.065 / 0.11, 1e-15);
  EXPECT_FALSE(out.error_flag);
  EXPECT_TRUE(Once(BodyAngleControllerParams{}, table, {2.005, 0.0}, 0.6).error_flag);
}

TEST(BodyAngleControllerTest, TargetIsUnwrappedAcrossPi) {
  // path heading −x: ψ = π; measured yaw just below −π wraps, the error must stay small
  const ReferenceTable table = testing::Straight(0.0, 0.0, -10.0, 0.0, 2.0);
  const BodyAngleControllerOutput out =
      Once(BodyAngleControllerParams{}, table, {-2.005, 0.0}, -kPi + 0.05);
  EXPECT_NEAR(out.error, -0.05, 1e-12);
}

// the robot exactly on the R = 10 m arc at 2 m/s, sampled half a row into each chord, where
// the chord direction equals the tangent: ψ(t) = v·κ·t exactly
Vector2 OnArc(double t) {
  const double theta = 0.2 * t;
  return {10.0 * std::sin(theta), 10.0 - 10.0 * std::cos(theta)};
}

TEST(BodyAngleControllerTest, IntegratedTargetMatchesGeometricOnArcAtConstantBeta) {
  const ReferenceTable table = testing::ArcThenLine(0.1, 3.0 * kPi / 2.0, 5.0, 2.0);
  BodyAngleControllerParams geometric, integrated;
  integrated.target = BodyAngleTarget::kIntegrated;
  LocatorState loc_g, loc_i;
  BodyAngleControllerState st_g, st_i;
  double worst = 0.0;
  for (int k = 0; k < 4000; ++k) {  // 20 s of the 23.6 s arc
    const double t = (k + 0.5) * kDt;
    const Vector2 p = OnArc(t);
    const double yaw = 0.2 * t;
    const BodyAngleControllerOutput g =
        Step(geometric, table, {yaw, Step(LocatorParams{}, table, p, &loc_g)}, kDt, &st_g);
    const BodyAngleControllerOutput i =
        Step(integrated, table, {yaw, Step(LocatorParams{}, table, p, &loc_i)}, kDt, &st_i);
    ASSERT_NEAR(g.phi_target, 0.2 * t, 1e-9) << k;
    worst = std::max(worst, std::abs(i.phi_target - g.phi_target));
  }
  // the integral starts at the measured yaw 0.2·Δt/2 and adds Δt·v·κ per step
  EXPECT_LT(worst, 1e-9);
}

TEST(BodyAngleControllerTest, ClosedLoopSettlesInTheBoundaryLayer) {
  // φ' = ω_b against a target turning at ω = v·κ = 0.2 rad/s: U·e/(|e| + ε) = ω gives
  // e = ε·ω/(U − ω) = 0.01·0.2/0.45
  const ReferenceTable table = testing::ArcThenLine(0.1, 3.0 * kPi / 2.0, 5.0, 2.0);
  BodyAngleControllerParams params;
  params.target = BodyAngleTarget::kIntegrated;
  params.feed_forward = false;  // the thesis's law
  LocatorState locator;
  BodyAngleControllerState state;
  double yaw = -0.3;  // start 0.3 rad off
  BodyAngleControllerOutput out;
  bool flagged = false;
  for (int k = 0; k < 2000; ++k) {
    const double t = (k + 0.5) * kDt;
    out = Step(params, table, {yaw, Step(LocatorParams{}, table, OnArc(t), &locator)}, kDt, &state);
    if (k == 0) {
      // the integrated target starts at the measured yaw: restart it from the path
      state.phi_target = 0.2 * t;
      state.target_filter = {};
    }
    flagged = flagged || out.error_flag;
    yaw = WrapToPi(yaw + kDt * out.omega_b);
  }
  const double e_ss = 0.01 * 0.2 / (0.65 - 0.2);
  EXPECT_NEAR(out.error, e_ss, 1e-9);
  EXPECT_NEAR(out.omega_b, 0.2, 1e-9);
  EXPECT_FALSE(flagged);  // 0.3 rad < max_phi_error
}

TEST(BodyAngleControllerTest, FeedForwardRemovesTheLagOfATurningTarget) {
  // the same loop with ω_b = (ω_traj − ω_c) + U·e/(|e| + ε): the target's 0.2 rad/s come from
  // the feed-forward, so the error settles at 0, with ε = 0.1 where the plain law lags by
  // ε·ω/(U − ω) = 0.044 rad
  const ReferenceTable table = testing::ArcThenLine(0.1, 3.0 * kPi / 2.0, 5.0, 2.0);
  for (const bool feed_forward : {false, true}) {
    BodyAngleControllerParams params;
    params.target = BodyAngleTarget::kIntegrated;
    params.epsilon = 0.1;
    params.feed_forward = feed_forward;
    LocatorState locator;
    BodyAngleControllerState state;
    double yaw = -0.3;
    BodyAngleControllerOutput out;
    for (int k = 0; k < 2000; ++k) {
      const double t = (k + 0.5) * kDt;
      out =
          Step(params, table, {yaw, Step(LocatorParams{}, table, OnArc(t), &locator)}, kDt, &state);
      if (k == 0) {
        state.phi_target = 0.2 * t;
        state.target_filter = {};
      }
      yaw = WrapToPi(yaw + kDt * out.omega_b);
    }
    EXPECT_NEAR(out.omega_trajectory - out.omega_c, 0.2, 1e-9);
    EXPECT_NEAR(out.error, feed_forward ? 0.0 : 0.1 * 0.2 / (0.65 - 0.2), 1e-6) << feed_forward;
    EXPECT_NEAR(out.omega_b, 0.2, 1e-6) << feed_forward;
  }
}

}  // namespace
}  // namespace omnisteer
