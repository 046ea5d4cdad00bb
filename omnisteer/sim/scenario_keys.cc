#include "omnisteer/sim/scenario_keys.h"

#include "omnisteer/sim/closed_loop_file.h"
#include "omnisteer/sim/scenario_file.h"

namespace omnisteer::sim {

namespace {

// the defaults of a scenario without a `controller:` section
motion_control::MotionControllerParams DefaultController() {
  return motion_control::PresetControllerParams(motion_control::ControllerPreset::kDefault);
}

constexpr const char* kPreamble = R"(# Scenario keys

<!-- Written by `omnisteer keys --markdown > docs/scenario_keys.md`; do not edit by hand: the
tests compare this file with what the program writes. -->

Every key of the sections below is declared once, in the schema of its section
(`omnisteer/scenario/schema.h`); the reading of the file, its unknown-key and range problems and
this reference all come from that declaration, and each default is the value a scenario gets when
it leaves the key out. How the keys fit together: [scenario_files.md](scenario_files.md) and
[closed_loop.md](closed_loop.md).

## The unit rule

A key whose value has a physical unit ends in that unit: `_s`, `_m`, `_mps` (m/s), `_mps2`
(m/s²), `_rad`, `_deg`, `_rad_s` (rad/s), `_nm` (N m), `_kgm2` (kg m²), `_w` (W), `_per_m`
(1/m), `_per_s` (1/s). A key without a unit suffix is a count, a switch, a word, a share or
another dimensionless number ([-]), or a gain of the thesis named by its symbol in Tab. B.1–B.3
(`p_v`, `k_v`, `U_s`, `p`, `epsilon`, `u`, `P_motion`, `I_motion`, `a_w_motion`), whose unit is
given in the table. Keys that were spelled without their unit are still read under the older
name, with exactly the same value ("older name" in the doc column); giving both spellings is an
error. Positions in a frame keep the frame's axis names (`x`, `y` [m]), as everywhere in the
files. The rule holds for the sections listed here; the sections not yet declared by a schema
(`vehicle`, `road`, `inputs`, `trajectory`, `command`, `faults`, the top level) are described in
scenario_files.md and keep their names.

)";

}  // namespace

std::vector<KeyReference> ScenarioKeyReference() {
  std::vector<KeyReference> rows;
  InitialSchema().Reference("initial", InitialSpec{}, &rows);
  OutputSchema().Reference("output", ScenarioSpec{}, &rows);
  ControllerSchema().Reference("controller", DefaultController(), &rows);
  SensorsSchema().Reference("sensors", SensorParams{}, &rows);
  return rows;
}

std::string ScenarioKeyAsSpelledIn(const YAML::Node& root, const std::string& path) {
  for (const auto* name : {"controller", "sensors"}) {
    const std::string prefix = std::string(name) + ".";
    if (path.rfind(prefix, 0) != 0) continue;
    const YAML::Node section = root.IsMap() ? root[name] : YAML::Node();
    const std::string rest = path.substr(prefix.size());
    return prefix + (name == std::string("controller")
                         ? ControllerSchema().AsSpelledIn(section, rest)
                         : SensorsSchema().AsSpelledIn(section, rest));
  }
  return path;
}

std::string ScenarioKeysMarkdown() {
  std::string out = kPreamble;
  std::vector<KeyReference> rows;
  out +=
      "## `initial`\n\nThe start of the run; without it a closed loop starts on the first "
      "point of its trajectory, an open loop at rest at the origin.\n\n";
  InitialSchema().Reference("initial", InitialSpec{}, &rows);
  out += KeyReferenceMarkdown(rows);
  rows.clear();
  out += "\n## `output`\n\nWhat a run writes besides its CSV and JSON files.\n\n";
  OutputSchema().Reference("output", ScenarioSpec{}, &rows);
  out += KeyReferenceMarkdown(rows);
  rows.clear();
  out += "\n## `controller`\n\n" + std::string("The motion controller (docs/closed_loop.md).\n\n");
  ControllerSchema().Reference("controller", DefaultController(), &rows);
  out += KeyReferenceMarkdown(rows);
  rows.clear();
  out += "\n## `sensors`\n\n" + std::string("What the controller measures (sim/sensors.h).\n\n");
  SensorsSchema().Reference("sensors", SensorParams{}, &rows);
  out += KeyReferenceMarkdown(rows);
  return out;
}

}  // namespace omnisteer::sim
