#pragma once
/// @file
/// A scenario file with values changed from the command line: `omnisteer run SCENARIO --set
/// vehicle.mass=350 --set trajectory.speed_kmh=35` (and `validate`). Each `--set` is a key path
/// of the sweeps' (key_path.h) and a YAML value; they apply in order, as a sweep applies its
/// variations to its base scenario.

#include <string>
#include <vector>

#include "omnisteer/sim/scenario_file.h"

namespace omnisteer::sweep {

/// One `KEY=VALUE` of `--set`.
struct Override {
  std::string text;  ///< as given, "vehicle.mass=350"
  std::string key;   ///< "vehicle.mass"
  std::string value; ///< "350" (YAML: a number, a word, a flow list or map)
};

/// Splits every `KEY=VALUE`; throws InputError at "--set" naming each malformed one (no `=`,
/// a key path that does not parse, a value that is not YAML).
[[nodiscard]] std::vector<Override> ParseOverrides(const std::vector<std::string>& texts);

/// Reads the scenario file `path` with `overrides` applied. The file on its own is read first:
/// its problems are reported at its lines. Then the overrides are set in its tree and the
/// result read again; a problem at or below an overridden key is reported as that `--set`'s
/// ("--set vehicle.mass=-5: vehicle.mass: must be > 0, found -5"), any other one as the file's
/// with the overrides named, without a line (the lines are those of the changed tree).
[[nodiscard]] sim::ScenarioSpec ReadScenarioWithOverrides(const std::string& path,
                                                          const std::vector<Override>& overrides);

}  // namespace omnisteer::sweep
