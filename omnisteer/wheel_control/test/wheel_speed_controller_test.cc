// Wheel-speed control: the PI law of eq. 4.43–4.44 by hand, the motor limit at the wheel, the
// persistence of the warnings, the linear closed-loop response, and the back-calculation
// anti-windup of eq. 4.45 under a saturated demand.

#include "omnisteer/wheel_control/wheel_speed_controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "omnisteer/wheel_control/test/robot_constants.h"
#include "omnisteer/wheel_control/wheel_observer.h"

namespace omnisteer {
namespace {

using test::kControllerPeriod;
using test::kSpinInertia;

TEST(WheelSpeedControllerTest, DefaultsAreTableB3) {
  const WheelSpeedControllerParams p;
  EXPECT_EQ(p.inertia, 1.3154);
  EXPECT_EQ(p.P_motion, 2.0);
  EXPECT_EQ(p.I_motion, 0.5);
  EXPECT_EQ(p.a_w_motion, 0.05);
  EXPECT_EQ(p.motor_max_torque, 20.0);
  EXPECT_EQ(p.motor_min_torque, -20.0);
  EXPECT_EQ(p.gear_ratio, 7.0);
  EXPECT_NEAR(p.max_speed_error, 5.0 / 0.215, 1e-12);
  EXPECT_TRUE(Validate(p).empty());
}

TEST(WheelSpeedControllerTest, TorqueIsThePiLawPlusTheRestoringTorque) {
  const WheelSpeedControllerParams params;
  WheelSpeedControllerState state{1.5};
  const WheelSpeedControllerOutput out =
      Step(params, {20.0, 17.0, 12.0}, kControllerPeriod, &state);
  // e = 3, M_res = J·(P·e + u_i) = J·(6 + 1.5) (eq. 4.44), M = M_res + M̂_r
  EXPECT_NEAR(out.speed_error, 3.0, 1e-15);
  EXPECT_NEAR(out.resultant_torque, kSpinInertia * 7.5, 1e-12);
  EXPECT_NEAR(out.torque, kSpinInertia * 7.5 + 12.0, 1e-12);
  EXPECT_FALSE(out.saturated);
  // unsaturated: u_i ← u_i + h·I·e
  EXPECT_NEAR(state.integral, 1.5 + kControllerPeriod * 0.5 * 3.0, 1e-15);
}

TEST(WheelSpeedControllerTest, LimitIsTheMotorTorqueTimesTheGear) {
  const WheelSpeedControllerParams params;
  WheelSpeedControllerState state;
  WheelSpeedControllerOutput out = Step(params, {200.0, 0.0, 0.0}, kControllerPeriod, &state);
  EXPECT_EQ(out.torque, 140.0);
  EXPECT_TRUE(out.saturated);
  // back-calculation: u_i ← u_i + h·(I·e + a_w·(M − M_cmd))
  EXPECT_NEAR(state.integral,
              kControllerPeriod * (0.5 * 200.0 + 0.05 * (140.0 - kSpinInertia * 400.0)), 1e-12);
  state = {};
  out = Step(params, {-200.0, 0.0, 0.0}, kControllerPeriod, &state);
  EXPECT_EQ(out.torque, -140.0);
  EXPECT_TRUE(out.saturated);
}

TEST(WheelSpeedControllerTest, WarningsNeedTheConditionToPersist) {
  WheelSpeedControllerParams params;
  params.warning_delay = 0.02;  // four periods
  WheelSpeedControllerState state;
  // |e| = 30 rad/s > 23.26 rad/s and saturated
  std::vector<bool> error_warning, saturation_warning;
  for (int k = 0; k < 6; ++k) {
    const WheelSpeedControllerOutput out =
        Step(params, {130.0, 100.0, 150.0}, kControllerPeriod, &state);
    EXPECT_TRUE(out.speed_error_exceeded);
    EXPECT_TRUE(out.saturated);
    error_warning.push_back(out.speed_error_warning);
    saturation_warning.push_back(out.saturation_warning);
  }
  EXPECT_EQ(error_warning, (std::vector<bool>{false, false, false, true, true, true}));
  EXPECT_EQ(saturation_warning, error_warning);
  // one good step resets the timers
  const WheelSpeedControllerOutput ok =
      Step(params, {100.0, 100.0, 0.0}, kControllerPeriod, &state);
  EXPECT_FALSE(ok.speed_error_warning);
  EXPECT_EQ(state.speed_error_time, 0.0);
  EXPECT_EQ(state.saturation_time, 0.0);
}

// Plant J·ω̇ = M − M_r at 1 ms, controller and observer at 5 ms with a zero-order hold.
struct WheelLoop {
  WheelSpeedControllerParams params;
  WheelObserverModel model = MakeWheelObserverModel({});
  WheelObserverState observer;
  WheelSpeedControllerState controller;
  double speed = 0.0, torque = 0.0;
  bool use_observer = true;
  bool blocked = false;  // the wheel is held at rest

  void Run(double duration, double target, double restoring_torque,
           const std::function<void(double)>& each_period) {
    const int ticks = static_cast<int>(std::lround(duration / 1e-3));
    for (int k = 0; k < ticks; ++k) {
      if (k % 5 == 0) {
        const WheelObserverOutput est = Step(model, {speed, torque}, kControllerPeriod, &observer);
        const WheelSpeedControllerOutput out =
            Step(params, {target, speed, use_observer ? est.restoring_torque : 0.0},
                 kControllerPeriod, &controller);
        torque = out.torque;
        if (each_period) each_period(speed);
      }
      speed = blocked ? 0.0 : speed + (torque - restoring_torque) / kSpinInertia * 1e-3;
    }
  }
};

// With M̂_r = M_r the loop is linear: ė = −P·e − u_i, u̇_i = I·e, so for a step r the error is
// e(t) = r·(p₁e^{p₁t} − p₂e^{p₂t})/(p₁ − p₂) with p₁,₂ the roots of s² + P·s + I
// (−0.293 and −1.707 for Tab. B.3: real, but the zero of the PI gives a slight overshoot,
// which the thesis accepts, §4.4.2).
TEST(WheelSpeedControllerTest, SmallStepFollowsTheLinearPiResponse) {
  WheelLoop loop;
  loop.speed = 10.0;
  loop.Run(1.0, 10.0, 12.0, nullptr);  // observer settles on M_r = 12 N m
  const double r = 5.0;
  const double p1 = -1.0 + std::sqrt(0.5), p2 = -1.0 - std::sqrt(0.5);
  double t = 0.0, max_deviation = 0.0;
  loop.Run(8.0, 10.0 + r, 12.0, [&](double speed) {
    const double e = r * (p1 * std::exp(p1 * t) - p2 * std::exp(p2 * t)) / (p1 - p2);
    max_deviation = std::max(max_deviation, std::fabs((10.0 + r - speed) - e));
    t += kControllerPeriod;
  });
  // zero-order hold and Euler integral at 5 ms: O(h) against the continuous response
  EXPECT_LE(max_deviation, 0.02 * r);
}

// Blocked wheel (ω = 0) and a demand r it cannot meet: saturated at M_lim = 140 N m throughout.
// Then u_i⁺ = u_i + h·(I·r + a_w·(M_lim − J·(P·r + u_i))) is affine with factor ρ = 1 − h·a_w·J:
//   u_i[k] = u* + (u_i[0] − u*)·ρ^k,   u* = I·r/(a_w·J) + M_lim/J − P·r,
// so the integrator stays below u*; without back-calculation it grows as h·k·I·r.
TEST(AntiWindupTest, IntegratorStaysBoundedUnderASaturatedDemand) {
  const double r = 60.0, m_lim = 140.0;
  for (const double a_w : {0.05, 1.0}) {
    WheelSpeedControllerParams params;
    params.a_w_motion = a_w;
    const double u_star = 0.5 * r / (a_w * kSpinInertia) + m_lim / kSpinInertia - 2.0 * r;
    const double rho = 1.0 - kControllerPeriod * a_w * kSpinInertia;
    WheelSpeedControllerState state;
    for (int k = 1; k <= 6000; ++k) {
      const WheelSpeedControllerOutput out = Step(params, {r, 0.0, 0.0}, kControllerPeriod, &state);
      ASSERT_TRUE(out.saturated);
      ASSERT_NEAR(state.integral, u_star * (1.0 - std::pow(rho, k)), 1e-9 * u_star) << k;
      ASSERT_LE(state.integral, u_star);
    }
  }
  // no anti-windup: the integral grows without bound
  WheelSpeedControllerParams none;
  none.a_w_motion = 0.0;
  WheelSpeedControllerState state;
  for (int k = 1; k <= 6000; ++k) (void)Step(none, {r, 0.0, 0.0}, kControllerPeriod, &state);
  EXPECT_NEAR(state.integral, 6000 * kControllerPeriod * 0.5 * r, 1e-9);
  EXPECT_GT(state.integral, 0.5 * r / (0.05 * kSpinInertia) + m_lim / kSpinInertia - 2.0 * r);
}

// After T_b = 3 s blocked at r = 60 rad/s the wheel is freed and the demand returns to its
// speed (target 0, M_r = 0). The wound-up integral u_b alone drives it: with e(0) = 0,
// ė(0) = −u_b the linear loop gives e(t) = −u_b·(e^{p₁t} − e^{p₂t})/(p₁ − p₂), so the excursion
// is κ·u_b, κ = max_t (e^{p₁t} − e^{p₂t})/(p₁ − p₂) = 0.4066 s at t = ln(p₂/p₁)/(p₁ − p₂). The
// torque J·ω̇ ≤ J·u_b stays within the limit, so the bound is exact for the continuous loop.
TEST(AntiWindupTest, RecoversWithinTheBoundOnceTheDemandReturns) {
  const double r = 60.0, m_lim = 140.0, t_block = 3.0;
  const double p1 = -1.0 + std::sqrt(0.5), p2 = -1.0 - std::sqrt(0.5);
  const double t_peak = std::log(p2 / p1) / (p1 - p2);
  const double kappa = (std::exp(p1 * t_peak) - std::exp(p2 * t_peak)) / (p1 - p2);
  EXPECT_NEAR(kappa, 0.4066, 1e-4);
  const int periods = static_cast<int>(std::lround(t_block / kControllerPeriod));

  const auto excursion = [&](double a_w) {
    WheelLoop loop;
    loop.params.a_w_motion = a_w;
    loop.use_observer = false;
    loop.blocked = true;
    loop.Run(t_block, r, 0.0, nullptr);
    loop.blocked = false;
    double max_speed = 0.0;
    loop.Run(10.0, 0.0, 0.0,
             [&](double speed) { max_speed = std::max(max_speed, std::fabs(speed)); });
    return max_speed;
  };
  // windup at release: the closed form above (a_w > 0) or h·k·I·r (a_w = 0)
  const auto wound_up = [&](double a_w) {
    if (a_w == 0.0) return periods * kControllerPeriod * 0.5 * r;
    const double u_star = 0.5 * r / (a_w * kSpinInertia) + m_lim / kSpinInertia - 2.0 * r;
    return u_star * (1.0 - std::pow(1.0 - kControllerPeriod * a_w * kSpinInertia, periods));
  };
  std::vector<double> excursions;
  for (const double a_w : {0.0, 0.05, 1.0}) {
    const double u_b = wound_up(a_w);
    ASSERT_LE(kSpinInertia * u_b, m_lim);  // premise: the recovery is unsaturated
    const double bound = kappa * u_b;
    const double x = excursion(a_w);
    EXPECT_LE(x, 1.03 * bound) << "a_w = " << a_w;
    EXPECT_GE(x, 0.97 * bound) << "a_w = " << a_w;
    excursions.push_back(x);
  }
  // the thesis's a_w = 0.05 acts slowly (rate a_w·J = 0.066 1/s) but helps; a_w = 1 much more
  EXPECT_LT(excursions[1], excursions[0]);
  EXPECT_LT(excursions[2], 0.2 * excursions[0]);
}

TEST(WheelSpeedControllerTest, ValidateRejectsEveryBadParameterWithItsKey) {
  const auto one = [](const std::function<void(WheelSpeedControllerParams&)>& spoil) {
    WheelSpeedControllerParams p;
    spoil(p);
    const std::vector<std::string> problems = Validate(p);
    EXPECT_EQ(problems.size(), 1u);
    return problems.empty() ? std::string() : problems[0];
  };
  EXPECT_EQ(one([](auto& p) { p.inertia = 0.0; }),
            "controller.wheel.inertia_kgm2: found 0 kg m^2, expected a finite value > 0");
  EXPECT_EQ(one([](auto& p) { p.P_motion = 0.0; }),
            "controller.wheel.P_motion: found 0 1/s, expected a finite value > 0");
  EXPECT_EQ(one([](auto& p) { p.I_motion = -0.5; }),
            "controller.wheel.I_motion: found -0.5 1/s^2, expected a finite value > 0");
  EXPECT_EQ(one([](auto& p) { p.a_w_motion = -0.05; }),
            "controller.wheel.a_w_motion: found -0.05, expected a finite value >= 0");
  EXPECT_EQ(one([](auto& p) { p.motor_max_torque = 0.0; }),
            "controller.wheel.motor_max_torque_nm: found 0 N m, expected a finite value > 0");
  EXPECT_EQ(one([](auto& p) { p.motor_min_torque = 20.0; }),
            "controller.wheel.motor_min_torque_nm: found 20 N m, expected a finite value < 0");
  EXPECT_EQ(one([](auto& p) { p.gear_ratio = 0.0; }),
            "controller.wheel.gear_ratio: found 0, expected a finite value > 0");
  EXPECT_EQ(one([](auto& p) { p.max_speed_error = 0.0; }),
            "controller.wheel.max_speed_error_rad_s: found 0 rad/s, expected a finite value > 0");
  EXPECT_EQ(one([](auto& p) { p.warning_delay = -1.0; }),
            "controller.wheel.warning_delay_s: found -1 s, expected a finite value >= 0");
  WheelSpeedControllerParams zero;
  zero.warning_delay = 0.0;
  zero.a_w_motion = 0.0;
  EXPECT_TRUE(Validate(zero).empty());
}

}  // namespace
}  // namespace omnisteer
