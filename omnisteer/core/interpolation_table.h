#pragma once
/// @file
/// A one-dimensional lookup table y(x), linear between strictly increasing breakpoints.
///
/// Used for the gain schedules of Tab. B.2 (p over |S_e|, ratio over omega_ratio, §4.3.4.3).
/// Outside the breakpoints the table is clamped to its end values (the default) or extended
/// with the slope of the first / last interval (Tab. B.2: "Ist die Abweichung größer als 2 Meter,
/// wird für die Bestimmung des Parameters p linear extrapoliert").
///
/// Evaluation is `noexcept` and allocation-free; the table must have passed
/// `Validate(table, key)` (checked once when parameters are read, never inside a step).

#include <string>
#include <string_view>
#include <vector>

namespace omnisteer {

/// What the table returns outside [breakpoints.front(), breakpoints.back()].
enum class Extrapolation {
  kClamp,   ///< the end value
  kLinear,  ///< the line through the two end breakpoints
};

/// y(x) by linear interpolation between (breakpoints[i], values[i]).
struct InterpolationTable {
  std::vector<double> breakpoints;  ///< x_i, finite and strictly increasing, at least one
  std::vector<double> values;       ///< y_i, finite, as many as breakpoints
  Extrapolation extrapolation = Extrapolation::kClamp;

  /// y(x): y_i + (y_{i+1} − y_i)·(x − x_i)/(x_{i+1} − x_i) on [x_i, x_{i+1}]; outside as
  /// `extrapolation` says. A one-point table is constant. NaN in, NaN out.
  [[nodiscard]] double At(double x) const noexcept;
};

/// Every problem of `table`, each as "`key`.field: found …, expected …"; empty when valid.
[[nodiscard]] std::vector<std::string> Validate(const InterpolationTable& table,
                                                std::string_view key);

}  // namespace omnisteer
