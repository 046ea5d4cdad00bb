#include "omnisteer/sweep/limit_search.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace omnisteer::sweep {
namespace {

// a monotone synthetic verdict: passes up to x* = 3.3
LimitEvaluator Threshold(double x_star, int* calls = nullptr) {
  return [x_star, calls](const std::vector<double>& values) {
    std::vector<LimitProbe> out;
    for (double v : values) out.push_back({v, v <= x_star, ""});
    if (calls != nullptr) ++*calls;
    return out;
  };
}

TEST(LimitSearchTest, BisectionFindsTheThresholdWithinTheTolerance) {
  int rounds = 0;
  const LimitResult r = FindLimit(0.0, 10.0, 0.01, 1, Threshold(3.3, &rounds));
  EXPECT_EQ(r.outcome, LimitOutcome::kFound);
  EXPECT_LE(r.limit, 3.3);
  EXPECT_GT(r.first_failure, 3.3);
  EXPECT_LE(r.first_failure - r.limit, 0.01);
  EXPECT_TRUE(r.monotone);
  // both ends, then ceil(log2(10 / 0.01)) = 10 halvings
  EXPECT_EQ(r.probes.size(), 12u);
  EXPECT_EQ(rounds, 11);
  EXPECT_EQ(r.probes[0].value, 0.0);
  EXPECT_EQ(r.probes[1].value, 10.0);
  EXPECT_EQ(r.probes[2].value, 5.0);
}

TEST(LimitSearchTest, ParallelRoundsNeedFewerRounds) {
  int rounds = 0;
  const LimitResult r = FindLimit(0.0, 10.0, 0.01, 3, Threshold(3.3, &rounds));
  EXPECT_EQ(r.outcome, LimitOutcome::kFound);
  EXPECT_LE(r.limit, 3.3);
  EXPECT_LE(r.first_failure - r.limit, 0.01);
  EXPECT_GT(r.first_failure, 3.3);
  // 4 sub-intervals per round: ceil(log4(1000)) = 5 rounds after the ends
  EXPECT_EQ(rounds, 6);
}

TEST(LimitSearchTest, ReportsARangeThatFailsOrPassesWhole) {
  const LimitResult low = FindLimit(5.0, 10.0, 0.1, 1, Threshold(3.3));
  EXPECT_EQ(low.outcome, LimitOutcome::kLowerFails);
  EXPECT_EQ(low.probes.size(), 2u);
  const LimitResult high = FindLimit(0.0, 3.0, 0.1, 1, Threshold(3.3));
  EXPECT_EQ(high.outcome, LimitOutcome::kUpperPasses);
  EXPECT_EQ(high.limit, 3.0);
  EXPECT_EQ(high.probes.size(), 2u);
}

TEST(LimitSearchTest, FlagsANonMonotoneVerdict) {
  // passes below 3 and in (7, 8): the first round of 3 points sees 2.5 pass, 5 fail, 7.5 pass
  const LimitEvaluator bumpy = [](const std::vector<double>& values) {
    std::vector<LimitProbe> out;
    for (double v : values) out.push_back({v, v < 3.0 || (v > 7.0 && v < 8.0), ""});
    return out;
  };
  const LimitResult r = FindLimit(0.0, 10.0, 0.01, 3, bumpy);
  EXPECT_FALSE(r.monotone);
  EXPECT_EQ(r.outcome, LimitOutcome::kFound);
  EXPECT_LT(r.limit, 3.0);
}

TEST(LimitSearchTest, RejectsAnEmptyRangeOrTolerance) {
  EXPECT_THROW((void)FindLimit(1.0, 1.0, 0.1, 1, Threshold(0.0)), std::invalid_argument);
  EXPECT_THROW((void)FindLimit(0.0, 1.0, 0.0, 1, Threshold(0.0)), std::invalid_argument);
}

}  // namespace
}  // namespace omnisteer::sweep
