#include "omnisteer/trajectory/generators.h"

#include <algorithm>
#include <cmath>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/core/units.h"
#include "omnisteer/trajectory/path.h"

namespace omnisteer {

namespace {

constexpr double kKmh = 3.6;         // m/s → km/h
constexpr double kMaxSpeed = 100.0;  // [m/s], as a user point's v (trajectory_file.h)

// collects "trajectory.KEY: found …, expected …"
class Checker {
 public:
  void Require(bool ok, const std::string& key, double found, const std::string& expected) {
    if (!ok)
      problems_.push_back("trajectory." + key + ": found " + FormatNumber(found) + ", expected " +
                          expected);
  }
  void Positive(const std::string& key, double value, double scale = 1.0) {
    Require(std::isfinite(value) && value > 0.0, key, value * scale, "> 0");
  }
  void NonNegative(const std::string& key, double value, double scale = 1.0) {
    Require(std::isfinite(value) && value >= 0.0, key, value * scale, ">= 0");
  }
  // a speed [m/s], given in km/h: at most 100 m/s (360 km/h), the bound of a user point's v in
  // a trajectory file (a generator at 78746 km/h made a 162 633 km straight of 3 million rows)
  void Speed(const std::string& key, double value, bool zero_allowed) {
    const bool low = zero_allowed ? value >= 0.0 : value > 0.0;
    Require(std::isfinite(value) && low && value <= kMaxSpeed, key, value * kKmh,
            std::string(zero_allowed ? ">= 0" : "> 0") + " and <= " +
                FormatNumber(kMaxSpeed * kKmh) + " (" + FormatNumber(kMaxSpeed) + " m/s)");
  }
  void Text(const std::string& key, const std::string& message) {
    problems_.push_back("trajectory." + key + ": " + message);
  }
  std::vector<std::string> Take() { return std::move(problems_); }

 private:
  std::vector<std::string> problems_;
};

double Sign(TurnDirection turn) { return turn == TurnDirection::kLeft ? 1.0 : -1.0; }

// builds a piece list; zero-length lines are left out
class Pieces {
 public:
  Pieces(double heading, double start_speed) {
    spec_.form = TrajectoryForm::kPieces;
    spec_.start.heading = heading;
    spec_.start.speed = start_speed;
  }
  void Line(double length, double speed) {
    if (length <= 0.0) return;
    PieceSpec p;
    p.kind = PieceSpecKind::kLine;
    p.length = length;
    p.speed = speed;
    Add(p);
  }
  void Clothoid(double length, double curvature_end, double speed) {
    if (length <= 0.0) return;
    PieceSpec p;
    p.kind = PieceSpecKind::kClothoid;
    p.length = length;
    p.curvature_end = curvature_end;
    p.speed = speed;
    Add(p);
  }
  void Arc(double length, double curvature, double speed) {
    if (length <= 0.0) return;
    PieceSpec p;
    p.kind = PieceSpecKind::kArc;
    p.length = length;
    p.has_curvature = true;
    p.curvature = curvature;
    p.speed = speed;
    Add(p);
  }
  void Append(const std::vector<PieceSpec>& pieces) {
    for (const PieceSpec& p : pieces) Add(p);
  }
  TrajectorySpec Finish(BodyMode mode) {
    spec_.body_mode = mode;
    return std::move(spec_);
  }
  TrajectorySpec& spec() { return spec_; }

 private:
  void Add(PieceSpec p) {
    p.source.key_path = "pieces[" + std::to_string(spec_.pieces.size()) + "]";
    spec_.pieces.push_back(p);
  }
  TrajectorySpec spec_;
};

// end curvature of each piece, for the heading and the clothoids that follow
double EndCurvature(const PieceSpec& p, double before) {
  switch (p.kind) {
    case PieceSpecKind::kLine:
      return 0.0;
    case PieceSpecKind::kClothoid:
      return p.curvature_end;
    case PieceSpecKind::kArc:
      return p.has_curvature ? p.curvature : before;
  }
  return 0.0;
}

// shape of one lane change with half arc length 1 and middle heading theta (see LaneChangePieces)
struct UnitLaneChange {
  double curvature = 0.0;
  double clothoid = 0.0;
  double arc = 0.0;
  Vector2 end = Vector2::Zero();
};

UnitLaneChange UnitShape(double theta, double q) {
  UnitLaneChange u;
  // heading change of a half: κ·(c + a) with c = q/2, a = 1 − q
  u.clothoid = q / 2.0;
  u.arc = 1.0 - q;
  u.curvature = theta / (1.0 - q / 2.0);
  Vector2 p = Vector2::Zero();
  double heading = 0.0;
  double kappa = 0.0;
  const auto run = [&](const PathPiece& piece) {
    const PathSample end = EndOf(piece);
    p = end.position_W;
    heading = end.heading;
    kappa = end.curvature;
  };
  for (const double sign : {1.0, -1.0}) {
    if (u.clothoid > 0.0) run(MakeClothoid(p, heading, kappa, sign * u.curvature, u.clothoid));
    if (u.arc > 0.0) run(MakeArc(p, heading, sign * u.curvature, u.arc));
    if (u.clothoid > 0.0) run(MakeClothoid(p, heading, kappa, 0.0, u.clothoid));
  }
  u.end = p;
  return u;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

std::vector<std::string> Validate(const StraightSpec& spec) {
  Checker c;
  c.Positive("length", spec.length);
  c.Speed("speed_kmh", spec.speed, false);
  c.Speed("start_speed_kmh", spec.start_speed, true);
  c.Speed("end_speed_kmh", spec.end_speed, true);
  c.NonNegative("accelerate_distance", spec.accelerate_distance);
  c.NonNegative("brake_distance", spec.brake_distance);
  c.Require(std::isfinite(spec.heading), "heading_deg", RadToDeg(spec.heading), "a finite angle");
  if (std::isfinite(spec.length) && spec.accelerate_distance + spec.brake_distance > spec.length) {
    c.Require(
        false, "accelerate_distance", spec.accelerate_distance,
        "accelerate_distance + brake_distance <= length (" + FormatNumber(spec.length) + " m)");
  }
  return c.Take();
}

TrajectorySpec GenerateStraight(const StraightSpec& spec) {
  ThrowIfAnyText(Validate(spec));
  const double cruise = spec.length - spec.accelerate_distance - spec.brake_distance;
  Pieces p(spec.heading, spec.accelerate_distance > 0.0 ? spec.start_speed : spec.speed);
  p.Line(spec.accelerate_distance, spec.speed);
  p.Line(cruise, spec.speed);
  p.Line(spec.brake_distance, spec.end_speed);
  return p.Finish(spec.mode);
}

std::vector<std::string> Validate(const AccelerationBrakingSpec& spec) {
  Checker c;
  c.Speed("speed_kmh", spec.speed, false);
  c.Positive("acceleration_g", spec.acceleration, 1.0 / kGravity);
  c.Positive("deceleration_g", spec.deceleration, 1.0 / kGravity);
  c.NonNegative("cruise_length", spec.cruise_length);
  return c.Take();
}

StraightSpec ToStraight(const AccelerationBrakingSpec& spec) {
  StraightSpec s;
  s.speed = spec.speed;
  s.accelerate_distance = spec.speed * spec.speed / (2.0 * spec.acceleration);
  s.brake_distance = spec.speed * spec.speed / (2.0 * spec.deceleration);
  s.length = s.accelerate_distance + spec.cruise_length + s.brake_distance;
  s.mode = spec.mode;
  return s;
}

TrajectorySpec GenerateAccelerationBraking(const AccelerationBrakingSpec& spec) {
  ThrowIfAnyText(Validate(spec));
  return GenerateStraight(ToStraight(spec));
}

std::vector<std::string> Validate(const MuSplitBrakingSpec& spec) {
  Checker c;
  c.Speed("speed_kmh", spec.speed, false);
  c.Positive("acceleration_g", spec.acceleration, 1.0 / kGravity);
  c.Positive("deceleration_g", spec.deceleration, 1.0 / kGravity);
  c.NonNegative("cruise_length", spec.cruise_length);
  return c.Take();
}

double BrakeStartDistance(const MuSplitBrakingSpec& spec) {
  return spec.speed * spec.speed / (2.0 * spec.acceleration) + spec.cruise_length;
}

StraightSpec ToStraight(const MuSplitBrakingSpec& spec) {
  AccelerationBrakingSpec a;
  a.speed = spec.speed;
  a.acceleration = spec.acceleration;
  a.deceleration = spec.deceleration;
  a.cruise_length = spec.cruise_length;
  a.mode = spec.mode;
  return ToStraight(a);
}

TrajectorySpec GenerateMuSplitBraking(const MuSplitBrakingSpec& spec) {
  ThrowIfAnyText(Validate(spec));
  return GenerateStraight(ToStraight(spec));
}

// ---------------------------------------------------------------------------------------------

std::vector<std::string> Validate(const CornerSpec& spec) {
  Checker c;
  c.Positive("leg_length", spec.leg_length);
  c.Positive("second_leg_length", spec.second_leg_length);
  c.Speed("speed_kmh", spec.speed, false);
  c.Positive("accelerate_distance", spec.accelerate_distance);
  c.Positive("brake_distance", spec.brake_distance);
  const bool cut = spec.replacement != CornerReplacement::kNone;
  if (cut) c.Positive("radius", spec.radius);
  if (spec.replacement == CornerReplacement::kChamfer) {
    c.Require(spec.chamfer_segments >= 1 && spec.chamfer_segments <= 16, "chamfer_segments",
              spec.chamfer_segments, "an integer in [1, 16]");
  }
  // the speed phases must fit on the straight parts of the legs
  const double cut_length = cut ? spec.radius : 0.0;
  if (std::isfinite(spec.leg_length) && spec.accelerate_distance + cut_length >= spec.leg_length) {
    c.Require(
        false, cut ? "radius" : "accelerate_distance", cut ? spec.radius : spec.accelerate_distance,
        "accelerate_distance + radius < leg_length (" + FormatNumber(spec.leg_length) + " m)");
  }
  if (std::isfinite(spec.second_leg_length) &&
      spec.brake_distance + cut_length >= spec.second_leg_length) {
    c.Require(false, cut ? "radius" : "brake_distance", cut ? spec.radius : spec.brake_distance,
              "brake_distance + radius < second_leg_length (" +
                  FormatNumber(spec.second_leg_length) + " m)");
  }
  return c.Take();
}

TrajectorySpec GenerateCorner(const CornerSpec& spec) {
  ThrowIfAnyText(Validate(spec));
  const double side = Sign(spec.turn);
  const double v = spec.speed;
  const double l1 = spec.leg_length;
  const double l2 = spec.second_leg_length;
  if (spec.replacement == CornerReplacement::kQuarterCircle) {
    const double r = spec.radius;
    Pieces p(0.0, 0.0);
    p.Line(spec.accelerate_distance, v);
    p.Line(l1 - r - spec.accelerate_distance, v);
    p.Arc(r * kPi / 2.0, side / r, v);
    p.Line(l2 - r - spec.brake_distance, v);
    p.Line(spec.brake_distance, 0.0);
    return p.Finish(spec.mode);
  }
  TrajectorySpec out;
  out.form = TrajectoryForm::kWaypoints;
  out.body_mode = spec.mode;
  const auto add = [&out](double x, double y, double speed) {
    Waypoint w;
    w.position_W = {x, y};
    w.speed = speed;
    w.shape = SegmentShape::kLine;
    w.source.key_path = "waypoints[" + std::to_string(out.waypoints.size()) + "]";
    out.waypoints.push_back(w);
  };
  add(0.0, 0.0, 0.0);
  add(spec.accelerate_distance, 0.0, v);
  if (spec.replacement == CornerReplacement::kNone) {
    add(l1, 0.0, v);
  } else {
    // chord end points on the quarter circle about (l1 − r, ±r)
    const double r = spec.radius;
    const int n = spec.chamfer_segments;
    for (int k = 0; k <= n; ++k) {
      const double a = (kPi / 2.0) * k / n;
      add(l1 - r + r * std::sin(a), side * r * (1.0 - std::cos(a)), v);
    }
  }
  add(l1, side * (l2 - spec.brake_distance), v);
  add(l1, side * l2, 0.0);
  return out;
}

// ---------------------------------------------------------------------------------------------

std::vector<std::string> Validate(const ClothoidHalfCircleSpec& spec) {
  Checker c;
  c.Speed("speed_kmh", spec.speed, false);
  c.Positive("radius", spec.radius);
  c.NonNegative("clothoid_length", spec.clothoid_length);
  if (std::isfinite(spec.radius) && spec.radius > 0.0 &&
      !(spec.clothoid_length < kPi * spec.radius)) {
    c.Require(false, "clothoid_length", spec.clothoid_length,
              "< π·radius (" + FormatNumber(kPi * spec.radius) +
                  " m) so that the arc keeps a positive "
                  "angle");
  }
  c.NonNegative("entry_length", spec.entry_length);
  c.NonNegative("exit_length", spec.exit_length);
  c.Speed("start_speed_kmh", spec.start_speed, true);
  c.Speed("end_speed_kmh", spec.end_speed, true);
  if (spec.speed_change != CurveSpeedChange::kConstant) {
    c.Require(std::isfinite(spec.speed_change_amount) && spec.speed_change_amount > 0.0 &&
                  spec.speed_change_amount < spec.speed,
              "speed_change_kmh", spec.speed_change_amount * kKmh,
              "in (0, speed_kmh = " + FormatNumber(spec.speed * kKmh) + ")");
  }
  if (spec.body_turn != BodyTurn::kNone && spec.mode != BodyMode::kWaypoints) {
    c.Text("mode", std::string("found '") + (spec.mode == BodyMode::kCar ? "car" : "robot") +
                       "', expected 'waypoints' with a body_turn (β is given per user point)");
  }
  return c.Take();
}

TrajectorySpec GenerateClothoidHalfCircle(const ClothoidHalfCircleSpec& spec) {
  ThrowIfAnyText(Validate(spec));
  const double side = Sign(spec.turn);
  const double kappa = side / spec.radius;
  const double arc = kPi * spec.radius - spec.clothoid_length;  // arc turns π − L_c/R
  double v_in = spec.speed;
  double v_out = spec.speed;
  if (spec.speed_change == CurveSpeedChange::kAccelerate) v_in -= spec.speed_change_amount;
  if (spec.speed_change == CurveSpeedChange::kBrake) v_out -= spec.speed_change_amount;
  Pieces p(0.0, spec.entry_length > 0.0 ? spec.start_speed : v_in);
  p.Line(spec.entry_length, v_in);
  const std::size_t curve_begin = p.spec().pieces.size();  // first piece of the curve
  p.Clothoid(spec.clothoid_length, kappa, v_in);
  p.Arc(arc / 3.0, kappa, v_in);
  p.Arc(arc / 3.0, kappa, v_out);
  p.Arc(arc / 3.0, kappa, v_out);
  p.Clothoid(spec.clothoid_length, 0.0, v_out);
  const std::size_t curve_end = p.spec().pieces.size();  // one past the last piece of the curve
  p.Line(spec.exit_length, spec.end_speed);
  if (spec.body_turn == BodyTurn::kNone) return p.Finish(spec.mode);

  // β per user point: φ = ψ − β linear in time over the curve, from 0 to ±turn (§4.4.5.2)
  const double turn = side * (spec.body_turn == BodyTurn::kFull ? 2.0 * kPi : 1.5 * kPi);
  std::vector<PieceSpec>& pieces = p.spec().pieces;
  std::vector<double> time(pieces.size() + 1, 0.0);  // at the start of piece i
  std::vector<double> heading(pieces.size() + 1, 0.0);
  double v = p.spec().start.speed;
  double kappa_now = 0.0;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const double k_end = EndCurvature(pieces[i], kappa_now);
    heading[i + 1] = heading[i] + 0.5 * (kappa_now + k_end) * pieces[i].length;
    time[i + 1] = time[i] + 2.0 * pieces[i].length / (v + pieces[i].speed);  // eq. 4.6
    v = pieces[i].speed;
    kappa_now = k_end;
  }
  const double t0 = time[curve_begin];
  const double duration = time[curve_end] - t0;
  for (std::size_t i = curve_begin; i < pieces.size(); ++i) {
    const double fraction = std::min(1.0, (time[i + 1] - t0) / duration);
    pieces[i].beta = heading[i + 1] - turn * fraction;
  }
  return p.Finish(BodyMode::kWaypoints);
}

// ---------------------------------------------------------------------------------------------

std::vector<std::string> Validate(const SCurveSpec& spec) {
  Checker c;
  c.Speed("speed_kmh", spec.speed, false);
  c.Speed("start_speed_kmh", spec.start_speed, true);
  c.Speed("end_speed_kmh", spec.end_speed, true);
  c.NonNegative("entry_length", spec.entry_length);
  c.NonNegative("between_length", spec.between_length);
  c.NonNegative("exit_length", spec.exit_length);
  if (spec.arcs.empty()) c.Text("arcs", "found an empty list, expected at least one arc");
  for (std::size_t i = 0; i < spec.arcs.size(); ++i) {
    const std::string key = "arcs[" + std::to_string(i) + "]";
    c.Positive(key + ".radius", spec.arcs[i].radius);
    const double deg = RadToDeg(spec.arcs[i].angle);
    c.Require(std::isfinite(deg) && deg != 0.0 && std::abs(deg) <= 360.0, key + ".angle_deg", deg,
              "a non-zero angle within ±360");
  }
  return c.Take();
}

TrajectorySpec GenerateSCurve(const SCurveSpec& spec) {
  ThrowIfAnyText(Validate(spec));
  Pieces p(0.0, spec.entry_length > 0.0 ? spec.start_speed : spec.speed);
  p.Line(spec.entry_length, spec.speed);
  for (std::size_t i = 0; i < spec.arcs.size(); ++i) {
    if (i > 0) p.Line(spec.between_length, spec.speed);
    const SCurveArc& a = spec.arcs[i];
    p.Arc(a.radius * std::abs(a.angle), (a.angle > 0.0 ? 1.0 : -1.0) / a.radius, spec.speed);
  }
  p.Line(spec.exit_length, spec.end_speed);
  return p.Finish(spec.mode);
}

// ---------------------------------------------------------------------------------------------

std::vector<PieceSpec> LaneChangePieces(double dx, double dy, double transition_fraction,
                                        double speed) {
  const double q = std::clamp(transition_fraction, 0.0, 1.0);
  const double ratio = std::abs(dy) / dx;
  // the end point's slope y/x grows with the middle heading θ on (0, π/2)
  double lo = 0.0;
  double hi = kPi / 2.0 - 1e-9;
  for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
    const double mid = 0.5 * (lo + hi);
    const UnitLaneChange u = UnitShape(mid, q);
    (u.end.y() / u.end.x() < ratio ? lo : hi) = mid;
  }
  const UnitLaneChange u = UnitShape(0.5 * (lo + hi), q);
  const double scale = dx / u.end.x();  // half arc length of the real lane change
  const double sign = dy > 0.0 ? 1.0 : -1.0;
  const double kappa = sign * u.curvature / scale;
  Pieces p(0.0, speed);
  for (const double s : {1.0, -1.0}) {
    p.Clothoid(u.clothoid * scale, s * kappa, speed);
    p.Arc(u.arc * scale, s * kappa, speed);
    p.Clothoid(u.clothoid * scale, 0.0, speed);
  }
  return p.spec().pieces;
}

std::vector<std::string> Validate(const Iso3888Spec& spec) {
  Checker c;
  c.Positive("vehicle_width", spec.vehicle_width);
  c.Speed("speed_kmh", spec.speed, false);
  c.Speed("start_speed_kmh", spec.start_speed, true);
  c.Speed("end_speed_kmh", spec.end_speed, true);
  c.NonNegative("entry_length", spec.entry_length);
  c.NonNegative("exit_length", spec.exit_length);
  for (std::size_t i = 0; i < spec.section_lengths.size(); ++i) {
    c.Positive("section_lengths[" + std::to_string(i) + "]", spec.section_lengths[i]);
  }
  c.NonNegative("lateral_gap", spec.lateral_gap);
  c.Require(std::isfinite(spec.transition_fraction) && spec.transition_fraction >= 0.0 &&
                spec.transition_fraction <= 1.0,
            "transition_fraction", spec.transition_fraction, "in [0, 1]");
  c.Positive("cone_spacing", spec.cone_spacing);
  std::vector<std::string> problems = c.Take();
  if (!problems.empty()) return problems;
  // each lane change must be flatter than 45°
  const Iso3888Track track = [&] {
    Iso3888Track t;
    const double w = spec.vehicle_width;
    t.lane_width = {1.1 * w + 0.25, w + 1.0, std::max(1.3 * w + 0.25, 3.0)};
    t.lane_centre_y = {0.0, t.lane_width[0] / 2.0 + spec.lateral_gap + t.lane_width[1] / 2.0,
                       t.lane_width[2] / 2.0 - t.lane_width[0] / 2.0};
    return t;
  }();
  const double up = track.lane_centre_y[1] - track.lane_centre_y[0];
  const double down = track.lane_centre_y[1] - track.lane_centre_y[2];
  if (!(up < spec.section_lengths[1])) {
    c.Require(false, "section_lengths[1]", spec.section_lengths[1],
              "> the first lane change's offset " + FormatNumber(up) + " m");
  }
  if (!(down < spec.section_lengths[3])) {
    c.Require(false, "section_lengths[3]", spec.section_lengths[3],
              "> the second lane change's offset " + FormatNumber(down) + " m");
  }
  return c.Take();
}

Iso3888Track Iso3888Layout(const Iso3888Spec& spec) {
  ThrowIfAnyText(Validate(spec));
  Iso3888Track t;
  const double w = spec.vehicle_width;
  t.section_x[0] = 0.0;
  for (int i = 0; i < 5; ++i) t.section_x[i + 1] = t.section_x[i] + spec.section_lengths[i];
  // ISO 3888-2 Tab. 1; the 3 m minimum is the exit lane's
  t.lane_width = {1.1 * w + 0.25, w + 1.0, std::max(1.3 * w + 0.25, 3.0)};
  const double right1 = -t.lane_width[0] / 2.0;
  const double right2 = t.lane_width[0] / 2.0 + spec.lateral_gap;
  const double right3 = right1;  // the exit lane continues the entry lane's right line
  const std::array<double, 3> right = {right1, right2, right3};
  for (int k = 0; k < 3; ++k) {
    LaneBoundary lane;
    lane.x_start = t.section_x[2 * k];
    lane.x_end = t.section_x[2 * k + 1];
    lane.y_right = right[k];
    lane.y_left = right[k] + t.lane_width[k];
    t.lane_centre_y[k] = 0.5 * (lane.y_left + lane.y_right);
    t.lanes.push_back(lane);
  }
  for (const LaneBoundary& lane : t.lanes) {
    const double length = lane.x_end - lane.x_start;
    const int n = std::max(1, static_cast<int>(std::ceil(length / spec.cone_spacing - 1e-9)));
    for (const double y : {lane.y_right, lane.y_left}) {
      for (int i = 0; i <= n; ++i) t.cones.push_back({lane.x_start + length * i / n, y});
    }
  }
  return t;
}

TrajectorySpec GenerateIso3888(const Iso3888Spec& spec) {
  const Iso3888Track t = Iso3888Layout(spec);
  const double v = spec.speed;
  const std::array<double, 5>& l = spec.section_lengths;
  Pieces p(0.0, spec.entry_length > 0.0 ? spec.start_speed : v);
  p.spec().start.position_W = {-spec.entry_length, 0.0};
  p.Line(spec.entry_length, v);
  p.Line(l[0], v);
  p.Append(
      LaneChangePieces(l[1], t.lane_centre_y[1] - t.lane_centre_y[0], spec.transition_fraction, v));
  p.Line(l[2], v);
  p.Append(
      LaneChangePieces(l[3], t.lane_centre_y[2] - t.lane_centre_y[1], spec.transition_fraction, v));
  if (spec.exit_length > 0.0) {
    p.Line(l[4], v);
    p.Line(spec.exit_length, spec.end_speed);
  } else {
    p.Line(l[4], spec.end_speed);
  }
  TrajectorySpec out = p.Finish(spec.mode);
  return out;
}

}  // namespace omnisteer
