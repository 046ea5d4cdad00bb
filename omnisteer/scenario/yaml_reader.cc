#include "omnisteer/scenario/yaml_reader.h"

#include <algorithm>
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

// "0xE4"
std::string Hex(unsigned char byte) {
  constexpr char kDigits[] = "0123456789ABCDEF";
  return std::string("0x") + kDigits[byte >> 4] + kDigits[byte & 0xF];
}

// the UTF-16 or UTF-32 text the NUL pattern of the first bytes shows, or nullptr: YAML is
// mostly ASCII, whose characters have NUL high bytes (UTF-16LE "a:" = 61 00 3A 00)
const char* WideEncodingByNulPattern(std::string_view text) {
  const std::size_t n = std::min<std::size_t>(text.size(), 4096);
  const auto byte = [&text](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  // UTF-32: the two high bytes of every character NUL (the BMP), the low byte mostly not
  const std::size_t groups = n / 4;
  if (groups > 0) {
    std::size_t le = 0;
    std::size_t be = 0;
    std::size_t le_low = 0;
    std::size_t be_low = 0;
    for (std::size_t g = 0; g < groups; ++g) {
      const std::size_t i = 4 * g;
      le += byte(i + 2) == 0 && byte(i + 3) == 0 ? 1 : 0;
      be += byte(i) == 0 && byte(i + 1) == 0 ? 1 : 0;
      le_low += byte(i) != 0 ? 1 : 0;
      be_low += byte(i + 3) != 0 ? 1 : 0;
    }
    if (le == groups && 2 * le_low >= groups) return "UTF-32 text (little-endian)";
    if (be == groups && 2 * be_low >= groups) return "UTF-32 text (big-endian)";
  }
  // UTF-16: no NUL in one half of the pairs, NULs in at least half of the other
  const std::size_t pairs = n / 2;
  if (pairs == 0) return nullptr;
  std::size_t even = 0;
  std::size_t odd = 0;
  for (std::size_t k = 0; k < pairs; ++k) {
    even += byte(2 * k) == 0 ? 1 : 0;
    odd += byte(2 * k + 1) == 0 ? 1 : 0;
  }
  if (even == 0 && 2 * odd >= pairs) return "UTF-16 text (little-endian)";
  if (odd == 0 && 2 * even >= pairs) return "UTF-16 text (big-endian)";
  return nullptr;
}

// the length of the UTF-8 character at text[i], 0 when the bytes there are not UTF-8
// (overlong forms, surrogates and code points above U+10FFFF are not)
std::size_t Utf8Length(std::string_view text, std::size_t i) {
  const auto byte = [&text](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b = byte(i);
  if (b < 0x80) return 1;
  std::size_t length = 0;
  unsigned char lo = 0x80;  // the range of the second byte
  unsigned char hi = 0xBF;
  if (b >= 0xC2 && b <= 0xDF) {
    length = 2;
  } else if (b >= 0xE0 && b <= 0xEF) {
    length = 3;
    if (b == 0xE0) lo = 0xA0;
    if (b == 0xED) hi = 0x9F;
  } else if (b >= 0xF0 && b <= 0xF4) {
    length = 4;
    if (b == 0xF0) lo = 0x90;
    if (b == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < length; ++k) {
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  }
  return length;
}

constexpr const char* kExpectUtf8 = ", expected UTF-8 YAML";

// the Levenshtein distance of two keys
std::size_t KeyEditDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string UnknownKeyMessage(std::string_view key, const std::vector<std::string_view>& allowed) {
  std::string_view nearest;
  std::size_t nearest_distance = 0;
  std::string list;
  for (std::string_view a : allowed) {
    const std::size_t distance = KeyEditDistance(key, a);
    if (nearest.empty() || distance < nearest_distance) {
      nearest = a;
      nearest_distance = distance;
    }
    list += (list.empty() ? "" : ", ") + std::string(a);
  }
  const std::size_t near_enough = std::max<std::size_t>(2, key.size() / 3);
  std::string hint;
  if (!nearest.empty() && nearest_distance <= near_enough && nearest_distance < key.size()) {
    hint = " did you mean '" + std::string(nearest) + "'?";
  }
  return "unknown key;" + hint + " expected one of: " + list;
}

std::optional<Problem> CheckUtf8Text(std::string_view text, const std::string& name) {
  const auto whole_file = [&name](std::string message) {
    return Problem{name, 0, 0, "", std::move(message)};
  };
  const auto starts = [&text](std::string_view prefix) {
    return text.substr(0, prefix.size()) == prefix;
  };
  // byte-order marks: UTF-32 before UTF-16, whose little-endian mark begins UTF-32's
  using namespace std::string_view_literals;
  const char* wide = nullptr;
  if (starts("\xFF\xFE\x00\x00"sv)) {
    wide = "UTF-32 text (little-endian, by its byte-order mark)";
  } else if (starts("\x00\x00\xFE\xFF"sv)) {
    wide = "UTF-32 text (big-endian, by its byte-order mark)";
  } else if (starts("\xFF\xFE"sv)) {
    wide = "UTF-16 text (little-endian, by its byte-order mark)";
  } else if (starts("\xFE\xFF"sv)) {
    wide = "UTF-16 text (big-endian, by its byte-order mark)";
  } else if (text.find('\0') != std::string_view::npos) {
    wide = WideEncodingByNulPattern(text);
  }
  if (wide != nullptr) {
    return whole_file("is " + std::string(wide) + kExpectUtf8 + " (save it as UTF-8)");
  }
  // line and column (in characters) of the byte looked at, for a text in another encoding
  int line = 1;
  int column = 1;
  for (std::size_t i = starts("\xEF\xBB\xBF"sv) ? 3 : 0; i < text.size(); ++column) {
    const auto b = static_cast<unsigned char>(text[i]);
    if (b == 0) {
      return whole_file("is a binary file (a NUL byte at offset " + std::to_string(i) + ")" +
                        kExpectUtf8);
    }
    if (b < 0x20 && b != '\t' && b != '\n' && b != '\r') {
      return whole_file("is a binary file (control byte " + Hex(b) + " at offset " +
                        std::to_string(i) + ")" + kExpectUtf8);
    }
    const std::size_t length = Utf8Length(text, i);
    if (length == 0) {
      return Problem{name, line, column, "",
                     "is not UTF-8 text: byte " + Hex(b) +
                         " does not begin or continue a UTF-8 character here (a binary file, "
                         "or text saved as Latin-1 or Windows-1252?)" +
                         kExpectUtf8};
    }
    if (b == '\n') {
      ++line;
      column = 0;
    }
    i += length;
  }
  return std::nullopt;
}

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
  if (std::optional<Problem> problem = CheckUtf8Text(text, name)) {
    throw InputError({std::move(*problem)});
  }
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

Problem YamlReader::At(const YAML::Node& node, std::string key_path, std::string message) const {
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
  return p;
}

void YamlReader::Report(const YAML::Node& node, std::string key_path, std::string message) {
  diagnostics_.Add(At(node, std::move(key_path), std::move(message)));
}

void YamlReader::Warn(const YAML::Node& node, std::string key_path, std::string message) {
  warnings_.Add(At(node, std::move(key_path), std::move(message)));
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
  CheckKeys(node, path, std::vector<std::string_view>(allowed));
}

void YamlReader::CheckKeys(const YAML::Node& node, const std::string& path,
                           const std::vector<std::string_view>& allowed,
                           const std::vector<std::string_view>& also_accepted) {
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
    for (std::string_view a : also_accepted) known = known || key == a;
    if (!known) Report(item.first, Join(path, key), UnknownKeyMessage(key, allowed));
  }
}

bool YamlReader::Has(const YAML::Node& node, std::string_view key) {
  // (a node looked up under a missing key of a const map is invalid: IsMap would throw)
  return node.IsDefined() && node.IsMap() && node[std::string(key)].IsDefined();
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
  return String(node, key, path, std::vector<std::string_view>(choices), required);
}

std::optional<std::string> YamlReader::String(const YAML::Node& node, std::string_view key,
                                              const std::string& path,
                                              const std::vector<std::string_view>& choices,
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
  if (choices.empty()) return s;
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
