#pragma once
/// @file
/// The range checks of the `Validate` functions (actuators, controllers, sensors): each appends
/// "key: found <value>[ unit], expected <what>" to a list of problems (`ThrowIfAnyText` turns
/// the list into an InputError).

#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "omnisteer/core/diagnostics.h"

namespace omnisteer::param_check {

/// `prefix.name`, or `name` alone for an empty prefix.
inline std::string Key(std::string_view prefix, std::string_view name) {
  std::string key(prefix);
  if (!key.empty()) key += '.';
  key += name;
  return key;
}

/// Appends a problem when `value` is not finite and > 0.
inline void RequirePositive(std::vector<std::string>* problems, std::string_view prefix,
                            std::string_view name, double value, std::string_view unit,
                            double scale = 1.0) {
  if (std::isfinite(value) && value > 0.0) return;
  problems->push_back(Key(prefix, name) + ": found " + FormatSixDigits(value * scale) +
                      (unit.empty() ? "" : " ") + std::string(unit) +
                      ", expected a finite value > 0");
}

/// Appends a problem when `value` is not finite and < 0.
inline void RequireNegative(std::vector<std::string>* problems, std::string_view prefix,
                            std::string_view name, double value, std::string_view unit) {
  if (std::isfinite(value) && value < 0.0) return;
  problems->push_back(Key(prefix, name) + ": found " + FormatSixDigits(value) +
                      (unit.empty() ? "" : " ") + std::string(unit) +
                      ", expected a finite value < 0");
}

/// Appends a problem when `value` is not finite and ≥ 0.
inline void RequireNonNegative(std::vector<std::string>* problems, std::string_view prefix,
                               std::string_view name, double value, std::string_view unit) {
  if (std::isfinite(value) && value >= 0.0) return;
  problems->push_back(Key(prefix, name) + ": found " + FormatSixDigits(value) +
                      (unit.empty() ? "" : " ") + std::string(unit) +
                      ", expected a finite value >= 0");
}

/// Appends a problem when an observer pole is not finite and strictly in the left half-plane.
inline void RequireStablePole(std::vector<std::string>* problems, std::string_view prefix,
                              std::string_view name, std::size_t index, double pole) {
  if (std::isfinite(pole) && pole < 0.0) return;
  problems->push_back(Key(prefix, name) + "[" + std::to_string(index) + "]: found " +
                      FormatSixDigits(pole) +
                      " 1/s, expected a finite pole < 0 (left half-plane, not at 0)");
}

}  // namespace omnisteer::param_check
