#pragma once
/// @file
/// A small condition language over the fields of a run (a flattened summary, variant_run.h
/// RecordFields), for `omnisteer limit --until`:
/// @code
///   condition  := and_expr { "or" and_expr }
///   and_expr   := comparison { "and" comparison }
///   comparison := "(" condition ")" | field op value
///   op         := ">" | ">=" | "<" | "<=" | "==" | "!="
///   value      := a number | a word (letters, digits, '_', '.', '-') | "a quoted string"
/// @endcode
/// e.g. `cones_hit > 0`, `max_abs_cross_track_error_m >= 0.2 or status != passed`,
/// `termination != goal_reached`. A field is compared as a number when its value is a number
/// (the literal must be one) and as text when it is a string (only == and != apply).
/// A number field without a value (null: not computed, e.g. cones_hit without a cone track, or
/// no summary at all for a bad variant) makes its comparison true — a run that cannot be judged
/// counts as meeting the condition (failing, for `limit`).

#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

namespace omnisteer::sweep {

/// A parsed condition.
class Condition {
 public:
  /// Parses `text`; throws InputError("--until", …) naming the position and what was expected,
  /// or a field not in `fields` (when `fields` is not empty; `string_fields` are those compared
  /// as text).
  static Condition Parse(const std::string& text, const std::set<std::string>& fields = {},
                         const std::set<std::string>& string_fields = {});

  /// The condition on `fields` (a JSON object of field → number, string or null).
  [[nodiscard]] bool Evaluate(const nlohmann::json& fields) const;
  /// The fields the condition names, in order of first appearance.
  [[nodiscard]] const std::vector<std::string>& fields() const { return names_; }
  [[nodiscard]] const std::string& text() const { return text_; }

  struct Node;

 private:
  std::shared_ptr<const Node> root_;
  std::vector<std::string> names_;
  std::string text_;
};

}  // namespace omnisteer::sweep
