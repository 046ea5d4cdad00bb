#include "omnisteer/core/fresnel.h"

#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

namespace omnisteer {

namespace {

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
constexpr double kHalfPi = std::numbers::pi / 2.0;
constexpr double kSeriesLimit = 1.5;
// positive nodes and weights of the 8-point Gauss–Legendre rule on [−1, 1]
constexpr double kNodes[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                              0.9602898564975363};
constexpr double kWeights[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                0.1012285362903763};

// power series of C and S; the terms alternate and the largest is below e^(πx²/2) ≈ 34 at
// x = 1.5, so the cancellation costs less than two digits
FresnelValues FresnelSeries(double x) {
  const double x2 = x * x;
  const double z = kHalfPi * x2;  // π x²/2
  const double z2 = z * z;
  double power_c = x;      // x · (−1)ⁿ z²ⁿ / (2n)!
  double power_s = x * z;  // x · (−1)ⁿ z²ⁿ⁺¹ / (2n+1)!
  double c = 0.0;
  double s = 0.0;
  for (int n = 0; n < 60; ++n) {
    const double tc = power_c / (4.0 * n + 1.0);
    const double ts = power_s / (4.0 * n + 3.0);
    c += tc;
    s += ts;
    if (std::abs(tc) <= kEpsilon * 1e-3 * std::abs(c) &&
        std::abs(ts) <= kEpsilon * 1e-3 * std::abs(s)) {
      break;
    }
    const double k = 2.0 * n;
    power_c *= -z2 / ((k + 1.0) * (k + 2.0));
    power_s *= -z2 / ((k + 2.0) * (k + 3.0));
  }
  return {c, s};
}

// (cos, sin) of π x²/2 with the argument reduced exactly: π x²/2 mod 2π = (π/2)·(x² mod 4)
std::complex<double> UnitPhase(double x) {
  const double p = x * x;
  const double e = std::fma(x, x, -p);  // x² = p + e exactly
  const double r = std::fmod(p, 4.0) + e;
  const double angle = kHalfPi * r;
  return {std::cos(angle), std::sin(angle)};
}

// continued fraction for x > kSeriesLimit
FresnelValues FresnelContinuedFraction(double x) {
  using Complex = std::complex<double>;
  constexpr double kTiny = 1e-300;
  const Complex w(0.0, -std::numbers::pi * x * x);  // 2z²
  // tail T = 1/(b1 + a2/(b2 + a3/(b3 + …))), b_k = w + 4k − 3, a_k = −(2k−3)(2k−2)
  Complex b = w + 1.0;
  Complex f = 1.0 / b;
  Complex d = f;
  Complex cc = 1.0 / kTiny;  // C₁ = b₁ + a₁/C₀ with C₀ = 0: the b₂ + a₂/C₁ of the next step is b₂
  for (int k = 2; k < 100000; ++k) {
    const double a = -(2.0 * k - 3.0) * (2.0 * k - 2.0);
    b += 4.0;
    d = b + a * d;
    if (std::abs(d) < kTiny) d = kTiny;
    cc = b + a / cc;
    if (std::abs(cc) < kTiny) cc = kTiny;
    d = 1.0 / d;
    const Complex delta = cc * d;
    f *= delta;
    if (std::abs(delta - 1.0) < kEpsilon) break;
  }
  const Complex z = (std::sqrt(std::numbers::pi) / 2.0) * Complex(x, -x);
  const Complex erfc = UnitPhase(x) * (2.0 * z * f) / std::sqrt(std::numbers::pi);
  const Complex result = Complex(0.5, 0.5) * (1.0 - erfc);
  return {result.real(), result.imag()};
}

// exact arc (or line) from the start
CurvePoint ArcPoint(const ClothoidStart& start, double s) {
  const double kappa = start.curvature;
  const double heading = start.heading + kappa * s;
  const double angle = kappa * s;
  // chord of an arc: length s·sinc(κs/2), direction θ₀ + κs/2; robust for κ → 0
  const double half = 0.5 * angle;
  const double sinc = std::abs(half) < 1e-8 ? 1.0 - half * half / 6.0 : std::sin(half) / half;
  const double chord = s * sinc;
  const double direction = start.heading + half;
  return {start.x + chord * std::cos(direction), start.y + chord * std::sin(direction), heading};
}

// composite 8-point Gauss–Legendre of (cos θ, sin θ) over [0, s]
CurvePoint QuadraturePoint(const ClothoidStart& start, double s, double heading) {
  const double kappa0 = start.curvature;
  const double rate = start.curvature_rate;
  // bound of the heading change over the interval
  const double turn = (std::abs(kappa0) + std::abs(rate * s)) * std::abs(s);
  const double panels_real = std::ceil(turn / 0.25);
  const int panels =
      panels_real < 1.0 ? 1 : (panels_real > 1e7 ? 10000000 : static_cast<int>(panels_real));
  const double h = s / panels;
  double sum_x = 0.0;
  double sum_y = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double mid = (p + 0.5) * h;
    for (int k = 0; k < 4; ++k) {
      for (double sign : {-1.0, 1.0}) {
        const double u = mid + sign * 0.5 * h * kNodes[k];
        const double theta = start.heading + kappa0 * u + 0.5 * rate * u * u;
        sum_x += kWeights[k] * std::cos(theta);
        sum_y += kWeights[k] * std::sin(theta);
      }
    }
  }
  return {start.x + 0.5 * h * sum_x, start.y + 0.5 * h * sum_y, heading};
}

}  // namespace

FresnelValues Fresnel(double x) noexcept {
  const double ax = std::abs(x);
  FresnelValues v = ax <= kSeriesLimit ? FresnelSeries(ax) : FresnelContinuedFraction(ax);
  if (x < 0.0) {
    v.c = -v.c;
    v.s = -v.s;
  }
  return v;
}

CurvePoint EvaluateClothoid(const ClothoidStart& start, double s) noexcept {
  const double kappa0 = start.curvature;
  const double rate = start.curvature_rate;
  const double heading = start.heading + kappa0 * s + 0.5 * rate * s * s;
  // negligible curvature rate: the exact arc
  if (std::abs(rate) * s * s <= 1e-13) return ArcPoint(start, s);

  // error estimate of the Fresnel form: rounding of C, S (~ε) scaled by 1/√(|c|/π), plus the
  // phase error ε·τ² of arguments far from the inflection point, scaled the same way
  const double scale = std::sqrt(std::abs(rate) / std::numbers::pi);
  const double offset = kappa0 / rate;  // arc length from the inflection point to the start
  const double fresnel_error = 8.0 * kEpsilon * (1.0 / scale + std::abs(offset) + std::abs(s));
  if (fresnel_error > 1e-13 * (1.0 + std::abs(s))) return QuadraturePoint(start, s, heading);

  const double tau0 = scale * offset;
  const double tau1 = scale * (s + offset);
  const FresnelValues f0 = Fresnel(tau0);
  const FresnelValues f1 = Fresnel(tau1);
  const double sign = rate > 0.0 ? 1.0 : -1.0;
  const double dc = f1.c - f0.c;
  const double ds = sign * (f1.s - f0.s);
  // rotate by the heading at the inflection point
  const double phi = start.heading - 0.5 * kappa0 * offset;
  const double cp = std::cos(phi);
  const double sp = std::sin(phi);
  return {start.x + (cp * dc - sp * ds) / scale, start.y + (sp * dc + cp * ds) / scale, heading};
}

}  // namespace omnisteer
