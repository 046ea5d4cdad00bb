#include "omnisteer/trajectory/reference_builder.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "omnisteer/core/check.h"
#include "omnisteer/core/diagnostics.h"
#include "omnisteer/trajectory/speed_profile.h"

namespace omnisteer {

namespace {

constexpr double kCoincident = 1e-9;      // m: consecutive points closer than this coincide
constexpr double kParallel = 1e-9;        // |sin| of the angle between two equal directions
constexpr double kMinPaddingStep = 0.05;  // m
constexpr double kMaxRows = 2e7;          // rows of a table (about 2 GB)

// a user point as the builder needs it
struct UserPoint {
  Vector2 position_W;
  double speed = 0.0;
  double beta = 0.0;
  SourceLocation source;
};

void AddProblem(Diagnostics& diagnostics, const std::string& file, const SourceLocation& where,
                std::string key_suffix, std::string message) {
  Problem p;
  p.file = file;
  p.line = where.line;
  p.column = where.column;
  p.key_path = where.key_path + key_suffix;
  p.message = std::move(message);
  diagnostics.Add(std::move(p));
}

// +1 when p0 → p1 → p2 turns left, −1 when it turns right (the orientation of the triangle)
double TurnSense(const Vector2& p0, const Vector2& p1, const Vector2& p2) {
  return Cross(p1 - p0, p2 - p1) > 0.0 ? 1.0 : -1.0;
}

// true when the directions p0 → p1 and p1 → p2 differ (the auto rule's comparison, §4.3.2)
bool DirectionChanges(const Vector2& p0, const Vector2& p1, const Vector2& p2) {
  const Vector2 d0 = p1 - p0;
  const Vector2 d = p2 - p1;
  const double n = d0.norm() * d.norm();
  return n > 0.0 && std::abs(Cross(d0, d)) > kParallel * n;
}

// the first segment P0 → P1 under `auto`: the thesis compares the direction of a segment with the
// previous one, and the first has none. It is the arc of the circle through P0, P1, P2 when the
// second segment is the arc of that same circle (shape arc, or auto with a change of direction),
// so the path is tangent-continuous at P1; else straight (two points, collinear P0, P1, P2, or a
// line into P2). Only the first segment is open: the last one, P_{N−2} → P_{N−1}, is already the
// arc of the circle through its own three points P_{N−3}, P_{N−2}, P_{N−1}.
bool FirstSegmentIsArc(const std::vector<Waypoint>& w) {
  return w.size() >= 3 && w[2].shape != SegmentShape::kLine &&
         DirectionChanges(w[0].position_W, w[1].position_W, w[2].position_W);
}

std::vector<PathPiece> WaypointPieces(const TrajectorySpec& spec, Diagnostics& diagnostics) {
  const std::vector<Waypoint>& w = spec.waypoints;
  std::vector<PathPiece> pieces;
  for (std::size_t j = 1; j < w.size(); ++j) {
    const Vector2& p1 = w[j - 1].position_W;
    const Vector2& p2 = w[j].position_W;
    // (a NaN coordinate comes from a reader that has reported it already: no segment, silently)
    if (!p1.allFinite() || !p2.allFinite()) continue;
    const Vector2 d = p2 - p1;
    if (d.norm() <= kCoincident) {
      AddProblem(diagnostics, spec.file, w[j].source, "",
                 "coincides with waypoint " + std::to_string(j - 1) +
                     " (consecutive waypoints must be distinct)");
      continue;
    }
    SegmentShape shape = w[j].shape;
    if (shape == SegmentShape::kAuto) {
      shape = SegmentShape::kLine;
      if (j == 1) {
        if (FirstSegmentIsArc(w)) shape = SegmentShape::kArc;
      } else if (DirectionChanges(w[j - 2].position_W, p1, p2)) {
        shape = SegmentShape::kArc;
      } else if ((p1 - w[j - 2].position_W).dot(d) < 0.0) {
        AddProblem(diagnostics, spec.file, w[j].source, "",
                   "reverses the direction of the previous segment at waypoint " +
                       std::to_string(j - 1) +
                       "; no circle passes through three collinear points (use shape: line "
                       "for a turn on the spot)");
        continue;
      }
    }
    if (shape == SegmentShape::kLine) {
      pieces.push_back(MakeLine(p1, std::atan2(d.y(), d.x()), d.norm()));
      continue;
    }
    if (j == 1 && w.size() < 3) {
      AddProblem(diagnostics, spec.file, w[j].source, ".shape",
                 "'arc' into waypoint 1 needs a waypoint 2 (the first segment is the arc of the "
                 "circle through waypoints 0, 1 and 2); found 2 waypoints; use 'line' or 'auto'");
      continue;
    }
    // the circle through P_{j−2}, P_{j−1}, P_j; for the first segment through P0, P1, P2
    const std::size_t first = j == 1 ? 0 : j - 2;
    const Vector2& q0 = w[first].position_W;
    const Vector2& q1 = w[first + 1].position_W;
    const Vector2& q2 = w[first + 2].position_W;
    if (!q0.allFinite() || !q1.allFinite() || !q2.allFinite()) continue;  // reported (above)
    const std::optional<Circle> circle = CircleThroughPoints(q0, q1, q2);
    if (!circle) {
      AddProblem(diagnostics, spec.file, w[j].source, ".shape",
                 "'arc': waypoints " + std::to_string(first) + ", " + std::to_string(first + 1) +
                     " and " + std::to_string(first + 2) +
                     " are collinear (or coincide), so no circle passes through them");
      continue;
    }
    pieces.push_back(ArcOnCircle(*circle, p1, p2, TurnSense(q0, q1, q2)));
  }
  return pieces;
}

std::vector<PathPiece> PiecesOfPieceForm(const TrajectorySpec& spec, Diagnostics& diagnostics) {
  std::vector<PathPiece> pieces;
  Vector2 position = spec.start.position_W;
  double heading = spec.start.heading;
  double curvature = 0.0;
  for (const PieceSpec& p : spec.pieces) {
    // (NaN entries come from a reader that has reported them already: pass them silently)
    if (p.length <= 0.0 && !(p.kind == PieceSpecKind::kArc && p.has_angle)) {
      AddProblem(diagnostics, spec.file, p.source, "",
                 "length must be > 0, found " + FormatSixDigits(p.length));
      continue;
    }
    PathPiece piece;
    switch (p.kind) {
      case PieceSpecKind::kLine:
        piece = MakeLine(position, heading, p.length);
        break;
      case PieceSpecKind::kClothoid:
        piece = MakeClothoid(position, heading, curvature, p.curvature_end, p.length);
        break;
      case PieceSpecKind::kArc: {
        const double kappa = p.has_curvature ? p.curvature : curvature;
        if (kappa == 0.0) {
          AddProblem(diagnostics, spec.file, p.source, "",
                     "the arc has zero curvature: the path is straight here; give a radius or "
                     "use a line");
          continue;
        }
        double length = p.length;
        if (p.has_angle) {
          length = p.angle / kappa;
          if (length <= 0.0) {
            AddProblem(diagnostics, spec.file, p.source, ".arc_deg",
                       "turning angle " + FormatSixDigits(RadToDeg(p.angle)) +
                           " deg is against the current curvature " + FormatSixDigits(kappa) +
                           " 1/m (positive angles turn left); give a radius or change the sign");
            continue;
          }
        }
        piece = MakeArc(position, heading, kappa, length);
        break;
      }
    }
    const PathSample end = EndOf(piece);
    position = end.position_W;
    heading = end.heading;
    curvature = end.curvature;
    pieces.push_back(piece);
  }
  return pieces;
}

// (NaN values, from a reader that has reported them, fail no comparison and pass silently)
std::vector<UserPoint> UserPoints(const TrajectorySpec& spec,
                                  const std::vector<PathPiece>& pieces) {
  std::vector<UserPoint> points;
  if (spec.form == TrajectoryForm::kWaypoints) {
    for (const Waypoint& w : spec.waypoints) {
      points.push_back({w.position_W, w.speed, w.beta, w.source});
    }
    return points;
  }
  points.push_back({spec.start.position_W, spec.start.speed, spec.start.beta, spec.start.source});
  for (std::size_t i = 0; i < spec.pieces.size(); ++i) {
    const PieceSpec& p = spec.pieces[i];
    const Vector2 end = i < pieces.size() ? EndOf(pieces[i]).position_W : Vector2::Zero();
    points.push_back({end, p.speed, p.beta, p.source});
  }
  return points;
}

ReferenceRow RowAt(const PathSample& sample, double s, double beta, double v, double t, double a,
                   bool user_point, int segment) {
  ReferenceRow r;
  r.x = sample.position_W.x();
  r.y = sample.position_W.y();
  r.s = s;
  r.beta = beta;
  r.v = v;
  r.t = t;
  r.tx = std::cos(sample.heading);
  r.ty = std::sin(sample.heading);
  r.curvature = sample.curvature;
  if (const std::optional<Vector2> c = CurvatureCentre(sample)) {
    r.cx = c->x();
    r.cy = c->y();
  } else {
    r.curvature = 0.0;
  }
  r.a = a;
  r.user_point = user_point;
  r.segment = segment;
  return r;
}

}  // namespace

std::vector<PathPiece> BuildPieces(const TrajectorySpec& spec, Diagnostics& diagnostics) {
  return spec.form == TrajectoryForm::kWaypoints ? WaypointPieces(spec, diagnostics)
                                                 : PiecesOfPieceForm(spec, diagnostics);
}

void CheckSpec(const TrajectorySpec& spec, Diagnostics& diagnostics) {
  const std::string& file = spec.file;
  if (!(spec.time_step > 0.0) || !std::isfinite(spec.time_step)) {
    AddProblem(diagnostics, file, {}, "time_step",
               "must be a finite number > 0, found " + FormatSixDigits(spec.time_step));
  }
  const std::size_t count =
      spec.form == TrajectoryForm::kWaypoints ? spec.waypoints.size() : spec.pieces.size() + 1;
  if (count < 2) {
    AddProblem(diagnostics, file, {},
               spec.form == TrajectoryForm::kWaypoints ? "waypoints" : "pieces",
               "found " + std::to_string(count) + " user point(s), expected at least 2");
    return;
  }
  const std::vector<PathPiece> pieces = BuildPieces(spec, diagnostics);
  const std::vector<UserPoint> points = UserPoints(spec, pieces);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double v = points[i].speed;
    if (v < 0.0) {
      AddProblem(diagnostics, file, points[i].source, ".v",
                 "must be >= 0, found " + FormatSixDigits(v));
    } else if (v == 0.0 && i > 0 && i + 1 < points.size()) {
      AddProblem(diagnostics, file, points[i].source, ".v",
                 "must be > 0 at an interior point (the speed may be 0 only at the first and the "
                 "last point), found 0");
    } else if (i > 0 && v + points[i - 1].speed <= 0.0) {
      AddProblem(diagnostics, file, points[i].source, ".v",
                 "the segment from point " + std::to_string(i - 1) +
                     " has zero speed at both ends (v_i + v_i+1 must be > 0)");
    }
  }
}

namespace {

// car mode: β ≡ 0; robot mode: β = ψ − φ0 with ψ unwrapped along the rows, so the body yaw
// φ = ψ − β stays at its start value φ0 = ψ0 − β0 (the first user point's β).
void ApplyBodyMode(BodyMode mode, std::vector<ReferenceRow>* rows) {
  if (mode == BodyMode::kWaypoints || rows->empty()) return;
  if (mode == BodyMode::kCar) {
    for (ReferenceRow& r : *rows) r.beta = 0.0;
    return;
  }
  std::size_t first_user = 0;
  while (first_user < rows->size() && !(*rows)[first_user].user_point) ++first_user;
  if (first_user == rows->size()) first_user = 0;
  const ReferenceRow& start = (*rows)[first_user];
  const double psi_start = std::atan2(start.ty, start.tx);
  const double phi0 = psi_start - start.beta;
  // unwrap ψ forwards and backwards from the first user point
  double psi = psi_start;
  for (std::size_t i = first_user; i < rows->size(); ++i) {
    ReferenceRow& r = (*rows)[i];
    psi += AngleDifference(std::atan2(r.ty, r.tx), psi);
    r.beta = psi - phi0;
  }
  psi = psi_start;
  for (std::size_t i = first_user; i-- > 0;) {
    ReferenceRow& r = (*rows)[i];
    psi += AngleDifference(std::atan2(r.ty, r.tx), psi);
    r.beta = psi - phi0;
  }
}

}  // namespace

namespace {

// the timing of a segment's rows: where the vehicle is τ after the segment's start
struct Motion {
  double ds = 0.0;  // arc length from the segment's start [m]
  double v = 0.0;   // speed [m/s]
  double a = 0.0;   // acceleration [m/s²]
  double beta = 0.0;
};

// The segments of `spec` (geometry and β; the timing from `timing`, called with each segment
// after its piece, speeds and β are set) and the rows: the padding, each user point, the rows
// every Δt_step given by `motion(i, segment, τ)`, the goal. `goal_a` is the acceleration of the
// goal row.
template <typename Timing, typename MotionAt>
ReferenceTable BuildRows(const TrajectorySpec& spec, Timing&& timing, MotionAt&& motion) {
  Diagnostics diagnostics;
  CheckSpec(spec, diagnostics);
  diagnostics.ThrowIfAny();
  const std::vector<PathPiece> pieces = BuildPieces(spec, diagnostics);
  const std::vector<UserPoint> points = UserPoints(spec, pieces);
  OMNISTEER_CHECK(pieces.size() + 1 == points.size());
  const double dt = spec.time_step;

  std::vector<ReferenceSegment> segments;
  segments.reserve(pieces.size());
  double s = 0.0;
  double t = 0.0;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    ReferenceSegment seg;
    seg.piece = pieces[i];
    seg.s_start = s;
    seg.t_start = t;
    seg.v_start = points[i].speed;
    seg.v_end = points[i + 1].speed;
    timing(i, seg);
    seg.beta_start = points[i].beta;
    seg.beta_end = points[i + 1].beta;
    // at a corner (a kink into an explicit line) the body yaw φ = ψ − β stays continuous: β
    // jumps with the tangent
    const bool corner = spec.form == TrajectoryForm::kWaypoints &&
                        spec.waypoints[i + 1].shape == SegmentShape::kLine;
    if (i > 0 && corner) {
      const double kink = AngleDifference(pieces[i].start_heading, EndOf(pieces[i - 1]).heading);
      if (std::abs(kink) > 1e-9) seg.beta_start += kink;
    }
    segments.push_back(seg);
    s += pieces[i].length;
    t += seg.duration;
  }

  // rows: estimate the count to reserve once
  double total_steps = 0.0;
  for (const ReferenceSegment& seg : segments) total_steps += std::ceil(seg.duration / dt) + 1.0;
  if (!(total_steps <= kMaxRows)) {
    throw InputError({Problem{spec.file, 0, 0, "time_step",
                              "the table would have " + FormatSixDigits(total_steps) +
                                  " rows (more than " + FormatSixDigits(kMaxRows) +
                                  "): raise time_step or the speeds, or shorten the route"}});
  }
  std::vector<ReferenceRow> rows;
  rows.reserve(static_cast<std::size_t>(total_steps) + 8);
  std::vector<std::size_t> user_rows;

  // leading padding along the start tangent
  const PathSample first = Evaluate(pieces.front(), 0.0);
  const double pad_start = std::max(points.front().speed * dt, kMinPaddingStep);
  for (int j = 2; j >= 1; --j) {
    PathSample p{points.front().position_W - j * pad_start * UnitVector(first.heading),
                 first.heading, 0.0};
    ReferenceRow r = RowAt(p, -j * pad_start, points.front().beta, points.front().speed, -j * dt,
                           0.0, false, -1);
    r.padding = true;
    rows.push_back(r);
  }

  double goal_a = 0.0;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const ReferenceSegment& seg = segments[i];
    const int index = static_cast<int>(i);
    PathSample start = Evaluate(seg.piece, 0.0);
    start.position_W = points[i].position_W;
    user_rows.push_back(rows.size());
    const Motion at_start = motion(i, seg, 0.0);
    rows.push_back(RowAt(start, seg.s_start, seg.beta_start, seg.v_start, seg.t_start, at_start.a,
                         true, index));
    goal_a = at_start.a;
    // intermediate points every Δt_step (eq. 4.8–4.14)
    for (long k = 1;; ++k) {
      const double tau = static_cast<double>(k) * dt;
      if (tau > seg.duration - 1e-6 * dt) break;
      const Motion m = motion(i, seg, tau);
      rows.push_back(RowAt(Evaluate(seg.piece, m.ds), seg.s_start + m.ds, m.beta, m.v,
                           seg.t_start + tau, m.a, false, index));
      goal_a = m.a;
    }
  }

  // the goal
  const ReferenceSegment& last = segments.back();
  PathSample goal = EndOf(last.piece);
  goal.position_W = points.back().position_W;
  user_rows.push_back(rows.size());
  rows.push_back(RowAt(goal, s, last.beta_end, last.v_end, t, goal_a, true,
                       static_cast<int>(segments.size())));

  // trailing padding along the end tangent
  const double pad_end = std::max(points.back().speed * dt, kMinPaddingStep);
  for (int j = 1; j <= 2; ++j) {
    PathSample p{points.back().position_W + j * pad_end * UnitVector(goal.heading), goal.heading,
                 0.0};
    ReferenceRow r = RowAt(p, s + j * pad_end, points.back().beta, points.back().speed, t + j * dt,
                           0.0, false, static_cast<int>(segments.size()));
    r.padding = true;
    rows.push_back(r);
  }
  ApplyBodyMode(spec.body_mode, &rows);
  return ReferenceTable(std::move(rows), std::move(segments), std::move(user_rows), dt);
}

}  // namespace

ReferenceTable BuildReference(const TrajectorySpec& spec) {
  // speed linear in time between the user points (eq. 4.5–4.11), β linear in time
  auto timing = [](std::size_t, ReferenceSegment& seg) {
    seg.duration = 2.0 * seg.piece.length / (seg.v_start + seg.v_end);  // eq. 4.6
    seg.acceleration = (seg.v_end - seg.v_start) / seg.duration;        // eq. 4.7
  };
  auto motion = [](std::size_t, const ReferenceSegment& seg, double tau) {
    Motion m;
    m.ds = std::clamp(seg.v_start * tau + 0.5 * seg.acceleration * tau * tau, 0.0,
                      seg.piece.length);                   // eq. 4.9
    m.v = seg.v_start + seg.acceleration * tau;            // eq. 4.11
    m.a = seg.acceleration;
    m.beta = seg.beta_start + (seg.beta_end - seg.beta_start) * tau / seg.duration;
    return m;
  };
  return BuildRows(spec, timing, motion);
}

ReferenceTable BuildReference(const TrajectorySpec& spec, const SpeedProfile& profile) {
  const std::vector<SpeedProfileSample>& p = profile.samples;
  const std::vector<std::size_t>& users = profile.user_samples;
  const std::size_t expected =
      spec.form == TrajectoryForm::kWaypoints ? spec.waypoints.size() : spec.pieces.size() + 1;
  if (users.size() != expected || p.empty() || users.back() + 1 != p.size()) {
    throw InputError("speed_profile", "found a profile of " + std::to_string(users.size()) +
                                          " user points, expected " + std::to_string(expected) +
                                          " (the profile of this trajectory)");
  }
  // the profile's speeds at the user points, its time per segment
  auto timing = [&](std::size_t i, ReferenceSegment& seg) {
    const SpeedProfileSample& a = p[users[i]];
    const SpeedProfileSample& b = p[users[i + 1]];
    seg.v_start = a.v;
    seg.v_end = b.v;
    seg.duration = b.t - a.t;
    seg.acceleration = seg.duration > 0.0 ? (b.v - a.v) / seg.duration : 0.0;
  };
  // the grid interval holding τ (τ grows within a segment: walk forward from the last one)
  std::size_t segment = 0;
  std::size_t j = 0;
  auto motion = [&](std::size_t i, const ReferenceSegment& seg, double tau) {
    if (i != segment || tau == 0.0) {
      segment = i;
      j = users[i];
    }
    const double t = seg.t_start + tau;
    while (j + 1 < users[i + 1] && p[j + 1].t <= t) ++j;
    const SpeedProfileSample& q = p[j];
    const double tl = std::max(0.0, t - q.t);
    Motion m;
    m.ds = std::clamp(q.s - seg.s_start + q.v * tl + 0.5 * q.a * tl * tl, q.s - seg.s_start,
                      p[j + 1].s - seg.s_start);
    m.ds = std::min(m.ds, seg.piece.length);
    m.v = std::max(0.0, q.v + q.a * tl);
    m.a = q.a;
    // β linear in arc length between the user points
    m.beta = seg.beta_start + (seg.beta_end - seg.beta_start) * m.ds / seg.piece.length;
    return m;
  };
  return BuildRows(spec, timing, motion);
}

}  // namespace omnisteer
