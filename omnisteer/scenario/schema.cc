#include "omnisteer/scenario/schema.h"

#include <cmath>

namespace omnisteer {

std::string FormatReferenceNumber(double value, bool off_allowed) {
  if (std::isnan(value)) return "unset";
  if (std::isinf(value)) return off_allowed && value > 0 ? "off" : (value > 0 ? "inf" : "-inf");
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value == 0.0 ? 0.0 : value);
  return buffer;
}

std::string DescribeRule(const NumberRule& rule) {
  const bool has_min = rule.min_inclusive || rule.min_exclusive;
  const bool has_max = rule.max_inclusive || rule.max_exclusive;
  const auto min = [&rule] {
    return FormatReferenceNumber(rule.min_inclusive ? *rule.min_inclusive : *rule.min_exclusive);
  };
  const auto max = [&rule] {
    return FormatReferenceNumber(rule.max_inclusive ? *rule.max_inclusive : *rule.max_exclusive);
  };
  if (has_min && has_max) {
    return std::string(rule.min_inclusive ? "[" : "(") + min() + ", " + max() +
           (rule.max_inclusive ? "]" : ")");
  }
  if (has_min) return std::string(rule.min_inclusive ? ">= " : "> ") + min();
  if (has_max) return std::string(rule.max_inclusive ? "<= " : "< ") + max();
  return "";
}

std::string KeyReferenceMarkdown(const std::vector<KeyReference>& rows) {
  const auto cell = [](const std::string& text) {
    std::string out;
    for (const char c : text) {
      if (c == '|') {
        out += "\\|";
      } else {
        out += c;
      }
    }
    return out;
  };
  std::string out =
      "| key | type | unit | range | default | doc |\n"
      "|---|---|---|---|---|---|\n";
  for (const KeyReference& row : rows) {
    std::string doc = row.doc;
    if (!row.aliases.empty()) doc += " (older name: `" + row.aliases + "`)";
    // the type of a choice is written with its bars escaped already
    out += "| `" + row.path + "` | " + row.type + " | " + cell(row.unit) + " | " + cell(row.range) +
           " | " + cell(row.default_value) + " | " + cell(doc) + " |\n";
  }
  return out;
}

std::optional<std::string> FindKeySpelling(YamlReader& r, const YAML::Node& node,
                                           const std::string& path, const std::string& name,
                                           const std::vector<std::string>& aliases) {
  std::optional<std::string> found;
  const auto look = [&](const std::string& spelling) {
    if (!YamlReader::Has(node, spelling)) return;
    if (!found) {
      found = spelling;
      return;
    }
    r.Report(node[spelling], YamlReader::Join(path, spelling),
             "found '" + spelling + "' beside '" + *found + "': both spell the key " + name +
                 ", expected it once");
  };
  look(name);
  for (const std::string& a : aliases) look(a);
  return found;
}

}  // namespace omnisteer
