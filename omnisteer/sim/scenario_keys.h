#pragma once
/// @file
/// The reference of the scenario keys declared by a schema (scenario/schema.h):
/// docs/scenario_keys.md is `ScenarioKeysMarkdown()`, written by `omnisteer keys --markdown`
/// and compared with the file by the tests, so the reference cannot drift from the readers.

#include <string>
#include <vector>

#include "omnisteer/scenario/schema.h"

namespace omnisteer::sim {

/// Every key of the sections read through a schema, in file order; defaults are those of a
/// scenario that leaves the key out.
[[nodiscard]] std::vector<KeyReference> ScenarioKeyReference();

/// Key path `path` of a scenario with each key a schema declares spelled as scenario `root`
/// spells it (SectionSchema::AsSpelledIn): `controller.t_pt1_v` is `controller.t_pt1_v_s` in a
/// file that holds the new name or neither, and stays `controller.t_pt1_v` in one that holds it.
[[nodiscard]] std::string ScenarioKeyAsSpelledIn(const YAML::Node& root, const std::string& path);

/// docs/scenario_keys.md: the unit rule, then one table per section.
[[nodiscard]] std::string ScenarioKeysMarkdown();

}  // namespace omnisteer::sim
