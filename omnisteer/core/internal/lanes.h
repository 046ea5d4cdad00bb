#pragma once
/// @file
/// Lane-parallel double arithmetic for the wheels of one vehicle step: `Lanes` holds one value
/// per wheel (kLaneWidth wheels at once), and every operation acts on each lane on its own, so
/// the compiler maps it onto the SIMD registers the target has (two SSE2 halves, one AVX
/// register). Lane k of a result depends only on lane k of the inputs.
///
/// The elementary functions here (`Atan`, `SinCos`, `Sin`, `Cos`, `Tan`, `Exp`, `Expm1`)
/// are plain IEEE double arithmetic without tables or branches on the data, so the same input
/// gives the same bits on every run. Each agrees with the correctly rounded value to a few
/// units in the last place (measured in omnisteer/core/test/lanes_test.cc):
///  - atan: |x| is mapped onto |r| ≤ tan(π/8) by r = |x| (|x| ≤ tan π/8),
///    r = (|x| − 1)/(|x| + 1) (+π/4, up to tan 3π/8) or r = −1/|x| (+π/2), one division for
///    all three; atan(r) = r + r·z·g(z), z = r², with g of degree 10 the Chebyshev
///    interpolant of (atan(√z)/√z − 1)/z on [0, tan²(π/8)] (max error ≈ 1 ulp);
///  - sin, cos: n = round(x·2/π), y = x − n·π/2 with π/2 in three parts (the first two with
///    33 significant bits, exact for |n| < 2²⁰, i.e. |x| < 1.6e6); Taylor kernels to y¹⁵ and
///    y¹⁶ on |y| ≤ π/4; the quadrant n mod 4 picks and signs them. A lane beyond
///    kReductionLimit is evaluated by <cmath> (and NaN, ±∞ give NaN);
///  - exp: k = round(x/ln 2), r = x − k·ln 2 (ln 2 in two parts), Taylor to r¹³ on
///    |r| ≤ ln2/2, times 2^k built in the exponent bits; x is clamped to [−708, 709] (so
///    exp never returns 0 or ∞: e^−708 ≈ 3e−308), NaN stays NaN;
///  - expm1: 2^k·(e^r − 1) + (2^k − 1) from the same reduction (no cancellation);
///  - `ExpDecay`: e^−z − 1 and (1 − e^−z)/z of a lag's step, the second without a division for
///    z < ln2/2.

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "omnisteer/core/lane_types.h"

// The x86 intrinsics where the target has them; elsewhere (aarch64, or any target with
// OMNISTEER_PORTABLE_LANES defined) plain per-lane C++ with the same results to the bit
// (√ is correctly rounded either way; the masks are all-ones or all-zero per lane).
#if (defined(__x86_64__) || defined(__i386__)) && !defined(OMNISTEER_PORTABLE_LANES)
#define OMNISTEER_LANES_X86 1
#include <immintrin.h>
#endif

// Lanes are passed by value between inline functions of one build; without AVX GCC notes
// that 32-byte vectors cross a function boundary differently than with it.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

namespace omnisteer {

/// Whether one register holds eight lanes (AVX-512). Without it a Lanes8 operation is two of
/// four lanes, and GCC compiles the eight-lane functions poorly: callers then use the
/// four-lane ones twice (the same bits).
inline constexpr bool kEightLanesInOneRegister =
#if defined(OMNISTEER_LANES_X86) && defined(__AVX512F__)
    true;
#else
    false;
#endif
namespace lanes {

/// Every lane = `x`.
[[nodiscard]] inline Lanes Splat(double x) noexcept {
  Lanes r;
  for (int i = 0; i < kLaneWidth; ++i) r[i] = x;
  return r;
}

/// Per lane: `mask` ? `a` : `b`.
[[nodiscard]] inline Lanes Select(LaneMask mask, Lanes a, Lanes b) noexcept { return mask ? a : b; }
/// Per lane: `mask` ? `a` : 0.
[[nodiscard]] inline Lanes SelectOrZero(LaneMask mask, Lanes a) noexcept {
  return std::bit_cast<Lanes>(std::bit_cast<LaneMask>(a) & mask);
}

/// |x| (clears the sign bit, so |−0| = +0 and |NaN| is NaN).
[[nodiscard]] inline Lanes Abs(Lanes x) noexcept {
  constexpr std::int64_t kMagnitude = 0x7fffffffffffffff;
  return std::bit_cast<Lanes>(std::bit_cast<LaneMask>(x) & kMagnitude);
}
/// std::min per lane (returns `a` unless b < a).
[[nodiscard]] inline Lanes Min(Lanes a, Lanes b) noexcept { return b < a ? b : a; }
[[nodiscard]] inline Lanes Min(Lanes a, double b) noexcept { return Min(a, Splat(b)); }
/// std::max per lane (returns `a` unless a < b).
[[nodiscard]] inline Lanes Max(Lanes a, Lanes b) noexcept { return a < b ? b : a; }
[[nodiscard]] inline Lanes Max(Lanes a, double b) noexcept { return Max(a, Splat(b)); }
namespace internal {
/// std::clamp per lane (NaN stays NaN), for either vector.
template <typename V>
[[nodiscard]] inline V ClampOf(V x, V lo, V hi) noexcept {
  return x < lo ? lo : (hi < x ? hi : x);
}
}  // namespace internal
/// std::clamp per lane (NaN stays NaN).
[[nodiscard]] inline Lanes Clamp(Lanes x, Lanes lo, Lanes hi) noexcept {
  return internal::ClampOf(x, lo, hi);
}
[[nodiscard]] inline Lanes Clamp(Lanes x, double lo, double hi) noexcept {
  return Clamp(x, Splat(lo), Splat(hi));
}
/// −1 where x < 0, else +1 (also for ±0 and NaN).
[[nodiscard]] inline Lanes SignOf(Lanes x) noexcept {
  return Select(x < 0.0, Splat(-1.0), Splat(1.0));
}
/// `x` with the sign of `sign_of` (−0 counts as positive, as `SignOf`).
[[nodiscard]] inline Lanes WithSignOf(Lanes x, Lanes sign_of) noexcept {
  return Select(sign_of < 0.0, -x, x);
}
/// Lanes that are neither ±∞ nor NaN.
[[nodiscard]] inline LaneMask IsFinite(Lanes x) noexcept { return (x - x) == 0.0; }
/// √x per lane (correctly rounded, as std::sqrt).
[[nodiscard]] inline Lanes Sqrt(Lanes x) noexcept {
  static_assert(kLaneWidth == 4, "the SIMD mapping below is written for four lanes");
#if defined(OMNISTEER_LANES_X86) && defined(__AVX__)
  return _mm256_sqrt_pd(x);
#elif defined(OMNISTEER_LANES_X86)
  const __m128d low = _mm_sqrt_pd(_mm_set_pd(x[1], x[0]));
  const __m128d high = _mm_sqrt_pd(_mm_set_pd(x[3], x[2]));
  return Lanes{low[0], low[1], high[0], high[1]};
#else
  return Lanes{std::sqrt(x[0]), std::sqrt(x[1]), std::sqrt(x[2]), std::sqrt(x[3])};
#endif
}
/// Whether any lane of `mask` is set.
[[nodiscard]] inline bool Any(LaneMask mask) noexcept {
#if defined(OMNISTEER_LANES_X86) && defined(__AVX__)
  return _mm256_movemask_pd(std::bit_cast<__m256d>(mask)) != 0;
#else
  return ((mask[0] | mask[1]) | (mask[2] | mask[3])) != 0;
#endif
}
/// How many lanes of `mask` are set.
[[nodiscard]] inline int Count(LaneMask mask) noexcept {
#if defined(OMNISTEER_LANES_X86) && defined(__AVX__)
  return __builtin_popcount(
      static_cast<unsigned>(_mm256_movemask_pd(std::bit_cast<__m256d>(mask))));
#else
  return (mask[0] != 0 ? 1 : 0) + (mask[1] != 0 ? 1 : 0) + (mask[2] != 0 ? 1 : 0) +
         (mask[3] != 0 ? 1 : 0);
#endif
}

/// `a` in lanes 0–3, `b` in lanes 4–7.
[[nodiscard]] inline Lanes8 Join(Lanes a, Lanes b) noexcept {
  return __builtin_shufflevector(a, b, 0, 1, 2, 3, 4, 5, 6, 7);
}
/// Lanes 0–3 of `x`.
[[nodiscard]] inline Lanes Low(Lanes8 x) noexcept {
  return __builtin_shufflevector(x, x, 0, 1, 2, 3);
}
/// Lanes 4–7 of `x`.
[[nodiscard]] inline Lanes High(Lanes8 x) noexcept {
  return __builtin_shufflevector(x, x, 4, 5, 6, 7);
}
/// Whether any lane of `mask` is set.
[[nodiscard]] inline bool Any(LaneMask8 mask) noexcept {
#if defined(OMNISTEER_LANES_X86) && defined(__AVX512F__)
  return _mm512_test_epi64_mask(std::bit_cast<__m512i>(mask), std::bit_cast<__m512i>(mask)) != 0;
#else
  return Any(__builtin_shufflevector(mask, mask, 0, 1, 2, 3)) ||
         Any(__builtin_shufflevector(mask, mask, 4, 5, 6, 7));
#endif
}
/// √x per lane (correctly rounded, as std::sqrt).
[[nodiscard]] inline Lanes8 Sqrt(Lanes8 x) noexcept {
#if defined(OMNISTEER_LANES_X86) && defined(__AVX512F__)
  return _mm512_sqrt_pd(x);
#else
  return Join(Sqrt(Low(x)), Sqrt(High(x)));
#endif
}

namespace internal {

/// The mask type of a lane vector.
template <typename V>
struct MaskOfT;
template <>
struct MaskOfT<Lanes> {
  using type = LaneMask;
};
template <>
struct MaskOfT<Lanes8> {
  using type = LaneMask8;
};
template <typename V>
using MaskOf = typename MaskOfT<V>::type;
/// Lanes of V.
template <typename V>
inline constexpr int kCount = static_cast<int>(sizeof(V) / sizeof(double));

/// Splat, Abs and WithSignOf for either lane vector (the same operations).
template <typename V>
[[nodiscard]] inline V SplatOf(double x) noexcept {
  V r;
  for (int i = 0; i < kCount<V>; ++i) r[i] = x;
  return r;
}
template <typename V>
[[nodiscard]] inline V AbsOf(V x) noexcept {
  constexpr std::int64_t kMagnitude = 0x7fffffffffffffff;
  return std::bit_cast<V>(std::bit_cast<MaskOf<V>>(x) & kMagnitude);
}
template <typename V>
[[nodiscard]] inline V WithSignOfOf(V x, V sign_of) noexcept {
  return sign_of < 0.0 ? -x : x;
}

}  // namespace internal

static_assert(kLaneWidth == 4, "the transpose and the sums are written for four lanes");

// The shuffles below are __builtin_shufflevector over two `Lanes` with constant lane indices
// (0–3 the first vector, 4–7 the second), which GCC (12 and later) and Clang both take:
//   even pairs   0 4 2 6   a0 b0 a2 b2
//   odd pairs    1 5 3 7   a1 b1 a3 b3
//   low halves   0 1 4 5   a0 a1 b0 b1
//   high halves  2 3 6 7   a2 a3 b2 b3

/// The 4×4 transpose of the rows a, b, c, d: lane k of `r[j]` is lane j of the k-th row
/// (r[0] = a0 b0 c0 d0, …), e.g. four fields of four wheels into the four fields of each wheel.
inline void Transpose(Lanes a, Lanes b, Lanes c, Lanes d, Lanes r[4]) noexcept {
  const Lanes ab_even = __builtin_shufflevector(a, b, 0, 4, 2, 6);
  const Lanes ab_odd = __builtin_shufflevector(a, b, 1, 5, 3, 7);
  const Lanes cd_even = __builtin_shufflevector(c, d, 0, 4, 2, 6);
  const Lanes cd_odd = __builtin_shufflevector(c, d, 1, 5, 3, 7);
  r[0] = __builtin_shufflevector(ab_even, cd_even, 0, 1, 4, 5);
  r[1] = __builtin_shufflevector(ab_odd, cd_odd, 0, 1, 4, 5);
  r[2] = __builtin_shufflevector(ab_even, cd_even, 2, 3, 6, 7);
  r[3] = __builtin_shufflevector(ab_odd, cd_odd, 2, 3, 6, 7);
}

/// The sums of the lanes of four vectors at once: lane j is (x0 + x1) + (x2 + x3) of the j-th
/// argument x (the order of the transpose's columns added pairwise, in two shuffle stages).
[[nodiscard]] inline Lanes Sums(Lanes a, Lanes b, Lanes c, Lanes d) noexcept {
  // a0+a1 b0+b1 a2+a3 b2+b3, and the same of c, d
  const Lanes ab =
      __builtin_shufflevector(a, b, 0, 4, 2, 6) + __builtin_shufflevector(a, b, 1, 5, 3, 7);
  const Lanes cd =
      __builtin_shufflevector(c, d, 0, 4, 2, 6) + __builtin_shufflevector(c, d, 1, 5, 3, 7);
  return __builtin_shufflevector(ab, cd, 0, 1, 4, 5) + __builtin_shufflevector(ab, cd, 2, 3, 6, 7);
}

/// kLaneWidth consecutive doubles from `p` (no alignment needed).
[[nodiscard]] inline Lanes Load(const double* p) noexcept {
  Lanes x;
  std::memcpy(&x, p, sizeof x);
  return x;
}
/// `x` to kLaneWidth consecutive doubles at `p` (no alignment needed).
inline void Store(Lanes x, double* p) noexcept { std::memcpy(p, &x, sizeof x); }

namespace internal {

inline constexpr double kRoundShift = 0x1.8p52;  ///< (v + 1.5·2⁵²) − 1.5·2⁵² rounds v
inline constexpr std::int64_t kRoundShiftBits = 0x4338000000000000;  ///< bits of kRoundShift

/// round(v) for |v| < 2⁵¹, as a double and as an integer.
template <typename V>
inline void Round(V v, V* as_double, MaskOf<V>* as_integer) noexcept {
  const V shifted = v + kRoundShift;
  *as_double = shifted - kRoundShift;
  *as_integer = std::bit_cast<MaskOf<V>>(shifted) - kRoundShiftBits;
}

}  // namespace internal

namespace internal {

/// atan(x) [rad] per lane, in [−π/2, π/2] (method in the file header), for either vector.
template <typename V>
[[nodiscard]] [[gnu::always_inline]] inline V AtanOf(V x) noexcept {
  using M = MaskOf<V>;
  constexpr double kTan3PiOver8 = 2.414213562373095;   // tan(3π/8)
  constexpr double kTanPiOver8 = 0.41421356237309503;  // tan(π/8)
  constexpr double kHalfPiHigh = 0x1.921fb54442d18p+0;
  constexpr double kHalfPiLow = 0x1.1a62633145c07p-54;
  constexpr double kQuarterPiHigh = 0x1.921fb54442d18p-1;
  constexpr double kQuarterPiLow = 0x1.1a62633145c07p-55;
  const V a = AbsOf(x);
  const M big = a > kTan3PiOver8;
  const M mid = a > kTanPiOver8;
  const V zero = SplatOf<V>(0.0);
  // every lane already in the kernel's range: r = |x| and no offset, as below, without the
  // division (the same bits)
  V r = a;
  V offset_high = zero;
  V offset_low = zero;
  if (Any(mid)) {
    const V one = SplatOf<V>(1.0);
    const V num = big ? -one : (mid ? a - 1.0 : a);
    const V den = big ? a : (mid ? a + 1.0 : one);
    r = num / den;
    offset_high = big ? SplatOf<V>(kHalfPiHigh) : (mid ? SplatOf<V>(kQuarterPiHigh) : zero);
    offset_low = big ? SplatOf<V>(kHalfPiLow) : (mid ? SplatOf<V>(kQuarterPiLow) : zero);
  }
  const V z = r * r;
  // (atan(√z)/√z − 1)/z, Chebyshev interpolant of degree 10 on [0, tan²(π/8)], evaluated in
  // Estrin's scheme (pairs in z, then z², z⁴, z⁸) for a short dependency chain
  const V z2 = z * z;
  const V z4 = z2 * z2;
  const V z8 = z4 * z4;
  const V p01 = -0x1.5555555555555p-2 + z * 0x1.999999999934ep-3;
  const V p23 = -0x1.249249243638cp-3 + z * 0x1.c71c718549846p-4;
  const V p45 = -0x1.745d0b2a30774p-4 + z * 0x1.3b1263241485ap-4;
  const V p67 = -0x1.10fa791db53f6p-4 + z * 0x1.dfe65fb160931p-5;
  const V p89 = -0x1.a09a07c714c07p-5 + z * 0x1.4163e57d2a2aep-5;
  const V p03 = p01 + z2 * p23;
  const V p47 = p45 + z2 * p67;
  const V p8a = p89 + z2 * -0x1.3a346488de91p-6;
  const V g = (p03 + z4 * p47) + z8 * p8a;
  const V result = offset_high + ((offset_low + r * z * g) + r);
  return WithSignOfOf(result, x);
}

}  // namespace internal

/// atan(x) [rad] per lane, in [−π/2, π/2] (method in the file header); of Lanes or Lanes8.
template <typename V, typename = internal::MaskOf<V>>
[[nodiscard]] [[gnu::always_inline]] inline V Atan(V x) noexcept {
  return internal::AtanOf(x);
}

/// atan(a) and atan(b): in one evaluation of eight lanes where one register holds them
/// (AVX-512), else one after the other; the same bits either way.
[[gnu::always_inline]] inline void AtanOfBoth(Lanes a, Lanes b, Lanes* atan_a,
                                              Lanes* atan_b) noexcept {
  if constexpr (kEightLanesInOneRegister) {
    const Lanes8 both = Atan(Join(a, b));
    *atan_a = Low(both);
    *atan_b = High(both);
  } else {
    *atan_a = Atan(a);
    *atan_b = Atan(b);
  }
}

/// atan2(y, x) per lane [rad], in [−π, π]: atan(y/x) moved by ±π for x < 0 (y/x = ±∞ at
/// x = 0 gives ±π/2; atan2(0, 0) = 0). A few ulps, as `Atan` plus the rounding of y/x.
[[nodiscard]] [[gnu::always_inline]] inline Lanes Atan2(Lanes y, Lanes x) noexcept {
  constexpr double kPi = 0x1.921fb54442d18p+1;
  const Lanes base = Atan(y / x);
  const Lanes turned = base + Select(y < 0.0, Splat(-kPi), Splat(kPi));
  const Lanes result = Select(x < 0.0, turned, base);
  return Select((x == 0.0) & (y == 0.0), Splat(0.0), result);
}

namespace internal {

/// sin(x) and cos(x) per lane (method in the file header), for either vector.
template <typename V>
[[gnu::always_inline]] inline void SinCosOf(V x, V* sin_x, V* cos_x) noexcept {
  using M = MaskOf<V>;
  constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
  constexpr double kHalfPi1 = 0x1.921fb54400000p+0;
  constexpr double kHalfPi2 = 0x1.0b4611a600000p-34;
  constexpr double kHalfPi3 = 0x1.3198a2e037073p-69;
  constexpr double kReductionLimit = 1e5;
  constexpr double kQuarterPi = 0x1.921fb54442d18p-1;
  const M in_range = AbsOf(x) < kReductionLimit;
  // every lane within ±π/4 (rounded down): n = 0 and y = x, as below, without the reduction
  const bool reduce = Any(~(AbsOf(x) < kQuarterPi));
  const V x_safe = (in_range ? x : SplatOf<V>(0.0));
  V fn = SplatOf<V>(0.0);
  M n{};
  V y = x;
  if (reduce) {
    Round(x_safe * kTwoOverPi, &fn, &n);
    y = ((x_safe - fn * kHalfPi1) - fn * kHalfPi2) - fn * kHalfPi3;
  }
  const V z = y * y;
  const V z2 = z * z;
  const V z4 = z2 * z2;
  // Taylor kernels in Estrin's scheme: sin y = y + y·z·(−1/3! + z/5! − … − z⁶/15!),
  // cos y = 1 − z/2 + z²·(1/4! − z/6! + … + z⁶/16!) with the leading difference kept exact
  const V s01 = -1.0 / 6.0 + z * (1.0 / 120.0);
  const V s23 = -1.0 / 5040.0 + z * (1.0 / 362880.0);
  const V s45 = -1.0 / 39916800.0 + z * (1.0 / 6227020800.0);
  const V sp = (s01 + z2 * s23) + z4 * (s45 + z2 * (-1.0 / 1307674368000.0));
  const V s = y + y * z * sp;
  const V c01 = 1.0 / 24.0 + z * (-1.0 / 720.0);
  const V c23 = 1.0 / 40320.0 + z * (-1.0 / 3628800.0);
  const V c45 = 1.0 / 479001600.0 + z * (-1.0 / 87178291200.0);
  const V cp = (c01 + z2 * c23) + z4 * (c45 + z2 * (1.0 / 20922789888000.0));
  const V hz = 0.5 * z;
  const V w = 1.0 - hz;
  const V c = w + (((1.0 - w) - hz) + z2 * cp);
  // quadrant n mod 4: sin(y + q·π/2) = s, c, −s, −c; cos = c, −s, −c, s
  if (!reduce) {
    *sin_x = s;
    *cos_x = c;
    return;
  }
  const M q = n & 3;
  const M odd = (q & 1) != 0;
  const V sin_value = odd ? c : s;
  const V cos_value = odd ? s : c;
  *sin_x = q >= 2 ? -sin_value : sin_value;
  *cos_x = ((q == 1) | (q == 2)) ? -cos_value : cos_value;
  if (Any(~in_range)) {
    for (int i = 0; i < kCount<V>; ++i) {
      if (!in_range[i]) {
        (*sin_x)[i] = std::sin(x[i]);
        (*cos_x)[i] = std::cos(x[i]);
      }
    }
  }
}

}  // namespace internal

/// sin(x) and cos(x) per lane (method in the file header); of Lanes or Lanes8.
template <typename V, typename = internal::MaskOf<V>>
[[gnu::always_inline]] inline void SinCos(V x, V* sin_x, V* cos_x) noexcept {
  internal::SinCosOf(x, sin_x, cos_x);
}
/// sin(x) per lane; of Lanes or Lanes8.
template <typename V, typename = internal::MaskOf<V>>
[[nodiscard]] [[gnu::always_inline]] inline V Sin(V x) noexcept {
  V s;
  V c;
  internal::SinCosOf(x, &s, &c);
  return s;
}
/// cos(x) per lane; of Lanes or Lanes8.
template <typename V, typename = internal::MaskOf<V>>
[[nodiscard]] [[gnu::always_inline]] inline V Cos(V x) noexcept {
  V s;
  V c;
  internal::SinCosOf(x, &s, &c);
  return c;
}
/// tan(x) per lane: for |x| ≤ 1/16 (the Magic Formula's shifts) its Taylor series to x¹³
/// (first omitted term below 3e-20·|x|) in Estrin's scheme, otherwise sin(x)/cos(x) from one
/// reduction (computed only when some lane needs it; the choice is made lane by lane).
[[nodiscard]] [[gnu::always_inline]] inline Lanes Tan(Lanes x) noexcept {
  constexpr double kSeriesLimit = 0.0625;
  const Lanes z = x * x;
  const Lanes z2 = z * z;
  const Lanes z4 = z2 * z2;
  const Lanes p01 = 1.0 / 3.0 + z * (2.0 / 15.0);
  const Lanes p23 = 17.0 / 315.0 + z * (62.0 / 2835.0);
  const Lanes p45 = 1382.0 / 155925.0 + z * (21844.0 / 6081075.0);
  const Lanes series = x + x * z * ((p01 + z2 * p23) + z4 * p45);
  const LaneMask small = Abs(x) <= kSeriesLimit;
  if (!Any(~small)) return series;
  Lanes s;
  Lanes c;
  SinCos(x, &s, &c);
  return Select(small, series, s / c);
}

namespace internal {

/// p(r) = 1/2! + r/3! + … + r¹¹/13! in Estrin's scheme (pairs in r, then r², r⁴, r⁸), so that
/// e^r − 1 = r + r²·p(r); for either vector.
template <typename V>
[[nodiscard]] [[gnu::always_inline]] inline V Expm1Poly(V r) noexcept {
  const V r2 = r * r;
  const V r4 = r2 * r2;
  const V r8 = r4 * r4;
  const V p01 = 1.0 / 2.0 + r * (1.0 / 6.0);
  const V p23 = 1.0 / 24.0 + r * (1.0 / 120.0);
  const V p45 = 1.0 / 720.0 + r * (1.0 / 5040.0);
  const V p67 = 1.0 / 40320.0 + r * (1.0 / 362880.0);
  const V p89 = 1.0 / 3628800.0 + r * (1.0 / 39916800.0);
  const V pab = 1.0 / 479001600.0 + r * (1.0 / 6227020800.0);
  return ((p01 + r2 * p23) + r4 * (p45 + r2 * p67)) + r8 * (p89 + r2 * pab);
}

}  // namespace internal

/// e^r − 1 for |r| ≤ ln2/2 (plus rounding): r + r²·(1/2! + r/3! + … + r¹¹/13!); of Lanes or
/// Lanes8.
template <typename V, typename = internal::MaskOf<V>>
[[nodiscard]] [[gnu::always_inline]] inline V Expm1Kernel(V r) noexcept {
  return r + r * r * internal::Expm1Poly(r);
}

namespace internal {

/// e^x = 2^k·(1 + p) with p = e^r − 1, |r| ≤ ln2/2; returns p and sets `scale` = 2^k; for
/// either vector.
template <typename V>
inline V ExpParts(V x, V* scale) noexcept {
  constexpr double kInvLn2 = 0x1.71547652b82fep0;
  constexpr double kLn2High = 0x1.62e42fefa3800p-1;  // 43 significant bits: k·high exact
  constexpr double kLn2Low = 0x1.ef35793c7673p-45;
  constexpr double kHalfLn2 = 0x1.62e42fefa39efp-2;
  // every lane within ±ln2/2 (rounded down): k = 0, r = x and 2^k = 1, without the reduction
  if (!Any(~(AbsOf(x) < kHalfLn2))) {
    *scale = SplatOf<V>(1.0);
    return Expm1Kernel(x);
  }
  const V xc = ClampOf(x, SplatOf<V>(-708.0), SplatOf<V>(709.0));
  V fk;
  MaskOf<V> k;
  Round(xc * kInvLn2, &fk, &k);
  const V r = (xc - fk * kLn2High) - fk * kLn2Low;
  *scale = std::bit_cast<V>((k + 1023) << 52);
  return Expm1Kernel(r);
}

}  // namespace internal

/// e^x per lane (method in the file header).
[[nodiscard]] [[gnu::always_inline]] inline Lanes Exp(Lanes x) noexcept {
  Lanes scale;
  const Lanes p = internal::ExpParts(x, &scale);
  return (p + 1.0) * scale;
}

/// e^x − 1 per lane, accurate also for small |x|: 2^k·p + (2^k − 1), which is the kernel
/// itself for |x| < ln2/2 (k = 0); of Lanes or Lanes8.
template <typename V, typename = internal::MaskOf<V>>
[[nodiscard]] [[gnu::always_inline]] inline V Expm1(V x) noexcept {
  V scale;
  const V p = internal::ExpParts(x, &scale);
  return scale * p + (scale - 1.0);
}

/// The decay of a first-order lag over a step, for z = rate·dt ≥ 0: `minus_one` = e^−z − 1
/// (= Expm1(−z), the same bits) and `phi` = (1 − e^−z)/z (→ 1 as z → 0), without dividing
/// where z < ln2/2: there e^−z − 1 = −z + z²·p(−z), so phi = 1 − z·p(−z). Lane by lane; of
/// Lanes or Lanes8.
template <typename V, typename = internal::MaskOf<V>>
[[gnu::always_inline]] inline void ExpDecay(V z, V* minus_one, V* phi) noexcept {
  constexpr double kHalfLn2 = 0x1.62e42fefa39efp-2;
  const V p = internal::Expm1Poly(-z);
  const internal::MaskOf<V> small = z < kHalfLn2;
  *minus_one = -z + z * z * p;
  *phi = 1.0 - z * p;
  if (Any(~small)) {
    const V m = Expm1(-z);
    *minus_one = small ? *minus_one : m;
    *phi = small ? *phi : -m / z;
  }
}

}  // namespace lanes
}  // namespace omnisteer

#pragma GCC diagnostic pop
