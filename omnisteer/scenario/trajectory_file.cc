#include "omnisteer/scenario/trajectory_file.h"

#include <cmath>
#include <limits>
#include <string_view>

#include "omnisteer/core/units.h"
#include "omnisteer/trajectory/reference_builder.h"

namespace omnisteer {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr NumberRule kSpeed{.min_inclusive = 0.0, .max_inclusive = 100.0};
constexpr NumberRule kAngleDeg{.min_inclusive = -720.0, .max_inclusive = 720.0};
constexpr NumberRule kPositiveLength{.min_exclusive = 0.0, .max_inclusive = 1e7};

SourceLocation Where(const YAML::Node& node, const std::string& path) {
  SourceLocation s;
  s.key_path = path;
  if (node.IsDefined()) {
    const YAML::Mark mark = node.Mark();
    if (!mark.is_null()) {
      s.line = mark.line + 1;
      s.column = mark.column + 1;
    }
  }
  return s;
}

// a failed or missing value becomes NaN, which the spec checks pass over silently
double Or(std::optional<double> value, double fallback = kNaN) { return value.value_or(fallback); }

SegmentShape ReadShape(YamlReader& r, const YAML::Node& node, const std::string& path) {
  const std::optional<std::string> s = r.String(node, "shape", path, {"auto", "line", "arc"});
  if (s == "line") return SegmentShape::kLine;
  if (s == "arc") return SegmentShape::kArc;
  return SegmentShape::kAuto;
}

Waypoint ReadWaypoint(YamlReader& r, const YAML::Node& node, const std::string& path) {
  Waypoint w;
  w.position_W = {kNaN, kNaN};
  w.speed = kNaN;
  w.source = Where(node, path);
  if (!r.ExpectMap(node, path)) return w;
  r.CheckKeys(node, path, {"x", "y", "v", "beta_deg", "shape"});
  w.position_W = {Or(r.RequiredNumber(node, "x", path, kCoordinate)),
                  Or(r.RequiredNumber(node, "y", path, kCoordinate))};
  w.speed = Or(r.RequiredNumber(node, "v", path, kSpeed));
  w.beta = DegToRad(Or(r.Number(node, "beta_deg", path, kAngleDeg), 0.0));
  w.shape = ReadShape(r, node, path);
  return w;
}

void ReadWaypoints(YamlReader& r, const YAML::Node& node, const std::string& path,
                   TrajectorySpec& spec) {
  if (!r.ExpectSequence(node, path)) return;
  for (std::size_t i = 0; i < node.size(); ++i) {
    spec.waypoints.push_back(ReadWaypoint(r, node[i], YamlReader::Index(path, i)));
  }
}

void ReadPolar(YamlReader& r, const YAML::Node& node, const std::string& polar,
               TrajectorySpec& spec) {
  if (!r.ExpectMap(node, polar)) return;
  r.CheckKeys(node, polar, {"start", "points"});
  const std::string start_path = YamlReader::Join(polar, "start");
  const std::string points_path = YamlReader::Join(polar, "points");
  Waypoint start;
  start.position_W = {kNaN, kNaN};
  start.speed = kNaN;
  const YAML::Node s = node["start"];
  if (!s.IsDefined()) {
    r.Report(node, start_path, "required key is missing (expected {x, y, v, beta_deg})");
  } else if (r.ExpectMap(s, start_path)) {
    r.CheckKeys(s, start_path, {"x", "y", "v", "beta_deg"});
    start.position_W = {Or(r.RequiredNumber(s, "x", start_path, kCoordinate)),
                        Or(r.RequiredNumber(s, "y", start_path, kCoordinate))};
    start.speed = Or(r.RequiredNumber(s, "v", start_path, kSpeed));
    start.beta = DegToRad(Or(r.Number(s, "beta_deg", start_path, kAngleDeg), 0.0));
    start.source = Where(s, start_path);
  }
  std::vector<PolarPoint> points;
  const YAML::Node list = node["points"];
  if (!list.IsDefined()) {
    r.Report(node, points_path, "required key is missing (expected a list of points)");
  } else if (r.ExpectSequence(list, points_path)) {
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string path = YamlReader::Index(points_path, i);
      const YAML::Node p = list[i];
      PolarPoint q;
      q.distance = kNaN;
      q.direction = kNaN;
      q.speed = kNaN;
      q.source = Where(p, path);
      if (r.ExpectMap(p, path)) {
        r.CheckKeys(p, path, {"distance", "direction_deg", "v", "beta_deg", "shape"});
        q.distance = Or(r.RequiredNumber(p, "distance", path, kPositiveLength));
        q.direction = DegToRad(Or(r.RequiredNumber(p, "direction_deg", path, kAngleDeg)));
        q.speed = Or(r.RequiredNumber(p, "v", path, kSpeed));
        q.beta = DegToRad(Or(r.Number(p, "beta_deg", path, kAngleDeg), 0.0));
        q.shape = ReadShape(r, p, path);
      }
      points.push_back(q);
    }
  }
  spec.waypoints = PolarToCartesian(start, points);
}

void ReadPieces(YamlReader& r, const YAML::Node& root, const std::string& prefix,
                TrajectorySpec& spec) {
  const std::string start_path = YamlReader::Join(prefix, "start");
  const std::string pieces_path = YamlReader::Join(prefix, "pieces");
  spec.form = TrajectoryForm::kPieces;
  spec.start.position_W = {kNaN, kNaN};
  spec.start.speed = kNaN;
  const YAML::Node s = root["start"];
  if (!s.IsDefined()) {
    r.Report(root, start_path,
             "required key is missing (the piece form needs start: {x, y, heading_deg, v, "
             "beta_deg})");
  } else if (r.ExpectMap(s, start_path)) {
    r.CheckKeys(s, start_path, {"x", "y", "heading_deg", "v", "beta_deg"});
    spec.start.position_W = {Or(r.RequiredNumber(s, "x", start_path, kCoordinate)),
                             Or(r.RequiredNumber(s, "y", start_path, kCoordinate))};
    spec.start.heading = DegToRad(Or(r.Number(s, "heading_deg", start_path, kAngleDeg), 0.0));
    spec.start.speed = Or(r.RequiredNumber(s, "v", start_path, kSpeed));
    spec.start.beta = DegToRad(Or(r.Number(s, "beta_deg", start_path, kAngleDeg), 0.0));
    spec.start.source = Where(s, start_path);
  }
  const YAML::Node list = root["pieces"];
  if (!r.ExpectSequence(list, pieces_path)) return;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = YamlReader::Index(pieces_path, i);
    const YAML::Node p = list[i];
    PieceSpec piece;
    piece.length = kNaN;
    piece.speed = kNaN;
    piece.source = Where(p, path);
    if (!r.ExpectMap(p, path)) {
      spec.pieces.push_back(piece);
      continue;
    }
    r.CheckKeys(p, path,
                {"line", "clothoid", "curvature_end", "arc", "arc_deg", "radius", "v", "beta_deg"});
    int kinds = 0;
    for (const char* k : {"line", "clothoid", "arc", "arc_deg"}) kinds += YamlReader::Has(p, k);
    if (kinds != 1) {
      r.Report(p, path,
               "found " + std::to_string(kinds) +
                   " piece kinds, expected exactly one of: line, clothoid, arc, arc_deg");
    }
    if (YamlReader::Has(p, "line")) {
      piece.kind = PieceSpecKind::kLine;
      piece.length = Or(r.Number(p, "line", path, kPositiveLength));
    } else if (YamlReader::Has(p, "clothoid")) {
      piece.kind = PieceSpecKind::kClothoid;
      piece.length = Or(r.Number(p, "clothoid", path, kPositiveLength));
      piece.curvature_end = Or(r.RequiredNumber(p, "curvature_end", path,
                                                {.min_inclusive = -100.0, .max_inclusive = 100.0}));
    } else if (YamlReader::Has(p, "arc")) {
      piece.kind = PieceSpecKind::kArc;
      piece.length = Or(r.Number(p, "arc", path, kPositiveLength));
      if (YamlReader::Has(p, "radius")) {
        r.Report(p["radius"], YamlReader::Join(path, "radius"),
                 "a radius needs arc_deg (its sign gives the direction), not arc");
      }
    } else if (YamlReader::Has(p, "arc_deg")) {
      piece.kind = PieceSpecKind::kArc;
      piece.length = 0.0;
      piece.has_angle = true;
      const std::optional<double> angle = r.Number(p, "arc_deg", path, kAngleDeg);
      piece.angle = DegToRad(Or(angle));
      if (angle && *angle == 0.0) {
        r.Report(p["arc_deg"], YamlReader::Join(path, "arc_deg"), "must not be 0");
        piece.angle = kNaN;
      }
      if (YamlReader::Has(p, "radius")) {
        const double radius = Or(r.Number(p, "radius", path, kPositiveLength));
        piece.has_curvature = true;
        piece.curvature = (piece.angle < 0.0 ? -1.0 : 1.0) / radius;
      }
    }
    if (kinds == 1 && YamlReader::Has(p, "radius") &&
        (YamlReader::Has(p, "line") || YamlReader::Has(p, "clothoid"))) {
      r.Report(p["radius"], YamlReader::Join(path, "radius"),
               "applies to an arc_deg piece only (a line has no curvature, a clothoid ends at "
               "curvature_end)");
    }
    if (YamlReader::Has(p, "curvature_end") && piece.kind != PieceSpecKind::kClothoid) {
      r.Report(p["curvature_end"], YamlReader::Join(path, "curvature_end"),
               "applies to a clothoid piece only");
    }
    piece.speed = Or(r.RequiredNumber(p, "v", path, kSpeed));
    piece.beta = DegToRad(Or(r.Number(p, "beta_deg", path, kAngleDeg), 0.0));
    spec.pieces.push_back(piece);
  }
}

}  // namespace

void ReadSpeedProfileKeys(YamlReader& r, const YAML::Node& node, const std::string& path,
                          TrajectorySpec* spec) {
  if (const auto p = r.String(node, "speed_profile", path, {"given", "fastest"})) {
    spec->speed_profile = *p == "fastest" ? SpeedProfileKind::kFastest : SpeedProfileKind::kGiven;
  }
  spec->speed_profile_reserve =
      r.Number(node, "speed_profile_reserve", path, {.min_inclusive = 0.0, .max_exclusive = 1.0})
          .value_or(spec->speed_profile_reserve);
}

TrajectorySpec ReadTrajectoryNode(YamlReader& r, const YAML::Node& root, const std::string& prefix,
                                  bool generator_allowed) {
  TrajectorySpec spec;
  spec.file = r.file();
  const auto key = [&prefix](std::string_view k) { return YamlReader::Join(prefix, k); };
  if (!r.ExpectMap(root, prefix)) return spec;
  if (generator_allowed) {
    r.CheckKeys(root, prefix,
                {"generator", "time_step", "lateral_acceleration_limit_g", "mode", "speed_profile",
                 "speed_profile_reserve", "waypoints", "polar", "start", "pieces"});
  } else {
    r.CheckKeys(root, prefix,
                {"time_step", "lateral_acceleration_limit_g", "mode", "speed_profile",
                 "speed_profile_reserve", "waypoints", "polar", "start", "pieces"});
  }
  if (const auto mode = r.String(root, "mode", prefix, {"waypoints", "car", "robot"})) {
    spec.body_mode = *mode == "car"     ? BodyMode::kCar
                     : *mode == "robot" ? BodyMode::kRobot
                                        : BodyMode::kWaypoints;
  }
  ReadSpeedProfileKeys(r, root, prefix, &spec);
  spec.time_step = r.Number(root, "time_step", prefix, {.min_exclusive = 0.0, .max_inclusive = 1.0})
                       .value_or(0.005);
  spec.lateral_acceleration_limit_g = r.Number(root, "lateral_acceleration_limit_g", prefix,
                                               {.min_exclusive = 0.0, .max_inclusive = 5.0})
                                          .value_or(0.5);
  const bool has_waypoints = YamlReader::Has(root, "waypoints");
  const bool has_polar = YamlReader::Has(root, "polar");
  const bool has_pieces = YamlReader::Has(root, "pieces");
  const int forms = int{has_waypoints} + int{has_polar} + int{has_pieces};
  bool complete = false;
  if (forms != 1) {
    const std::string expected =
        generator_allowed ? "expected 'generator' or one of 'waypoints', 'polar' or 'pieces' "
                            "(with 'start')"
                          : "expected one of 'waypoints', 'polar' or 'pieces' (with 'start')";
    r.Report(root, prefix,
             forms == 0 ? "no trajectory: " + expected
                        : "found more than one of 'waypoints', 'polar', 'pieces'; expected "
                          "exactly one");
  } else if (has_waypoints) {
    ReadWaypoints(r, root["waypoints"], key("waypoints"), spec);
    complete = root["waypoints"].IsSequence();
  } else if (has_polar) {
    ReadPolar(r, root["polar"], key("polar"), spec);
    complete = YamlReader::Has(root["polar"], "points") && root["polar"]["points"].IsSequence();
  } else {
    ReadPieces(r, root, prefix, spec);
    complete = root["pieces"].IsSequence();
  }
  if (YamlReader::Has(root, "start") && !has_pieces) {
    r.Report(root["start"], key("start"),
             "'start' belongs to the piece form; expected 'pieces' too");
  }
  // geometry and timing problems, with the indices and lines of the entries
  if (complete) CheckSpec(spec, r.diagnostics());
  return spec;
}

TrajectorySpec ReadTrajectory(YamlReader& r) {
  TrajectorySpec spec = ReadTrajectoryNode(r, r.root(), "", false);
  r.diagnostics().ThrowIfAny();
  return spec;
}

TrajectorySpec ReadTrajectoryFile(const std::string& path) {
  YamlReader r = YamlReader::FromFile(path);
  return ReadTrajectory(r);
}

TrajectorySpec ReadTrajectoryYaml(const std::string& text, const std::string& name) {
  YamlReader r = YamlReader::FromString(text, name);
  return ReadTrajectory(r);
}

}  // namespace omnisteer
