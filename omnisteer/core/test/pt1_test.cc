// PT1: the exact discretisation reproduces the step response 1 − exp(−t/T) at every sample.

#include "omnisteer/core/pt1.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace omnisteer {
namespace {

TEST(Pt1Test, StepResponseIsExactForAnyStepSize) {
  const Pt1Params params{0.1};
  for (const double dt : {1e-3, 5e-3, 0.02, 0.07}) {
    const Pt1Model model = MakePt1Model(params, dt);
    Pt1State state{0.0, true};
    double t = 0.0;
    for (int k = 1; k <= static_cast<int>(std::lround(0.7 / dt)); ++k) {
      const double y = Step(model, 1.0, &state);
      t = k * dt;
      // y(t) = 1 − exp(−t/T)
      ASSERT_NEAR(y, 1.0 - std::exp(-t / 0.1), 1e-12) << "dt = " << dt << ", t = " << t;
    }
  }
}

TEST(Pt1Test, OneLongStepEqualsManyShortOnes) {
  const Pt1Params params{0.05};
  Pt1State a{0.3, true}, b{0.3, true};
  (void)Step(MakePt1Model(params, 0.25), -2.0, &a);
  const Pt1Model short_steps = MakePt1Model(params, 1e-3);
  for (int k = 0; k < 250; ++k) (void)Step(short_steps, -2.0, &b);
  // y(0.25) = u + (y0 − u)·exp(−0.25/T)
  const double expected = -2.0 + 2.3 * std::exp(-5.0);
  EXPECT_NEAR(a.y, expected, 1e-12);
  EXPECT_NEAR(b.y, expected, 1e-12);
}

// The model holds the gain of its own dt and T, whatever state it steps: one model's steps after
// another's continue from the state as it is.
TEST(Pt1Test, AModelIsItsStepAndTimeConstant) {
  Pt1State state{0.0, true};
  const Pt1Model slow_short = MakePt1Model(Pt1Params{0.1}, 1e-3);
  for (int k = 0; k < 10; ++k) (void)Step(slow_short, 1.0, &state);  // y = 1 − e^(−0.01/0.1)
  (void)Step(MakePt1Model(Pt1Params{0.1}, 0.05), 1.0, &state);       // + 0.05 s at T = 0.1
  const double y1 = 1.0 - std::exp(-0.01 / 0.1) * std::exp(-0.05 / 0.1);
  EXPECT_NEAR(state.y, y1, 1e-12);
  (void)Step(MakePt1Model(Pt1Params{0.02}, 0.05), 1.0, &state);  // same dt, new T
  EXPECT_NEAR(state.y, 1.0 - (1.0 - y1) * std::exp(-0.05 / 0.02), 1e-12);
  EXPECT_EQ(slow_short.gain, -std::expm1(-0.01));
  EXPECT_EQ(slow_short.time_constant, 0.1);
}

TEST(Pt1Test, ValueAfterOneTimeConstant) {
  Pt1State state{0.0, true};
  EXPECT_NEAR(Step(MakePt1Model(Pt1Params{0.1}, 0.1), 4.0, &state), 4.0 * (1.0 - std::exp(-1.0)), 1e-12);
}

TEST(Pt1Test, ZeroTimeConstantPassesThrough) {
  Pt1State state{5.0, true};
  const Pt1Model through = MakePt1Model(Pt1Params{0.0}, 0.005);
  EXPECT_EQ(Step(through, 1.25, &state), 1.25);
  EXPECT_EQ(Step(through, -3.0, &state), -3.0);
  EXPECT_EQ(Derivative(through, 7.0, state), 0.0);
}

TEST(Pt1Test, FirstStepTakesTheInput) {
  Pt1State state;
  const Pt1Model model = MakePt1Model(Pt1Params{0.1}, 0.005);
  EXPECT_EQ(Step(model, 0.8, &state), 0.8);
  EXPECT_TRUE(state.initialised);
  // then it lags as usual
  EXPECT_NEAR(Step(model, 1.8, &state), 0.8 + 1.0 * (1.0 - std::exp(-0.05)), 1e-12);
}

TEST(Pt1Test, NonPositiveStepLeavesTheValue) {
  Pt1State state{0.5, true};
  EXPECT_EQ(Step(MakePt1Model(Pt1Params{0.1}, 0.0), 3.0, &state), 0.5);
  EXPECT_EQ(Step(MakePt1Model(Pt1Params{0.1}, -1.0), 3.0, &state), 0.5);
}

TEST(Pt1Test, DerivativeIsTheRightHandSide) {
  const Pt1State state{0.25, true};
  // ẏ = (u − y)/T
  const Pt1Model model = MakePt1Model(Pt1Params{0.05}, 0.005);
  EXPECT_NEAR(Derivative(model, 1.0, state), 15.0, 1e-12);
  EXPECT_EQ(Derivative(model, 1.0, Pt1State{}), 0.0);
}

TEST(Pt1Test, ValidateRejectsNegativeOrNonFiniteTimeConstants) {
  EXPECT_TRUE(Validate(Pt1Params{0.0}, "t").empty());
  EXPECT_TRUE(Validate(Pt1Params{0.05}, "t").empty());
  const std::vector<std::string> negative =
      Validate(Pt1Params{-0.1}, "controller.steering.target_filter_time_constant_s");
  ASSERT_EQ(negative.size(), 1u);
  EXPECT_EQ(negative[0],
            "controller.steering.target_filter_time_constant_s: found -0.1 s, "
            "expected a finite time constant >= 0 (0 passes the input through)");
  const std::vector<std::string> nan = Validate(Pt1Params{std::nan("")}, "k");
  ASSERT_EQ(nan.size(), 1u);
  EXPECT_EQ(nan[0].rfind("k: found nan s", 0), 0u) << nan[0];
  const std::vector<std::string> inf =
      Validate(Pt1Params{std::numeric_limits<double>::infinity()}, "k");
  ASSERT_EQ(inf.size(), 1u);
  EXPECT_EQ(inf[0].rfind("k: found inf s", 0), 0u) << inf[0];
}

}  // namespace
}  // namespace omnisteer
