#pragma once
/// @file
/// Key paths into a scenario's YAML tree and overrides by path.
///
/// A key path is map keys joined by dots, each optionally followed by list indices:
/// `vehicle.mass`, `road.friction.mu_right`, `vehicle.wheels[2].x`, `inputs.drive[0].speed_kmh`
/// (the spelling of YamlReader's key paths in messages). A key is letters, digits and `_`.

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

namespace omnisteer::sweep {

/// One step of a key path: a map key, or (when `key` is empty) a list index.
struct PathStep {
  std::string key;
  std::size_t index = 0;
};

/// Splits a key path; nullopt (with `error` set) when it is malformed.
[[nodiscard]] std::optional<std::vector<PathStep>> ParseKeyPath(const std::string& path,
                                                                std::string* error);

/// Sets the node at `path` in `root` to `value`. Missing map keys are created (with maps on the
/// way); a list index must exist in the tree. Returns an empty string on success, else what is
/// wrong (e.g. "vehicle.wheels[7]: the list has 4 elements").
[[nodiscard]] std::string SetByPath(YAML::Node root, const std::vector<PathStep>& path,
                                    const YAML::Node& value);

/// Whether key path `path` is `ancestor` or lies below it: `vehicle.wheels[2].x` is at or below
/// `vehicle.wheels`, `vehicle.wheels[2]` and itself, not below `vehicle.wheel` or `""`.
[[nodiscard]] bool IsAtOrBelow(const std::string& path, const std::string& ancestor);

/// The node at `path` when it exists (nothing is created).
[[nodiscard]] std::optional<YAML::Node> GetByPath(const YAML::Node& root,
                                                  const std::vector<PathStep>& path);

}  // namespace omnisteer::sweep
