#include "omnisteer/scenario/yaml_reader.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace omnisteer {

namespace {

std::string Describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "an empty value";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Scalar:
      return "'" + node.Scalar() + "'";
    default:
      return "nothing";
  }
}

// Parses a YAML scalar as a double; accepts YAML's .inf/.nan spellings so they can be rejected
// as non-finite with a clear message rather than as "not a number".
std::optional<double> ParseDouble(const std::string& s) {
  if (s == ".inf" || s == ".Inf" || s == ".INF" || s == "+.inf") return HUGE_VAL;
  if (s == "-.inf" || s == "-.Inf" || s == "-.INF") return -HUGE_VAL;
  if (s == ".nan" || s == ".NaN" || s == ".NAN") return std::nan("");
  double value = 0.0;
  const char* begin = s.data();
  const char* end = s.data() + s.size();
  if (begin != end && *begin == '+') ++begin;
  auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec == std::errc::result_out_of_range) return std::copysign(HUGE_VAL, s[0] == '-' ? -1 : 1);
  if (ec != std::errc() || ptr != end || begin == end) return std::nullopt;
  return value;
}

}  // namespace

YamlReader YamlReader::FromFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError({Problem{path, 0, 0, "", "cannot open the file (does it exist and is it readable?)"}});
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  return FromString(buffer.str(), path);
}

YamlReader YamlReader::FromString(const std::string& text, const std::string& name) {
  try {
    YAML::Node root = YAML::Load(text);
    return YamlReader(root, name);
  } catch (const YAML::Exception& e) {
    throw InputError({Problem{name, e.mark.is_null() ? 0 : e.mark.line + 1,
                              e.mark.is_null() ? 0 : e.mark.column + 1, "",
                              "not valid YAML: " + e.msg}});
  }
}

std::string YamlReader::Join(std::string_view path, std::string_view key) {
  if (path.empty()) return std::string(key);
  std::string out(path);
  out += '.';
  out += key;
  return out;
}

std::string YamlReader::Index(std::string_view path, std::size_t i) {
  return std::string(path) + '[' + std::to_string(i) + ']';
}

void YamlReader::Report(const YAML::Node& node, std::string key_path, std::string message) {
  Problem p;
  p.file = file_;
  if (node.IsDefined()) {
    const YAML::Mark mark = node.Mark();
    if (!mark.is_null()) {
      p.line = mark.line + 1;
      p.column = mark.column + 1;
    }
  }
  p.key_path = std::move(key_path);
  p.message = std::move(message);
  diagnostics_.Add(std::move(p));
}

bool YamlReader::ExpectMap(const YAML::Node& node, const std::string& path) {
  if (node.IsMap()) return true;
  Report(node, path, "expected a map of keys, found " + Describe(node));
  return false;
}

bool YamlReader::ExpectSequence(const YAML::Node& node, const std::string& path) {
  if (node.IsSequence()) return true;
  Report(node, path, "expected a list, found " + Describe(node));
  return false;
}

void YamlReader::CheckKeys(const YAML::Node& node, const std::string& path,
                           std::initializer_list<std::string_view> allowed) {
  if (!node.IsMap()) return;
  // the keys met so far with their lines: YAML keeps the first of a repeated key and drops the
  // rest without a word, so a repeat is an error here
  std::vector<std::pair<std::string, int>> seen;
  for (const auto& item : node) {
    const std::string key = item.first.Scalar();
    const int line = item.first.Mark().line + 1;
    for (const auto& [earlier, earlier_line] : seen) {
      if (earlier == key) {
        Report(item.first, Join(path, key),
               "duplicate key (first at line " + std::to_string(earlier_line) +
                   "), expected each key once");
        break;
      }
    }
    seen.emplace_back(key, line);
    bool known = false;
    for (std::string_view a : allowed) known = known || key == a;
    if (!known) {
      std::string list;
      for (std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      Report(item.first, Join(path, key), "unknown key; expected one of: " + list);
    }
  }
}

bool YamlReader::Has(const YAML::Node& node, std::string_view key) {
  return node.IsMap() && node[std::string(key)].IsDefined();
}

std::optional<double> YamlReader::NumberValue(const YAML::Node& value, const std::string& path,
                                              NumberRule rule) {
  if (!value.IsScalar()) {
    Report(value, path, "expected a number, found " + Describe(value));
    return std::nullopt;
  }
  const std::optional<double> parsed = ParseDouble(value.Scalar());
  if (!parsed) {
    Report(value, path, "expected a number, found " + Describe(value));
    return std::nullopt;
  }
  const double v = *parsed;
  if (!std::isfinite(v)) {
    Report(value, path, "expected a finite number, found " + value.Scalar());
    return std::nullopt;
  }
  auto fail = [&](const char* op, double bound) {
    Report(value, path, "must be " + std::string(op) + " " + FormatNumber(bound) + ", found " +
                            FormatNumber(v));
    return std::nullopt;
  };
  if (rule.min_inclusive && !(v >= *rule.min_inclusive)) return fail(">=", *rule.min_inclusive);
  if (rule.min_exclusive && !(v > *rule.min_exclusive)) return fail(">", *rule.min_exclusive);
  if (rule.max_inclusive && !(v <= *rule.max_inclusive)) return fail("<=", *rule.max_inclusive);
  if (rule.max_exclusive && !(v < *rule.max_exclusive)) return fail("<", *rule.max_exclusive);
  return v;
}

std::optional<double> YamlReader::Number(const YAML::Node& node, std::string_view key,
                                         const std::string& path, NumberRule rule, bool required) {
  const std::string child = Join(path, key);
  if (!Has(node, key)) {
    if (required) Report(node, child, "required key is missing (expected a number)");
    return std::nullopt;
  }
  return NumberValue(node[std::string(key)], child, rule);
}

std::optional<std::string> YamlReader::String(const YAML::Node& node, std::string_view key,
                                              const std::string& path,
                                              std::initializer_list<std::string_view> choices,
                                              bool required) {
  const std::string child = Join(path, key);
  if (!Has(node, key)) {
    if (required) Report(node, child, "required key is missing (expected a text value)");
    return std::nullopt;
  }
  const YAML::Node value = node[std::string(key)];
  if (!value.IsScalar()) {
    Report(value, child, "expected a text value, found " + Describe(value));
    return std::nullopt;
  }
  const std::string s = value.Scalar();
  if (choices.size() == 0) return s;
  std::string list;
  for (std::string_view c : choices) {
    if (s == c) return s;
    list += (list.empty() ? "" : ", ") + std::string(c);
  }
  Report(value, child, "found '" + s + "', expected one of: " + list);
  return std::nullopt;
}

std::optional<long long> YamlReader::Integer(const YAML::Node& node, std::string_view key,
                                             const std::string& path, long long min, long long max,
                                             bool required) {
  const std::string child = Join(path, key);
  if (!Has(node, key)) {
    if (required) Report(node, child, "required key is missing (expected an integer)");
    return std::nullopt;
  }
  const YAML::Node value = node[std::string(key)];
  long long v = 0;
  const std::string s = value.IsScalar() ? value.Scalar() : std::string();
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (!value.IsScalar() || s.empty() || ec != std::errc() || ptr != s.data() + s.size()) {
    Report(value, child, "expected an integer, found " + Describe(value));
    return std::nullopt;
  }
  if (v < min || v > max) {
    Report(value, child, "must be in [" + std::to_string(min) + ", " + std::to_string(max) +
                             "], found " + std::to_string(v));
    return std::nullopt;
  }
  return v;
}

std::optional<bool> YamlReader::Bool(const YAML::Node& node, std::string_view key,
                                     const std::string& path, bool required) {
  const std::string child = Join(path, key);
  if (!Has(node, key)) {
    if (required) Report(node, child, "required key is missing (expected true or false)");
    return std::nullopt;
  }
  const YAML::Node value = node[std::string(key)];
  bool b = false;
  if (!value.IsScalar() || !YAML::convert<bool>::decode(value, b)) {
    Report(value, child, "expected true or false, found " + Describe(value));
    return std::nullopt;
  }
  return b;
}

}  // namespace omnisteer
