#include "omnisteer/io/number_text.h"

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

namespace omnisteer::io {
namespace {

std::string Fast(double v) {
  char buf[kGeneral9MaxChars];
  return std::string(buf, FormatGeneral9(buf, v));
}

std::string Reference(double v) {
  char buf[64];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 9).ptr);
}

TEST(FormatGeneral9Test, WritesPrintfsShortestNineDigitForms) {
  EXPECT_EQ(Fast(0.0), "0");
  EXPECT_EQ(Fast(-0.0), "-0");
  EXPECT_EQ(Fast(1.0), "1");
  EXPECT_EQ(Fast(0.01), "0.01");
  EXPECT_EQ(Fast(-11.75), "-11.75");
  EXPECT_EQ(Fast(25.0 / 3.0), "8.33333333");
  EXPECT_EQ(Fast(3.66897736e-05), "3.66897736e-05");
  EXPECT_EQ(Fast(0.0001), "0.0001");
  EXPECT_EQ(Fast(123456789.0), "123456789");
  EXPECT_EQ(Fast(1234567890.0), "1.23456789e+09");
  EXPECT_EQ(Fast(999999999.6), "1e+09");
  EXPECT_EQ(Fast(1e100), "1e+100");
  EXPECT_EQ(Fast(-2.5e-300), "-2.5e-300");
}

// every class of value gives to_chars's text: halfway cases and their neighbours, powers of
// ten, integers, decimals, realistic magnitudes, and arbitrary bit patterns
TEST(FormatGeneral9Test, AgreesWithToCharsEverywhere) {
  std::mt19937_64 rng(20261212);
  std::uniform_real_distribution<double> unit(1.0, 10.0);
  std::uniform_int_distribution<int> exponent(-12, 12);
  long checked = 0;
  auto check = [&](double v) {
    ASSERT_EQ(Fast(v), Reference(v)) << "value " << std::hexfloat << v;
    ASSERT_EQ(Fast(-v), Reference(-v)) << "value " << std::hexfloat << -v;
    ++checked;
  };
  for (int i = 0; i < 300000; ++i) check(unit(rng) * std::pow(10.0, exponent(rng)));
  for (int i = 0; i < 200000; ++i) {
    const auto bits = rng() & 0x7fffffffffffffffULL;
    const double v = std::bit_cast<double>(bits);
    if (std::isfinite(v)) check(v);
  }
  for (int k = -320; k <= 308; ++k) {
    const double p = std::pow(10.0, k);
    check(p);
    check(std::nextafter(p, 0.0));
    check(std::nextafter(p, 1e308));
  }
  // 9-digit values and the halfway points between them, at many scales
  for (int i = 0; i < 100000; ++i) {
    const double digits = static_cast<double>(100000000 + rng() % 900000000);
    const double scale = std::pow(10.0, exponent(rng));
    check(digits * scale);
    check((digits + 0.5) * scale);
    check(std::nextafter((digits + 0.5) * scale, 0.0));
    check(std::nextafter((digits + 0.5) * scale, 1e308));
  }
  for (int i = 0; i <= 100000; ++i) {
    check(i);
    check(i / 1000.0);
    check(i * 0.005);
  }
  check(std::numeric_limits<double>::max());
  check(std::numeric_limits<double>::min());
  check(std::numeric_limits<double>::denorm_min());
  check(999999999.5);
  check(99999999.95);
  EXPECT_GT(checked, 1000000);
}

}  // namespace
}  // namespace omnisteer::io
