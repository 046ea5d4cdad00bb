#include "omnisteer/sweep/overrides.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <optional>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/files/read_file.h"
#include "omnisteer/sim/scenario_keys.h"
#include "omnisteer/sweep/key_path.h"

namespace omnisteer::sweep {

std::vector<Override> ParseOverrides(const std::vector<std::string>& texts) {
  std::vector<Override> out;
  std::vector<Problem> problems;
  auto bad = [&problems](const std::string& text, const std::string& why) {
    problems.push_back(Problem{"", 0, 0, "--set", "'" + text + "': " + why});
  };
  for (const std::string& text : texts) {
    const std::size_t eq = text.find('=');
    if (eq == std::string::npos || eq == 0) {
      bad(text, "expected KEY=VALUE with a scenario key path, e.g. vehicle.mass=350");
      continue;
    }
    Override o{text, text.substr(0, eq), text.substr(eq + 1)};
    std::string error;
    if (!ParseKeyPath(o.key, &error)) {
      bad(text, error);
      continue;
    }
    try {
      (void)YAML::Load(o.value);
    } catch (const YAML::Exception& e) {
      bad(text, "the value is not YAML (" + e.msg + ")");
      continue;
    }
    out.push_back(std::move(o));
  }
  if (!problems.empty()) throw InputError(std::move(problems));
  return out;
}

sim::ScenarioSpec ReadScenarioWithOverrides(const std::string& path,
                                            const std::vector<Override>& overrides) {
  sim::ScenarioSpec plain = sim::ReadScenarioFile(path);  // the file's own problems, at its lines
  if (overrides.empty()) return plain;
  const FileContents file = ReadWholeFile(path);
  YAML::Node root = YAML::Load(file.text);
  std::string with;
  for (const Override& o : overrides) {
    std::string error;
    const std::vector<PathStep> steps =
        *ParseKeyPath(sim::ScenarioKeyAsSpelledIn(root, o.key), &error);
    const std::string problem = SetByPath(root, steps, YAML::Load(o.value));
    if (!problem.empty()) {
      throw InputError({Problem{"", 0, 0, "--set", "'" + o.text + "': " + problem}});
    }
    with += (with.empty() ? "" : ", ") + o.text;
  }
  YAML::Emitter emitter;
  emitter << root;
  try {
    return sim::ReadScenarioYaml(emitter.c_str(), path, std::filesystem::path(path).parent_path());
  } catch (const InputError& e) {
    std::vector<Problem> problems;
    for (Problem p : e.problems()) {
      const Override* cause = nullptr;
      for (const Override& o : overrides) {
        if (IsAtOrBelow(p.key_path, o.key) || IsAtOrBelow(o.key, p.key_path)) cause = &o;
      }
      if (p.file == path) {
        p.line = 0;
        p.column = 0;
        if (cause != nullptr) {
          p.file.clear();
          p.key_path = "--set " + cause->text + ": " + p.key_path;
        } else {
          p.message += " (with --set " + with + ")";
        }
      }
      problems.push_back(std::move(p));
    }
    throw InputError(std::move(problems));
  }
}

}  // namespace omnisteer::sweep
