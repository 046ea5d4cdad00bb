#include "omnisteer/core/internal/lanes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

namespace omnisteer {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

/// |got − want| in units of the last place of `want` (want computed in long double).
double Ulps(double got, long double want) {
  if (std::isnan(got) && std::isnan(want)) return 0.0;
  const double w = static_cast<double>(want);
  if (w == 0.0) return got == 0.0 ? 0.0 : kInf;
  const double ulp = std::nextafter(std::abs(w), kInf) - std::abs(w);
  return static_cast<double>(std::abs(static_cast<long double>(got) - want) / ulp);
}

/// A uniform grid on [−range, range] plus a logarithmic one of both signs.
std::vector<double> Grid(double range, int uniform, double log_min, double log_max) {
  std::vector<double> xs;
  for (int i = 0; i <= uniform; ++i) xs.push_back(-range + 2.0 * range * i / uniform);
  for (double e = log_min; e <= log_max; e += 0.001) {
    xs.push_back(std::pow(10.0, e));
    xs.push_back(-std::pow(10.0, e));
  }
  return xs;
}

/// The largest error in ulps of `lanes_f` against `exact` over `xs`, lanes filled in turn.
template <typename LaneF, typename ExactF>
double WorstUlps(const std::vector<double>& xs, LaneF lanes_f, ExactF exact) {
  double worst = 0.0;
  for (std::size_t i = 0; i + kLaneWidth <= xs.size(); i += kLaneWidth) {
    Lanes x;
    for (int k = 0; k < kLaneWidth; ++k) x[k] = xs[i + k];
    const Lanes y = lanes_f(x);
    for (int k = 0; k < kLaneWidth; ++k) {
      worst = std::max(worst, Ulps(y[k], exact(static_cast<long double>(x[k]))));
    }
  }
  return worst;
}

TEST(LanesTest, AtanIsWithinTwoUlpsEverywhere) {
  const double worst = WorstUlps(
      Grid(20.0, 400000, -300.0, 300.0), [](Lanes x) { return lanes::Atan(x); },
      [](long double x) { return std::atan(x); });
  EXPECT_LE(worst, 2.0);
  // the three branches meet without a step: across tan(π/8) and tan(3π/8)
  for (const double edge : {0.41421356237309503, 2.414213562373095}) {
    const Lanes x = {std::nextafter(edge, 0.0), edge, std::nextafter(edge, 3.0), 1.0};
    const Lanes y = lanes::Atan(x);
    EXPECT_LE(y[0], y[1]);
    EXPECT_LE(y[1], y[2]);
    EXPECT_DOUBLE_EQ(y[3], std::numbers::pi / 4.0);
  }
}

TEST(LanesTest, AtanLimitsAndSpecialValues) {
  const Lanes y = lanes::Atan(Lanes{kInf, -kInf, kNan, 0.0});
  EXPECT_EQ(y[0], std::numbers::pi / 2.0);
  EXPECT_EQ(y[1], -std::numbers::pi / 2.0);
  EXPECT_TRUE(std::isnan(y[2]));
  EXPECT_EQ(y[3], 0.0);
  // odd: atan(−x) = −atan(x) bit for bit
  const Lanes x = {0.3, 1.7, 12.0, 1e-8};
  const Lanes a = lanes::Atan(x);
  const Lanes b = lanes::Atan(-x);
  for (int k = 0; k < kLaneWidth; ++k) EXPECT_EQ(a[k], -b[k]);
}

TEST(LanesTest, Atan2CoversAllFourQuadrants) {
  double worst = 0.0;
  for (double angle = -3.14159; angle < 3.14159; angle += 0.001) {
    const Lanes x = {std::cos(angle), 2.0 * std::cos(angle), 1e-3 * std::cos(angle), 1.0};
    const Lanes y = {std::sin(angle), 2.0 * std::sin(angle), 1e-3 * std::sin(angle), 0.0};
    const Lanes a = lanes::Atan2(y, x);
    for (int k = 0; k < kLaneWidth; ++k) {
      worst = std::max(worst, Ulps(a[k], std::atan2(static_cast<long double>(y[k]),
                                                    static_cast<long double>(x[k]))));
    }
  }
  EXPECT_LE(worst, 4.0);
  const Lanes a = lanes::Atan2(Lanes{1.0, -1.0, 0.0, 0.0}, Lanes{0.0, 0.0, 0.0, -1.0});
  EXPECT_EQ(a[0], std::numbers::pi / 2.0);
  EXPECT_EQ(a[1], -std::numbers::pi / 2.0);
  EXPECT_EQ(a[2], 0.0);
  EXPECT_EQ(a[3], std::numbers::pi);
}

TEST(LanesTest, SinAndCosAreWithinTwoUlpsInTheReductionRange) {
  const std::vector<double> xs = Grid(200.0, 400000, -300.0, 4.9);
  const double worst_sin = WorstUlps(
      xs, [](Lanes x) { return lanes::Sin(x); }, [](long double x) { return std::sin(x); });
  const double worst_cos = WorstUlps(
      xs, [](Lanes x) { return lanes::Cos(x); }, [](long double x) { return std::cos(x); });
  // near a zero of sin or cos the ulp of the result is tiny: measure those relative to 1
  EXPECT_LE(worst_sin, 2.0);
  EXPECT_LE(worst_cos, 2.0);
}

TEST(LanesTest, TanIsWithinThreeUlpsOnTheSeriesAndTheQuotientBranch) {
  // small arguments (all lanes on the series) and ordinary ones (sin/cos quotient)
  const double small = WorstUlps(
      Grid(0.0625, 100000, -300.0, std::log10(0.0625)), [](Lanes x) { return lanes::Tan(x); },
      [](long double x) { return std::tan(x); });
  const double large = WorstUlps(
      Grid(1.5, 100000, -300.0, 0.17), [](Lanes x) { return lanes::Tan(x); },
      [](long double x) { return std::tan(x); });
  EXPECT_LE(small, 2.0);
  EXPECT_LE(large, 3.0);
  // the branch is chosen lane by lane: a lane beyond the series limit changes no other lane
  const Lanes mixed = lanes::Tan(Lanes{0.01, -0.05, 0.0625, 0.7});
  const Lanes series = lanes::Tan(Lanes{0.01, -0.05, 0.0625, 0.0});
  for (int k = 0; k < 3; ++k) EXPECT_EQ(mixed[k], series[k]);
}

TEST(LanesTest, SinCosOutsideTheReductionRangeFallBackToCmath) {
  Lanes s;
  Lanes c;
  lanes::SinCos(Lanes{1e7, kInf, kNan, std::numbers::pi / 6.0}, &s, &c);
  EXPECT_EQ(s[0], std::sin(1e7));
  EXPECT_EQ(c[0], std::cos(1e7));
  EXPECT_TRUE(std::isnan(s[1]) && std::isnan(c[1]));
  EXPECT_TRUE(std::isnan(s[2]) && std::isnan(c[2]));
  EXPECT_NEAR(s[3], 0.5, 1e-16);
  EXPECT_NEAR(c[3], std::sqrt(3.0) / 2.0, 2e-16);
  // sin² + cos² = 1 over many turns
  for (double x = -1000.0; x < 1000.0; x += 0.37) {
    lanes::SinCos(lanes::Splat(x), &s, &c);
    EXPECT_NEAR(s[0] * s[0] + c[0] * c[0], 1.0, 4e-16) << x;
  }
}

TEST(LanesTest, ExpIsWithinTwoUlpsAndClampsItsRange) {
  std::vector<double> xs;
  for (int i = 0; i <= 200000; ++i) xs.push_back(-700.0 + 1400.0 * i / 200000.0);
  for (double e = -300.0; e <= 1.0; e += 0.001) {
    xs.push_back(std::pow(10.0, e));
    xs.push_back(-std::pow(10.0, e));
  }
  const double worst = WorstUlps(
      xs, [](Lanes x) { return lanes::Exp(x); }, [](long double x) { return std::exp(x); });
  EXPECT_LE(worst, 2.0);
  const Lanes y = lanes::Exp(Lanes{-1e4, 1e4, kNan, 0.0});
  EXPECT_GT(y[0], 0.0);
  EXPECT_LT(y[0], 1e-307);
  EXPECT_TRUE(std::isfinite(y[1]));
  EXPECT_TRUE(std::isnan(y[2]));
  EXPECT_EQ(y[3], 1.0);
}

TEST(LanesTest, Expm1IsWithinTwoUlpsDownToTinyArguments) {
  std::vector<double> xs;
  for (int i = 0; i <= 200000; ++i) xs.push_back(-40.0 + 80.0 * i / 200000.0);
  for (double e = -300.0; e <= 1.0; e += 0.001) {
    xs.push_back(std::pow(10.0, e));
    xs.push_back(-std::pow(10.0, e));
  }
  const double worst = WorstUlps(
      xs, [](Lanes x) { return lanes::Expm1(x); }, [](long double x) { return std::expm1(x); });
  EXPECT_LE(worst, 2.0);
}

TEST(LanesTest, ExpDecayGivesExpm1AndTheLagFactor) {
  double worst = 0.0;
  std::vector<double> zs = {0.0};
  for (double e = -300.0; e <= 2.5; e += 0.001) zs.push_back(std::pow(10.0, e));
  for (std::size_t i = 0; i + kLaneWidth <= zs.size(); i += kLaneWidth) {
    Lanes z;
    for (int k = 0; k < kLaneWidth; ++k) z[k] = zs[i + k];
    Lanes minus_one;
    Lanes phi;
    lanes::ExpDecay(z, &minus_one, &phi);
    const Lanes m = lanes::Expm1(-z);
    for (int k = 0; k < kLaneWidth; ++k) {
      EXPECT_EQ(minus_one[k], m[k]) << z[k];
      const long double zl = z[k];
      const long double want = zl == 0.0L ? 1.0L : -std::expm1(-zl) / zl;
      worst = std::max(worst, Ulps(phi[k], want));
    }
  }
  EXPECT_LE(worst, 3.0);
}

// When every lane is in the kernel's range the functions skip their range reduction; a lane
// out of range sends all four through it. The other lanes' bits must not change.
TEST(LanesTest, SkippingTheReductionGivesTheSameBits) {
  for (double v = -0.78; v <= 0.78; v += 0.0173) {
    const Lanes small = {v, 0.5 * v, 0.25 * v, -v};
    const Lanes mixed = {v, 0.5 * v, 0.25 * v, 3.0};
    Lanes s1, c1, s2, c2;
    lanes::SinCos(small, &s1, &c1);
    lanes::SinCos(mixed, &s2, &c2);
    const Lanes x_small = 0.5 * small;  // |x| < tan(π/8) and < ln2/2
    const Lanes x_mixed = {x_small[0], x_small[1], x_small[2], 3.0};
    const Lanes a1 = lanes::Atan(x_small), a2 = lanes::Atan(x_mixed);
    const Lanes e1 = lanes::Expm1(x_small), e2 = lanes::Expm1(x_mixed);
    const Lanes x1 = lanes::Exp(x_small), x2 = lanes::Exp(x_mixed);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(s1[k], s2[k]) << v;
      EXPECT_EQ(c1[k], c2[k]) << v;
      EXPECT_EQ(a1[k], a2[k]) << v;
      EXPECT_EQ(e1[k], e2[k]) << v;
      EXPECT_EQ(x1[k], x2[k]) << v;
    }
  }
}

TEST(LanesTest, TransposeSwapsRowsAndColumnsAndLoadStoreCopy) {
  const Lanes a{1, 2, 3, 4}, b{5, 6, 7, 8}, c{9, 10, 11, 12}, d{13, 14, 15, 16};
  Lanes r[4];
  lanes::Transpose(a, b, c, d, r);
  const Lanes rows[4] = {a, b, c, d};
  for (int j = 0; j < 4; ++j) {
    for (int k = 0; k < 4; ++k) EXPECT_EQ(r[j][k], rows[k][j]) << j << " " << k;
  }
  // unaligned: one double past the start of an array
  double buffer[6] = {0, -1, -2, -3, -4, 0};
  const Lanes loaded = lanes::Load(buffer + 1);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(loaded[k], -1.0 - k);
  lanes::Store(a, buffer + 1);
  EXPECT_EQ(buffer[0], 0.0);
  EXPECT_EQ(buffer[1], 1.0);
  EXPECT_EQ(buffer[4], 4.0);
  EXPECT_EQ(buffer[5], 0.0);
}

// each lane of Sums is its argument's lanes added as (x0 + x1) + (x2 + x3), to the bit: values
// chosen so that another order rounds differently
TEST(LanesTest, SumsAddEachArgumentsLanesInPairs) {
  const Lanes a{1.0, 1e-16, -1.0, 1e-16};  // (1 + 1e-16) + (−1 + 1e-16) = 1.1102e-16
  const Lanes b{1e16, 1.0, -1e16, 1.0};    // (1e16 + 1) + (−1e16 + 1) = 0: each 1 is rounded off
  const Lanes c{0.1, 0.2, 0.3, 0.4};
  const Lanes d{-2.5, 0.0, 7.0, -3.25};
  const Lanes sums = lanes::Sums(a, b, c, d);
  const Lanes args[4] = {a, b, c, d};
  for (int j = 0; j < 4; ++j) {
    const Lanes& x = args[j];
    EXPECT_EQ(sums[j], (x[0] + x[1]) + (x[2] + x[3])) << j;
  }
  EXPECT_NE(sums[0], ((a[0] + a[2]) + a[1]) + a[3]);  // the order shows in the bits
  EXPECT_EQ(sums[1], 0.0);
  EXPECT_EQ(sums[3], 1.25);
}

TEST(LanesTest, SelectionHelpersFollowTheStdSemantics) {
  const Lanes a = {1.0, -2.0, 3.0, kNan};
  const Lanes b = {2.0, -3.0, 3.0, 0.0};
  const Lanes lo = lanes::Min(a, b);
  const Lanes hi = lanes::Max(a, b);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(lo[k], std::min(a[k], b[k]));
    EXPECT_EQ(hi[k], std::max(a[k], b[k]));
  }
  const Lanes c = lanes::Clamp(Lanes{-5.0, 0.5, 5.0, kNan}, -1.0, 1.0);
  EXPECT_EQ(c[0], -1.0);
  EXPECT_EQ(c[1], 0.5);
  EXPECT_EQ(c[2], 1.0);
  EXPECT_TRUE(std::isnan(c[3]));
  const Lanes s = lanes::SignOf(Lanes{-0.5, 0.0, -0.0, 7.0});
  EXPECT_EQ(s[0], -1.0);
  EXPECT_EQ(s[1], 1.0);
  EXPECT_EQ(s[2], 1.0);
  EXPECT_EQ(s[3], 1.0);
  const LaneMask finite = lanes::IsFinite(Lanes{1.0, kInf, kNan, -3.0});
  EXPECT_NE(finite[0], 0);
  EXPECT_EQ(finite[1], 0);
  EXPECT_EQ(finite[2], 0);
  EXPECT_NE(finite[3], 0);
  const Lanes z = lanes::SelectOrZero(Lanes{1.0, 2.0, 3.0, 4.0} > 2.5, Lanes{5.0, 6.0, 7.0, 8.0});
  EXPECT_EQ(z[0], 0.0);
  EXPECT_EQ(z[1], 0.0);
  EXPECT_EQ(z[2], 7.0);
  EXPECT_EQ(z[3], 8.0);
  EXPECT_EQ(lanes::Abs(lanes::Splat(-0.0))[0], 0.0);
  EXPECT_FALSE(std::signbit(lanes::Abs(lanes::Splat(-0.0))[0]));
}

// Eight lanes are two sets of four side by side: lane by lane the same bits as the four-lane
// functions, also when one set takes a branch (atan's reduction, sin/cos's quadrants, the
// cmath fallback) and the other does not.
TEST(LanesTest, EightLanesGiveTheBitsOfFourLanesEachHalf) {
  const auto same = [](Lanes a, Lanes b) {
    for (int k = 0; k < kLaneWidth; ++k) {
      if (std::isnan(a[k]) && std::isnan(b[k])) continue;
      if (std::bit_cast<std::uint64_t>(a[k]) != std::bit_cast<std::uint64_t>(b[k])) return false;
    }
    return true;
  };
  const std::vector<Lanes> sets = {
      Lanes{0.1, -0.2, 0.3, 1e-9},        // no reduction anywhere
      Lanes{0.5, -3.0, 100.0, -0.0},      // atan reduced (mid, big), sin/cos in other quadrants
      Lanes{1e7, kInf, kNan, 2.5},        // beyond sin/cos's reduction range, non-finite
      Lanes{-1e-300, 0.41, 0.42, -2.41},  // around atan's range limits
      Lanes{0.34, 0.35, -800.0, 720.0},   // around exp's kernel range, beyond its clamp
  };
  for (const Lanes& a : sets) {
    for (const Lanes& b : sets) {
      const Lanes8 x = lanes::Join(a, b);
      EXPECT_TRUE(same(lanes::Low(lanes::Atan(x)), lanes::Atan(a)));
      EXPECT_TRUE(same(lanes::High(lanes::Atan(x)), lanes::Atan(b)));
      Lanes8 s8;
      Lanes8 c8;
      lanes::SinCos(x, &s8, &c8);
      Lanes s;
      Lanes c;
      lanes::SinCos(a, &s, &c);
      EXPECT_TRUE(same(lanes::Low(s8), s) && same(lanes::Low(c8), c));
      lanes::SinCos(b, &s, &c);
      EXPECT_TRUE(same(lanes::High(s8), s) && same(lanes::High(c8), c));
      EXPECT_TRUE(same(lanes::High(lanes::Sin(x)), lanes::Sin(b)));
      EXPECT_TRUE(same(lanes::Low(lanes::Cos(x)), lanes::Cos(a)));
      const Lanes8 r = lanes::Sqrt(lanes::Join(lanes::Abs(a), lanes::Abs(b)));
      EXPECT_TRUE(same(lanes::Low(r), lanes::Sqrt(lanes::Abs(a))));
      EXPECT_TRUE(same(lanes::High(r), lanes::Sqrt(lanes::Abs(b))));
      EXPECT_EQ(lanes::Any(lanes::Join(a, b) > 50.0), lanes::Any(a > 50.0) || lanes::Any(b > 50.0));
      // e^x − 1 (reduced beyond ±ln2/2, clamped beyond [−708, 709]) and a lag's decay (z ≥ 0)
      EXPECT_TRUE(same(lanes::Low(lanes::Expm1(x)), lanes::Expm1(a)));
      EXPECT_TRUE(same(lanes::High(lanes::Expm1(x)), lanes::Expm1(b)));
      Lanes8 m8;
      Lanes8 phi8;
      lanes::ExpDecay(lanes::Join(lanes::Abs(a), lanes::Abs(b)), &m8, &phi8);
      Lanes m;
      Lanes phi;
      lanes::ExpDecay(lanes::Abs(a), &m, &phi);
      EXPECT_TRUE(same(lanes::Low(m8), m) && same(lanes::Low(phi8), phi));
      lanes::ExpDecay(lanes::Abs(b), &m, &phi);
      EXPECT_TRUE(same(lanes::High(m8), m) && same(lanes::High(phi8), phi));
    }
  }
}

}  // namespace
}  // namespace omnisteer
