#include "omnisteer/plant/tyre/relaxation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace omnisteer::plant {
namespace {

constexpr char kChronoFile[] = "tests/data/tir/mf_185_80R14.tir";

RelaxationInput Rolling(double vx, double vsx, double vsy, double sigma_kappa, double sigma_alpha) {
  RelaxationInput in;
  in.vx = vx;
  in.slip_velocity_x = vsx;
  in.slip_velocity_y = vsy;
  in.lengths = {sigma_kappa, sigma_alpha};
  return in;
}

TEST(RelaxationTest, StepResponseIsFirstOrderWithTimeConstantSigmaOverSpeed) {
  const RelaxationParams params;
  const double vx = 5.0;
  const double sigma_kappa = 0.3;
  const double sigma_alpha = 0.5;
  // steady slips: kappa = −Vsx/|Vx| = 0.05, tan alpha = Vsy/|Vx| = 0.1
  const RelaxationInput in = Rolling(vx, -0.25, 0.5, sigma_kappa, sigma_alpha);
  RelaxationState state;
  const double dt = 1e-3;
  for (int i = 1; i <= 400; ++i) {
    const RelaxationOutput out = Step(params, in, dt, &state);
    const double t = i * dt;
    EXPECT_NEAR(state.kappa, 0.05 * (1.0 - std::exp(-t * vx / sigma_kappa)), 1e-12);
    EXPECT_NEAR(state.tan_alpha, 0.1 * (1.0 - std::exp(-t * vx / sigma_alpha)), 1e-12);
    EXPECT_NEAR(out.alpha, std::atan(state.tan_alpha), 1e-15);
    EXPECT_EQ(out.kappa, state.kappa);
  }
  // after 400 ms = 4 and 6.7 time constants: close to the steady slip
  EXPECT_NEAR(state.kappa, 0.05, 0.05 * std::exp(-6.0));
  EXPECT_NEAR(state.tan_alpha, 0.1, 0.1 * std::exp(-3.9));
}

TEST(RelaxationTest, OneTimeConstantReachesOneMinusOneOverE) {
  const RelaxationParams params;
  const double sigma = 0.4;
  const double vx = -8.0;  // reversing: the time constant uses |Vx|
  RelaxationState state;
  (void)Step(params, Rolling(vx, 0.0, 0.8, sigma, sigma), sigma / std::abs(vx), &state);
  EXPECT_NEAR(state.tan_alpha, 0.1 * (1.0 - std::exp(-1.0)), 1e-14);
}

TEST(RelaxationTest, StepIsExactForAnyStepSize) {
  const RelaxationParams params;
  const RelaxationInput in = Rolling(3.0, 0.1, -0.2, 0.2, 0.6);
  RelaxationState one{0.02, -0.01};
  RelaxationState two = one;
  (void)Step(params, in, 0.05, &one);
  (void)Step(params, in, 0.025, &two);
  (void)Step(params, in, 0.025, &two);
  EXPECT_NEAR(one.kappa, two.kappa, 1e-15);
  EXPECT_NEAR(one.tan_alpha, two.tan_alpha, 1e-15);
  // a huge step lands on the steady state
  RelaxationState big;
  (void)Step(params, in, 1e6, &big);
  EXPECT_NEAR(big.kappa, -0.1 / 3.0, 1e-15);
  EXPECT_NEAR(big.tan_alpha, -0.2 / 3.0, 1e-15);
}

TEST(RelaxationTest, StandstillIsASpringWithoutCreep) {
  const RelaxationParams params;
  const double sigma = 0.5;
  RelaxationState state{0.01, 0.02};
  // no slip velocity at standstill: the deflection neither grows nor decays
  for (int i = 0; i < 60000; ++i)
    (void)Step(params, Rolling(0.0, 0.0, 0.0, sigma, sigma), 1e-3, &state);
  EXPECT_EQ(state.kappa, 0.01);
  EXPECT_EQ(state.tan_alpha, 0.02);
  // a lateral slip velocity deflects the patch: tan alpha' grows as Vsy·t/sigma
  RelaxationState pushed;
  (void)Step(params, Rolling(0.0, 0.0, 0.01, sigma, sigma), 0.1, &pushed);
  EXPECT_NEAR(pushed.tan_alpha, 0.01 * 0.1 / sigma, 1e-15);
  // and saturates at the slip range instead of winding up
  for (int i = 0; i < 100000; ++i)
    (void)Step(params, Rolling(0.0, 0.0, 1.0, sigma, sigma), 1e-3, &pushed);
  EXPECT_NEAR(pushed.tan_alpha, std::tan(params.max_abs_alpha), 1e-12);
}

TEST(RelaxationTest, MinimumLengthKeepsZeroLoadWellPosed) {
  RelaxationParams params;
  params.min_length = 0.02;
  RelaxationState state;
  // lengths of zero (tyre off the ground) behave as min_length
  (void)Step(params, Rolling(2.0, 0.0, 0.2, 0.0, 0.0), 0.01, &state);
  EXPECT_NEAR(state.tan_alpha, 0.1 * (1.0 - std::exp(-0.01 * 2.0 / 0.02)), 1e-14);
}

TEST(RelaxationTest, NonFiniteInputsKeepTheStateFinite) {
  const RelaxationParams params;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  RelaxationState state;
  for (const double v : {nan, inf, -inf, 1e300}) {
    const RelaxationOutput out = Step(params, Rolling(v, v, v, v, v), v, &state);
    EXPECT_TRUE(std::isfinite(out.kappa) && std::isfinite(out.alpha));
    EXPECT_TRUE(std::isfinite(state.kappa) && std::isfinite(state.tan_alpha));
  }
}

TEST(RelaxationTest, LengthsOfTheSharedFileAtNominalLoad) {
  const MagicFormulaParams p = LoadMagicFormulaParams(kChronoFile);
  const RelaxationLengths at_nominal = ComputeRelaxationLengths(p, 3800.0, 0.0);
  // dfz = 0: sigma_kappa = PTX1·R0, sigma_alpha = PTY1·sin(2·atan(1/PTY2))·R0
  EXPECT_NEAR(at_nominal.sigma_kappa, 1.9021 * 0.376, 1e-12);
  EXPECT_NEAR(at_nominal.sigma_alpha, 1.8473 * std::sin(2.0 * std::atan(1.0 / 1.9465)) * 0.376,
              1e-12);
  const RelaxationLengths unloaded = ComputeRelaxationLengths(p, 0.0, 0.0);
  EXPECT_EQ(unloaded.sigma_kappa, 0.0);
  EXPECT_EQ(unloaded.sigma_alpha, 0.0);
  const RelaxationParams params = MakeRelaxationParams(p);
  EXPECT_EQ(params.max_abs_kappa, 1.5);
  EXPECT_EQ(params.max_abs_alpha, 1.5);
}

}  // namespace
}  // namespace omnisteer::plant
