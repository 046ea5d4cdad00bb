#include "omnisteer/trajectory/reference_builder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace omnisteer {
namespace {

Waypoint Point(double x, double y, double v, double beta_deg = 0.0,
               SegmentShape shape = SegmentShape::kAuto) {
  Waypoint w;
  w.position_W = {x, y};
  w.speed = v;
  w.beta = DegToRad(beta_deg);
  w.shape = shape;
  return w;
}

TrajectorySpec Waypoints(std::vector<Waypoint> w, double dt = 0.005) {
  TrajectorySpec spec;
  spec.time_step = dt;
  spec.waypoints = std::move(w);
  for (std::size_t i = 0; i < spec.waypoints.size(); ++i) {
    spec.waypoints[i].source.key_path = "waypoints[" + std::to_string(i) + "]";
  }
  return spec;
}

// rows strictly between two user points
std::vector<ReferenceRow> RowsOfSegment(const ReferenceTable& table, int segment) {
  std::vector<ReferenceRow> out;
  for (const ReferenceRow& r : table.rows()) {
    if (r.segment == segment && !r.padding) out.push_back(r);
  }
  return out;
}

TEST(ReferenceBuilderTest, QuarterCircleArcLengthAndTiming) {
  // P0 on the circle r = 10 about the origin at −45°, then (10, 0) and (0, 10): the segment
  // P1 → P2 is the quarter circle of the circle through the three points (auto rule), and the
  // first segment the eighth of the same circle from −45° to 0°
  const double h = 10.0 / std::sqrt(2.0);
  const ReferenceTable table =
      BuildReference(Waypoints({Point(h, -h, 2.0), Point(10.0, 0.0, 2.0), Point(0.0, 10.0, 4.0)}));
  ASSERT_EQ(table.segments().size(), 2u);
  const ReferenceSegment& first = table.segments()[0];
  const ReferenceSegment& arc = table.segments()[1];
  ASSERT_EQ(first.piece.kind, PieceKind::kArc);
  ASSERT_EQ(arc.piece.kind, PieceKind::kArc);
  // b = r·α with α = 2·asin(chord/2r) = 2·asin(√2/2) = π/2 (eq. 4.3–4.4)
  const double b = 5.0 * kPi;
  EXPECT_NEAR(arc.piece.length, b, 1e-12);
  EXPECT_NEAR(arc.piece.curvature_start, 0.1, 1e-14);
  EXPECT_NEAR(arc.piece.centre_W.norm(), 0.0, 1e-12);
  EXPECT_NEAR(first.piece.length, 2.5 * kPi, 1e-12);
  EXPECT_NEAR(first.piece.curvature_start, 0.1, 1e-14);
  EXPECT_NEAR(first.piece.centre_W.norm(), 0.0, 1e-12);
  EXPECT_NEAR(first.piece.start_heading, kPi / 4.0, 1e-14);  // the tangent at −45°
  // Δt = 2b/(v1 + v2) (eq. 4.6), a = Δv/Δt (eq. 4.7)
  const double dt = 2.0 * b / 6.0;
  EXPECT_NEAR(arc.duration, dt, 1e-12);
  EXPECT_NEAR(arc.acceleration, 2.0 / dt, 1e-12);
  EXPECT_NEAR(table.duration(), 2.5 * kPi / 2.0 + dt, 1e-12);
  EXPECT_NEAR(table.rows()[table.user_rows()[2]].t, table.duration(), 1e-12);
}

TEST(ReferenceBuilderTest, PointsLieOnTheArc) {
  const double h = 10.0 / std::sqrt(2.0);
  const ReferenceTable table =
      BuildReference(Waypoints({Point(h, -h, 2.0), Point(10.0, 0.0, 2.0), Point(0.0, 10.0, 4.0)}));
  for (int segment : {0, 1}) {
    const std::vector<ReferenceRow> rows = RowsOfSegment(table, segment);
    ASSERT_GT(rows.size(), 100u);
    for (const ReferenceRow& r : rows) {
      EXPECT_NEAR(std::hypot(r.x, r.y), 10.0, 1e-12);
      EXPECT_NEAR(r.curvature, 0.1, 1e-14);
      EXPECT_NEAR(r.cx, 0.0, 1e-12);
      EXPECT_NEAR(r.cy, 0.0, 1e-12);
      // tangent ⟂ radius, turning left
      EXPECT_NEAR(r.tx * r.x + r.ty * r.y, 0.0, 1e-11);
      EXPECT_GT(r.x * r.ty - r.y * r.tx, 0.0);
    }
  }
  // the arc ends exactly at the user point
  const ReferenceRow& goal = table.rows()[table.user_rows()[2]];
  EXPECT_EQ(goal.x, 0.0);
  EXPECT_EQ(goal.y, 10.0);
}

// N user points on the circle about `centre` with `radius`, from angle θ0 over `span` (signed:
// positive counter-clockwise, a left turn), equally spaced in angle
TrajectorySpec PointsOnACircle(const Vector2& centre, double radius, double theta0, double span,
                               int count) {
  std::vector<Waypoint> w;
  // speed so that the route takes about 10 s; rows every 10 ms
  const double v = radius * std::abs(span) / 10.0;
  for (int k = 0; k < count; ++k) {
    const double theta = theta0 + span * k / (count - 1);
    const Vector2 p = centre + radius * UnitVector(theta);
    w.push_back(Point(p.x(), p.y(), v));
  }
  return Waypoints(std::move(w), 0.01);
}

TEST(ReferenceBuilderTest, PointsSampledFromAnArcReproduceTheArc) {
  // every segment an arc of that circle (κ = ±1/R to 1e-9 relative, the same centre), no kink at
  // any user point, every row on the circle, and the total length R·|span|
  struct Case {
    Vector2 centre;
    double radius;
    double theta0_deg;
    double span_deg;
  };
  const Case cases[] = {
      {{0.0, 0.0}, 10.0, -90.0, 90.0},      {{3.0, -2.0}, 0.5, 10.0, -180.0},
      {{-250.0, 40.0}, 25.0, 200.0, 300.0}, {{1e3, -3e2}, 4000.0, 80.0, -30.0},
      {{0.0, 5.0}, 7.0, 45.0, 355.0},       {{12.0, 12.0}, 150.0, -30.0, -350.0},
      {{-1.0, 2.0}, 2.0, 0.0, 359.0},
  };
  for (const Case& c : cases) {
    for (int count : {3, 4, 5, 8}) {
      const double span = DegToRad(c.span_deg);
      const double sense = span > 0.0 ? 1.0 : -1.0;
      const ReferenceTable table =
          BuildReference(PointsOnACircle(c.centre, c.radius, DegToRad(c.theta0_deg), span, count));
      const std::string what = "R = " + std::to_string(c.radius) +
                               ", span = " + std::to_string(c.span_deg) +
                               " deg, N = " + std::to_string(count);
      const std::vector<ReferenceSegment>& seg = table.segments();
      ASSERT_EQ(seg.size(), static_cast<std::size_t>(count - 1)) << what;
      double length = 0.0;
      for (std::size_t i = 0; i < seg.size(); ++i) {
        const PathPiece& p = seg[i].piece;
        ASSERT_EQ(p.kind, PieceKind::kArc) << what << ", segment " << i;
        EXPECT_NEAR(p.curvature_start * c.radius * sense, 1.0, 1e-9) << what << ", segment " << i;
        EXPECT_LE((p.centre_W - c.centre).norm(), 1e-9 * c.radius) << what << ", segment " << i;
        length += p.length;
        if (i + 1 < seg.size()) {
          const PathSample end = EndOf(p);
          EXPECT_LE(std::abs(AngleDifference(seg[i + 1].piece.start_heading, end.heading)), 1e-9)
              << what << ", kink at waypoint " << i + 1;
          EXPECT_LE((end.position_W - seg[i + 1].piece.start_W).norm(), 1e-9 * c.radius)
              << what << ", gap at waypoint " << i + 1;
        }
      }
      EXPECT_NEAR(length, c.radius * std::abs(span), 1e-9 * c.radius * std::abs(span)) << what;
      // the start tangent is the circle's: the radius vector turned by 90° towards the travel
      EXPECT_LE(std::abs(AngleDifference(seg[0].piece.start_heading,
                                         DegToRad(c.theta0_deg) + sense * kPi / 2.0)),
                1e-9)
          << what;
      for (const ReferenceRow& r : table.rows()) {
        if (r.padding) continue;
        EXPECT_NEAR((Vector2(r.x, r.y) - c.centre).norm(), c.radius, 1e-9 * c.radius) << what;
        EXPECT_NEAR(r.curvature * c.radius * sense, 1.0, 1e-9) << what;
      }
    }
  }
}

TEST(ReferenceBuilderTest, FirstSegmentSharesTheCircleOfTheSecond) {
  // P0 … P2 on the circle r = 10 about the origin, P3 off it: the first two segments are arcs of
  // that circle (tangent-continuous at P1); the third is the arc through P1, P2, P3, centre
  // (10, −10) (the bisectors x + y = 0 of P1P2 and y = −10 of P2P3), r = √500. At P2 the inner
  // rule's two circles meet with a kink: the tangent −90° of the first circle against the
  // tangent of the second, (−10, −20)/√500, i.e. by −atan(1/2).
  const ReferenceTable table = BuildReference(
      Waypoints({Point(10, 0, 2.0), Point(0, 10, 2.0), Point(-10, 0, 2.0), Point(-10, -20, 2.0)}));
  const std::vector<ReferenceSegment>& seg = table.segments();
  ASSERT_EQ(seg.size(), 3u);
  for (std::size_t i = 0; i < 2; ++i) {
    ASSERT_EQ(seg[i].piece.kind, PieceKind::kArc) << i;
    EXPECT_NEAR(seg[i].piece.curvature_start, 0.1, 1e-15) << i;
    EXPECT_NEAR(seg[i].piece.centre_W.norm(), 0.0, 1e-13) << i;
    EXPECT_NEAR(seg[i].piece.length, 5.0 * kPi, 1e-12) << i;
  }
  EXPECT_NEAR(seg[0].piece.start_heading, kPi / 2.0, 1e-15);
  EXPECT_NEAR(AngleDifference(seg[1].piece.start_heading, EndOf(seg[0].piece).heading), 0.0, 1e-13);
  ASSERT_EQ(seg[2].piece.kind, PieceKind::kArc);
  EXPECT_NEAR(seg[2].piece.curvature_start, 1.0 / std::sqrt(500.0), 1e-15);
  EXPECT_NEAR((seg[2].piece.centre_W - Vector2(10.0, -10.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(AngleDifference(seg[2].piece.start_heading, EndOf(seg[1].piece).heading),
              -std::atan(0.5), 1e-13);
}

TEST(ReferenceBuilderTest, FirstSegmentStaysStraightBeforeALineOrCollinearPoints) {
  // collinear P0, P1, P2: straight (the second segment is straight too)
  const ReferenceTable collinear =
      BuildReference(Waypoints({Point(0, 0, 1.0), Point(5, 5, 1.0), Point(7, 7, 1.0)}));
  EXPECT_EQ(collinear.segments()[0].piece.kind, PieceKind::kLine);
  EXPECT_EQ(collinear.segments()[1].piece.kind, PieceKind::kLine);
  // an explicit line into P2 is the thesis's corner: the kink at P1 stays
  const ReferenceTable corner = BuildReference(Waypoints(
      {Point(0, 0, 1.0), Point(15, 0, 1.0), Point(15, 15, 1.0, 0.0, SegmentShape::kLine)}));
  EXPECT_EQ(corner.segments()[0].piece.kind, PieceKind::kLine);
  // two points: straight
  const ReferenceTable two = BuildReference(Waypoints({Point(0, 0, 1.0), Point(3, 4, 1.0)}));
  ASSERT_EQ(two.segments().size(), 1u);
  EXPECT_EQ(two.segments()[0].piece.kind, PieceKind::kLine);
  EXPECT_NEAR(two.segments()[0].piece.length, 5.0, 1e-15);
  // an explicit line into P1 stays straight even on a circle
  const ReferenceTable line_first = BuildReference(Waypoints(
      {Point(10, 0, 1.0), Point(0, 10, 1.0, 0.0, SegmentShape::kLine), Point(-10, 0, 1.0)}));
  EXPECT_EQ(line_first.segments()[0].piece.kind, PieceKind::kLine);
  EXPECT_EQ(line_first.segments()[1].piece.kind, PieceKind::kArc);
}

TEST(ReferenceBuilderTest, ExplicitArcIntoTheFirstWaypoint) {
  // 'arc' into waypoint 1 is the arc of the circle through waypoints 0, 1, 2, also before a line
  const ReferenceTable table =
      BuildReference(Waypoints({Point(10, 0, 1.0), Point(0, 10, 1.0, 0.0, SegmentShape::kArc),
                                Point(-10, 0, 1.0, 0.0, SegmentShape::kLine)}));
  ASSERT_EQ(table.segments()[0].piece.kind, PieceKind::kArc);
  EXPECT_NEAR(table.segments()[0].piece.curvature_start, 0.1, 1e-15);
  EXPECT_NEAR(table.segments()[0].piece.length, 5.0 * kPi, 1e-12);
  EXPECT_EQ(table.segments()[1].piece.kind, PieceKind::kLine);
  // with only two waypoints there is no circle: an error naming the key
  TrajectorySpec spec = Waypoints({Point(0, 0, 1.0), Point(5, 0, 1.0, 0.0, SegmentShape::kArc)});
  spec.file = "route.yaml";
  try {
    (void)BuildReference(spec);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_EQ(e.problems()[0].key_path, "waypoints[1].shape");
    EXPECT_EQ(e.problems()[0].message,
              "'arc' into waypoint 1 needs a waypoint 2 (the first segment is the arc of the "
              "circle through waypoints 0, 1 and 2); found 2 waypoints; use 'line' or 'auto'");
  }
  // through collinear waypoints 0, 1, 2: the error names them
  TrajectorySpec collinear =
      Waypoints({Point(0, 0, 1.0), Point(5, 0, 1.0, 0.0, SegmentShape::kArc), Point(9, 0, 1.0)});
  try {
    (void)BuildReference(collinear);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_EQ(e.problems()[0].key_path, "waypoints[1].shape");
    EXPECT_NE(e.problems()[0].message.find("waypoints 0, 1 and 2 are collinear"), std::string::npos)
        << e.problems()[0].message;
  }
}

TEST(ReferenceBuilderTest, IntermediatePointCountAndSpacing) {
  // 10 m at 2 m/s with Δt_step = 5 ms: Δt = 5 s, 1000 intervals of 0.01 m (eq. 4.8)
  const ReferenceTable table = BuildReference(Waypoints({Point(0, 0, 2.0), Point(10, 0, 2.0)}));
  ASSERT_EQ(table.user_point_count(), 2u);
  const std::size_t first = table.user_rows()[0];
  const std::size_t last = table.user_rows()[1];
  EXPECT_EQ(last - first, 1000u);
  EXPECT_EQ(table.size(), 1001u + 4u);
  for (std::size_t k = first + 1; k <= last; ++k) {
    const ReferenceRow& a = table.rows()[k - 1];
    const ReferenceRow& b = table.rows()[k];
    EXPECT_NEAR(b.x - a.x, 0.01, 1e-12);
    EXPECT_NEAR(b.s - a.s, 0.01, 1e-12);
    EXPECT_NEAR(b.t - a.t, 0.005, 1e-12);
    EXPECT_EQ(b.user_point, k == last);
  }
}

TEST(ReferenceBuilderTest, UniformlyAcceleratedMotion) {
  // 30 m from 1 to 5 m/s: Δt = 60/6 = 10 s, a = 0.4 m/s²; at τ = 2.5 s: s = 2.5 + 0.2·6.25
  // (eq. 4.9)
  const ReferenceTable table = BuildReference(Waypoints({Point(0, 0, 1.0), Point(0, 30, 5.0)}));
  EXPECT_NEAR(table.duration(), 10.0, 1e-12);
  const ReferenceRow& r = table.rows()[table.user_rows()[0] + 500];
  EXPECT_NEAR(r.t, 2.5, 1e-12);
  EXPECT_NEAR(r.s, 3.75, 1e-12);
  EXPECT_NEAR(r.y, 3.75, 1e-12);
  EXPECT_NEAR(r.x, 0.0, 1e-12);
  EXPECT_NEAR(r.v, 2.0, 1e-12);  // eq. 4.11
  EXPECT_NEAR(r.a, 0.4, 1e-12);
  EXPECT_NEAR(r.tx, 0.0, 1e-15);
  EXPECT_NEAR(r.ty, 1.0, 1e-15);
}

TEST(ReferenceBuilderTest, RemainderIntervalAtTheEndOfASegment) {
  // 1 m at 0.3 m/s: Δt = 3.333… s, 666 steps of 5 ms and a shorter last interval
  const ReferenceTable table = BuildReference(Waypoints({Point(0, 0, 0.3), Point(1, 0, 0.3)}));
  EXPECT_EQ(table.user_rows()[1] - table.user_rows()[0], 667u);
  const ReferenceRow& before_goal = table.rows()[table.user_rows()[1] - 1];
  EXPECT_NEAR(before_goal.t, 666 * 0.005, 1e-12);
}

TEST(ReferenceBuilderTest, BetaIsLinearInTime) {
  const ReferenceTable table =
      BuildReference(Waypoints({Point(0, 0, 2.0, 0.0), Point(10, 0, 2.0, 90.0)}));
  for (const ReferenceRow& r : RowsOfSegment(table, 0)) {
    EXPECT_NEAR(r.beta, (kPi / 2.0) * r.t / 5.0, 1e-13);
  }
  EXPECT_NEAR(table.rows()[table.user_rows()[1]].beta, kPi / 2.0, 1e-15);
}

TEST(ReferenceBuilderTest, PaddingTwoRowsBeforeAndAfter) {
  const ReferenceTable table = BuildReference(Waypoints({Point(0, 0, 2.0), Point(10, 0, 0.0)}));
  const std::vector<ReferenceRow>& rows = table.rows();
  ASSERT_EQ(table.user_rows()[0], 2u);
  ASSERT_EQ(table.user_rows()[1], rows.size() - 3);
  // spacing max(v·Δt_step, 0.05 m): 0.05 m at both ends here (2·0.005 = 0.01, and v = 0)
  const double expected_x[4] = {-0.1, -0.05, 10.05, 10.1};
  const std::size_t index[4] = {0, 1, rows.size() - 2, rows.size() - 1};
  for (int k = 0; k < 4; ++k) {
    const ReferenceRow& r = rows[index[k]];
    EXPECT_TRUE(r.padding);
    EXPECT_FALSE(r.user_point);
    EXPECT_NEAR(r.x, expected_x[k], 1e-12);
    EXPECT_NEAR(r.y, 0.0, 1e-15);
    EXPECT_EQ(r.curvature, 0.0);
    EXPECT_EQ(r.a, 0.0);
  }
  EXPECT_NEAR(rows[0].s, -0.1, 1e-15);
  EXPECT_NEAR(rows[0].t, -0.01, 1e-15);
  EXPECT_EQ(rows[0].v, 2.0);
  EXPECT_EQ(rows.back().v, 0.0);
  EXPECT_NEAR(rows.back().t, table.duration() + 0.01, 1e-12);
  for (std::size_t k = 2; k + 2 < rows.size(); ++k) EXPECT_FALSE(rows[k].padding);
}

TEST(ReferenceBuilderTest, PaddingSpacingFollowsTheSpeed) {
  // 20 m/s · 5 ms = 0.1 m > 0.05 m
  const ReferenceTable table = BuildReference(Waypoints({Point(0, 0, 20.0), Point(0, -10, 20.0)}));
  EXPECT_NEAR(table.rows()[0].y, 0.2, 1e-12);
  EXPECT_NEAR(table.rows()[1].y, 0.1, 1e-12);
  EXPECT_NEAR(table.rows().back().y, -10.2, 1e-12);
}

TEST(ReferenceBuilderTest, CornerKeepsTheBodyYawContinuous) {
  // 90° left corner with β = 0 on arrival and 90° at the end: φ = ψ − β stays 0 (robot mode)
  const ReferenceTable table = BuildReference(Waypoints(
      {Point(0, 0, 1.0), Point(15, 0, 1.0), Point(15, 15, 1.0, 90.0, SegmentShape::kLine)}));
  ASSERT_EQ(table.segments()[1].piece.kind, PieceKind::kLine);
  for (const ReferenceRow& r : table.rows()) {
    if (r.padding) continue;
    EXPECT_NEAR(std::atan2(r.ty, r.tx) - r.beta, 0.0, 1e-12) << r.t;
  }
}

TEST(ReferenceBuilderTest, CollinearArcIsAnErrorNamingTheIndex) {
  TrajectorySpec spec =
      Waypoints({Point(0, 0, 1.0), Point(1, 0, 1.0), Point(2, 0, 1.0, 0.0, SegmentShape::kArc)});
  spec.file = "route.yaml";
  try {
    (void)BuildReference(spec);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_EQ(e.problems()[0].file, "route.yaml");
    EXPECT_EQ(e.problems()[0].key_path, "waypoints[2].shape");
    EXPECT_NE(e.problems()[0].message.find("collinear"), std::string::npos);
  }
}

TEST(ReferenceBuilderTest, PolarToCartesianFollowsEquation42) {
  Waypoint start = Point(1.0, 1.0, 0.5);
  std::vector<PolarPoint> points(2);
  points[0].distance = 10.0;
  points[0].direction = kPi / 2.0;
  points[1].distance = 2.0;
  points[1].direction = kPi;
  const std::vector<Waypoint> w = PolarToCartesian(start, points);
  ASSERT_EQ(w.size(), 3u);
  EXPECT_NEAR(w[1].position_W.x(), 1.0, 1e-15);
  EXPECT_NEAR(w[1].position_W.y(), 11.0, 1e-15);
  EXPECT_NEAR(w[2].position_W.x(), -1.0, 1e-15);
  EXPECT_NEAR(w[2].position_W.y(), 11.0, 1e-15);
}

// piece form: line → clothoid → arc → clothoid → line (§4.4.5)
TrajectorySpec HalfCircle(double kappa, double clothoid, double v) {
  TrajectorySpec spec;
  spec.form = TrajectoryForm::kPieces;
  spec.start.speed = v;
  auto add = [&](PieceSpecKind kind, double length, double curvature_end) {
    PieceSpec p;
    p.kind = kind;
    p.length = length;
    p.curvature_end = curvature_end;
    p.speed = v;
    spec.pieces.push_back(p);
  };
  add(PieceSpecKind::kLine, 20.0, 0.0);
  add(PieceSpecKind::kClothoid, clothoid, kappa);
  PieceSpec arc;
  arc.kind = PieceSpecKind::kArc;
  arc.has_angle = true;
  arc.angle = kPi - kappa * clothoid;  // each clothoid turns κL/2
  arc.speed = v;
  spec.pieces.push_back(arc);
  add(PieceSpecKind::kClothoid, clothoid, 0.0);
  add(PieceSpecKind::kLine, 20.0, 0.0);
  return spec;
}

TEST(ReferenceBuilderTest, CurvatureIsContinuousThroughClothoids) {
  const double kappa = 0.025;
  const double length = 15.0;
  const ReferenceTable table = BuildReference(HalfCircle(kappa, length, 10.0));
  const auto& seg = table.segments();
  ASSERT_EQ(seg.size(), 5u);
  for (std::size_t i = 0; i + 1 < seg.size(); ++i) {
    const PathSample end = EndOf(seg[i].piece);
    EXPECT_NEAR(end.curvature, seg[i + 1].piece.curvature_start, 1e-15) << i;
    EXPECT_NEAR(end.heading, seg[i + 1].piece.start_heading, 1e-15) << i;
    EXPECT_NEAR((end.position_W - seg[i + 1].piece.start_W).norm(), 0.0, 1e-12) << i;
  }
  // row to row the curvature changes by at most |dκ/ds|·Δs
  const double rate = kappa / length;
  const auto& rows = table.rows();
  for (std::size_t k = 3; k + 2 < rows.size(); ++k) {
    EXPECT_LE(std::abs(rows[k].curvature - rows[k - 1].curvature),
              rate * (rows[k].s - rows[k - 1].s) + 1e-12)
        << k;
  }
  // the half circle ends heading −x, and the arc holds κ
  const ReferenceRow& goal = rows[table.user_rows().back()];
  EXPECT_NEAR(goal.tx, -1.0, 1e-12);
  EXPECT_NEAR(goal.ty, 0.0, 1e-12);
  EXPECT_NEAR(seg[2].piece.curvature_start, kappa, 1e-15);
  EXPECT_NEAR(seg[2].piece.length, (kPi - kappa * length) / kappa, 1e-12);
}

// Gauss–Legendre (20 panels × 5 nodes) of (cos θ, sin θ), independent of the code under test
Vector2 IntegrateHeading(double rate, double length) {
  const double nodes[5] = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                           0.9061798459386640};
  const double weights[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                             0.2369268850561891, 0.2369268850561891};
  Vector2 sum = Vector2::Zero();
  const int panels = 20;
  const double h = length / panels;
  for (int p = 0; p < panels; ++p) {
    for (int k = 0; k < 5; ++k) {
      const double u = (p + 0.5) * h + 0.5 * h * nodes[k];
      const double theta = 0.5 * rate * u * u;
      sum += 0.5 * h * weights[k] * Vector2(std::cos(theta), std::sin(theta));
    }
  }
  return sum;
}

TEST(ReferenceBuilderTest, ClothoidEndPointMatchesNumericalIntegration) {
  TrajectorySpec spec;
  spec.form = TrajectoryForm::kPieces;
  spec.start.speed = 5.0;
  PieceSpec c;
  c.kind = PieceSpecKind::kClothoid;
  c.length = 15.0;
  c.curvature_end = 0.0256;
  c.speed = 5.0;
  spec.pieces.push_back(c);
  const ReferenceTable table = BuildReference(spec);
  const ReferenceRow& end = table.rows()[table.user_rows()[1]];
  const Vector2 expected = IntegrateHeading(0.0256 / 15.0, 15.0);
  EXPECT_NEAR(end.x, expected.x(), 1e-12);
  EXPECT_NEAR(end.y, expected.y(), 1e-12);
  EXPECT_NEAR(std::atan2(end.ty, end.tx), 0.5 * 0.0256 * 15.0, 1e-14);
  EXPECT_NEAR(end.curvature, 0.0256, 1e-15);
  // intermediate rows on the clothoid as well
  for (const ReferenceRow& r : table.rows()) {
    if (r.segment != 0 || r.padding || r.s < 1.0) continue;
    const Vector2 p = IntegrateHeading(0.0256 / 15.0, r.s);
    EXPECT_NEAR(r.x, p.x(), 1e-12);
    EXPECT_NEAR(r.y, p.y(), 1e-12);
  }
}

TEST(ReferenceBuilderTest, ArcAgainstItsCurvatureIsAnError) {
  TrajectorySpec spec = HalfCircle(0.025, 15.0, 10.0);
  spec.pieces[2].angle = -1.0;  // turns right while the curvature turns left
  EXPECT_THROW((void)BuildReference(spec), InputError);
}

TEST(ReferenceBuilderTest, ZeroSpeedOnlyAtTheEnds) {
  EXPECT_NO_THROW(
      (void)BuildReference(Waypoints({Point(0, 0, 0.0), Point(5, 0, 1.0), Point(10, 0, 0.0)})));
  EXPECT_THROW(
      (void)BuildReference(Waypoints({Point(0, 0, 1.0), Point(5, 0, 0.0), Point(10, 0, 1.0)})),
      InputError);
  EXPECT_THROW((void)BuildReference(Waypoints({Point(0, 0, 0.0), Point(5, 0, 0.0)})), InputError);
}

TEST(ReferenceBuilderTest, RefusesAnOversizedTable) {
  // 1000 km at 0.01 m/s in 5 ms steps: 2·10¹⁰ rows
  EXPECT_THROW((void)BuildReference(Waypoints({Point(0, 0, 0.01), Point(1e6, 0, 0.01)})),
               InputError);
}

}  // namespace
}  // namespace omnisteer

namespace omnisteer {
namespace {

// a quarter circle to the left (r = 10 m) between two straights
TrajectorySpec QuarterTurnSpec(BodyMode mode) {
  TrajectorySpec spec;
  spec.form = TrajectoryForm::kPieces;
  spec.body_mode = mode;
  spec.start.speed = 2.0;
  spec.start.beta = DegToRad(10.0);
  PieceSpec line;
  line.kind = PieceSpecKind::kLine;
  line.length = 5.0;
  line.speed = 2.0;
  PieceSpec arc;
  arc.kind = PieceSpecKind::kArc;
  arc.has_curvature = true;
  arc.curvature = 0.1;
  arc.has_angle = true;
  arc.angle = kPi / 2;
  arc.speed = 2.0;
  spec.pieces = {line, arc, line};
  return spec;
}

TEST(BodyModeTest, RobotModeKeepsTheBodyYawAtItsStartValue) {
  const ReferenceTable table = BuildReference(QuarterTurnSpec(BodyMode::kRobot));
  // φ = ψ − β stays at ψ0 − β0 = 0 − 10° on every row, padding included; β ends at 100°
  for (const ReferenceRow& r : table.rows()) {
    EXPECT_NEAR(AngleDifference(std::atan2(r.ty, r.tx) - r.beta, DegToRad(-10.0)), 0.0, 1e-12);
  }
  EXPECT_NEAR(table.rows().back().beta, DegToRad(100.0), 1e-9);
}

TEST(BodyModeTest, CarModeHasZeroBeta) {
  const ReferenceTable table = BuildReference(QuarterTurnSpec(BodyMode::kCar));
  for (const ReferenceRow& r : table.rows()) EXPECT_EQ(r.beta, 0.0);
}

}  // namespace
}  // namespace omnisteer
