#include "omnisteer/report/decimate.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace omnisteer::report {
namespace {

std::vector<double> Ramp(std::size_t n) {
  std::vector<double> t(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = 0.001 * static_cast<double>(i);
  return t;
}

TEST(DecimateTest, ShortSeriesAreKeptAsTheyAre) {
  const std::vector<double> t = Ramp(100), y(100, 2.5);
  const MinMaxPlan plan = PlanMinMax(100, 100);
  EXPECT_FALSE(plan.thinned);
  EXPECT_EQ(plan.size(), 100u);
  EXPECT_EQ(MinMaxTime(plan, t), t);
  EXPECT_EQ(MinMaxValues(plan, y), y);
}

TEST(DecimateTest, ExactLengthFirstAndLastPointAndEveryExtreme) {
  const std::size_t n = 60001;  // 60 s at 1 kHz
  const std::size_t max_points = 4000;
  const std::vector<double> t = Ramp(n);
  std::vector<double> y(n);
  for (std::size_t i = 0; i < n; ++i) y[i] = std::sin(0.37 * t[i]) + 0.1 * std::sin(91.0 * t[i]);
  y[12345] = 7.0;   // one-sample spike up
  y[40000] = -9.0;  // and down
  y[0] = 0.25;
  y[n - 1] = -0.75;
  const MinMaxPlan plan = PlanMinMax(n, max_points);
  ASSERT_TRUE(plan.thinned);
  const std::size_t buckets = (max_points - 2) / 2;
  EXPECT_EQ(plan.bucket_begin.size(), buckets);
  EXPECT_EQ(plan.size(), 2 + 2 * buckets);
  EXPECT_LE(plan.size(), max_points);
  const std::vector<double> td = MinMaxTime(plan, t);
  const std::vector<double> yd = MinMaxValues(plan, y);
  ASSERT_EQ(td.size(), plan.size());
  ASSERT_EQ(yd.size(), plan.size());
  EXPECT_EQ(td.front(), t.front());
  EXPECT_EQ(td.back(), t.back());
  EXPECT_EQ(yd.front(), 0.25);
  EXPECT_EQ(yd.back(), -0.75);
  EXPECT_EQ(*std::max_element(yd.begin(), yd.end()), 7.0);
  EXPECT_EQ(*std::min_element(yd.begin(), yd.end()), -9.0);
  EXPECT_TRUE(std::is_sorted(td.begin(), td.end()));
  // every bucket's own extremes are among the output, in order of occurrence
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t first = plan.bucket_begin[b];
    const std::size_t end = b + 1 < buckets ? plan.bucket_begin[b + 1] : n - 1;
    ASSERT_GE(end - first, 2u);
    const auto lo = std::min_element(y.begin() + first, y.begin() + end);
    const auto hi = std::max_element(y.begin() + first, y.begin() + end);
    const double a = yd[1 + 2 * b], c = yd[2 + 2 * b];
    if (lo < hi) {
      EXPECT_EQ(a, *lo);
      EXPECT_EQ(c, *hi);
    } else {
      EXPECT_EQ(a, *hi);
      EXPECT_EQ(c, *lo);
    }
    EXPECT_EQ(td[1 + 2 * b], t[first]);
    EXPECT_EQ(td[2 + 2 * b], t[end - 1]);
  }
}

TEST(DecimateTest, BucketsCoverEveryInnerRowOnce) {
  const MinMaxPlan plan = PlanMinMax(1003, 10);  // 4 buckets over rows 1 … 1001
  ASSERT_EQ(plan.bucket_begin.size(), 4u);
  EXPECT_EQ(plan.bucket_begin.front(), 1u);
  std::size_t covered = 0;
  for (std::size_t b = 0; b < 4; ++b) {
    const std::size_t end = b + 1 < 4 ? plan.bucket_begin[b + 1] : 1002;
    covered += end - plan.bucket_begin[b];
    EXPECT_NEAR(static_cast<double>(end - plan.bucket_begin[b]), 1001.0 / 4.0, 1.0);
  }
  EXPECT_EQ(covered, 1001u);
}

TEST(DecimateTest, StrideKeepsFirstAndLastRowWithinTheLimit) {
  for (std::size_t n : {1u, 2u, 10u, 11u, 2000u, 2001u, 60001u}) {
    for (std::size_t m : {2u, 3u, 4u, 2000u}) {
      const std::vector<std::size_t> rows = StrideRows(n, m);
      ASSERT_FALSE(rows.empty());
      EXPECT_EQ(rows.front(), 0u);
      EXPECT_EQ(rows.back(), n - 1);
      EXPECT_LE(rows.size(), std::max<std::size_t>(m, 1)) << n << " " << m;
      EXPECT_TRUE(std::is_sorted(rows.begin(), rows.end()));
      if (n <= m) {
        EXPECT_EQ(rows.size(), n);
      }
    }
  }
  const std::vector<std::size_t> rows = StrideRows(10, 4);  // k = 3
  EXPECT_EQ(rows, (std::vector<std::size_t>{0, 3, 6, 9}));
}

}  // namespace
}  // namespace omnisteer::report
