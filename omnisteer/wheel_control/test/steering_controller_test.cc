// Steering-angle control: the law of eq. 4.39–4.41 by hand, the boundary layer, saturation with
// anti-windup, and super-twisting convergence on J·δ̈ = M − M_r with the observer in the loop.

#include "omnisteer/wheel_control/steering_controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "omnisteer/wheel_control/steering_observer.h"
#include "omnisteer/wheel_control/test/robot_constants.h"
#include "omnisteer/core/pt1.h"
#include "omnisteer/core/units.h"

namespace omnisteer {
namespace {

using test::kControllerPeriod;
using test::kSteerInertia;

TEST(SteeringControllerTest, DefaultsAreTableB3) {
  const SteeringControllerParams p;
  EXPECT_EQ(p.inertia, 3.2674);
  EXPECT_EQ(p.U_s, 0.409);
  EXPECT_EQ(p.p, 1.0);
  EXPECT_EQ(p.epsilon, 0.01);
  EXPECT_EQ(p.max_torque, 60.0);
  EXPECT_EQ(p.min_torque, -60.0);
  EXPECT_NEAR(p.max_angle_error, DegToRad(30.0), 1e-15);
  EXPECT_TRUE(Validate(p).empty());
}

TEST(SteeringControllerTest, TorqueIsTheSuperTwistingLawPlusTheRestoringTorque) {
  const SteeringControllerParams params;
  SteeringControllerState state{0.2};
  const SteeringControllerInput in{0.3, 0.1, 0.25, 0.4, 1.5};
  const SteeringControllerOutput out = Step(params, in, kControllerPeriod, &state);
  // e = 0.05, ė = −0.3, σ = p·e + ė = −0.25 (eq. 4.39–4.40)
  const double sigma = -0.25;
  const double s = sigma / (0.25 + 0.01);
  const double lambda = std::sqrt(0.409), w = 1.1 * 0.409;                    // eq. B.12–B.13
  const double m_res = kSteerInertia * (lambda * s * std::sqrt(0.25) + 0.2);  // eq. 4.41
  EXPECT_NEAR(out.angle_error, 0.05, 1e-15);
  EXPECT_NEAR(out.sigma, sigma, 1e-15);
  EXPECT_NEAR(out.resultant_torque, m_res, 1e-12);
  EXPECT_NEAR(out.torque, m_res + 1.5, 1e-12);
  EXPECT_FALSE(out.saturated);
  EXPECT_FALSE(out.angle_error_exceeded);
  // z ← z + h·W·s(σ), after the torque was formed from the old z
  EXPECT_NEAR(state.integral, 0.2 + kControllerPeriod * w * s, 1e-15);
}

TEST(SteeringControllerTest, SmoothSignIsTheBoundaryLayerApproximation) {
  for (const double eps : {0.01, 0.5}) {
    for (const double sigma : {-3.0, -0.02, -1e-5, 0.0, 1e-7, 0.004, 2.5}) {
      EXPECT_NEAR(SmoothSign(sigma, eps), sigma / (std::fabs(sigma) + eps), 1e-16);
    }
  }
  // odd, bounded by 1, → sgn(σ) for |σ| ≫ ε
  EXPECT_EQ(SmoothSign(-0.3, 0.01), -SmoothSign(0.3, 0.01));
  EXPECT_LT(std::fabs(SmoothSign(1e6, 0.01)), 1.0);
  EXPECT_NEAR(SmoothSign(1e3, 0.01), 1.0, 1e-5 + 1e-12);
}

TEST(SteeringControllerTest, InsideTheBoundaryLayerTheLawIsLinear) {
  const SteeringControllerParams params;  // ε = 0.01
  const double w = 1.1 * params.U_s, lambda = std::sqrt(params.U_s);
  for (const double sigma : {1e-6, -2e-6, 4e-6}) {
    SteeringControllerState state;
    // σ = p·e with ė = 0
    const SteeringControllerOutput out =
        Step(params, {sigma, 0.0, 0.0, 0.0, 0.0}, kControllerPeriod, &state);
    // integral action ż = (W/ε)·σ to relative order |σ|/ε
    const double linear = kControllerPeriod * w * sigma / params.epsilon;
    EXPECT_NEAR(state.integral, linear, std::fabs(linear) * std::fabs(sigma) / params.epsilon);
    // the root term λ·σ·√|σ|/(|σ| + ε) is of order |σ|^{3/2}: negligible against J·(W/ε)·σ
    EXPECT_LE(std::fabs(out.resultant_torque),
              kSteerInertia * lambda * std::pow(std::fabs(sigma), 1.5) / params.epsilon + 1e-18);
  }
  // and outside it the sign is saturated: the torque is J·λ·√|σ| to relative ε/|σ|
  SteeringControllerState state;
  const SteeringControllerOutput big =
      Step(params, {4.0, 0.0, 0.0, 0.0, 0.0}, kControllerPeriod, &state);
  EXPECT_NEAR(big.resultant_torque, kSteerInertia * lambda * 2.0,
              kSteerInertia * lambda * 2.0 * 0.01 / 4.0);
}

TEST(SteeringControllerTest, SaturatesAtSixtyNewtonMetresAndFreezesTheIntegral) {
  const SteeringControllerParams params;
  SteeringControllerState state{0.5};
  // a restoring torque beyond the limit: the command saturates, σ > 0 would wind z up
  SteeringControllerOutput out =
      Step(params, {0.1, 0.0, 0.0, 0.0, 80.0}, kControllerPeriod, &state);
  EXPECT_EQ(out.torque, 60.0);
  EXPECT_TRUE(out.saturated);
  EXPECT_TRUE(out.integral_frozen);
  EXPECT_EQ(state.integral, 0.5);
  // at the lower limit with σ > 0 the integral unwinds (it moves out of the limit)
  out = Step(params, {0.1, 0.0, 0.0, 0.0, -80.0}, kControllerPeriod, &state);
  EXPECT_EQ(out.torque, -60.0);
  EXPECT_TRUE(out.saturated);
  EXPECT_FALSE(out.integral_frozen);
  EXPECT_GT(state.integral, 0.5);
  // at the lower limit with σ < 0 it is frozen
  const double z = state.integral;
  out = Step(params, {-0.1, 0.0, 0.0, 0.0, -80.0}, kControllerPeriod, &state);
  EXPECT_TRUE(out.integral_frozen);
  EXPECT_EQ(state.integral, z);
}

TEST(SteeringControllerTest, FlagsAnAngleErrorAboveThirtyDegrees) {
  const SteeringControllerParams params;
  SteeringControllerState state;
  EXPECT_FALSE(
      Step(params, {DegToRad(29.9), 0, 0, 0, 0}, kControllerPeriod, &state).angle_error_exceeded);
  EXPECT_TRUE(
      Step(params, {DegToRad(30.1), 0, 0, 0, 0}, kControllerPeriod, &state).angle_error_exceeded);
  EXPECT_TRUE(
      Step(params, {0.0, 0, DegToRad(31.0), 0, 0}, kControllerPeriod, &state).angle_error_exceeded);
}

TEST(SteeringControllerTest, NonPositiveStepFormsTheTorqueOnly) {
  SteeringControllerState state{0.3};
  (void)Step(SteeringControllerParams{}, {0.2, 0, 0, 0, 0}, 0.0, &state);
  EXPECT_EQ(state.integral, 0.3);
}

TEST(SteeringControllerTest, ValidateRejectsEveryBadParameterWithItsKey) {
  const auto one = [](const std::function<void(SteeringControllerParams&)>& spoil) {
    SteeringControllerParams p;
    spoil(p);
    return Validate(p);
  };
  const auto expect = [](const std::vector<std::string>& problems, const std::string& text) {
    ASSERT_EQ(problems.size(), 1u) << text;
    EXPECT_EQ(problems[0], text);
  };
  expect(one([](auto& p) { p.inertia = 0.0; }),
         "controller.steering.inertia_kgm2: found 0 kg m^2, expected a finite value > 0");
  expect(one([](auto& p) { p.U_s = 0.0; }),
         "controller.steering.U_s: found 0, expected a finite value > 0");
  expect(one([](auto& p) { p.U_s = -0.4; }),
         "controller.steering.U_s: found -0.4, expected a finite value > 0");
  expect(one([](auto& p) { p.p = -1.0; }),
         "controller.steering.p: found -1 1/s, expected a finite value > 0");
  expect(one([](auto& p) { p.epsilon = 0.0; }),
         "controller.steering.epsilon: found 0 rad/s, expected a finite value > 0");
  expect(one([](auto& p) { p.max_torque = 0.0; }),
         "controller.steering.max_torque_nm: found 0 N m, expected a finite value > 0");
  expect(one([](auto& p) { p.min_torque = 60.0; }),
         "controller.steering.min_torque_nm: found 60 N m, expected a finite value < 0");
  expect(one([](auto& p) { p.max_angle_error = -DegToRad(30.0); }),
         "controller.steering.max_angle_error_deg: found -30 deg, expected a finite value > 0");
  expect(one([](auto& p) { p.epsilon = std::nan(""); }),
         "controller.steering.epsilon: found nan rad/s, expected a finite value > 0");
  // all at once, under another prefix
  SteeringControllerParams bad{0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  const std::vector<std::string> all = Validate(bad, "robot.fl");
  ASSERT_EQ(all.size(), 7u);
  EXPECT_EQ(all[0].rfind("robot.fl.inertia_kgm2: ", 0), 0u);
  EXPECT_EQ(all[6].rfind("robot.fl.max_angle_error_deg: ", 0), 0u);
}

// Closed loop of the thesis's steering: plant J·δ̈ = M − M_r integrated exactly at 1 ms (M held,
// M_r evaluated mid-tick), controller and observer at 5 ms with a zero-order hold, the target
// through the PT1 of T_steering_angle = 0.05 s (Tab. B.3) with its rate fed to the controller.
// The rate δ̇ the controller uses is the observer's estimate, as on the robot.
struct LoopResult {
  double max_abs_torque = 0.0;
  bool saturated = false;
  double max_abs_error_late = 0.0;  // over t ≥ late_from
  double max_abs_sigma_late = 0.0;
  double max_overshoot = 0.0;  // max(δ − δ_t) after the step (positive step)
};

LoopResult RunSteeringLoop(const std::function<double(double)>& restoring_torque, double step,
                           double step_time, double late_from, double end_time) {
  const SteeringControllerParams params;
  const SteeringObserverModel model = MakeSteeringObserverModel({});
  // the observer starts on the restoring torque at rest (its own convergence from zero is
  // SteeringObserverTest); from M̂_r = 0 the unobserved torque first pushes the wheel away
  SteeringObserverState observer{0.0, 0.0, restoring_torque(0.0), true};
  SteeringControllerState controller;
  const Pt1Model filter = MakePt1Model(Pt1Params{0.05}, kControllerPeriod);
  Pt1State filtered;
  LoopResult r;
  double angle = 0.0, rate = 0.0, torque = 0.0;
  const double tick = 1e-3;
  const int ticks = static_cast<int>(std::lround(end_time / tick));
  for (int k = 0; k <= ticks; ++k) {
    const double t = k * tick;
    if (k % 5 == 0) {
      const SteeringObserverOutput est = Step(model, {angle, torque}, kControllerPeriod, &observer);
      const double target_raw = t >= step_time ? step : 0.0;
      const double target = Step(filter, target_raw, &filtered);
      const double target_rate = Derivative(filter, target_raw, filtered);
      const SteeringControllerOutput out =
          Step(params, {target, target_rate, angle, est.rate, est.restoring_torque},
               kControllerPeriod, &controller);
      torque = out.torque;
      r.max_abs_torque = std::max(r.max_abs_torque, std::fabs(torque));
      r.saturated = r.saturated || out.saturated;
      if (t >= late_from) {
        r.max_abs_error_late = std::max(r.max_abs_error_late, std::fabs(target_raw - angle));
        r.max_abs_sigma_late = std::max(r.max_abs_sigma_late, std::fabs(out.sigma));
      }
      if (t >= step_time) r.max_overshoot = std::max(r.max_overshoot, angle - step);
    }
    // plant over one tick with M held: exact for constant acceleration
    const double acceleration = (torque - restoring_torque(t + 0.5 * tick)) / kSteerInertia;
    angle += rate * tick + 0.5 * acceleration * tick * tick;
    rate += acceleration * tick;
  }
  return r;
}

// Constant disturbance: the observer estimates it exactly (exact discretisation, see
// steering_observer.h), so the super-twisting part sees no disturbance; once σ is inside the
// boundary layer |σ| ≤ ε, ė = σ − p·e bounds the error by ε/p (ε sets the accuracy, text to
// eq. 4.35).
TEST(SuperTwistingTest, ConvergesUnderAConstantRestoringTorque) {
  const double step = 0.3;  // ≈ 17°, a step of the kind of Fig. 4.30
  const LoopResult r =
      RunSteeringLoop([](double) { return 8.0; }, step, /*step_time=*/2.0, /*late=*/12.0, 20.0);
  const double eps = 0.01, p = 1.0;
  EXPECT_LE(r.max_abs_sigma_late, eps);
  EXPECT_LE(r.max_abs_error_late, eps / p);
  // no overshoot beyond the boundary-layer accuracy
  EXPECT_LE(r.max_overshoot, eps / p);
  EXPECT_LE(r.max_abs_torque, 60.0);
  EXPECT_FALSE(r.saturated);
}

// Slowly varying disturbance M_r = 8 + A·sin(Ω·t): the observer (model Ṁ_r = 0) is biased. Its
// rate error for a drift w = Ṁ_r is e₂ = −l₁·w/(J·∏|λ|) quasi-statically (the steady state of
// ė = (A − L·C)·e + [0 0 w]ᵀ), so the controller's σ is off by e₂ and
//   |e| ≤ (ε + l₁·A·Ω/(J·|λ|³)) / p,   l₁ = 3·|λ| = 15, J·|λ|³ = 125·J.
TEST(SuperTwistingTest, ConvergesToABoundUnderASlowlyVaryingRestoringTorque) {
  const double amplitude = 5.0, omega = 0.5;
  const LoopResult r = RunSteeringLoop(
      [&](double t) { return 8.0 + amplitude * std::sin(omega * t); }, 0.3, 2.0, 12.0, 40.0);
  const double eps = 0.01, p = 1.0;
  const double observer_rate_bias = 15.0 * amplitude * omega / (125.0 * kSteerInertia);
  const double bound = (eps + observer_rate_bias) / p;
  EXPECT_LE(r.max_abs_error_late, bound);
  // the bound is not loose by an order of magnitude: the bias is what limits the accuracy
  EXPECT_GE(r.max_abs_error_late, 0.5 * observer_rate_bias / p);
  EXPECT_LE(r.max_abs_torque, 60.0);
  EXPECT_FALSE(r.saturated);
}

TEST(SuperTwistingTest, LargeStepStaysWithinTheTorqueLimit) {
  // 60° with a restoring torque of 20 N m: the weak thesis gains (λ = 0.64, W = 0.45) are not
  // enough to hold σ on the surface against p·ė while the error is large, so this step
  // overshoots (by about a fifth); it still ends inside the boundary-layer bound ε/p
  const LoopResult r =
      RunSteeringLoop([](double) { return 20.0; }, DegToRad(60.0), 2.0, 22.0, 30.0);
  EXPECT_LE(r.max_abs_torque, 60.0);
  EXPECT_FALSE(r.saturated);
  EXPECT_LE(r.max_overshoot, 0.25 * DegToRad(60.0));
  EXPECT_LE(r.max_abs_error_late, 0.01);
}

}  // namespace
}  // namespace omnisteer
