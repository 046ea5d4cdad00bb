// Steering observer: gains by the closed forms of eq. B.31–B.33 and of the discrete Ackermann
// formula give the requested poles; the estimate converges to the plant's restoring torque in
// the time the poles predict.

#include "omnisteer/wheel_control/steering_observer.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "omnisteer/wheel_control/test/robot_constants.h"
#include "omnisteer/wheel_control/test/spectrum.h"
#include "omnisteer/core/diagnostics.h"

namespace omnisteer {
namespace {

using test::kControllerPeriod;
using test::kSteerInertia;

Eigen::Matrix3d SteeringA() {
  Eigen::Matrix3d a;
  a << 0, 1, 0, 0, 0, -1 / kSteerInertia, 0, 0, 0;  // eq. B.22
  return a;
}

// coefficients [c2, c1, c0] of det(sI − M) = s³ + c2·s² + c1·s + c0 (Faddeev–LeVerrier)
std::array<double, 3> CharPoly(const Eigen::Matrix3d& m) {
  const double t1 = m.trace(), t2 = (m * m).trace();
  return {-t1, 0.5 * (t1 * t1 - t2), -m.determinant()};
}

// coefficients of ∏(s − r_i)
std::array<double, 3> PolyFromRoots(double r1, double r2, double r3) {
  return {-(r1 + r2 + r3), r1 * r2 + r2 * r3 + r1 * r3, -r1 * r2 * r3};
}

Eigen::Matrix3d Closed(const Eigen::Matrix3d& a, const std::array<double, 3>& l) {
  Eigen::Matrix3d lc = Eigen::Matrix3d::Zero();
  lc.col(0) = Eigen::Vector3d(l[0], l[1], l[2]);  // L·C with C = [1 0 0]
  return a - lc;
}

TEST(SteeringObserverTest, ContinuousGainIsEquationB31ToB33) {
  const std::array<double, 3> l = SteeringObserverContinuousGain(kSteerInertia, {-5.0, -5.0, -5.0});
  EXPECT_NEAR(l[0], 15.0, 1e-12);
  EXPECT_NEAR(l[1], 75.0, 1e-12);
  EXPECT_NEAR(l[2], -125.0 * kSteerInertia, 1e-12);
  // det(sI − A + L·C) = (s + 5)³
  const std::array<double, 3> c = CharPoly(Closed(SteeringA(), l));
  const std::array<double, 3> want = PolyFromRoots(-5, -5, -5);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(c[i], want[i], 1e-9 * std::fabs(want[i]));
}

TEST(SteeringObserverTest, ContinuousGainPlacesDistinctPoles) {
  const std::array<double, 3> l = SteeringObserverContinuousGain(kSteerInertia, {-2.0, -5.0, -9.0});
  const Eigen::Matrix3d m = Closed(SteeringA(), l);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(test::EigenvalueOffset<3>(m, {-2.0, -5.0, -9.0}, i), 0.0, 1e-9) << i;
  }
}

// Φ = I + A·h + A²·h²/2 (A³ = 0), built here independently of the code
Eigen::Matrix3d Transition(double h) {
  const Eigen::Matrix3d a = SteeringA();
  return Eigen::Matrix3d::Identity() + a * h + a * a * (h * h / 2);
}

TEST(SteeringObserverTest, DiscreteGainPlacesThePolesAtExpLambdaH) {
  for (const std::array<double, 3> poles :
       {std::array<double, 3>{-5, -5, -5}, std::array<double, 3>{-2, -5, -9}}) {
    const std::array<double, 3> lp =
        SteeringObserverPredictorGain(kSteerInertia, poles, kControllerPeriod);
    const Eigen::Matrix3d m = Closed(Transition(kControllerPeriod), lp);
    const std::array<double, 3> c = CharPoly(m);
    const std::array<double, 3> want = PolyFromRoots(std::exp(poles[0] * kControllerPeriod),
                                                     std::exp(poles[1] * kControllerPeriod),
                                                     std::exp(poles[2] * kControllerPeriod));
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(c[i], want[i], 1e-12);
    if (poles[0] != poles[1]) {
      const std::array<double, 3> z = {std::exp(-2 * kControllerPeriod),
                                       std::exp(-5 * kControllerPeriod),
                                       std::exp(-9 * kControllerPeriod)};
      for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_NEAR(test::EigenvalueOffset<3>(m, z, i), 0.0, 1e-9) << i;
      }
    }
  }
}

TEST(SteeringObserverTest, DiscreteGainTendsToTheContinuousOneTimesH) {
  const std::array<double, 3> l = SteeringObserverContinuousGain(kSteerInertia, {-5, -5, -5});
  for (const double h : {1e-3, 1e-5}) {
    const std::array<double, 3> lp = SteeringObserverPredictorGain(kSteerInertia, {-5, -5, -5}, h);
    // L_p = h·L·(1 + O(|λ|·h))
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(lp[i] / h, l[i], std::fabs(l[i]) * 20.0 * h);
  }
}

TEST(SteeringObserverTest, ModelHoldsTheGains) {
  const SteeringObserverModel model = MakeSteeringObserverModel({});
  EXPECT_EQ(model.params.poles[0], -5.0);
  EXPECT_EQ(model.params.period, 0.005);
  EXPECT_NEAR(model.continuous_gain[2], -125.0 * kSteerInertia, 1e-12);
  // L_c = Φ⁻¹·L_p
  const Eigen::Vector3d lp(model.predictor_gain[0], model.predictor_gain[1],
                           model.predictor_gain[2]);
  const Eigen::Vector3d lc = Transition(kControllerPeriod).inverse() * lp;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(model.correction_gain[i], lc[i], 1e-12 * std::max(1.0, std::fabs(lc[i])));
  }
}

// the time after which e^{-x}(1 + x + x²/2) < fraction, x = |λ|·t: the error of M̂_r for a
// triple pole λ and an initial error in M_r alone is ΔM·e^{λt}(1 − λt + λ²t²/2), from
// E₃(s) = ΔM·(s² + l₁s + l₂)/(s − λ)³ = ΔM·[1/(s−λ) − λ/(s−λ)² + λ²/(s−λ)³]
double TimeToFractionTriplePole(double pole, double fraction) {
  double lo = 0.0, hi = 100.0;
  for (int i = 0; i < 200; ++i) {
    const double x = 0.5 * (lo + hi);
    (std::exp(-x) * (1 + x + 0.5 * x * x) > fraction ? lo : hi) = x;
  }
  return hi / std::fabs(pole);
}

TEST(SteeringObserverTest, EstimateConvergesToTheTrueRestoringTorque) {
  const SteeringObserverModel model = MakeSteeringObserverModel({});
  const double true_mr = 7.5;
  const double t1 = TimeToFractionTriplePole(-5.0, 0.01);  // 1.681 s
  EXPECT_NEAR(t1, 8.406 / 5.0, 1e-3);
  SteeringObserverState state;
  double angle = 0.2, rate = 0.0, torque = 0.0;
  double error_at_t1 = 0.0, error_half = 0.0, error_late = 0.0;
  for (int k = 0; k <= 6000; ++k) {
    const double t = k * 1e-3;
    if (k % 5 == 0) {
      const SteeringObserverOutput est = Step(model, {angle, torque}, kControllerPeriod, &state);
      const double err = std::fabs(est.restoring_torque - true_mr);
      if (std::fabs(t - std::ceil(t1 / kControllerPeriod) * kControllerPeriod) < 1e-9)
        error_at_t1 = err;
      if (std::fabs(t - std::round(0.5 * t1 / kControllerPeriod) * kControllerPeriod) < 1e-9)
        error_half = err;
      if (t >= 5.0) error_late = std::max(error_late, err);
      // any torque, held over the period
      torque = 10.0 * std::sin(2.0 * t) + 7.5;
    }
    const double acceleration = (torque - true_mr) / kSteerInertia;
    angle += rate * 1e-3 + 0.5 * acceleration * 1e-6;
    rate += acceleration * 1e-3;
  }
  EXPECT_LE(error_at_t1, 0.01 * true_mr);
  EXPECT_GT(error_half, 0.01 * true_mr);  // and not much earlier
  // exact discretisation: no bias once the transient has died out
  EXPECT_LE(error_late, 1e-6 * true_mr);  // rounding only
}

// a ramp M_r = c·t: the constant-M_r model lags; the steady state of ė = (A − L·C)·e + [0 0 c]ᵀ
// is e₃ = −J·l₂·c/l₃ = 0.6·c for the triple pole at −5 (l₂ = 75, l₃ = −125·J)
TEST(SteeringObserverTest, RampRestoringTorqueLagsByTheSteadyStateError) {
  const SteeringObserverModel model = MakeSteeringObserverModel({});
  const double c = 2.0;
  SteeringObserverState state;
  double angle = 0.0, rate = 0.0, torque = 0.0, last_error = 0.0;
  for (int k = 0; k <= 8000; ++k) {
    const double t = k * 1e-3;
    if (k % 5 == 0) {
      const SteeringObserverOutput est = Step(model, {angle, torque}, kControllerPeriod, &state);
      last_error = c * t - est.restoring_torque;
      torque = c * t;  // keeps the wheel near rest
    }
    const double acceleration = (torque - c * (t + 0.5e-3)) / kSteerInertia;
    angle += rate * 1e-3 + 0.5 * acceleration * 1e-6;
    rate += acceleration * 1e-3;
  }
  EXPECT_NEAR(last_error, 0.6 * c, 0.02 * 0.6 * c);
}

TEST(SteeringObserverTest, OffNominalPeriodUsesItsOwnExactGain) {
  const SteeringObserverModel model = MakeSteeringObserverModel({});
  SteeringObserverState a{0.1, 0.2, 1.0, true};
  SteeringObserverState b = a;
  // the same period in one 2 ms step of a model compiled for 2 ms
  SteeringObserverParams p2;
  p2.period = 0.002;
  const SteeringObserverModel model2 = MakeSteeringObserverModel(p2);
  const SteeringObserverOutput oa = Step(model, {0.1005, 3.0}, 0.002, &a);
  const SteeringObserverOutput ob = Step(model2, {0.1005, 3.0}, 0.002, &b);
  EXPECT_NEAR(oa.angle, ob.angle, 1e-15);
  EXPECT_NEAR(oa.rate, ob.rate, 1e-13);
  EXPECT_NEAR(oa.restoring_torque, ob.restoring_torque, 1e-10);
}

TEST(SteeringObserverTest, FirstStepStartsAtTheMeasurement) {
  const SteeringObserverModel model = MakeSteeringObserverModel({});
  SteeringObserverState state;
  const SteeringObserverOutput out = Step(model, {0.4, 12.0}, kControllerPeriod, &state);
  EXPECT_TRUE(state.initialised);
  EXPECT_EQ(out.angle, 0.4);
  EXPECT_EQ(out.rate, 0.0);
  EXPECT_EQ(out.restoring_torque, 0.0);
}

TEST(SteeringObserverTest, ValidateRejectsBadPolesInertiaAndPeriod) {
  SteeringObserverParams p;
  p.inertia = -1.0;
  p.poles = {-5.0, 0.0, 2.0};
  p.period = 0.0;
  const std::vector<std::string> problems = Validate(p);
  ASSERT_EQ(problems.size(), 4u);
  EXPECT_EQ(problems[0],
            "controller.steering.inertia_kgm2: found -1 kg m^2, expected a finite value > 0");
  EXPECT_EQ(problems[1],
            "controller.steering.observer_poles[1]: found 0 1/s, expected a finite pole < 0 "
            "(left half-plane, not at 0)");
  EXPECT_EQ(problems[2],
            "controller.steering.observer_poles[2]: found 2 1/s, expected a finite pole < 0 "
            "(left half-plane, not at 0)");
  EXPECT_EQ(problems[3], "controller.period_s: found 0 s, expected a finite value > 0");
  EXPECT_TRUE(Validate(SteeringObserverParams{}).empty());
  EXPECT_THROW((void)MakeSteeringObserverModel(p), InputError);
  try {
    (void)MakeSteeringObserverModel(p);
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 4u);
    EXPECT_EQ(e.problems()[1].key_path, "controller.steering.observer_poles[1]");
  }
}

}  // namespace
}  // namespace omnisteer
