#include "omnisteer/scenario/vehicle_file.h"

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "omnisteer/core/units.h"
#include "omnisteer/scenario/data_dir.h"
#include "omnisteer/scenario/road_keys.h"
#include "omnisteer/scenario/schema.h"

namespace omnisteer {

namespace {

namespace fs = std::filesystem;
using plant::RoadClass;
using plant::RoadSpec;
using plant::VehicleParams;
using plant::WheelParams;

constexpr NumberRule kPositive{.min_exclusive = 0.0, .max_inclusive = 1e9};
constexpr NumberRule kNonNegative{.min_inclusive = 0.0, .max_inclusive = 1e9};
constexpr NumberRule kLength{.min_inclusive = -1e4, .max_inclusive = 1e4};
constexpr NumberRule kInertiaEntry{.min_inclusive = -1e6, .max_inclusive = 1e6};
constexpr NumberRule kSteerDeg{.min_inclusive = -360.0, .max_inclusive = 360.0};
constexpr NumberRule kFraction{.min_exclusive = 0.0, .max_inclusive = 1.0};
constexpr NumberRule kFriction{.min_inclusive = 0.0, .max_inclusive = 10.0};

// assigns when present
void Set(std::optional<double> value, double* target) {
  if (value) *target = *value;
}

std::optional<RoadClass> ParseRoadClass(const std::string& s) {
  if (s.size() != 1) return std::nullopt;
  const char c = s[0];
  if (c < 'A' || c > 'H') return std::nullopt;
  return static_cast<RoadClass>(c - 'A');
}

// follows a key path like `vehicle.wheels[2].x` through the file, returns the deepest node found
// (YAML::Node::operator= would overwrite the node it refers to, so the walk rebinds with reset)
YAML::Node DeepestNode(const YAML::Node& root, std::string_view path) {
  YAML::Node node;
  node.reset(root);
  std::size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '.') {
      ++i;
      continue;
    }
    if (path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string_view::npos) break;
      const std::string digits(path.substr(i + 1, close - i - 1));
      char* end = nullptr;
      const unsigned long index = std::strtoul(digits.c_str(), &end, 10);
      if (!node.IsSequence() || end == digits.c_str() || index >= node.size()) break;
      const YAML::Node& const_node = node;
      node.reset(const_node[index]);
      i = close + 1;
      continue;
    }
    const std::size_t stop = path.find_first_of(".[", i);
    const std::string key(path.substr(i, stop == std::string_view::npos ? path.size() - i
                                                                         : stop - i));
    if (!node.IsMap()) break;
    const YAML::Node& const_node = node;
    const YAML::Node child = const_node[key];
    if (!child.IsDefined()) break;
    node.reset(child);
    if (stop == std::string_view::npos) break;
    i = stop;
  }
  return node;
}

// the file spells some keys of the spec differently: road.roughness.* are flat under road, and
// a key of the road's schema is named as the file spells it
std::string FileKeyPath(const YAML::Node& root, const std::string& key) {
  const std::string roughness = "road.roughness.";
  const std::string road = "road.";
  const YAML::Node section = YamlReader::Has(root, "road") ? root["road"] : YAML::Node();
  if (key.rfind(roughness, 0) == 0) {
    std::string rest = key.substr(roughness.size());
    if (rest == "road_class") rest = "class";
    return road + RoadSchema().AsSpelledIn(section, rest);
  }
  if (key.rfind(road, 0) == 0) return road + RoadSchema().AsSpelledIn(section, key.substr(road.size()));
  return key;
}

WheelParams ReadWheel(YamlReader& r, const YAML::Node& node, const std::string& path,
                      bool tyre_is_left) {
  WheelParams w;
  if (!r.ExpectMap(node, path)) return w;
  r.CheckKeys(node, path,
              {"name", "x", "y", "steer_inertia", "spin_inertia", "steer_damping",
               "steer_friction", "min_steer_deg", "max_steer_deg"});
  w.name = r.String(node, "name", path, {}, true).value_or("");
  w.position_B = {r.RequiredNumber(node, "x", path, kLength).value_or(0.0),
                  r.RequiredNumber(node, "y", path, kLength).value_or(0.0)};
  Set(r.Number(node, "steer_inertia", path, kPositive), &w.steer_inertia);
  Set(r.Number(node, "spin_inertia", path, kPositive), &w.spin_inertia);
  Set(r.Number(node, "steer_damping", path, kNonNegative), &w.steer_damping);
  Set(r.Number(node, "steer_friction", path, kNonNegative), &w.steer_friction);
  if (auto v = r.Number(node, "min_steer_deg", path, kSteerDeg)) w.min_steer_angle = DegToRad(*v);
  if (auto v = r.Number(node, "max_steer_deg", path, kSteerDeg)) w.max_steer_angle = DegToRad(*v);
  if (w.min_steer_angle >= w.max_steer_angle) {
    r.Report(node, path,
             "min_steer_deg must be below max_steer_deg, found " +
                 FormatNumber(RadToDeg(w.min_steer_angle)) + " and " +
                 FormatNumber(RadToDeg(w.max_steer_angle)));
  }
  // a wheel on the other side than the tyre was measured on uses the mirrored tyre
  w.mirror_tyre = tyre_is_left ? w.position_B.y() < 0.0 : w.position_B.y() > 0.0;
  return w;
}

void ReadMotor(YamlReader& r, const YAML::Node& node, const std::string& path,
               VehicleParams& params) {
  if (!r.ExpectMap(node, path)) return;
  r.CheckKeys(node, path,
              {"peak_torque_nm", "gear_ratio", "gear_efficiency", "base_speed_kmh",
               "base_wheel_speed", "top_speed_kmh", "regenerative", "rotor_inertia"});
  plant::MotorParams& m = params.motor;
  Set(r.Number(node, "peak_torque_nm", path, kPositive), &m.peak_torque);
  Set(r.Number(node, "gear_ratio", path, kPositive), &m.gear_ratio);
  Set(r.Number(node, "gear_efficiency", path, kFraction), &m.gear_efficiency);
  Set(r.Number(node, "rotor_inertia", path, kNonNegative), &m.rotor_inertia);
  if (auto b = r.Bool(node, "regenerative", path)) m.regenerative = *b;
  const double radius = StaticLoadedRadius(params);
  // (the plant's effective rolling radius is within 2 % of it for the shipped tyre)
  const bool has_kmh = YamlReader::Has(node, "base_speed_kmh");
  const bool has_rate = YamlReader::Has(node, "base_wheel_speed");
  if (has_kmh && has_rate) {
    r.Report(node["base_wheel_speed"], YamlReader::Join(path, "base_wheel_speed"),
             "give base_speed_kmh or base_wheel_speed, not both");
  }
  if (auto v = r.Number(node, "base_speed_kmh", path, kPositive); v && !has_rate) {
    m.base_wheel_speed = KmhToMps(*v) / radius;
  }
  Set(r.Number(node, "base_wheel_speed", path, kPositive), &m.base_wheel_speed);
  if (auto v = r.Number(node, "top_speed_kmh", path, kPositive)) {
    m.max_wheel_speed = KmhToMps(*v) / radius;
  }
  if (m.base_wheel_speed > m.max_wheel_speed) {
    r.Report(node, path,
             "the base speed (" + FormatNumber(MpsToKmh(m.base_wheel_speed * radius)) +
                 " km/h) must not exceed the top speed (" +
                 FormatNumber(MpsToKmh(m.max_wheel_speed * radius)) + " km/h)");
  }
}

void ReadInertia(YamlReader& r, const YAML::Node& node, const std::string& path,
                 Eigen::Matrix3d& inertia) {
  if (!r.ExpectMap(node, path)) return;
  r.CheckKeys(node, path, {"ixx", "iyy", "izz", "ixy", "ixz", "iyz"});
  if (auto v = r.Number(node, "ixx", path, kPositive)) inertia(0, 0) = *v;
  if (auto v = r.Number(node, "iyy", path, kPositive)) inertia(1, 1) = *v;
  if (auto v = r.Number(node, "izz", path, kPositive)) inertia(2, 2) = *v;
  // off-diagonal entries: symmetric by construction
  if (auto v = r.Number(node, "ixy", path, kInertiaEntry)) inertia(0, 1) = inertia(1, 0) = *v;
  if (auto v = r.Number(node, "ixz", path, kInertiaEntry)) inertia(0, 2) = inertia(2, 0) = *v;
  if (auto v = r.Number(node, "iyz", path, kInertiaEntry)) inertia(1, 2) = inertia(2, 1) = *v;
}

// mu_left or mu_right makes the road a μ-split: both start from mu
void StartSplit(plant::FrictionSpec& f) {
  if (f.split) return;
  f.split = true;
  f.mu_left = f.mu;
  f.mu_right = f.mu;
}

// `patches`: a list of rectangles {x_min, x_max, y_min, y_max, mu}, every key required
void ReadPatches(YamlReader& r, const YAML::Node& map, const std::string& key,
                 const std::string& path, RoadSpec& spec) {
  const std::string list_path = YamlReader::Join(path, key);
  const YAML::Node patches = map[key];
  if (!r.ExpectSequence(patches, list_path)) return;
  for (std::size_t i = 0; i < patches.size(); ++i) {
    const std::string p = YamlReader::Index(list_path, i);
    const YAML::Node item = patches[i];
    if (!r.ExpectMap(item, p)) continue;
    r.CheckKeys(item, p, {"x_min", "x_max", "y_min", "y_max", "mu"});
    plant::FrictionPatch patch;
    patch.x_min = r.RequiredNumber(item, "x_min", p, kCoordinate).value_or(0.0);
    patch.x_max = r.RequiredNumber(item, "x_max", p, kCoordinate).value_or(0.0);
    patch.y_min = r.RequiredNumber(item, "y_min", p, kCoordinate).value_or(0.0);
    patch.y_max = r.RequiredNumber(item, "y_max", p, kCoordinate).value_or(0.0);
    patch.mu = r.RequiredNumber(item, "mu", p, kFriction).value_or(1.0);
    spec.friction.patches.push_back(patch);
  }
}

SectionSchema<RoadSpec> FrictionSchema() {
  SectionSchema<RoadSpec> f("friction", "the ground's friction coefficient: a μ-split, patches");
  f.Number("mu", "-", OMNISTEER_SCHEMA_FIELD(RoadSpec, friction.mu), kFriction,
           "friction where nothing else applies");
  for (const bool left : {true, false}) {
    f.Custom(
        left ? "mu_left" : "mu_right", "number", "-", DescribeRule(kFriction),
        [left](YamlReader& r, const YAML::Node& map, const std::string& key,
               const std::string& path, RoadSpec& spec) {
          StartSplit(spec.friction);
          if (auto v = r.Number(map, key, path, kFriction)) {
            (left ? spec.friction.mu_left : spec.friction.mu_right) = *v;
          }
        },
        [](const RoadSpec&) { return std::string("mu"); },
        left ? "μ-split: friction for y > split_y" : "μ-split: friction for y ≤ split_y");
  }
  f.Number("split_y", "m", OMNISTEER_SCHEMA_FIELD(RoadSpec, friction.split_y), kCoordinate,
           "μ-split: the line y = split_y in W (needs mu_left or mu_right)");
  f.Number("split_x_start", "m", OMNISTEER_SCHEMA_FIELD(RoadSpec, friction.split_x_start),
           kCoordinate, "μ-split: applies for x ≥ this (needs mu_left or mu_right)");
  f.Custom("patches", "list of maps", "m, -", "", &ReadPatches,
           [](const RoadSpec&) { return std::string("[]"); },
           "rectangles {x_min, x_max, y_min, y_max, mu} in W with their own friction (the last "
           "one holding a point wins)");
  return f;
}

// the keys of an ISO 8608 profile (type: iso8608)
const char* const kRoughKeys[] = {"class",
                                  "seed",
                                  "length_m",
                                  "x_start",
                                  "sample_spacing_m",
                                  "min_wavenumber_per_m",
                                  "max_wavenumber_per_m",
                                  "track_correlation"};

SectionSchema<RoadSpec> MakeRoadSchema() {
  SectionSchema<RoadSpec> s("road", "the road: flat or an ISO 8608 profile, and its friction");
  s.Choice("type", OMNISTEER_SCHEMA_FIELD(RoadSpec, rough), {{"flat", false}, {"iso8608", true}},
           "a flat road, or a random ISO 8608 profile (the keys below up to friction)");
  s.Custom(
      "class", "one of A … H", "", "",
      [](YamlReader& r, const YAML::Node& map, const std::string& key, const std::string& path,
         RoadSpec& spec) {
        if (const auto c = r.String(map, key, path)) {
          if (const auto parsed = ParseRoadClass(*c)) {
            spec.roughness.road_class = *parsed;
          } else {
            r.Report(map[key], YamlReader::Join(path, key),
                     "found '" + *c + "', expected an ISO 8608 class: A, B, C, D, E, F, G or H");
          }
        }
      },
      [](const RoadSpec& spec) {
        return std::string(1, static_cast<char>('A' + static_cast<int>(spec.roughness.road_class)));
      },
      "iso8608: the road class (its roughness)");
  s.Integer("seed", OMNISTEER_SCHEMA_FIELD(RoadSpec, roughness.seed), 0, 1LL << 53,
            "iso8608: seed of the profile (default: the scenario's seed)");
  s.Number("length_m", "m", OMNISTEER_SCHEMA_FIELD(RoadSpec, roughness.length),
           {.min_exclusive = 0.0, .max_inclusive = 1e6}, "iso8608: profile length along x")
      .Alias("length");
  s.Number("x_start", "m", OMNISTEER_SCHEMA_FIELD(RoadSpec, roughness.x_start), kCoordinate,
           "iso8608: where the profile starts (flat outside it)");
  s.Number("sample_spacing_m", "m", OMNISTEER_SCHEMA_FIELD(RoadSpec, roughness.sample_spacing),
           {.min_exclusive = 0.0, .max_inclusive = 10.0},
           "iso8608: profile grid (heights interpolated linearly)")
      .Alias("sample_spacing");
  s.Number("min_wavenumber_per_m", "cycles/m",
           OMNISTEER_SCHEMA_FIELD(RoadSpec, roughness.min_wavenumber),
           {.min_exclusive = 0.0, .max_inclusive = 1e3}, "iso8608: lower band limit")
      .Alias("min_wavenumber");
  s.Number("max_wavenumber_per_m", "cycles/m",
           OMNISTEER_SCHEMA_FIELD(RoadSpec, roughness.max_wavenumber),
           {.min_exclusive = 0.0, .max_inclusive = 1e3}, "iso8608: upper band limit")
      .Alias("max_wavenumber");
  s.Number("track_correlation", "-", OMNISTEER_SCHEMA_FIELD(RoadSpec, roughness.track_correlation),
           {.min_inclusive = 0.0, .max_inclusive = 1.0},
           "iso8608: 0 independent left and right tracks, 1 identical");
  s.Section(FrictionSchema());
  return s;
}

}  // namespace

plant::MagicFormulaParams LoadScenarioTyre(const std::string& tyre_file,
                                           const fs::path& base_dir, Diagnostics* warnings) {
  fs::path path;
  if (tyre_file.empty()) {
    const std::optional<fs::path> found = FindDataFile(kDefaultTyreFile);
    if (!found) {
      std::string places;
      for (const fs::path& dir : DataSearchPaths()) {
        places += (places.empty() ? "" : ", ") + (dir / kDefaultTyreFile).string();
      }
      throw InputError("vehicle.tyre_file",
                       "the default tyre was not found (searched " + places +
                           "); set OMNISTEER_DATA_DIR or give vehicle.tyre_file");
    }
    path = *found;
  } else {
    path = fs::path(tyre_file);
    if (path.is_relative()) path = base_dir / path;
  }
  return plant::LoadMagicFormulaParams(path.string(), warnings);
}

double StaticLoadedRadius(const VehicleParams& params) {
  const double n = params.wheels.empty() ? 4.0 : static_cast<double>(params.wheels.size());
  const double stiffness = params.tyre.vertical.vertical_stiffness;
  const double deflection =
      stiffness > 0.0 ? params.mass * params.gravity / n / stiffness : 0.0;
  const double radius = params.tyre.dimension.unloaded_radius - deflection;
  // a stand-in when the tyre is missing (the run is refused anyway)
  return radius > 0.0 ? radius : 0.2;
}

void AddValidationProblems(YamlReader& r, const std::vector<std::string>& messages) {
  for (const std::string& m : messages) {
    const Problem p = ProblemFromText(m);
    const std::string file_key = FileKeyPath(r.root(), p.key_path);
    const YAML::Node node = p.key_path.empty() ? r.root() : DeepestNode(r.root(), file_key);
    r.Report(node, file_key, p.message);
  }
}

VehicleParams ReadVehicleSection(YamlReader& r, const YAML::Node& node, const std::string& path,
                                 const fs::path& base_dir) {
  // the tyre first: the defaults need it
  std::string tyre_file;
  bool tyre_ok = true;
  plant::MagicFormulaParams tyre;
  const bool present = node.IsDefined() && !node.IsNull();
  if (present && !r.ExpectMap(node, path)) return VehicleParams{};
  if (present) {
    r.CheckKeys(node, path,
                {"mass", "cog_height", "inertia", "tyre_file", "tyre_pressure_bar", "wheels",
                 "motor", "brake", "air_drag_area"});
    tyre_file = r.String(node, "tyre_file", path).value_or("");
  }
  try {
    tyre = LoadScenarioTyre(tyre_file, base_dir, &r.warnings());
  } catch (const InputError& e) {
    tyre_ok = false;
    const YAML::Node at = present && YamlReader::Has(node, "tyre_file") ? node["tyre_file"] : node;
    for (const Problem& p : e.problems()) {
      if (p.line > 0 || p.file.empty()) {
        r.diagnostics().Add(p);
      } else {
        // the file could not be opened: say where the scenario asked for it
        r.Report(at, YamlReader::Join(path, "tyre_file"), p.file + ": " + p.message);
      }
    }
  }
  // the inflation pressure of an MF 6.1 tyre (its pressure terms and vertical stiffness)
  if (present && YamlReader::Has(node, "tyre_pressure_bar")) {
    const std::optional<double> bar =
        r.Number(node, "tyre_pressure_bar", path, {.min_exclusive = 0.0, .max_inclusive = 100.0});
    if (bar && tyre_ok) {
      if (plant::HasPressureTerms(tyre)) {
        tyre = plant::WithInflationPressure(std::move(tyre), *bar * 1e5);
      } else {
        r.Report(node["tyre_pressure_bar"], YamlReader::Join(path, "tyre_pressure_bar"),
                 "the tyre file has no pressure terms (FITTYP " +
                     std::to_string(tyre.model.fittyp) +
                     ", no NOMPRES); expected an MF 6.1 tyre file (FITTYP 61 or 62) with NOMPRES");
      }
    }
  }
  // without a tyre the remaining keys are still read, and checked, for their problems
  // (a tyre that could not be read is the default-constructed one here)
  VehicleParams params = plant::ThesisRobotParams(tyre);
  if (tyre_ok) {
    try {
      (void)plant::VehicleModel(params);
    } catch (const InputError& e) {
      // a tyre the thesis robot cannot stand on (e.g. no vertical stiffness)
      for (const Problem& p : e.problems()) r.Report(node, p.key_path, p.message);
      tyre_ok = false;
    }
  }
  const plant::VehicleChecks checks =
      tyre_ok ? plant::VehicleChecks::kAll : plant::VehicleChecks::kWithoutTyre;
  if (!present) {
    AddValidationProblems(r, plant::ValidateVehicleParams(params, checks));
    return params;
  }

  Set(r.Number(node, "mass", path, kPositive), &params.mass);
  Set(r.Number(node, "cog_height", path, kPositive), &params.cog_height);
  Set(r.Number(node, "air_drag_area", path, kNonNegative), &params.air_drag_area);
  if (const YAML::Node inertia = node["inertia"]; inertia.IsDefined()) {
    ReadInertia(r, inertia, YamlReader::Join(path, "inertia"), params.inertia_B);
  }
  if (const YAML::Node wheels = node["wheels"]; wheels.IsDefined()) {
    const std::string wp = YamlReader::Join(path, "wheels");
    if (r.ExpectSequence(wheels, wp)) {
      params.wheels.clear();
      for (std::size_t i = 0; i < wheels.size(); ++i) {
        params.wheels.push_back(
            ReadWheel(r, wheels[i], YamlReader::Index(wp, i),
                      params.tyre.model.tyre_side == plant::TyreSide::kLeft));
      }
    }
  }
  // the motor after mass and wheels: km/h keys use the static loaded radius
  if (const YAML::Node motor = node["motor"]; motor.IsDefined()) {
    ReadMotor(r, motor, YamlReader::Join(path, "motor"), params);
  }
  if (const YAML::Node brake = node["brake"]; brake.IsDefined()) {
    const std::string bp = YamlReader::Join(path, "brake");
    if (r.ExpectMap(brake, bp)) {
      r.CheckKeys(brake, bp, {"max_torque_nm"});
      Set(r.Number(brake, "max_torque_nm", bp, kNonNegative), &params.brake.max_torque);
    }
  }
  // the plant's own checks (without a tyre those that do not need it)
  AddValidationProblems(r, plant::ValidateVehicleParams(params, checks));
  return params;
}

const SectionSchema<RoadSpec>& RoadSchema() {
  static const SectionSchema<RoadSpec> schema = MakeRoadSchema();
  return schema;
}

RoadSpec ReadRoadSection(YamlReader& r, const YAML::Node& node, const std::string& path) {
  RoadSpec spec;
  if (!node.IsDefined() || node.IsNull()) return spec;
  RoadSchema().Read(r, node, path, &spec);
  if (!node.IsMap()) return spec;
  // the profile's keys on a flat road, under either spelling
  if (!spec.rough) {
    const std::vector<std::pair<std::string, std::string>> aliases = RoadSchema().Aliases();
    for (const char* k : kRoughKeys) {
      std::vector<std::string> spellings{k};
      for (const std::pair<std::string, std::string>& a : aliases) {
        if (a.first == k) spellings.push_back(a.second);
      }
      for (const std::string& key : spellings) {
        if (YamlReader::Has(node, key)) {
          r.Report(node[key], YamlReader::Join(path, key), "applies to type: iso8608 only");
        }
      }
    }
  }
  const YAML::Node friction = YamlReader::Has(node, "friction") ? node["friction"] : YAML::Node();
  if (friction.IsMap() &&
      (YamlReader::Has(friction, "split_y") || YamlReader::Has(friction, "split_x_start")) &&
      !spec.friction.split) {
    r.Report(friction, YamlReader::Join(path, "friction"),
             "split_y and split_x_start need mu_left or mu_right (the μ-split)");
  }
  AddValidationProblems(r, plant::ValidateRoadSpec(spec));
  return spec;
}

}  // namespace omnisteer
