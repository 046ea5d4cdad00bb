#pragma once
/// @file
/// Physical constants and unit conversions. Everything inside omnisteer is SI
/// with angles in radians; conversions happen only where user input is read.

#include <numbers>

namespace omnisteer {

inline constexpr double kPi = std::numbers::pi;
/// Standard gravity [m/s^2] (ISO 80000-3).
inline constexpr double kGravity = 9.80665;

[[nodiscard]] constexpr double DegToRad(double deg) { return deg * (kPi / 180.0); }
[[nodiscard]] constexpr double RadToDeg(double rad) { return rad * (180.0 / kPi); }
[[nodiscard]] constexpr double KmhToMps(double kmh) { return kmh / 3.6; }
[[nodiscard]] constexpr double MpsToKmh(double mps) { return mps * 3.6; }
[[nodiscard]] constexpr double Square(double x) { return x * x; }

}  // namespace omnisteer
