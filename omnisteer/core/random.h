#pragma once
/// @file
/// The project's seeded random numbers, the same on every platform and compiler: SplitMix64
/// (Steele, Lea, Flood 2014, "Fast splittable pseudorandom number generators"), doubles from
/// its top 53 bits, and normal deviates by the Box–Muller transform. The sweep's variations
/// (sweep/variants.h), the rough road's phases (plant/road/road.h) and the sensor noise
/// (sim/sensors.h) all draw from here.

#include <cmath>
#include <cstdint>

#include "omnisteer/core/units.h"

namespace omnisteer {

/// One step of SplitMix64: a bijective 64-bit mix (the first output for state 0 is
/// 0xe220a8397b1dcdaf).
[[nodiscard]] constexpr std::uint64_t SplitMix64(std::uint64_t x) noexcept {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// A double in [0, 1) from the top 53 bits of `bits` (exact).
[[nodiscard]] constexpr double UnitInterval(std::uint64_t bits) noexcept {
  return static_cast<double>(bits >> 11) * 0x1.0p-53;
}

/// A double in (0, 1) from the top 53 bits of `bits`: the midpoints of UnitInterval's cells
/// (never 0, so that log(u) is finite).
[[nodiscard]] constexpr double OpenUnitInterval(std::uint64_t bits) noexcept {
  return (static_cast<double>(bits >> 11) + 0.5) * 0x1.0p-53;
}

/// Box–Muller: two independent standard normal deviates from u1 in (0, 1] and u2 in [0, 1),
/// r·cos(2π·u2) and r·sin(2π·u2) with r = √(−2·ln u1).
struct NormalPair {
  double first = 0.0;
  double second = 0.0;
};
[[nodiscard]] inline NormalPair BoxMuller(double u1, double u2) noexcept {
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double angle = 2.0 * kPi * u2;
  return {r * std::cos(angle), r * std::sin(angle)};
}

}  // namespace omnisteer
