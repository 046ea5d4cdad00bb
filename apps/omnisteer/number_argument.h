#pragma once
/// @file
/// A number given on the command line, in an option's value or a part of one.

#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>
#include <system_error>

namespace omnisteer::cli {

/// `s` without the spaces and tabs around it.
[[nodiscard]] inline std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

/// The number the whole of `token` spells, with spaces and tabs around it and a leading '+'
/// allowed (and "inf" and "nan" as std::from_chars reads them); nullopt for anything else.
[[nodiscard]] inline std::optional<double> ParseDouble(std::string_view token) {
  token = Trim(token);
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) return std::nullopt;
  double value = 0.0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (error != std::errc() || end != token.data() + token.size()) return std::nullopt;
  return value;
}

/// The same for a finite number only.
[[nodiscard]] inline std::optional<double> ParseFiniteDouble(std::string_view token) {
  const std::optional<double> value = ParseDouble(token);
  if (!value || !std::isfinite(*value)) return std::nullopt;
  return value;
}

}  // namespace omnisteer::cli
