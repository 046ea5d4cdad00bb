#include "omnisteer/sim/scenario_keys.h"

#include "omnisteer/scenario/road_keys.h"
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
(`vehicle`, `inputs`, `trajectory`, `command`, `faults`, the top level) are described in
scenario_files.md and keep their names.

)";

// one section of the reference: its key, a line about it and its rows
struct ReferenceSection {
  const char* name;
  const char* intro;
  std::vector<KeyReference> rows;
};

std::vector<ReferenceSection> ReferenceSections() {
  std::vector<ReferenceSection> sections{
      {"road",
       "The road under the vehicle (plant/road/road.h); the profile's keys apply to `type: "
       "iso8608` only.",
       {}},
      {"initial",
       "The start of the run; without it a closed loop starts on the first point of its "
       "trajectory, an open loop at rest at the origin.",
       {}},
      {"output", "What a run writes besides its CSV and JSON files.", {}},
      {"controller", "The motion controller (docs/closed_loop.md).", {}},
      {"sensors", "What the controller measures (sim/sensors.h).", {}}};
  RoadSchema().Reference("road", plant::RoadSpec{}, &sections[0].rows);
  InitialSchema().Reference("initial", InitialSpec{}, &sections[1].rows);
  OutputSchema().Reference("output", ScenarioSpec{}, &sections[2].rows);
  ControllerSchema().Reference("controller", DefaultController(), &sections[3].rows);
  SensorsSchema().Reference("sensors", SensorParams{}, &sections[4].rows);
  return sections;
}

}  // namespace

std::vector<KeyReference> ScenarioKeyReference() {
  std::vector<KeyReference> rows;
  for (ReferenceSection& section : ReferenceSections()) {
    rows.insert(rows.end(), section.rows.begin(), section.rows.end());
  }
  return rows;
}

std::string ScenarioKeyAsSpelledIn(const YAML::Node& root, const std::string& path) {
  const std::size_t dot = path.find('.');
  if (dot == std::string::npos) return path;
  const std::string name = path.substr(0, dot);
  const std::string rest = path.substr(dot + 1);
  const YAML::Node section = YamlReader::Has(root, name) ? root[name] : YAML::Node();
  if (name == "controller") return name + "." + ControllerSchema().AsSpelledIn(section, rest);
  if (name == "sensors") return name + "." + SensorsSchema().AsSpelledIn(section, rest);
  if (name == "road") return name + "." + RoadSchema().AsSpelledIn(section, rest);
  if (name == "initial") return name + "." + InitialSchema().AsSpelledIn(section, rest);
  return path;
}

std::string ScenarioKeysMarkdown() {
  std::string out = kPreamble;
  bool first = true;
  for (const ReferenceSection& section : ReferenceSections()) {
    out += std::string(first ? "" : "\n") + "## `" + section.name + "`\n\n" + section.intro +
           "\n\n" + KeyReferenceMarkdown(section.rows);
    first = false;
  }
  return out;
}

}  // namespace omnisteer::sim
