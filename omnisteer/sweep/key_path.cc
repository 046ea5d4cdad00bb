#include "omnisteer/sweep/key_path.h"

#include <cctype>

namespace omnisteer::sweep {

namespace {

bool KeyChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }

std::string Spell(const std::vector<PathStep>& path, std::size_t count) {
  std::string out;
  for (std::size_t i = 0; i < count && i < path.size(); ++i) {
    if (path[i].key.empty()) {
      out += "[" + std::to_string(path[i].index) + "]";
    } else {
      out += (out.empty() ? "" : ".") + path[i].key;
    }
  }
  return out;
}

}  // namespace

bool IsAtOrBelow(const std::string& path, const std::string& ancestor) {
  if (ancestor.empty()) return false;
  if (path == ancestor) return true;
  return path.size() > ancestor.size() && path.compare(0, ancestor.size(), ancestor) == 0 &&
         (path[ancestor.size()] == '.' || path[ancestor.size()] == '[');
}

std::optional<std::vector<PathStep>> ParseKeyPath(const std::string& path, std::string* error) {
  std::vector<PathStep> steps;
  std::size_t i = 0;
  auto fail = [&](const std::string& what) -> std::optional<std::vector<PathStep>> {
    if (error != nullptr) {
      *error = "found '" + path + "', " + what +
               " (expected keys joined by '.', each optionally followed by [index], e.g. "
               "vehicle.wheels[2].x)";
    }
    return std::nullopt;
  };
  if (path.empty()) return fail("an empty key path");
  while (i < path.size()) {
    const std::size_t start = i;
    while (i < path.size() && KeyChar(path[i])) ++i;
    if (i == start) return fail("a key is empty or has a character other than letters, digits, '_'");
    steps.push_back({path.substr(start, i - start), 0});
    while (i < path.size() && path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos || close == i + 1) return fail("an unclosed or empty [index]");
      std::size_t index = 0;
      for (std::size_t k = i + 1; k < close; ++k) {
        if (!std::isdigit(static_cast<unsigned char>(path[k]))) return fail("an index is not a number");
        index = index * 10 + static_cast<std::size_t>(path[k] - '0');
        if (index > 1'000'000) return fail("an index is too large");
      }
      steps.push_back({"", index});
      i = close + 1;
    }
    if (i < path.size()) {
      if (path[i] != '.' || i + 1 == path.size()) return fail("a '.' is missing or trailing");
      ++i;
    }
  }
  return steps;
}

std::string SetByPath(YAML::Node root, const std::vector<PathStep>& path, const YAML::Node& value) {
  YAML::Node node = root;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const PathStep& step = path[i];
    const bool last = i + 1 == path.size();
    if (step.key.empty()) {
      if (!node.IsSequence()) {
        return Spell(path, i) + ": is not a list in the base scenario, cannot take [" +
               std::to_string(step.index) + "]";
      }
      if (step.index >= node.size()) {
        return Spell(path, i + 1) + ": the list has " + std::to_string(node.size()) + " elements";
      }
      if (last) {
        node[step.index] = value;
        return {};
      }
      node.reset(node[step.index]);
      continue;
    }
    if (node.IsNull() || !node.IsDefined()) {
      node = YAML::Node(YAML::NodeType::Map);
    }
    if (!node.IsMap()) {
      return Spell(path, i) + ": is a " + (node.IsSequence() ? std::string("list") : "value") +
             " in the base scenario, cannot take the key '" + step.key + "'";
    }
    if (last) {
      node[step.key] = value;
      return {};
    }
    if (!node[step.key].IsDefined() || node[step.key].IsNull()) {
      node[step.key] = YAML::Node(YAML::NodeType::Map);
    }
    node.reset(node[step.key]);
  }
  return "empty key path";
}

std::optional<YAML::Node> GetByPath(const YAML::Node& root, const std::vector<PathStep>& path) {
  YAML::Node node = YAML::Clone(root);
  for (const PathStep& step : path) {
    if (step.key.empty()) {
      if (!node.IsSequence() || step.index >= node.size()) return std::nullopt;
      node.reset(node[step.index]);
    } else {
      if (!node.IsMap() || !node[step.key].IsDefined()) return std::nullopt;
      const YAML::Node child = node[step.key];
      node.reset(child);
    }
  }
  return node;
}

}  // namespace omnisteer::sweep
