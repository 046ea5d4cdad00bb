#include "omnisteer/core/fast_math.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>
#include <vector>

namespace omnisteer {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
// target relative error (≈ 4.5 units in the last place)
constexpr double kRelTol = 1e-15;

double RelativeError(double got, double want) {
  if (got == want) return 0.0;
  return std::abs(got - want) / std::abs(want);
}

bool SameBits(double a, double b) {
  std::uint64_t ia = 0;
  std::uint64_t ib = 0;
  std::memcpy(&ia, &a, sizeof a);
  std::memcpy(&ib, &b, sizeof b);
  return ia == ib;
}

/// Dense arguments: a uniform grid on [−range, range] plus a logarithmic one of both signs.
std::vector<double> Grid(double range, int uniform, double log_min, double log_max) {
  std::vector<double> xs;
  for (int i = 0; i <= uniform; ++i) xs.push_back(-range + 2.0 * range * i / uniform);
  for (double e = log_min; e <= log_max; e += 0.001) {
    xs.push_back(std::pow(10.0, e));
    xs.push_back(-std::pow(10.0, e));
  }
  return xs;
}

TEST(FastMathTest, AtanMatchesStdOverDenseGrid) {
  double worst = 0.0;
  for (const double x : Grid(20.0, 400000, -300.0, 300.0)) {
    const double err = RelativeError(FastAtan(x), std::atan(x));
    worst = std::max(worst, err);
    ASSERT_LE(err, kRelTol) << x;
  }
  EXPECT_LE(worst, kRelTol);
  // the table breakpoints k/16, their neighbours and the switch at |x| = 1
  for (int k = 0; k <= 32; ++k) {
    for (const double x : {k / 32.0, std::nextafter(k / 32.0, 0.0), std::nextafter(k / 32.0, 2.0),
                           16.0 / (k + 1), 1.0 + k * 1e-16}) {
      EXPECT_LE(RelativeError(FastAtan(x), std::atan(x)), kRelTol) << x;
      EXPECT_LE(RelativeError(FastAtan(-x), std::atan(-x)), kRelTol) << x;
    }
  }
}

TEST(FastMathTest, AtanEdgeCases) {
  EXPECT_TRUE(SameBits(FastAtan(0.0), 0.0));
  EXPECT_TRUE(SameBits(FastAtan(-0.0), -0.0));
  EXPECT_EQ(FastAtan(kInf), std::atan(kInf));
  EXPECT_EQ(FastAtan(-kInf), std::atan(-kInf));
  EXPECT_TRUE(std::isnan(FastAtan(kNan)));
  EXPECT_TRUE(std::isnan(FastAtan(-kNan)));
  const double tiny = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(FastAtan(tiny), tiny);
  EXPECT_EQ(FastAtan(-tiny), -tiny);
  EXPECT_EQ(FastAtan(1e-200), 1e-200);
  const double huge = std::numeric_limits<double>::max();
  EXPECT_EQ(FastAtan(huge), std::atan(huge));
  EXPECT_EQ(FastAtan(-huge), std::atan(-huge));
  EXPECT_LE(RelativeError(FastAtan(1.0), std::numbers::pi / 4.0), 2.3e-16);
}

TEST(FastMathTest, SinCosMatchStdOverDenseGrid) {
  double worst = 0.0;
  for (const double x : Grid(50.0, 400000, -300.0, 4.9)) {
    double s = 0.0;
    double c = 0.0;
    FastSinCos(x, &s, &c);
    const double es = RelativeError(s, std::sin(x));
    const double ec = RelativeError(c, std::cos(x));
    worst = std::max({worst, es, ec});
    ASSERT_LE(es, kRelTol) << x;
    ASSERT_LE(ec, kRelTol) << x;
    EXPECT_EQ(FastSin(x), s);
    EXPECT_EQ(FastCos(x), c);
  }
  EXPECT_LE(worst, kRelTol);
}

TEST(FastMathTest, SinCosNearMultiplesOfHalfPi) {
  // the zeros of sin and cos, where the reduction must keep relative accuracy
  for (int n = -2000; n <= 2000; ++n) {
    const double m = n * (std::numbers::pi / 2.0);
    for (const double x : {m, std::nextafter(m, -kInf), std::nextafter(m, kInf), m + 1e-9}) {
      EXPECT_LE(RelativeError(FastSin(x), std::sin(x)), kRelTol) << n << " " << x;
      EXPECT_LE(RelativeError(FastCos(x), std::cos(x)), kRelTol) << n << " " << x;
    }
  }
  // and the largest arguments that are still reduced here, and the first beyond
  for (const double x : {99999.0, 99999.999, 1e5, 1e5 + 1.0, 1e10, 1e300}) {
    EXPECT_LE(RelativeError(FastSin(x), std::sin(x)), kRelTol) << x;
    EXPECT_LE(RelativeError(FastCos(x), std::cos(x)), kRelTol) << x;
  }
}

TEST(FastMathTest, SinCosTanEdgeCases) {
  EXPECT_TRUE(SameBits(FastSin(0.0), 0.0));
  EXPECT_TRUE(SameBits(FastSin(-0.0), -0.0));
  EXPECT_EQ(FastCos(0.0), 1.0);
  EXPECT_EQ(FastCos(-0.0), 1.0);
  EXPECT_TRUE(SameBits(FastTan(0.0), 0.0));
  EXPECT_TRUE(SameBits(FastTan(-0.0), -0.0));
  const double tiny = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(FastSin(tiny), tiny);
  EXPECT_EQ(FastTan(-tiny), -tiny);
  for (const double x : {kInf, -kInf, kNan}) {
    EXPECT_TRUE(std::isnan(FastSin(x)));
    EXPECT_TRUE(std::isnan(FastCos(x)));
    EXPECT_TRUE(std::isnan(FastTan(x)));
  }
}

TEST(FastMathTest, TanMatchesStd) {
  for (const double x : Grid(1.57, 200000, -300.0, 4.9)) {
    ASSERT_LE(RelativeError(FastTan(x), std::tan(x)), 2.0 * kRelTol) << x;
  }
}

TEST(FastMathTest, ResultsAreReproducible) {
  // the same input gives the same bits (no state, no rounding-mode dependence here)
  for (const double x : {0.3, -1.7, 12.5, 1e4, 3e-9}) {
    EXPECT_TRUE(SameBits(FastAtan(x), FastAtan(x)));
    EXPECT_TRUE(SameBits(FastSin(x), FastSin(x)));
    EXPECT_TRUE(SameBits(FastCos(x), FastCos(x)));
  }
}

}  // namespace
}  // namespace omnisteer
