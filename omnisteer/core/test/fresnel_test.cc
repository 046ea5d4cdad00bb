#include "omnisteer/core/fresnel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

namespace omnisteer {
namespace {

constexpr double kPiValue = std::numbers::pi;

// adaptive Simpson quadrature, independent of the code under test
double Simpson(const std::function<double(double)>& f, double a, double b, double fa, double fm,
               double fb, double whole, double tol, int depth) {
  const double m = 0.5 * (a + b);
  const double lm = 0.5 * (a + m);
  const double rm = 0.5 * (m + b);
  const double flm = f(lm);
  const double frm = f(rm);
  const double left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
  const double right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
  if (depth <= 0 || std::abs(left + right - whole) <= 15.0 * tol) {
    return left + right + (left + right - whole) / 15.0;
  }
  return Simpson(f, a, m, fa, flm, fm, left, 0.5 * tol, depth - 1) +
         Simpson(f, m, b, fm, frm, fb, right, 0.5 * tol, depth - 1);
}

double Integrate(const std::function<double(double)>& f, double a, double b, double tol) {
  // split into panels so the recursion starts from a resolved integrand
  const int panels = 64;
  double sum = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double lo = a + (b - a) * p / panels;
    const double hi = a + (b - a) * (p + 1) / panels;
    const double flo = f(lo);
    const double fhi = f(hi);
    const double fm = f(0.5 * (lo + hi));
    sum += Simpson(f, lo, hi, flo, fm, fhi, (hi - lo) / 6.0 * (flo + 4.0 * fm + fhi), tol / panels,
                   40);
  }
  return sum;
}

TEST(FresnelTest, KnownValueAtOne) {
  const FresnelValues v = Fresnel(1.0);
  EXPECT_NEAR(v.c, 0.7798934003768228, 1e-15);
  EXPECT_NEAR(v.s, 0.4382591473903548, 1e-15);
}

TEST(FresnelTest, ZeroAndOddSymmetry) {
  EXPECT_EQ(Fresnel(0.0).c, 0.0);
  EXPECT_EQ(Fresnel(0.0).s, 0.0);
  for (double x : {0.3, 1.2, 1.5, 1.6, 3.7, 12.0}) {
    EXPECT_EQ(Fresnel(-x).c, -Fresnel(x).c) << x;
    EXPECT_EQ(Fresnel(-x).s, -Fresnel(x).s) << x;
  }
}

TEST(FresnelTest, LimitAtInfinity) {
  // C(x) = 1/2 + sin(πx²/2)/(πx) + O(x⁻³), S(x) = 1/2 − cos(πx²/2)/(πx) + O(x⁻³)
  for (double x : {1e3, 1e5, 1e8}) {
    const FresnelValues v = Fresnel(x);
    const double bound = 1.0 / (kPiValue * x) + 1e-15;
    EXPECT_NEAR(v.c, 0.5, bound) << x;
    EXPECT_NEAR(v.s, 0.5, bound) << x;
  }
  // x = 1e3: x² is a multiple of 4, so sin(πx²/2) = 0 and cos(πx²/2) = 1 exactly; with the
  // auxiliary functions f ≈ 1/(πx) − 3/(π³x⁵), g ≈ 1/(π²x³): C = 1/2 − g, S = 1/2 − f
  const double x = 1000.0;
  const FresnelValues v = Fresnel(x);
  EXPECT_NEAR(v.c, 0.5 - 1.0 / (kPiValue * kPiValue * x * x * x), 1e-16);
  EXPECT_NEAR(v.s, 0.5 - 1.0 / (kPiValue * x), 1e-15);
}

TEST(FresnelTest, AgreesWithNumericalIntegration) {
  for (double x : {0.1, 0.5, 1.0, 1.49, 1.5, 1.51, 2.0, 2.5, 3.3, 5.0, 7.25}) {
    const double c =
        Integrate([](double t) { return std::cos(kPiValue * t * t / 2.0); }, 0.0, x, 1e-15);
    const double s =
        Integrate([](double t) { return std::sin(kPiValue * t * t / 2.0); }, 0.0, x, 1e-15);
    const FresnelValues v = Fresnel(x);
    EXPECT_NEAR(v.c, c, 2e-14) << x;
    EXPECT_NEAR(v.s, s, 2e-14) << x;
  }
}

TEST(FresnelTest, SeriesAndContinuedFractionMeetSmoothly) {
  // the derivative is cos/sin(π x²/2): a central difference across the switch point matches
  const double x = 1.5;
  const double h = 1e-5;
  const double dc = (Fresnel(x + h).c - Fresnel(x - h).c) / (2.0 * h);
  const double ds = (Fresnel(x + h).s - Fresnel(x - h).s) / (2.0 * h);
  EXPECT_NEAR(dc, std::cos(kPiValue * x * x / 2.0), 1e-8);
  EXPECT_NEAR(ds, std::sin(kPiValue * x * x / 2.0), 1e-8);
}

struct Reference {
  double x;
  double y;
};

Reference IntegrateClothoid(const ClothoidStart& c, double s) {
  auto theta = [&](double u) {
    return c.heading + c.curvature * u + 0.5 * c.curvature_rate * u * u;
  };
  return {c.x + Integrate([&](double u) { return std::cos(theta(u)); }, 0.0, s, 1e-14),
          c.y + Integrate([&](double u) { return std::sin(theta(u)); }, 0.0, s, 1e-14)};
}

TEST(ClothoidTest, EndPointAgreesWithNumericalIntegration) {
  // entry clothoid, exit clothoid, a clothoid between two curvatures, right-hand turns
  const ClothoidStart cases[] = {
      {0.0, 0.0, 0.0, 0.0, 0.0256 / 15.0}, {3.0, -2.0, 0.7, 0.0256, -0.0256 / 15.0},
      {1.0, 1.0, -2.0, 0.05, 0.01},        {0.0, 0.0, 1.0, -0.02, -0.003},
      {0.0, 0.0, 0.0, 0.01, 1e-6},
  };
  for (const ClothoidStart& c : cases) {
    for (double s : {0.5, 7.0, 15.0, 40.0}) {
      const CurvePoint p = EvaluateClothoid(c, s);
      const Reference r = IntegrateClothoid(c, s);
      EXPECT_NEAR(p.x, r.x, 1e-11) << c.curvature << " " << c.curvature_rate << " s=" << s;
      EXPECT_NEAR(p.y, r.y, 1e-11) << c.curvature << " " << c.curvature_rate << " s=" << s;
      EXPECT_DOUBLE_EQ(p.heading, c.heading + c.curvature * s + 0.5 * c.curvature_rate * s * s);
    }
  }
}

TEST(ClothoidTest, StandardClothoidIsFresnel) {
  // θ = π s²/2 from the origin: p(s) = (C(s), S(s))
  const ClothoidStart c{0.0, 0.0, 0.0, 0.0, kPiValue};
  const CurvePoint p = EvaluateClothoid(c, 1.0);
  EXPECT_NEAR(p.x, 0.7798934003768228, 1e-15);
  EXPECT_NEAR(p.y, 0.4382591473903548, 1e-15);
}

TEST(ClothoidTest, ZeroRateIsArcOrLine) {
  const ClothoidStart line{1.0, 2.0, kPiValue / 4.0, 0.0, 0.0};
  const CurvePoint a = EvaluateClothoid(line, std::sqrt(2.0));
  EXPECT_NEAR(a.x, 2.0, 1e-15);
  EXPECT_NEAR(a.y, 3.0, 1e-15);
  // quarter circle of radius 10 turning left from the origin heading +x: ends at (10, 10)
  const ClothoidStart arc{0.0, 0.0, 0.0, 0.1, 0.0};
  const CurvePoint b = EvaluateClothoid(arc, 5.0 * kPiValue);
  EXPECT_NEAR(b.x, 10.0, 1e-13);
  EXPECT_NEAR(b.y, 10.0, 1e-13);
  EXPECT_NEAR(b.heading, kPiValue / 2.0, 1e-15);
}

TEST(ClothoidTest, NegativeArcLengthRunsBackwards) {
  const ClothoidStart c{0.0, 0.0, 0.3, 0.02, 0.004};
  const CurvePoint forward = EvaluateClothoid(c, 10.0);
  // restart at the end with the end state and run back
  const ClothoidStart back{forward.x, forward.y, forward.heading, 0.02 + 0.004 * 10.0, 0.004};
  const CurvePoint p = EvaluateClothoid(back, -10.0);
  EXPECT_NEAR(p.x, 0.0, 1e-12);
  EXPECT_NEAR(p.y, 0.0, 1e-12);
  EXPECT_NEAR(p.heading, 0.3, 1e-14);
}

}  // namespace
}  // namespace omnisteer
