#pragma once
// Small reference tables and the controller period shared by the tracking tests.

#include <cmath>

#include "omnisteer/trajectory/reference_builder.h"
#include "omnisteer/trajectory/reference_table.h"

namespace omnisteer::testing {

inline constexpr double kDt = 0.005;  // controller period T_csim [s], Tab. B.3

// straight from (x0, y0) to (x1, y1) at constant speed v and constant β
inline ReferenceTable Straight(double x0, double y0, double x1, double y1, double v,
                               double beta0 = 0.0, double beta1 = 0.0) {
  TrajectorySpec spec;
  spec.waypoints.resize(2);
  spec.waypoints[0].position_W = {x0, y0};
  spec.waypoints[0].speed = v;
  spec.waypoints[0].beta = beta0;
  spec.waypoints[1].position_W = {x1, y1};
  spec.waypoints[1].speed = v;
  spec.waypoints[1].beta = beta1;
  return BuildReference(spec);
}

// from the origin heading along +x: an arc of signed curvature kappa turning `angle` (same sign),
// then a straight of `tail` metres, all at speed v
inline ReferenceTable ArcThenLine(double kappa, double angle, double tail, double v,
                                  BodyMode mode = BodyMode::kCar) {
  TrajectorySpec spec;
  spec.form = TrajectoryForm::kPieces;
  spec.body_mode = mode;
  spec.start.speed = v;
  PieceSpec arc;
  arc.kind = PieceSpecKind::kArc;
  arc.has_curvature = true;
  arc.curvature = kappa;
  arc.has_angle = true;
  arc.angle = angle;
  arc.speed = v;
  spec.pieces.push_back(arc);
  PieceSpec line;
  line.kind = PieceSpecKind::kLine;
  line.length = tail;
  line.speed = v;
  spec.pieces.push_back(line);
  return BuildReference(spec);
}

// collinear user points along +x every `spacing` metres, `count` of them, at speed v
inline ReferenceTable DenseUserPoints(int count, double spacing, double v) {
  TrajectorySpec spec;
  spec.waypoints.resize(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    spec.waypoints[static_cast<std::size_t>(i)].position_W = {spacing * i, 0.0};
    spec.waypoints[static_cast<std::size_t>(i)].speed = v;
  }
  return BuildReference(spec);
}

inline Vector2 RowPoint(const ReferenceTable& t, std::size_t i) {
  return {t.rows()[i].x, t.rows()[i].y};
}

// the S-bend of the twist-controller test and benchmark: 10 m straight, a left arc of curvature
// 0.1 turning 1 rad, the mirrored right arc, 10 m straight; speed v, `end_speed` at the goal
inline ReferenceTable SBend(double v, double end_speed) {
  TrajectorySpec spec;
  spec.form = TrajectoryForm::kPieces;
  spec.start.speed = v;
  auto add = [&](PieceSpecKind kind, double length, double kappa, double angle) {
    PieceSpec p;
    p.kind = kind;
    p.length = length;
    p.has_curvature = kind == PieceSpecKind::kArc;
    p.curvature = kappa;
    p.has_angle = kind == PieceSpecKind::kArc;
    p.angle = angle;
    p.speed = v;
    spec.pieces.push_back(p);
  };
  add(PieceSpecKind::kLine, 10.0, 0.0, 0.0);
  add(PieceSpecKind::kArc, 0.0, 0.1, 1.0);
  add(PieceSpecKind::kArc, 0.0, -0.1, -1.0);
  add(PieceSpecKind::kLine, 10.0, 0.0, 0.0);
  spec.pieces.back().speed = end_speed;
  return BuildReference(spec);
}

}  // namespace omnisteer::testing
