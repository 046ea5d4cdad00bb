#include "omnisteer/io/number_text.h"

#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace omnisteer::io {

namespace {

// the fast path covers 1e-290 ≤ |value| < 1e290, so 10^k is needed for k in [−282, 298]
constexpr int kMinPower = -300;
constexpr int kMaxPower = 300;

/// 10^k for k in [kMinPower, kMaxPower]: exact up to 10^22, within 0.52 ulp beyond (pow).
const double* PowersOfTen() {
  static const std::array<double, kMaxPower - kMinPower + 1> table = [] {
    std::array<double, kMaxPower - kMinPower + 1> t{};
    for (int k = kMinPower; k <= kMaxPower; ++k) t[k - kMinPower] = std::pow(10.0, k);
    return t;
  }();
  return table.data() - kMinPower;
}

/// "00", "01", …, "99".
constexpr std::array<char, 200> kTwoDigits = [] {
  std::array<char, 200> t{};
  for (int i = 0; i < 100; ++i) {
    t[2 * i] = static_cast<char>('0' + i / 10);
    t[2 * i + 1] = static_cast<char>('0' + i % 10);
  }
  return t;
}();

/// The four digits of 0 ≤ v < 10000 at `out`.
void FourDigits(char* out, std::uint32_t v) {
  std::memcpy(out, &kTwoDigits[2 * (v / 100)], 2);
  std::memcpy(out + 2, &kTwoDigits[2 * (v % 100)], 2);
}

char* Fallback(char* first, double value) {
  return std::to_chars(first, first + kGeneral9MaxChars, value, std::chars_format::general, 9)
      .ptr;
}

}  // namespace

char* FormatGeneral9(char* first, double value) noexcept {
  const double a = std::fabs(value);
  char* p = first;
  *p = '-';
  p += std::signbit(value) ? 1 : 0;
  if (a == 0.0) {
    *p = '0';
    return p + 1;
  }
  if (!(a >= 1e-290 && a < 1e290)) return Fallback(first, value);

  // decimal exponent: floor(log10 a) is e or e + 1 for e = floor(binary exponent·log10 2),
  // which is (b·315653) >> 20 (>> floors) for every binary exponent |b| ≤ 1100
  const int binary_exponent =
      static_cast<int>((std::bit_cast<std::uint64_t>(a) >> 52) & 0x7ff) - 1023;
  int e = (binary_exponent * 315653) >> 20;
  const double* pow10 = PowersOfTen();
  double m = a * pow10[8 - e];
  if (m >= 1e9) {
    ++e;
    m = a * pow10[8 - e];
  }
  // m is within 1.5 ulp (< 2e-7) of the exact a·10^(8−e): decide the rounding only where
  // that cannot matter
  auto digits_value = static_cast<std::uint32_t>(m);  // m < 10^9 + 1: fits, truncates
  const double fraction = m - static_cast<double>(digits_value);
  if (std::fabs(fraction - 0.5) < 1e-6) return Fallback(first, value);
  digits_value += fraction > 0.5 ? 1U : 0U;
  if (digits_value >= 1000000000U) {  // rounded up to 10^9: one digit more in front
    digits_value = 100000000U;
    ++e;
  }
  if (digits_value < 100000000U) return Fallback(first, value);  // a guard: e ≤ log10 a keeps m ≥ 10^8

  // the nine digits, padded so that every copy below has a fixed length
  char digits[32];
  std::memset(digits + 9, '0', sizeof digits - 9);
  digits[0] = static_cast<char>('0' + digits_value / 100000000U);
  const std::uint32_t rest = digits_value % 100000000U;
  FourDigits(digits + 1, rest / 10000U);
  FourDigits(digits + 5, rest % 10000U);
  // significant digits without the trailing zeros: the last eight digits as one word, each
  // '0' a zero byte; the highest nonzero byte is the last digit kept
  std::uint64_t tail;
  std::memcpy(&tail, digits + 1, 8);
  tail ^= 0x3030303030303030ULL;
  const int count = tail == 0 ? 1 : 9 - std::countl_zero(tail) / 8;

  if (e < -4 || e >= 9) {
    // d.ddddddde±XX (the point only with more than one digit)
    p[0] = digits[0];
    p[1] = '.';
    std::memcpy(p + 2, digits + 1, 8);
    p += count > 1 ? count + 1 : 1;
    p[0] = 'e';
    p[1] = e < 0 ? '-' : '+';
    const int x = e < 0 ? -e : e;
    if (x >= 100) {
      p[2] = static_cast<char>('0' + x / 100);
      std::memcpy(p + 3, &kTwoDigits[2 * (x % 100)], 2);
      return p + 5;
    }
    std::memcpy(p + 2, &kTwoDigits[2 * x], 2);
    return p + 4;
  }
  if (e >= 0) {
    // e + 1 digits before the point, the point only before further digits
    const int whole_digits = e + 1;
    std::memcpy(p, digits, 16);
    p[whole_digits] = '.';
    std::memcpy(p + whole_digits + 1, digits + whole_digits, 16);
    return p + (count > whole_digits ? count + 1 : whole_digits);
  }
  // 0.000ddd for −4 ≤ e ≤ −1
  std::memcpy(p, "0.0000", 6);
  p += 1 - e;
  std::memcpy(p, digits, 16);
  return p + count;
}

}  // namespace omnisteer::io
