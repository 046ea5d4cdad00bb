#pragma once
/// @file
/// Fast, accurate elementary functions for the inner loop of the plant (the Magic Formula
/// tyre evaluates some twenty arc tangents per wheel and step): `FastAtan`, `FastSinCos`,
/// `FastSin`, `FastCos`, `FastTan`. Each agrees with the correctly rounded value to about
/// one unit in the last place (relative error below 1e-15 over the whole double range, see
/// omnisteer/core/test/fast_math_test.cc); ±0, ±∞ and NaN behave as in <cmath>. They are
/// plain IEEE double arithmetic in round-to-nearest (no fused multiply-add, no tables built
/// at run time), so the same input gives bit-identical output on every run and build.
///
/// Method:
///  - atan: |x| > 1 is mapped to 1/|x| by atan(x) = π/2 − atan(1/x); then with c = k/16 the
///    nearest sixteenth, atan(u) = atan(c) + atan(r), r = (u − c)/(1 + u·c), |r| ≤ 1/32, and
///    atan(r) is its Taylor series r − r³/3 + … − r¹¹/11 (first omitted term below 2⁻⁶⁰·r).
///    atan(k/16) and π/2 are stored as two doubles (high and low part).
///  - sin, cos: n = round(x·2/π), y = x − n·π/2 with π/2 split into three parts (the first
///    two with 33 significant bits, so n·part is exact for |n| < 2²⁰); on |y| ≤ π/4 the
///    Taylor series of sin to y¹⁵ and of cos to y¹⁶ (omitted terms below 7e-17·|y| and
///    3e-18); the quadrant
///    n mod 4 picks and signs them. |x| ≥ 1e5 (and ±∞, NaN) go to std::sin / std::cos.
///  - tan = sin/cos from one reduction.
///

#include <algorithm>
#include <cmath>
#include <limits>

namespace omnisteer {

namespace fast_math_internal {

/// atan(k/16), k = 0..16, as high and low part (|low| ≤ ulp(high)/2).
inline constexpr double kAtanTable[17][2] = {
    {0x0.0p+0, 0x0.0p+0},
    {0x1.ff55bb72cfdeap-5, -0x1.c934d86d23f1dp-60},
    {0x1.fd5ba9aac2f6ep-4, -0x1.cd37686760c17p-59},
    {0x1.7b97b4bce5b02p-3, 0x1.347b0b4f881cap-58},
    {0x1.f5b75f92c80ddp-3, 0x1.8ab6e3cf7afbdp-57},
    {0x1.362773707ebccp-2, -0x1.963a544b672d8p-57},
    {0x1.6f61941e4def1p-2, -0x1.c63aae6f6e918p-56},
    {0x1.a64eec3cc23fdp-2, -0x1.24dec1b50b7ffp-56},
    {0x1.dac670561bb4fp-2, 0x1.a2b7f222f65e2p-56},
    {0x1.0657e94db30d0p-1, -0x1.d5b495f6349e6p-56},
    {0x1.1e00babdefeb4p-1, -0x1.928df287a668fp-58},
    {0x1.345f01cce37bbp-1, 0x1.1021137c71102p-55},
    {0x1.4978fa3269ee1p-1, 0x1.2419a87f2a458p-56},
    {0x1.5d58987169b18p-1, 0x1.0028e4bc5e7cap-57},
    {0x1.700a7c5784634p-1, -0x1.8c34d25aadef6p-56},
    {0x1.819d0b7158a4dp-1, -0x1.bf76229d3b917p-56},
    {0x1.921fb54442d18p-1, 0x1.1a62633145c07p-55},
};
inline constexpr double kHalfPiHigh = 0x1.921fb54442d18p+0;  ///< π/2 rounded
inline constexpr double kHalfPiLow = 0x1.1a62633145c07p-54;  ///< π/2 − kHalfPiHigh
inline constexpr double kHalfPi1 = 0x1.921fb54400000p+0;     ///< π/2 to 33 bits
inline constexpr double kHalfPi2 = 0x1.0b4611a600000p-34;    ///< next 33 bits
inline constexpr double kHalfPi3 = 0x1.3198a2e037073p-69;    ///< the rest, rounded
inline constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;   ///< 2/π rounded
inline constexpr double kRoundShift = 0x1.8p52;  ///< (v + 1.5·2⁵²) − 1.5·2⁵² rounds v
inline constexpr double kReductionLimit = 1e5;   ///< |x| beyond: <cmath>

/// sin(y) for |y| ≤ π/4 (plus rounding): y + y·z·(−1/3! + z/5! − … − z⁶/15!), z = y².
inline double SinKernel(double y) noexcept {
  const double z = y * y;
  const double p =
      -1.0 / 6.0 +
      z * (1.0 / 120.0 + z * (-1.0 / 5040.0 +
                              z * (1.0 / 362880.0 +
                                   z * (-1.0 / 39916800.0 +
                                        z * (1.0 / 6227020800.0 + z * (-1.0 / 1307674368000.0))))));
  return y + y * z * p;
}

/// cos(y) for |y| ≤ π/4: 1 − z/2 + z²·(1/4! − z/6! + … + z⁶/16!), the leading difference
/// kept exact.
inline double CosKernel(double y) noexcept {
  const double z = y * y;
  const double p =
      1.0 / 24.0 +
      z * (-1.0 / 720.0 +
           z * (1.0 / 40320.0 + z * (-1.0 / 3628800.0 + z * (1.0 / 479001600.0 +
                                                             z * (-1.0 / 87178291200.0 +
                                                                  z * (1.0 / 20922789888000.0))))));
  const double hz = 0.5 * z;
  const double w = 1.0 - hz;
  return w + (((1.0 - w) - hz) + z * z * p);
}

/// y = x − n·π/2 with n = round(x·2/π), for |x| < kReductionLimit; returns n.
inline int Reduce(double x, double* y) noexcept {
  const double fn = (x * kTwoOverPi + kRoundShift) - kRoundShift;
  *y = ((x - fn * kHalfPi1) - fn * kHalfPi2) - fn * kHalfPi3;
  return static_cast<int>(fn);
}

}  // namespace fast_math_internal

/// atan(x) [rad] in [−π/2, π/2]; relative error ≤ 1e-15 (odd; atan(±∞) = ±π/2).
[[nodiscard]] inline double FastAtan(double x) noexcept {
  namespace in = fast_math_internal;
  if (x != x) return x + x;  // NaN
  const double a = std::abs(x);
  const bool large = a > 1.0;
  const double u = large ? 1.0 / a : a;
  const int k = static_cast<int>(u * 16.0 + 0.5);
  const double c = static_cast<double>(k) * 0.0625;
  const double r = (u - c) / (1.0 + u * c);
  const double z = r * r;
  const double p =
      r * z *
      (-1.0 / 3.0 + z * (1.0 / 5.0 + z * (-1.0 / 7.0 + z * (1.0 / 9.0 + z * (-1.0 / 11.0)))));
  const double atan_u = in::kAtanTable[k][0] + ((in::kAtanTable[k][1] + p) + r);
  const double result = large ? in::kHalfPiHigh - (atan_u - in::kHalfPiLow) : atan_u;
  return std::copysign(result, x);
}

/// sin(x); relative error ≤ 1e-15 for |x| < 1e5, <cmath> beyond (NaN for ±∞ and NaN).
[[nodiscard]] inline double FastSin(double x) noexcept {
  namespace in = fast_math_internal;
  if (!(std::abs(x) < in::kReductionLimit)) return std::sin(x);
  if (x == 0.0) return x;  // keeps the sign of zero
  double y = 0.0;
  const int n = in::Reduce(x, &y);
  const double r = (n & 1) != 0 ? in::CosKernel(y) : in::SinKernel(y);
  return (n & 2) != 0 ? -r : r;
}

/// cos(x); relative error ≤ 1e-15 for |x| < 1e5, <cmath> beyond (NaN for ±∞ and NaN).
[[nodiscard]] inline double FastCos(double x) noexcept {
  namespace in = fast_math_internal;
  if (!(std::abs(x) < in::kReductionLimit)) return std::cos(x);
  double y = 0.0;
  const int n = in::Reduce(x, &y);
  const double r = (n & 1) != 0 ? in::SinKernel(y) : in::CosKernel(y);
  return ((n + 1) & 2) != 0 ? -r : r;
}

/// sin(x) and cos(x) from one range reduction; as `FastSin` and `FastCos`.
inline void FastSinCos(double x, double* sin_x, double* cos_x) noexcept {
  namespace in = fast_math_internal;
  if (!(std::abs(x) < in::kReductionLimit)) {
    *sin_x = std::sin(x);
    *cos_x = std::cos(x);
    return;
  }
  if (x == 0.0) {  // keeps the sign of zero
    *sin_x = x;
    *cos_x = 1.0;
    return;
  }
  double y = 0.0;
  const int n = in::Reduce(x, &y);
  const double s = in::SinKernel(y);
  const double c = in::CosKernel(y);
  const bool odd = (n & 1) != 0;
  const double sin_r = odd ? c : s;
  const double cos_r = odd ? s : c;
  *sin_x = (n & 2) != 0 ? -sin_r : sin_r;
  *cos_x = ((n + 1) & 2) != 0 ? -cos_r : cos_r;
}

/// tan(x) = sin(x)/cos(x); relative error ≤ 2e-15 for |x| < 1e5, <cmath> beyond.
[[nodiscard]] inline double FastTan(double x) noexcept {
  double s = 0.0;
  double c = 0.0;
  FastSinCos(x, &s, &c);
  return s / c;
}

}  // namespace omnisteer
