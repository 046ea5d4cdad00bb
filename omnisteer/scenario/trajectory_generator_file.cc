#include "omnisteer/scenario/trajectory_generator_file.h"

#include <cstddef>
#include <iterator>
#include <string_view>
#include <vector>

#include "omnisteer/core/units.h"
#include "omnisteer/scenario/trajectory_file.h"
#include "omnisteer/trajectory/reference_builder.h"

namespace omnisteer {

namespace {

// reads the generator's keys into its spec; a missing or bad key keeps the default
class KeyReader {
 public:
  KeyReader(YamlReader& r, const YAML::Node& node, const std::string& path)
      : r_(r), node_(node), path_(path) {}

  void Number(std::string_view key, double& field, double scale = 1.0) {
    if (const auto v = r_.Number(node_, key, path_)) field = *v * scale;
  }
  void Speed(std::string_view key, double& field) { Number(key, field, 1.0 / 3.6); }
  void Angle(std::string_view key, double& field) { Number(key, field, kPi / 180.0); }
  void Gravity(std::string_view key, double& field) { Number(key, field, kGravity); }

  template <typename Enum>
  void Choice(std::string_view key, Enum& field,
              std::initializer_list<std::pair<std::string_view, Enum>> choices) {
    if (!YamlReader::Has(node_, key)) return;
    const YAML::Node value = node_[std::string(key)];
    std::string list;
    for (const auto& [name, e] : choices) {
      if (value.IsScalar() && value.Scalar() == name) {
        field = e;
        return;
      }
      list += (list.empty() ? "" : ", ") + std::string(name);
    }
    r_.Report(value, YamlReader::Join(path_, key),
              "found '" + (value.IsScalar() ? value.Scalar() : std::string("a non-scalar")) +
                  "', expected one of: " + list);
  }
  void Turn(TurnDirection& field) {
    Choice<TurnDirection>("turn", field,
                          {{"left", TurnDirection::kLeft}, {"right", TurnDirection::kRight}});
  }

 private:
  YamlReader& r_;
  const YAML::Node& node_;
  const std::string& path_;
};

// the node a Validate key (relative to the section, e.g. `arcs[1].angle_deg`) points at, or the
// section itself when the key is not in the file
YAML::Node NodeAt(const YAML::Node& section, const std::string& key) {
  YAML::Node node;
  node.reset(section);  // reset rebinds; operator= would write into the document
  std::size_t i = 0;
  while (i < key.size()) {
    std::size_t end = key.find_first_of(".[", i);
    if (end == std::string::npos) end = key.size();
    const std::string name = key.substr(i, end - i);
    if (!name.empty()) {
      if (!YamlReader::Has(node, name)) return section;
      node.reset(node[name]);
    }
    i = end;
    if (i < key.size() && key[i] == '[') {
      const std::size_t close = key.find(']', i);
      const std::size_t index = std::stoul(key.substr(i + 1, close - i - 1));
      if (!node.IsSequence() || index >= node.size()) return section;
      node.reset(node[index]);
      i = close + 1;
    }
    if (i < key.size() && key[i] == '.') ++i;
  }
  return node;
}

// Validate messages "trajectory.KEY: …" reported at the line of KEY, under the section's path
void ReportValidation(YamlReader& r, const YAML::Node& section, const std::string& path,
                      const std::vector<std::string>& problems) {
  constexpr std::string_view kPrefix = "trajectory.";
  for (const std::string& text : problems) {
    const Problem p = ProblemFromText(text);
    std::string key = p.key_path;
    if (key.starts_with(kPrefix)) key = key.substr(kPrefix.size());
    r.Report(NodeAt(section, key), YamlReader::Join(path, key), p.message);
  }
}

// unknown keys of a generator section, named with the allowed ones (the common keys first)
void CheckGeneratorKeys(YamlReader& r, const YAML::Node& node, const std::string& path,
                        std::initializer_list<std::string_view> specific) {
  constexpr std::string_view kCommon[] = {"generator", "mode", "time_step",
                                          "lateral_acceleration_limit_g", "speed_profile",
                                          "speed_profile_reserve"};
  for (const auto& item : node) {
    const std::string key = item.first.Scalar();
    bool known = false;
    for (std::string_view a : kCommon) known = known || key == a;
    for (std::string_view a : specific) known = known || key == a;
    if (known) continue;
    std::vector<std::string_view> allowed(std::begin(kCommon), std::end(kCommon));
    allowed.insert(allowed.end(), specific.begin(), specific.end());
    r.Report(item.first, YamlReader::Join(path, key), UnknownKeyMessage(key, allowed));
  }
}

// reads, validates and generates; returns nullopt when the section has problems
template <typename Spec, typename Generate>
std::optional<TrajectorySpec> Finish(YamlReader& r, const YAML::Node& node, const std::string& path,
                                     std::size_t problems_before, const Spec& spec,
                                     Generate generate) {
  ReportValidation(r, node, path, Validate(spec));
  if (r.diagnostics().size() != problems_before) return std::nullopt;
  return generate(spec);
}

}  // namespace

TrajectorySection ReadTrajectorySection(YamlReader& r, const YAML::Node& node,
                                        const std::string& path,
                                        std::optional<double> vehicle_width) {
  TrajectorySection section;
  if (!node.IsMap() || !YamlReader::Has(node, "generator")) {
    section.spec = ReadTrajectoryNode(r, node, path, true);
    return section;
  }
  const std::size_t before = r.diagnostics().size();
  const std::optional<std::string> name =
      r.String(node, "generator", path,
               {"corner", "clothoid_half_circle", "s_curve", "iso3888_2", "straight",
                "acceleration_braking", "mu_split_braking"});
  if (!name) return section;
  section.generator = *name;
  std::optional<BodyMode> mode;
  if (const auto m = r.String(node, "mode", path, {"waypoints", "car", "robot"})) {
    mode = *m == "car" ? BodyMode::kCar : *m == "robot" ? BodyMode::kRobot : BodyMode::kWaypoints;
  }
  const double time_step =
      r.Number(node, "time_step", path, {.min_exclusive = 0.0, .max_inclusive = 1.0})
          .value_or(0.005);
  const double limit_g = r.Number(node, "lateral_acceleration_limit_g", path,
                                  {.min_exclusive = 0.0, .max_inclusive = 5.0})
                             .value_or(0.5);
  TrajectorySpec profile_keys;
  ReadSpeedProfileKeys(r, node, path, &profile_keys);
  KeyReader k(r, node, path);
  std::optional<TrajectorySpec> spec;
  if (*name == "straight") {
    CheckGeneratorKeys(r, node, path,
                       {"length", "speed_kmh", "start_speed_kmh", "end_speed_kmh",
                        "accelerate_distance", "brake_distance", "heading_deg"});
    StraightSpec s;
    k.Number("length", s.length);
    k.Speed("speed_kmh", s.speed);
    k.Speed("start_speed_kmh", s.start_speed);
    k.Speed("end_speed_kmh", s.end_speed);
    k.Number("accelerate_distance", s.accelerate_distance);
    k.Number("brake_distance", s.brake_distance);
    k.Angle("heading_deg", s.heading);
    if (mode) s.mode = *mode;
    spec = Finish(r, node, path, before, s, GenerateStraight);
  } else if (*name == "acceleration_braking") {
    CheckGeneratorKeys(r, node, path,
                       {"speed_kmh", "acceleration_g", "deceleration_g", "cruise_length"});
    AccelerationBrakingSpec s;
    k.Speed("speed_kmh", s.speed);
    k.Gravity("acceleration_g", s.acceleration);
    k.Gravity("deceleration_g", s.deceleration);
    k.Number("cruise_length", s.cruise_length);
    if (mode) s.mode = *mode;
    spec = Finish(r, node, path, before, s, GenerateAccelerationBraking);
  } else if (*name == "mu_split_braking") {
    CheckGeneratorKeys(r, node, path,
                       {"speed_kmh", "acceleration_g", "deceleration_g", "cruise_length"});
    MuSplitBrakingSpec s;
    k.Speed("speed_kmh", s.speed);
    k.Gravity("acceleration_g", s.acceleration);
    k.Gravity("deceleration_g", s.deceleration);
    k.Number("cruise_length", s.cruise_length);
    if (mode) s.mode = *mode;
    spec = Finish(r, node, path, before, s, GenerateMuSplitBraking);
  } else if (*name == "corner") {
    CheckGeneratorKeys(r, node, path,
                       {"leg_length", "second_leg_length", "speed_kmh", "accelerate_distance",
                        "brake_distance", "replacement", "radius", "chamfer_segments", "turn"});
    CornerSpec s;
    k.Number("leg_length", s.leg_length);
    k.Number("second_leg_length", s.second_leg_length);
    k.Speed("speed_kmh", s.speed);
    k.Number("accelerate_distance", s.accelerate_distance);
    k.Number("brake_distance", s.brake_distance);
    k.Choice<CornerReplacement>("replacement", s.replacement,
                                {{"none", CornerReplacement::kNone},
                                 {"chamfer", CornerReplacement::kChamfer},
                                 {"quarter_circle", CornerReplacement::kQuarterCircle}});
    k.Number("radius", s.radius);
    if (const auto n = r.Integer(node, "chamfer_segments", path, 1, 16)) {
      s.chamfer_segments = static_cast<int>(*n);
    }
    k.Turn(s.turn);
    if (mode) s.mode = *mode;
    spec = Finish(r, node, path, before, s, GenerateCorner);
  } else if (*name == "clothoid_half_circle") {
    CheckGeneratorKeys(
        r, node, path,
        {"speed_kmh", "radius", "clothoid_length", "entry_length", "exit_length", "start_speed_kmh",
         "end_speed_kmh", "speed_change", "speed_change_kmh", "body_turn", "turn"});
    ClothoidHalfCircleSpec s;
    k.Speed("speed_kmh", s.speed);
    k.Number("radius", s.radius);
    k.Number("clothoid_length", s.clothoid_length);
    k.Number("entry_length", s.entry_length);
    k.Number("exit_length", s.exit_length);
    k.Speed("start_speed_kmh", s.start_speed);
    k.Speed("end_speed_kmh", s.end_speed);
    k.Choice<CurveSpeedChange>("speed_change", s.speed_change,
                               {{"constant", CurveSpeedChange::kConstant},
                                {"accelerate", CurveSpeedChange::kAccelerate},
                                {"brake", CurveSpeedChange::kBrake}});
    k.Speed("speed_change_kmh", s.speed_change_amount);
    k.Choice<BodyTurn>("body_turn", s.body_turn,
                       {{"none", BodyTurn::kNone},
                        {"full", BodyTurn::kFull},
                        {"three_quarter", BodyTurn::kThreeQuarter}});
    k.Turn(s.turn);
    // β per user point carries a body turn
    if (s.body_turn != BodyTurn::kNone) s.mode = BodyMode::kWaypoints;
    if (mode) s.mode = *mode;
    spec = Finish(r, node, path, before, s, GenerateClothoidHalfCircle);
  } else if (*name == "s_curve") {
    CheckGeneratorKeys(r, node, path,
                       {"speed_kmh", "start_speed_kmh", "end_speed_kmh", "entry_length",
                        "between_length", "exit_length", "arcs"});
    SCurveSpec s;
    k.Speed("speed_kmh", s.speed);
    k.Speed("start_speed_kmh", s.start_speed);
    k.Speed("end_speed_kmh", s.end_speed);
    k.Number("entry_length", s.entry_length);
    k.Number("between_length", s.between_length);
    k.Number("exit_length", s.exit_length);
    if (YamlReader::Has(node, "arcs")) {
      const std::string arcs_path = YamlReader::Join(path, "arcs");
      const YAML::Node arcs = node["arcs"];
      s.arcs.clear();
      if (r.ExpectSequence(arcs, arcs_path)) {
        for (std::size_t i = 0; i < arcs.size(); ++i) {
          const std::string p = YamlReader::Index(arcs_path, i);
          SCurveArc arc;
          if (r.ExpectMap(arcs[i], p)) {
            r.CheckKeys(arcs[i], p, {"radius", "angle_deg"});
            arc.radius = r.RequiredNumber(arcs[i], "radius", p).value_or(arc.radius);
            arc.angle = DegToRad(r.RequiredNumber(arcs[i], "angle_deg", p).value_or(90.0));
          }
          s.arcs.push_back(arc);
        }
      }
    }
    if (mode) s.mode = *mode;
    spec = Finish(r, node, path, before, s, GenerateSCurve);
  } else if (*name == "iso3888_2") {
    CheckGeneratorKeys(
        r, node, path,
        {"vehicle_width", "speed_kmh", "start_speed_kmh", "end_speed_kmh", "entry_length",
         "exit_length", "section_lengths", "lateral_gap", "transition_fraction", "cone_spacing"});
    Iso3888Spec s;
    if (vehicle_width) s.vehicle_width = *vehicle_width;
    k.Number("vehicle_width", s.vehicle_width);
    k.Speed("speed_kmh", s.speed);
    k.Speed("start_speed_kmh", s.start_speed);
    k.Speed("end_speed_kmh", s.end_speed);
    k.Number("entry_length", s.entry_length);
    k.Number("exit_length", s.exit_length);
    if (YamlReader::Has(node, "section_lengths")) {
      const std::string p = YamlReader::Join(path, "section_lengths");
      const YAML::Node list = node["section_lengths"];
      if (r.ExpectSequence(list, p)) {
        if (list.size() != s.section_lengths.size()) {
          r.Report(list, p,
                   "found " + std::to_string(list.size()) +
                       " numbers, expected 5 (ISO 3888-2: 12, 13.5, 11, 12.5, 12)");
        } else {
          for (std::size_t i = 0; i < list.size(); ++i) {
            if (const auto v = r.NumberValue(list[i], YamlReader::Index(p, i))) {
              s.section_lengths[i] = *v;
            }
          }
        }
      }
    }
    k.Number("lateral_gap", s.lateral_gap);
    k.Number("transition_fraction", s.transition_fraction);
    k.Number("cone_spacing", s.cone_spacing);
    if (mode) s.mode = *mode;
    spec = Finish(r, node, path, before, s, GenerateIso3888);
    if (spec) section.iso3888_track = Iso3888Layout(s);
  }
  if (!spec) return section;
  section.spec = std::move(*spec);
  section.spec.file = r.file();
  section.spec.time_step = time_step;
  section.spec.lateral_acceleration_limit_g = limit_g;
  section.spec.speed_profile = profile_keys.speed_profile;
  section.spec.speed_profile_reserve = profile_keys.speed_profile_reserve;
  // the generated points carry the section's line for messages about them
  for (Waypoint& w : section.spec.waypoints) {
    w.source.key_path = YamlReader::Join(path, w.source.key_path);
    w.source.line = node.Mark().line + 1;
  }
  for (PieceSpec& p : section.spec.pieces) {
    p.source.key_path = YamlReader::Join(path, p.source.key_path);
    p.source.line = node.Mark().line + 1;
  }
  CheckSpec(section.spec, r.diagnostics());
  return section;
}

bool HasTrajectorySection(const YamlReader& reader) {
  return YamlReader::Has(reader.root(), "trajectory");
}

TrajectorySection ReadTrajectorySection(YamlReader& r) {
  if (!r.ExpectMap(r.root(), "")) r.diagnostics().ThrowIfAny();
  if (!HasTrajectorySection(r)) {
    r.Report(r.root(), "trajectory", "required key is missing (expected a trajectory section)");
    r.diagnostics().ThrowIfAny();
  }
  TrajectorySection section = ReadTrajectorySection(r, r.root()["trajectory"], "trajectory");
  r.diagnostics().ThrowIfAny();
  return section;
}

TrajectorySection ReadTrajectorySectionYaml(const std::string& text, const std::string& name) {
  YamlReader r = YamlReader::FromString(text, name);
  return ReadTrajectorySection(r);
}

}  // namespace omnisteer
