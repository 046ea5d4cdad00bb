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
/// Batch variants (`LaneAtan`, `LaneSin`, `LaneCos`, `LaneExp`): branch-free (selects only,
/// no tables, no calls), so a loop over independent arguments vectorises at -O2 (two doubles
/// per SSE2 vector). Relative error ≤ 1e-13 is what they promise (tested; measured below
/// 4e-16), ±0, ±∞ and NaN as in <cmath> except where noted.
///  - atan: one division. With θ ∈ {0, π/4, π/2} the nearest to atan|x| (|x| against
///    tan(π/8) and tan(3π/8)), atan|x| = θ + atan(r), r = |x|, (|x| − 1)/(|x| + 1) or −1/|x|
///    (|r| ≤ tan(π/8)); atan(r) = r + r·z·P(z), z = r², P the degree-9 Chebyshev interpolant
///    of (atan(√z)/√z − 1)/z (error 1.5e-16·|r|). |x| is capped at 2¹⁰⁰⁰ first (atan is π/2
///    there), so ±∞ gives ±π/2.
///  - sin, cos: y = x − m·π/2 with the three-part π/2 above, m even (sin, nearest multiple
///    of π) or odd (cos, nearest zero of cos), so |y| ≤ π/2 and one odd Taylor series of
///    sin to y²³ serves both; the sign comes from the parity of n = ⌊m/2⌋, tested on the
///    double (n/2 rounded or not). |x| ≥ 1e5, ±∞ and NaN give NaN.
///  - exp: n = round(x/ln 2), r = x − n·ln 2 (two-part ln 2), Taylor series of e^r to r¹³
///    (|r| ≤ 0.35, omitted terms below 5e-18), times 2^n built from the exponent bits as two
///    factors 2^(n₁)·2^(n−n₁) so that subnormal results round once; x is clamped to
///    [−746, 710] first (e^x is 0 or +∞ beyond).

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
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
inline constexpr double kOneOverPi = 0x1.45f306dc9c883p-2;   ///< 1/π rounded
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

/// round(v) for |v| < 2⁵¹ (ties to even) by the shift trick; branch-free.
inline double RoundShift(double v) noexcept { return (v + kRoundShift) - kRoundShift; }

/// 2^n for an integer-valued double n in [−1022, 1023], from its exponent bits.
inline double TwoToThe(double n) noexcept {
  // unsigned: wraps instead of overflowing for a NaN n (whose result is discarded)
  const std::uint64_t k =
      std::bit_cast<std::uint64_t>(n + kRoundShift) - std::bit_cast<std::uint64_t>(kRoundShift);
  return std::bit_cast<double>((k + 1023) << 52);
}

/// Whether the integer-valued double n (|n| < 2⁵¹) is odd.
inline bool IsOdd(double n) noexcept {
  const double half = 0.5 * n;
  return RoundShift(half) != half;
}

// atan: breakpoints tan(π/8), tan(3π/8); π/4; coefficients of atan(r) = r + r·z·P(z),
// z = r², on |r| ≤ tan(π/8): Chebyshev interpolant of degree 9 (error 1.5e-16·|r|)
inline constexpr double kTanPi8 = 0x1.a827999fcef32p-2;
inline constexpr double kTan3Pi8 = 0x1.3504f333f9de6p+1;
inline constexpr double kPi4 = 0x1.921fb54442d18p-1;
inline constexpr double kAtanP0 = -0x1.5555555555546p-2;
inline constexpr double kAtanP1 = 0x1.9999999990a9fp-3;
inline constexpr double kAtanP2 = -0x1.2492491dd4b29p-3;
inline constexpr double kAtanP3 = 0x1.c71c6dd1ca28cp-4;
inline constexpr double kAtanP4 = -0x1.745c7f8421f5cp-4;
inline constexpr double kAtanP5 = 0x1.3b068efc532d3p-4;
inline constexpr double kAtanP6 = -0x1.105e40d85ead1p-4;
inline constexpr double kAtanP7 = 0x1.d5eb9ad0804d0p-5;
inline constexpr double kAtanP8 = -0x1.6f4657797fec4p-5;
inline constexpr double kAtanP9 = 0x1.74bea059cee82p-6;
inline constexpr double kAtanCap = 0x1p1000;
inline constexpr double kLn2High = 0x1.62e42fee00000p-1;  ///< ln 2 to 43 bits
inline constexpr double kLn2Low = 0x1.a39ef35793c76p-33;  ///< ln 2 − kLn2High
inline constexpr double kLog2E = 0x1.71547652b82fep+0;    ///< 1/ln 2

}  // namespace fast_math_internal

/// atan(x) [rad], branch-free (see the file comment); relative error ≤ 1e-13.
[[nodiscard]] inline double LaneAtan(double x) noexcept {
  namespace in = fast_math_internal;
  // NaN stays NaN through the cap (std::min keeps its first argument then)
  const double a = std::min(std::abs(x), in::kAtanCap);
  // (sin θ, cos θ) up to a common factor: (0, 1), (1, 1), (1, 0), from two 0/1 masks by
  // exact arithmetic (fewer selects)
  const double mid = a > in::kTanPi8 ? 1.0 : 0.0;
  const double high = a > in::kTan3Pi8 ? 1.0 : 0.0;
  const double st = mid;
  const double ct = 1.0 - high;
  const double theta = (mid + high) * in::kPi4;
  const double r = (a * ct - st) / (ct + a * st);
  const double z = r * r;
  const double p =
      in::kAtanP0 +
      z * (in::kAtanP1 +
           z * (in::kAtanP2 +
                z * (in::kAtanP3 +
                     z * (in::kAtanP4 +
                          z * (in::kAtanP5 +
                               z * (in::kAtanP6 +
                                    z * (in::kAtanP7 + z * (in::kAtanP8 + z * in::kAtanP9))))))));
  return std::copysign(theta + (r + r * z * p), x);
}

/// sin(x) and cos(x) of `LaneSin`/`LaneCos` without the range check; every value computed
/// unconditionally so that only selects remain.
inline void LaneSinCosUnchecked(double x, double* sin_x, double* cos_x) noexcept {
  namespace in = fast_math_internal;
  const double fn = in::RoundShift(x * in::kTwoOverPi);
  const double y = ((x - fn * in::kHalfPi1) - fn * in::kHalfPi2) - fn * in::kHalfPi3;
  const double s = in::SinKernel(y);
  const double c = in::CosKernel(y);
  const bool odd = in::IsOdd(fn);
  const double odd_one = odd ? 1.0 : 0.0;
  // floor(n/2) decides the sign of sin, floor((n + 1)/2) that of cos
  const bool sin_negative = in::IsOdd(0.5 * (fn - odd_one));
  const bool cos_negative = in::IsOdd(0.5 * (fn + odd_one));
  const double sin_r = odd ? c : s;
  const double cos_r = odd ? s : c;
  *sin_x = sin_negative ? -sin_r : sin_r;
  *cos_x = cos_negative ? -cos_r : cos_r;
}

/// sin(y) for |y| ≤ π/2 (plus rounding): y + y·z·(−1/3! + z/5! − … − z¹⁰/23!), z = y²
/// (first omitted term below 6e-21).
inline double WideSinKernel(double y) noexcept {
  const double z = y * y;
  const double p =
      -1.0 / 6.0 +
      z * (1.0 / 120.0 +
           z * (-1.0 / 5040.0 +
                z * (1.0 / 362880.0 +
                     z * (-1.0 / 39916800.0 +
                          z * (1.0 / 6227020800.0 +
                               z * (-1.0 / 1307674368000.0 +
                                    z * (1.0 / 355687428096000.0 +
                                         z * (-1.0 / 121645100408832000.0 +
                                              z * (1.0 / 51090942171709440000.0 +
                                                   z * (-1.0 / 25852016738884976640000.0))))))))));
  return y + y * (z * p);
}

/// sin(x) for |x| < 1e5 without the range check: y = x − n·π (n = round(x/π), three-part
/// π/2 with the even multiple 2n), sin x = (−1)ⁿ·sin y on |y| ≤ π/2; ±0 keeps its sign.
[[nodiscard]] inline double LaneSinUnchecked(double x) noexcept {
  namespace in = fast_math_internal;
  const double fn = in::RoundShift(x * in::kOneOverPi);
  const double m = fn + fn;
  const double y = ((x - m * in::kHalfPi1) - m * in::kHalfPi2) - m * in::kHalfPi3;
  const double s = WideSinKernel(y);
  const double v = in::IsOdd(fn) ? -s : s;
  return x == 0.0 ? x : v;
}

/// cos(x) for |x| < 1e5 without the range check: y = x − (2n + 1)·π/2 about the nearest
/// zero of cos (n = round(x/π − 1/2)), cos x = −(−1)ⁿ·sin y, so it stays accurate relative
/// to the result near its zeros.
[[nodiscard]] inline double LaneCosUnchecked(double x) noexcept {
  namespace in = fast_math_internal;
  const double fn = in::RoundShift(x * in::kOneOverPi - 0.5);
  const double m = (fn + fn) + 1.0;
  const double y = ((x - m * in::kHalfPi1) - m * in::kHalfPi2) - m * in::kHalfPi3;
  const double s = WideSinKernel(y);
  return in::IsOdd(fn) ? s : -s;
}

/// sin(x), branch-free; relative error ≤ 1e-13 for |x| < 1e5, NaN beyond and for ±∞, NaN.
[[nodiscard]] inline double LaneSin(double x) noexcept {
  const double nan = x - x + std::numeric_limits<double>::quiet_NaN();
  const double v = LaneSinUnchecked(x);
  return std::abs(x) < fast_math_internal::kReductionLimit ? v : nan;
}

/// cos(x), branch-free; relative error ≤ 1e-13 for |x| < 1e5, NaN beyond and for ±∞, NaN.
[[nodiscard]] inline double LaneCos(double x) noexcept {
  const double nan = x - x + std::numeric_limits<double>::quiet_NaN();
  const double v = LaneCosUnchecked(x);
  return std::abs(x) < fast_math_internal::kReductionLimit ? v : nan;
}

/// e^x, branch-free (see the file comment); relative error ≤ 1e-13, subnormal results
/// included; e^(−∞) = 0, e^(+∞) = +∞.
[[nodiscard]] inline double LaneExp(double x) noexcept {
  namespace in = fast_math_internal;
  const double xc = std::clamp(x, -746.0, 710.0);
  const double fn = in::RoundShift(xc * in::kLog2E);
  const double r = (xc - fn * in::kLn2High) - fn * in::kLn2Low;
  const double p =
      1.0 +
      r * (1.0 +
           r * (1.0 / 2.0 +
                r * (1.0 / 6.0 +
                     r * (1.0 / 24.0 +
                          r * (1.0 / 120.0 +
                               r * (1.0 / 720.0 +
                                    r * (1.0 / 5040.0 +
                                         r * (1.0 / 40320.0 +
                                              r * (1.0 / 362880.0 +
                                                   r * (1.0 / 3628800.0 +
                                                        r * (1.0 / 39916800.0 +
                                                             r * (1.0 / 479001600.0 +
                                                                  r * (1.0 / 6227020800.0)))))))))))));
  const double n1 = in::RoundShift(0.5 * fn);
  return (p * in::TwoToThe(n1)) * in::TwoToThe(fn - n1);
}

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
