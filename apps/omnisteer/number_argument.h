#pragma once
/// @file
/// A number given on the command line, in an option's value or a part of one.

#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>
#include <span>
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

/// A unit an option's value may carry as a suffix (`3deg`, `2.2bar`) and the value of one of
/// it in the option's own unit (the unit of a bare number).
struct UnitSuffix {
  std::string_view suffix;  ///< matched in any case, e.g. "deg"
  double factor;            ///< e.g. π/180 for degrees where a bare number is radians
};

/// The finite number `token` spells, bare (in the option's unit, returned as it is) or followed
/// by one of `units` (spaces allowed between; the longest suffix that matches wins), times that
/// unit's factor; nullopt for anything else (an unknown suffix, no number, inf, nan).
[[nodiscard]] inline std::optional<double> ParseFiniteQuantity(std::string_view token,
                                                               std::span<const UnitSuffix> units) {
  token = Trim(token);
  const UnitSuffix* unit = nullptr;
  for (const UnitSuffix& u : units) {
    if (u.suffix.size() >= token.size() ||
        (unit != nullptr && u.suffix.size() <= unit->suffix.size())) {
      continue;
    }
    const std::string_view tail = token.substr(token.size() - u.suffix.size());
    bool same = true;
    for (std::size_t i = 0; i < tail.size(); ++i) {
      same = same && std::tolower(static_cast<unsigned char>(tail[i])) ==
                         std::tolower(static_cast<unsigned char>(u.suffix[i]));
    }
    if (same) unit = &u;
  }
  if (unit == nullptr) return ParseFiniteDouble(token);
  const std::optional<double> value =
      ParseFiniteDouble(token.substr(0, token.size() - unit->suffix.size()));
  if (!value) return std::nullopt;
  const double scaled = unit->factor == 1.0 ? *value : *value * unit->factor;
  if (!std::isfinite(scaled)) return std::nullopt;
  return scaled;
}

}  // namespace omnisteer::cli
