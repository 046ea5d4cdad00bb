// `omnisteer keys [--markdown]`: the reference of the scenario keys declared by a schema — key
// path, type, unit, range, default and doc — as a list, or as docs/scenario_keys.md.

#include <cstdio>
#include <memory>
#include <string>

#include "apps/omnisteer/command.h"
#include "omnisteer/sim/scenario_keys.h"

namespace omnisteer::cli {

CommandRunner RegisterKeysCommand(CLI::App& app) {
  auto markdown = std::make_shared<bool>(false);
  CLI::App* sub = app.add_subcommand(
      "keys",
      "List the scenario keys with their type, unit, range, default and doc (--markdown: "
      "docs/scenario_keys.md).");
  sub->add_flag("--markdown", *markdown, "write the reference as markdown (docs/scenario_keys.md)");
  return [markdown]() {
    if (*markdown) {
      std::fputs(sim::ScenarioKeysMarkdown().c_str(), stdout);
      return kExitOk;
    }
    for (const KeyReference& k : sim::ScenarioKeyReference()) {
      // the type of a choice holds its bars escaped for the Markdown table
      std::string type = k.type;
      for (std::size_t at = type.find("\\|"); at != std::string::npos; at = type.find("\\|", at)) {
        type.erase(at, 1);
      }
      std::string line = k.path + "  " + type;
      if (!k.unit.empty()) line += "  [" + k.unit + "]";
      if (!k.range.empty()) line += "  " + k.range;
      if (!k.default_value.empty()) line += "  default " + k.default_value;
      if (!k.aliases.empty()) line += "  (older name " + k.aliases + ")";
      std::printf("%s\n    %s\n", line.c_str(), k.doc.c_str());
    }
    return kExitOk;
  };
}

}  // namespace omnisteer::cli
