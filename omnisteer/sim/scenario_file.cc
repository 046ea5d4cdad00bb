#include "omnisteer/sim/scenario_file.h"

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "omnisteer/core/units.h"
#include "omnisteer/plant/step_stability.h"
#include "omnisteer/scenario/schema.h"
#include "omnisteer/scenario/vehicle_file.h"
#include "omnisteer/scenario/yaml_reader.h"

namespace omnisteer::sim {

namespace {

namespace fs = std::filesystem;

constexpr NumberRule kAny{.min_inclusive = -1e9, .max_inclusive = 1e9};
constexpr NumberRule kTime{.min_inclusive = -1e6, .max_inclusive = 1e6};

// a number or a profile map at node[key]; `scale` converts the file's unit to SI
std::optional<ProfileSpec> ReadProfile(YamlReader& r, const YAML::Node& node, const char* key,
                                       const std::string& path, double scale,
                                       NumberRule value_rule = kAny) {
  if (!YamlReader::Has(node, key)) return std::nullopt;
  const std::string p = YamlReader::Join(path, key);
  const YAML::Node v = node[key];
  ProfileSpec s;
  if (v.IsScalar()) {
    s.value = r.NumberValue(v, p, value_rule).value_or(0.0) * scale;
    return s;
  }
  if (!r.ExpectMap(v, p)) return std::nullopt;
  const std::string type =
      r.String(v, "type", p, {"constant", "step", "ramp", "sine"}, true).value_or("constant");
  if (type == "constant") {
    r.CheckKeys(v, p, {"type", "value"});
    s.kind = ProfileSpec::Kind::kConstant;
    s.value = r.RequiredNumber(v, "value", p, value_rule).value_or(0.0) * scale;
  } else if (type == "step" || type == "ramp") {
    if (type == "step") {
      r.CheckKeys(v, p, {"type", "value", "final_value", "start_time"});
      s.kind = ProfileSpec::Kind::kStep;
    } else {
      r.CheckKeys(v, p, {"type", "value", "final_value", "start_time", "duration"});
      s.kind = ProfileSpec::Kind::kRamp;
      s.duration = r.RequiredNumber(v, "duration", p, {.min_inclusive = 0.0, .max_inclusive = 1e6})
                       .value_or(0.0);
    }
    s.value = r.Number(v, "value", p, value_rule).value_or(0.0) * scale;
    s.final_value = r.RequiredNumber(v, "final_value", p, value_rule).value_or(0.0) * scale;
    s.start_time = r.Number(v, "start_time", p, kTime).value_or(0.0);
  } else {
    r.CheckKeys(v, p, {"type", "value", "amplitude", "period", "start_time"});
    s.kind = ProfileSpec::Kind::kSine;
    s.value = r.Number(v, "value", p, value_rule).value_or(0.0) * scale;
    s.amplitude = r.RequiredNumber(v, "amplitude", p, kAny).value_or(0.0) * scale;
    s.period =
        r.RequiredNumber(v, "period", p, {.min_exclusive = 0.0, .max_inclusive = 1e6}).value_or(1.0);
    s.start_time = r.Number(v, "start_time", p, kTime).value_or(0.0);
  }
  return s;
}

// the wheel indices a drive/brake entry applies to (all when no `wheels` key)
std::vector<std::size_t> ReadWheelList(YamlReader& r, const YAML::Node& node,
                                       const std::string& path,
                                       const plant::VehicleParams& vehicle) {
  std::vector<std::size_t> out;
  if (!YamlReader::Has(node, "wheels")) {
    for (std::size_t i = 0; i < vehicle.wheels.size(); ++i) out.push_back(i);
    return out;
  }
  const std::string p = YamlReader::Join(path, "wheels");
  const YAML::Node list = node["wheels"];
  if (!r.ExpectSequence(list, p)) return out;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const YAML::Node item = list[k];
    const std::string name = item.IsScalar() ? item.Scalar() : std::string();
    bool found = false;
    for (std::size_t i = 0; i < vehicle.wheels.size(); ++i) {
      if (vehicle.wheels[i].name == name) {
        out.push_back(i);
        found = true;
      }
    }
    if (!found) {
      std::string names;
      for (const auto& w : vehicle.wheels) names += (names.empty() ? "" : ", ") + w.name;
      r.Report(item, YamlReader::Index(p, k),
               "found '" + name + "', expected a wheel name: " + names);
    }
  }
  return out;
}

// one map or a list of maps
template <typename Fn>
void ForEachEntry(YamlReader& r, const YAML::Node& node, const std::string& path, Fn fn) {
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string p = YamlReader::Index(path, i);
      if (r.ExpectMap(node[i], p)) fn(node[i], p);
    }
  } else if (r.ExpectMap(node, path)) {
    fn(node, path);
  }
}

void ReadDrive(YamlReader& r, const YAML::Node& node, const std::string& path,
               const plant::VehicleParams& vehicle, OpenLoopSpec& spec) {
  spec.drive.resize(vehicle.wheels.size());
  ForEachEntry(r, node, path, [&](const YAML::Node& e, const std::string& p) {
    r.CheckKeys(e, p, {"type", "motor_torque_nm", "speed_kmh", "servo", "wheels"});
    const std::string type =
        r.String(e, "type", p, {"torque", "speed_servo", "none"}, true).value_or("none");
    DriveSpec d;
    if (type == "torque") {
      d.mode = DriveMode::kTorque;
      if (auto prof = ReadProfile(r, e, "motor_torque_nm", p, 1.0)) {
        d.motor_torque = *prof;
      } else {
        r.Report(e, YamlReader::Join(p, "motor_torque_nm"),
                 "required key is missing (type: torque needs motor_torque_nm)");
      }
      for (const char* k : {"speed_kmh", "servo"}) {
        if (YamlReader::Has(e, k)) {
          r.Report(e[k], YamlReader::Join(p, k), "applies to type: speed_servo only");
        }
      }
    } else if (type == "speed_servo") {
      d.mode = DriveMode::kSpeedServo;
      if (auto prof = ReadProfile(r, e, "speed_kmh", p, 1.0 / 3.6,
                                  {.min_inclusive = -200.0, .max_inclusive = 200.0})) {
        d.speed = *prof;
      } else {
        r.Report(e, YamlReader::Join(p, "speed_kmh"),
                 "required key is missing (type: speed_servo needs speed_kmh)");
      }
      if (YamlReader::Has(e, "servo")) {
        const std::string sp = YamlReader::Join(p, "servo");
        const YAML::Node s = e["servo"];
        if (r.ExpectMap(s, sp)) {
          r.CheckKeys(s, sp, {"kp", "ki", "kinematic_targets"});
          if (auto b = r.Bool(s, "kinematic_targets", sp)) d.gains.kinematic_targets = *b;
          constexpr NumberRule kGain{.min_inclusive = 0.0, .max_inclusive = 1e7};
          if (auto v = r.Number(s, "kp", sp, kGain)) d.gains.kp = *v;
          if (auto v = r.Number(s, "ki", sp, kGain)) d.gains.ki = *v;
        }
      }
      if (YamlReader::Has(e, "motor_torque_nm")) {
        r.Report(e["motor_torque_nm"], YamlReader::Join(p, "motor_torque_nm"),
                 "applies to type: torque only");
      }
    }
    for (std::size_t i : ReadWheelList(r, e, p, vehicle)) spec.drive[i] = d;
  });
}

void ReadBrake(YamlReader& r, const YAML::Node& node, const std::string& path,
               const plant::VehicleParams& vehicle, OpenLoopSpec& spec) {
  spec.brake.resize(vehicle.wheels.size());
  ForEachEntry(r, node, path, [&](const YAML::Node& e, const std::string& p) {
    r.CheckKeys(e, p, {"torque_nm", "wheels"});
    ProfileSpec b;
    if (auto prof = ReadProfile(r, e, "torque_nm", p, 1.0,
                                {.min_inclusive = 0.0, .max_inclusive = 1e5})) {
      b = *prof;
    } else {
      r.Report(e, YamlReader::Join(p, "torque_nm"), "required key is missing (expected a number "
                                                    "or a profile)");
    }
    for (std::size_t i : ReadWheelList(r, e, p, vehicle)) spec.brake[i] = b;
  });
}

void ReadSteer(YamlReader& r, const YAML::Node& node, const std::string& path,
               const plant::VehicleParams& vehicle, OpenLoopSpec& spec) {
  if (!r.ExpectMap(node, path)) return;
  r.CheckKeys(node, path, {"layout", "angle_deg", "angles_deg", "servo"});
  SteerSpec& s = spec.steer;
  const std::string layout =
      r.String(node, "layout", path, {"none", "all_wheels", "per_wheel", "front_ackermann"}, true)
          .value_or("none");
  const double deg = kPi / 180.0;
  constexpr NumberRule kAngle{.min_inclusive = -360.0, .max_inclusive = 360.0};
  if (layout == "all_wheels" || layout == "front_ackermann") {
    s.layout = layout == "all_wheels" ? SteerLayout::kAllWheels : SteerLayout::kFrontAckermann;
    if (auto prof = ReadProfile(r, node, "angle_deg", path, deg, kAngle)) {
      s.angle = *prof;
    } else {
      r.Report(node, YamlReader::Join(path, "angle_deg"),
               "required key is missing (layout: " + layout + " needs angle_deg)");
    }
    if (YamlReader::Has(node, "angles_deg")) {
      r.Report(node["angles_deg"], YamlReader::Join(path, "angles_deg"),
               "applies to layout: per_wheel only (use angle_deg)");
    }
  } else if (layout == "per_wheel") {
    s.layout = SteerLayout::kPerWheel;
    s.wheel_angles.resize(vehicle.wheels.size());
    const std::string ap = YamlReader::Join(path, "angles_deg");
    const YAML::Node angles = node["angles_deg"];
    if (!angles.IsDefined()) {
      r.Report(node, ap, "required key is missing (layout: per_wheel needs angles_deg)");
    } else if (r.ExpectMap(angles, ap)) {
      for (const auto& item : angles) {
        const std::string name = item.first.Scalar();
        bool found = false;
        for (std::size_t i = 0; i < vehicle.wheels.size(); ++i) {
          if (vehicle.wheels[i].name != name) continue;
          found = true;
          if (auto prof = ReadProfile(r, angles, name.c_str(), ap, deg, kAngle)) {
            s.wheel_angles[i] = *prof;
          }
        }
        if (!found) {
          std::string names;
          for (const auto& w : vehicle.wheels) names += (names.empty() ? "" : ", ") + w.name;
          r.Report(item.first, YamlReader::Join(ap, name),
                   "unknown wheel; expected one of: " + names);
        }
      }
    }
  } else {
    s.layout = SteerLayout::kNone;
  }
  if (YamlReader::Has(node, "servo")) {
    const std::string sp = YamlReader::Join(path, "servo");
    const YAML::Node v = node["servo"];
    if (r.ExpectMap(v, sp)) {
      r.CheckKeys(v, sp, {"bandwidth_hz", "damping_ratio", "max_torque_nm"});
      if (auto x = r.Number(v, "bandwidth_hz", sp, {.min_exclusive = 0.0, .max_inclusive = 100.0}))
        s.servo.bandwidth_hz = *x;
      if (auto x = r.Number(v, "damping_ratio", sp, {.min_exclusive = 0.0, .max_inclusive = 10.0}))
        s.servo.damping_ratio = *x;
      if (auto x = r.Number(v, "max_torque_nm", sp, {.min_exclusive = 0.0, .max_inclusive = 1e5}))
        s.servo.max_torque = *x;
    }
  }
}

bool ValidName(const std::string& s) {
  if (s.empty() || s.size() > 200) return false;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    if (!ok) return false;
  }
  return s != "." && s != "..";
}

// `command:` of a closed-loop scenario (closed_loop_file.h)
TwistCommandSpec ReadCommand(YamlReader& r, const YAML::Node& node) {
  TwistCommandSpec c;
  const std::string path = "command";
  if (!r.ExpectMap(node, path)) return c;
  r.CheckKeys(node, path, {"speed_kmh", "direction_deg", "yaw_rate_deg_s", "speed_filter_s"});
  constexpr NumberRule kSpeed{.min_inclusive = 0.0, .max_inclusive = 200.0};
  constexpr NumberRule kAngle{.min_inclusive = -720.0, .max_inclusive = 720.0};
  constexpr NumberRule kRate{.min_inclusive = -3600.0, .max_inclusive = 3600.0};
  if (auto v = ReadProfile(r, node, "speed_kmh", path, 1.0 / 3.6, kSpeed)) {
    c.speed = *v;
  } else {
    r.Report(node, "command.speed_kmh", "required key is missing (the commanded speed)");
  }
  if (auto v = ReadProfile(r, node, "direction_deg", path, kPi / 180.0, kAngle)) c.direction = *v;
  if (auto v = ReadProfile(r, node, "yaw_rate_deg_s", path, kPi / 180.0, kRate)) c.yaw_rate = *v;
  c.speed_filter =
      r.Number(node, "speed_filter_s", path, {.min_inclusive = 0.0, .max_inclusive = 100.0})
          .value_or(0.0);
  return c;
}

// plant_step against the largest stable step of the vehicle's fastest mode
// (plant/step_stability.h): beyond it an input error, near it a warning, each naming the mode
void CheckPlantStep(YamlReader& r, const YAML::Node& root, const ScenarioSpec& spec) {
  // (called only for a vehicle section read without a problem, so the model can be made)
  const std::vector<plant::PlantMode> modes = plant::PlantModes(plant::VehicleModel(spec.vehicle));
  if (modes.empty()) return;
  const plant::PlantMode& fastest = modes.front();
  const double h = spec.plant_step;
  const double bound = fastest.max_stable_step;
  if (h <= plant::kNearStableStepShare * bound) return;
  const std::string wheel =
      fastest.wheel >= 0 ? " of wheel " + spec.vehicle.wheels[fastest.wheel].name : "";
  const std::string mode = "the vehicle's fastest mode, " + fastest.name + wheel + " (omega = " +
                           FormatSixDigits(fastest.omega) + " rad/s, zeta = " +
                           FormatSixDigits(fastest.damping_ratio) + "; " + fastest.detail +
                           "; set by " + fastest.keys + ")";
  const YAML::Node& at = YamlReader::Has(root, "plant_step") ? root["plant_step"] : root;
  if (h > bound) {
    r.Report(at, "plant_step",
             "found " + FormatSixDigits(h) + " s, expected at most " + FormatSixDigits(bound) +
                 " s: the semi-implicit Euler step is unstable beyond it for " + mode);
  } else {
    r.Warn(at, "plant_step",
           FormatSixDigits(h) + " s is " + std::to_string(std::lround(100.0 * h / bound)) +
               " % of the largest stable step " + FormatSixDigits(bound) + " s of " + mode +
               ": stable, but that mode is integrated coarsely (a step below " +
               FormatSixDigits(plant::kNearStableStepShare * bound) + " s resolves it)");
  }
}

ScenarioSpec Read(YamlReader& r, const fs::path& base_dir) {
  ScenarioSpec spec;
  spec.file = r.file();
  const YAML::Node& root = r.root();
  if (!r.ExpectMap(root, "")) r.diagnostics().ThrowIfAny();
  // another of the program's file kinds: say which, besides the keys a scenario does not know
  if (YamlReader::Has(root, "waypoints") && !YamlReader::Has(root, "trajectory")) {
    r.Report(root["waypoints"], "waypoints",
             "a waypoint file, not a scenario: `omnisteer trajectory FILE` reads it; a scenario "
             "takes waypoints under `trajectory:` and needs a `duration`");
  }
  for (const char* key : {"variations", "base"}) {
    if (!YamlReader::Has(root, key)) continue;
    r.Report(root[key], key, "a sweep file, not a scenario: `omnisteer sweep FILE -o DIR` runs it");
    break;
  }
  r.CheckKeys(root, "",
              {"name", "description", "duration", "plant_step", "output_step", "seed", "vehicle",
               "road", "initial", "inputs", "trajectory", "command", "controller", "sensors",
               "goal_tolerance", "faults", "output"});
  const std::string stem = fs::path(r.file()).stem().string();
  spec.name = r.String(root, "name", "").value_or(stem.empty() ? "scenario" : stem);
  if (!ValidName(spec.name)) {
    r.Report(root["name"], "name",
             "found '" + spec.name +
                 "', expected letters, digits, '_', '-' or '.' (it names the output directory)");
  }
  spec.description = r.String(root, "description", "").value_or("");
  spec.duration =
      r.RequiredNumber(root, "duration", "", {.min_exclusive = 0.0, .max_inclusive = 1e5})
          .value_or(spec.duration);
  // 1 µs resolves the fastest mode of any vehicle this model is meant for (docs/scenario_files.md);
  // a smaller step only multiplies the steps (1e-300 overflowed the step count: no step ran)
  spec.plant_step = r.Number(root, "plant_step", "", {.min_inclusive = 1e-6, .max_inclusive = 0.01})
                        .value_or(spec.plant_step);
  if (const double steps = spec.duration / spec.plant_step; steps > kMaxPlantSteps) {
    r.Report(YamlReader::Has(root, "plant_step") ? root["plant_step"] : root, "plant_step",
             "duration / plant_step = " + FormatNumber(steps) + " steps, more than " +
                 FormatNumber(kMaxPlantSteps) + " (a longer plant_step or a shorter duration)");
  }
  spec.output_step = r.Number(root, "output_step", "", {.min_exclusive = 0.0, .max_inclusive = 10.0})
                         .value_or(std::max(spec.output_step, spec.plant_step));
  if (!IsWholeMultiple(spec.output_step, spec.plant_step)) {
    r.Report(root["output_step"].IsDefined() ? root["output_step"] : root, "output_step",
             "must be a whole multiple of plant_step (" + FormatNumber(spec.plant_step) +
                 " s), found " + FormatNumber(spec.output_step));
  }
  if (auto s = r.Integer(root, "seed", "", 0, (1LL << 53))) spec.seed = static_cast<std::uint64_t>(*s);
  if (YamlReader::Has(root, "output")) OutputSchema().Read(r, root["output"], "output", &spec);

  spec.vehicle = ReadVehicleSection(r, root["vehicle"], "vehicle", base_dir);
  if (r.diagnostics().empty()) CheckPlantStep(r, root, spec);
  spec.road = ReadRoadSection(r, root["road"], "road");
  if (!(YamlReader::Has(root, "road") && YamlReader::Has(root["road"], "seed"))) {
    spec.road.roughness.seed = spec.seed;
  }

  if (const YAML::Node init = root["initial"]; init.IsDefined()) {
    spec.has_initial = true;
    InitialSchema().Read(r, init, "initial", &spec.initial);
  }

  if (const YAML::Node in = root["inputs"]; in.IsDefined()) {
    if (r.ExpectMap(in, "inputs")) {
      r.CheckKeys(in, "inputs", {"drive", "steer", "brake"});
      if (in["drive"].IsDefined()) ReadDrive(r, in["drive"], "inputs.drive", spec.vehicle, spec.inputs);
      if (in["steer"].IsDefined()) ReadSteer(r, in["steer"], "inputs.steer", spec.vehicle, spec.inputs);
      if (in["brake"].IsDefined()) ReadBrake(r, in["brake"], "inputs.brake", spec.vehicle, spec.inputs);
    }
  }
  const bool has_trajectory = YamlReader::Has(root, "trajectory");
  const bool has_command = YamlReader::Has(root, "command");
  if (has_trajectory || has_command) {
    if (YamlReader::Has(root, "inputs")) {
      r.Report(root["inputs"], "inputs",
               "a scenario has either `trajectory:` or `command:` (closed loop) or `inputs:` "
               "(open loop), found both");
    }
    if (has_trajectory && has_command) {
      r.Report(root["command"], "command",
               "a closed-loop scenario follows either a `trajectory:` or a `command:` (a "
               "commanded twist), found both");
    }
    spec.closed_loop = ReadClosedLoopSections(r, root, spec.vehicle);
    // the controller samples at plant steps (a period ≤ 0 is the controller check's)
    const double period = spec.closed_loop->controller.period;
    if (period > 0.0 && std::isfinite(period) && !IsWholeMultiple(period, spec.plant_step)) {
      // (a missing `controller:` is yaml-cpp's invalid node, which must not be asked IsMap)
      const bool at_period = YamlReader::Has(root, "controller") &&
                             YamlReader::Has(root["controller"], "period_s");
      r.Report(at_period ? root["controller"]["period_s"]
                         : (YamlReader::Has(root, "plant_step") ? root["plant_step"] : root),
               "controller.period_s",
               "must be a whole multiple of plant_step (" + FormatNumber(spec.plant_step) +
                   " s), found " + FormatNumber(period) + " s" +
                   (at_period ? "" : " (the default; set controller.period_s or plant_step)"));
    }
    if (has_command) spec.closed_loop->command = ReadCommand(r, root["command"]);
    if (YamlReader::Has(root, "faults")) {
      spec.closed_loop->faults = ReadFaults(r, root["faults"], spec.duration,
                                            static_cast<int>(spec.vehicle.wheels.size()));
    }
  } else {
    for (const char* key : {"controller", "sensors", "goal_tolerance", "faults"}) {
      if (YamlReader::Has(root, key)) {
        r.Report(root[key], key,
                 "applies to a closed-loop scenario only (add `trajectory:` or `command:`)");
      }
    }
  }
  if (r.diagnostics().empty() && !spec.closed_loop) {
    AddValidationProblems(r, ValidateOpenLoopSpec(spec.inputs, spec.vehicle));
  }
  r.diagnostics().ThrowIfAny();
  spec.warnings = r.warnings().problems();
  return spec;
}

}  // namespace

const SectionSchema<InitialSpec>& InitialSchema() {
  static const SectionSchema<InitialSpec> schema = [] {
    SectionSchema<InitialSpec> s("initial", "the start of the run");
    constexpr NumberRule kCoord{.min_inclusive = -1e6, .max_inclusive = 1e6};
    s.Number("x", "m", OMNISTEER_SCHEMA_FIELD(InitialSpec, x), kCoord, "CoG x in W");
    s.Number("y", "m", OMNISTEER_SCHEMA_FIELD(InitialSpec, y), kCoord, "CoG y in W");
    s.Number("yaw_deg", "deg", OMNISTEER_SCHEMA_FIELD(InitialSpec, yaw),
             {.min_inclusive = -720.0, .max_inclusive = 720.0}, "body yaw", &DegToRad, &RadToDeg);
    s.Number("speed_kmh", "km/h", OMNISTEER_SCHEMA_FIELD(InitialSpec, speed),
             {.min_inclusive = -200.0, .max_inclusive = 200.0},
             "speed along body x, the wheels free rolling", &KmhToMps, &MpsToKmh);
    return s;
  }();
  return schema;
}

const SectionSchema<ScenarioSpec>& OutputSchema() {
  static const SectionSchema<ScenarioSpec> schema = [] {
    SectionSchema<ScenarioSpec> s("output", "what a run writes besides its CSV and JSON files");
    s.Bool("mat", OMNISTEER_SCHEMA_FIELD(ScenarioSpec, write_mat),
           "also timeseries.mat (MATLAB level 5, io/mat_file.h)");
    return s;
  }();
  return schema;
}

ScenarioSpec ReadScenarioFile(const std::string& path) {
  YamlReader r = YamlReader::FromFile(path);
  return Read(r, fs::path(path).parent_path());
}

ScenarioSpec ReadScenarioYaml(const std::string& text, const std::string& name,
                              const fs::path& base_dir) {
  YamlReader r = YamlReader::FromString(text, name);
  return Read(r, base_dir);
}

}  // namespace omnisteer::sim
