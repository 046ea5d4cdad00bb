// Wheel observer: eq. B.44–B.45 and the discrete closed form give the requested poles; the
// estimate converges to the plant's restoring torque in the time the double pole predicts.

#include "omnisteer/wheel_control/wheel_observer.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "omnisteer/wheel_control/test/robot_constants.h"
#include "omnisteer/wheel_control/test/spectrum.h"

namespace omnisteer {
namespace {

using test::kControllerPeriod;
using test::kSpinInertia;

Eigen::Matrix2d WheelA() {
  Eigen::Matrix2d a;
  a << 0, -1 / kSpinInertia, 0, 0;  // eq. B.35
  return a;
}

Eigen::Matrix2d Closed(const Eigen::Matrix2d& a, const std::array<double, 2>& l) {
  Eigen::Matrix2d lc = Eigen::Matrix2d::Zero();
  lc.col(0) = Eigen::Vector2d(l[0], l[1]);
  return a - lc;
}

TEST(WheelObserverTest, ContinuousGainIsEquationB44ToB45) {
  const std::array<double, 2> l = WheelObserverContinuousGain(kSpinInertia, {-25.0, -25.0});
  EXPECT_NEAR(l[0], 50.0, 1e-12);
  EXPECT_NEAR(l[1], -625.0 * kSpinInertia, 1e-12);
  // det(sI − A + L·C) = s² − tr·s + det = (s + 25)²
  const Eigen::Matrix2d m = Closed(WheelA(), l);
  EXPECT_NEAR(-m.trace(), 50.0, 1e-9 * 50.0);
  EXPECT_NEAR(m.determinant(), 625.0, 1e-9 * 625.0);
}

TEST(WheelObserverTest, ContinuousAndDiscreteGainsPlaceDistinctPoles) {
  const std::array<double, 2> poles{-10.0, -40.0};
  const Eigen::Matrix2d m = Closed(WheelA(), WheelObserverContinuousGain(kSpinInertia, poles));
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(test::EigenvalueOffset<2>(m, poles, i), 0.0, 1e-9) << i;
  }
  // Φ = I + A·h (A² = 0)
  const Eigen::Matrix2d phi = Eigen::Matrix2d::Identity() + WheelA() * kControllerPeriod;
  const Eigen::Matrix2d m_discrete =
      Closed(phi, WheelObserverPredictorGain(kSpinInertia, poles, kControllerPeriod));
  const std::array<double, 2> z = {std::exp(poles[0] * kControllerPeriod),
                                   std::exp(poles[1] * kControllerPeriod)};
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(test::EigenvalueOffset<2>(m_discrete, z, i), 0.0, 1e-9) << i;
  }
}

TEST(WheelObserverTest, DiscreteDoublePoleHasTheRightCharacteristicPolynomial) {
  const Eigen::Matrix2d phi = Eigen::Matrix2d::Identity() + WheelA() * kControllerPeriod;
  const Eigen::Matrix2d m =
      Closed(phi, WheelObserverPredictorGain(kSpinInertia, {-25.0, -25.0}, kControllerPeriod));
  const double z = std::exp(-25.0 * kControllerPeriod);
  EXPECT_NEAR(m.trace(), 2 * z, 1e-12);
  EXPECT_NEAR(m.determinant(), z * z, 1e-12);
}

// the error of M̂_r for a double pole λ and an initial error in M_r alone:
// E₂(s) = ΔM·(s + l₁)/(s − λ)² → ΔM·e^{λt}(1 − λt); 1 % at x = |λ|t with e^{−x}(1 + x) = 0.01
double TimeToFractionDoublePole(double pole, double fraction) {
  double lo = 0.0, hi = 100.0;
  for (int i = 0; i < 200; ++i) {
    const double x = 0.5 * (lo + hi);
    (std::exp(-x) * (1 + x) > fraction ? lo : hi) = x;
  }
  return hi / std::fabs(pole);
}

TEST(WheelObserverTest, EstimateConvergesToTheTrueRestoringTorque) {
  const WheelObserverModel model = MakeWheelObserverModel({});
  const double true_mr = 31.0;  // ≈ 144 N of tyre force at 0.215 m
  const double t1 = TimeToFractionDoublePole(-25.0, 0.01);
  EXPECT_NEAR(t1, 6.638 / 25.0, 1e-3);
  WheelObserverState state;
  double speed = 12.0, torque = 0.0;
  double error_at_t1 = 0.0, error_half = 0.0, error_late = 0.0;
  for (int k = 0; k <= 2000; ++k) {
    const double t = k * 1e-3;
    if (k % 5 == 0) {
      const WheelObserverOutput est = Step(model, {speed, torque}, kControllerPeriod, &state);
      const double err = std::fabs(est.restoring_torque - true_mr);
      if (std::fabs(t - std::ceil(t1 / kControllerPeriod) * kControllerPeriod) < 1e-9)
        error_at_t1 = err;
      if (std::fabs(t - std::round(0.5 * t1 / kControllerPeriod) * kControllerPeriod) < 1e-9)
        error_half = err;
      if (t >= 1.0) error_late = std::max(error_late, err);
      torque = 40.0 + 20.0 * std::sin(5.0 * t);
    }
    speed += (torque - true_mr) / kSpinInertia * 1e-3;
  }
  EXPECT_LE(error_at_t1, 0.01 * true_mr);
  EXPECT_GT(error_half, 0.01 * true_mr);
  EXPECT_LE(error_late, 1e-6 * true_mr);  // rounding only
}

TEST(WheelObserverTest, ValidateRejectsBadPolesInertiaAndPeriod) {
  WheelObserverParams p;
  p.inertia = 0.0;
  p.poles = {std::nan(""), 25.0};
  p.period = -0.005;
  const std::vector<std::string> problems = Validate(p);
  ASSERT_EQ(problems.size(), 4u);
  EXPECT_EQ(problems[0],
            "controller.wheel.inertia_kgm2: found 0 kg m^2, expected a finite value > 0");
  EXPECT_EQ(problems[1],
            "controller.wheel.observer_poles[0]: found nan 1/s, expected a finite pole < 0 "
            "(left half-plane, not at 0)");
  EXPECT_EQ(problems[2],
            "controller.wheel.observer_poles[1]: found 25 1/s, expected a finite pole < 0 "
            "(left half-plane, not at 0)");
  EXPECT_EQ(problems[3], "controller.period_s: found -0.005 s, expected a finite value > 0");
  EXPECT_TRUE(Validate(WheelObserverParams{}).empty());
}

}  // namespace
}  // namespace omnisteer
