#include "omnisteer/trajectory/generators.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/core/units.h"
#include "omnisteer/trajectory/feasibility.h"
#include "omnisteer/trajectory/reference_builder.h"

namespace omnisteer {
namespace {

bool Contains(const std::vector<std::string>& list, const std::string& text) {
  return std::any_of(list.begin(), list.end(),
                     [&](const std::string& s) { return s.find(text) != std::string::npos; });
}

// path rows (no padding)
std::vector<ReferenceRow> PathRows(const ReferenceTable& table) {
  std::vector<ReferenceRow> out;
  for (const ReferenceRow& r : table.rows()) {
    if (!r.padding) out.push_back(r);
  }
  return out;
}

double PeakCurvature(const ReferenceTable& table) {
  double peak = 0.0;
  for (const ReferenceRow& r : table.rows()) peak = std::max(peak, std::abs(r.curvature));
  return peak;
}

// unwrapped tangent direction ψ per row
std::vector<double> Headings(const std::vector<ReferenceRow>& rows) {
  std::vector<double> psi;
  for (const ReferenceRow& r : rows) {
    const double raw = std::atan2(r.ty, r.tx);
    if (psi.empty()) {
      psi.push_back(raw);
    } else {
      psi.push_back(psi.back() + std::remainder(raw - psi.back(), 2.0 * kPi));
    }
  }
  return psi;
}

// ---------------------------------------------------------------------------------------------
// ISO 3888-2

Iso3888Spec Iso(double width) {
  Iso3888Spec spec;
  spec.vehicle_width = width;
  return spec;
}

TEST(Iso3888Test, DefaultWidthIsTrackPlusTyreWidth) {
  // wheel centres at y = ±0.5 m (Tab. B.4) plus one 0.105 m tyre
  EXPECT_DOUBLE_EQ(Iso3888Spec{}.vehicle_width, 1.0 + 0.105);
  EXPECT_DOUBLE_EQ(Iso3888Spec{}.speed, 30.0 / 3.6);
}

TEST(Iso3888Test, LayoutForTheThesisRobotWidth) {
  const Iso3888Track t = Iso3888Layout(Iso(1.1));
  // sections 12 / 13.5 / 11 / 12.5 / 12 m from x = 0
  const std::array<double, 6> x = {0.0, 12.0, 25.5, 36.5, 49.0, 61.0};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(t.section_x[i], x[i], 1e-12);
  // 1.1·1.1 + 0.25 = 1.46; 1.1 + 1 = 2.1; 1.3·1.1 + 0.25 = 1.68 < 3 → 3
  EXPECT_NEAR(t.lane_width[0], 1.46, 1e-12);
  EXPECT_NEAR(t.lane_width[1], 2.1, 1e-12);
  EXPECT_NEAR(t.lane_width[2], 3.0, 1e-12);
  // lane 2 centre: 1.46/2 + 1 + 2.1/2 = 2.78; lane 3 centre: 3/2 − 1.46/2 = 0.77
  EXPECT_NEAR(t.lane_centre_y[0], 0.0, 1e-12);
  EXPECT_NEAR(t.lane_centre_y[1], 2.78, 1e-12);
  EXPECT_NEAR(t.lane_centre_y[2], 0.77, 1e-12);
  ASSERT_EQ(t.lanes.size(), 3u);
  EXPECT_NEAR(t.lanes[0].y_right, -0.73, 1e-12);
  EXPECT_NEAR(t.lanes[0].y_left, 0.73, 1e-12);
  EXPECT_NEAR(t.lanes[1].y_right, 1.73, 1e-12);
  EXPECT_NEAR(t.lanes[1].y_left, 3.83, 1e-12);
  EXPECT_NEAR(t.lanes[2].y_right, -0.73, 1e-12);
  EXPECT_NEAR(t.lanes[2].y_left, 2.27, 1e-12);
  EXPECT_NEAR(t.lanes[1].x_start, 25.5, 1e-12);
  EXPECT_NEAR(t.lanes[1].x_end, 36.5, 1e-12);
  // 5 cones per line (3 m, 2.75 m, 3 m apart), two lines per lane
  ASSERT_EQ(t.cones.size(), 30u);
  EXPECT_NEAR(t.cones[0].x, 0.0, 1e-12);
  EXPECT_NEAR(t.cones[1].x, 3.0, 1e-12);
  EXPECT_NEAR(t.cones[0].y, -0.73, 1e-12);
  EXPECT_NEAR(t.cones[5].y, 0.73, 1e-12);
  EXPECT_NEAR(t.cones[11].x, 28.25, 1e-12);
  EXPECT_NEAR(t.cones[11].y, 1.73, 1e-12);
  EXPECT_NEAR(t.cones[29].x, 61.0, 1e-12);
  EXPECT_NEAR(t.cones[29].y, 2.27, 1e-12);
}

TEST(Iso3888Test, WideVehicleExitLaneAboveTheMinimum) {
  // W = 2: 1.3·2 + 0.25 = 2.85 < 3 → 3; W = 2.5: 3.5
  EXPECT_NEAR(Iso3888Layout(Iso(2.0)).lane_width[2], 3.0, 1e-12);
  EXPECT_NEAR(Iso3888Layout(Iso(2.5)).lane_width[2], 3.5, 1e-12);
}

TEST(Iso3888Test, PathStaysInsideTheLanesWithHalfWidthMargin) {
  const double w = 1.1;
  const Iso3888Track t = Iso3888Layout(Iso(w));
  const ReferenceTable table = BuildReference(GenerateIso3888(Iso(w)));
  int checked = 0;
  for (const ReferenceRow& r : PathRows(table)) {
    for (const LaneBoundary& lane : t.lanes) {
      if (r.x < lane.x_start - 1e-9 || r.x > lane.x_end + 1e-9) continue;
      ++checked;
      EXPECT_LE(r.y, lane.y_left - w / 2.0 + 1e-9) << "x = " << r.x;
      EXPECT_GE(r.y, lane.y_right + w / 2.0 - 1e-9) << "x = " << r.x;
    }
  }
  // 35 m of lanes at 8.33 m/s and 5 ms: about 840 rows
  EXPECT_GT(checked, 800);
}

TEST(Iso3888Test, PathOnTheLaneCentresAndSpeed) {
  const Iso3888Track t = Iso3888Layout(Iso(1.1));
  const ReferenceTable table = BuildReference(GenerateIso3888(Iso(1.1)));
  for (const ReferenceRow& r : PathRows(table)) {
    for (int k = 0; k < 3; ++k) {
      const LaneBoundary& lane = t.lanes[k];
      if (r.x >= lane.x_start && r.x <= lane.x_end) {
        EXPECT_NEAR(r.y, t.lane_centre_y[k], 1e-9) << "x = " << r.x;
        EXPECT_NEAR(r.v, 30.0 / 3.6, 1e-9);
      }
    }
  }
  // starts 30 m before the track at rest, ends 20 m after it at rest
  const ReferenceRow& first = table.rows()[table.user_rows().front()];
  const ReferenceRow& last = table.rows()[table.user_rows().back()];
  EXPECT_NEAR(first.x, -30.0, 1e-12);
  EXPECT_NEAR(last.x, 81.0, 1e-9);
  EXPECT_NEAR(last.y, 0.77, 1e-9);
  EXPECT_EQ(last.v, 0.0);
}

TEST(Iso3888Test, PlainArcLaneChangeRadius) {
  // two arcs of radius R over L = 13.5, offset h = 2.78: R = (L² + h²)/(4h)
  const double l = 13.5;
  const double h = 2.78;
  const std::vector<PieceSpec> p = LaneChangePieces(l, h, 0.0, 8.0);
  ASSERT_EQ(p.size(), 2u);
  const double r = (l * l + h * h) / (4.0 * h);
  EXPECT_NEAR(p[0].curvature, 1.0 / r, 1e-9);
  EXPECT_NEAR(p[1].curvature, -1.0 / r, 1e-9);
  // arc length 2·R·θ with sin θ = (L/2)/R
  EXPECT_NEAR(p[0].length + p[1].length, 2.0 * r * std::asin(l / 2.0 / r), 1e-9);
}

TEST(Iso3888Test, LaneChangeEndsAtTheOffset) {
  for (const double q : {0.0, 0.2, 0.5, 1.0}) {
    TrajectorySpec spec;
    spec.form = TrajectoryForm::kPieces;
    spec.start.speed = 5.0;
    spec.pieces = LaneChangePieces(12.5, -2.01, q, 5.0);
    const ReferenceTable table = BuildReference(spec);
    const ReferenceRow& end = table.rows()[table.user_rows().back()];
    EXPECT_NEAR(end.x, 12.5, 1e-9) << q;
    EXPECT_NEAR(end.y, -2.01, 1e-9) << q;
    EXPECT_NEAR(end.ty, 0.0, 1e-9) << q;
  }
}

TEST(Iso3888Test, PeakLateralAccelerationFeasibleAt30Kmh) {
  const Iso3888Spec spec = Iso(1.1);
  const ReferenceTable table = BuildReference(GenerateIso3888(spec));
  const FeasibilityReport report = CheckFeasibility(table);
  EXPECT_TRUE(report.feasible()) << report.ToString();
  const double v = 30.0 / 3.6;
  EXPECT_LT(report.peak_lateral_acceleration, 0.5 * kGravity);
  EXPECT_NEAR(report.peak_lateral_acceleration, v * v * PeakCurvature(table), 1e-9);
  // clothoids raise the peak above the plain-arc S: v²·4h/(L² + h²) = 0.415 g
  const double h = 2.78;
  EXPECT_GT(report.peak_lateral_acceleration, v * v * 4.0 * h / (13.5 * 13.5 + h * h));
}

TEST(Iso3888Test, ValidateNamesTheKeys) {
  Iso3888Spec spec;
  spec.speed = -1.0;
  spec.transition_fraction = 2.0;
  spec.section_lengths[2] = 0.0;
  const std::vector<std::string> p = Validate(spec);
  EXPECT_EQ(p.size(), 3u);
  EXPECT_TRUE(Contains(p, "trajectory.speed_kmh: found -3.6, expected > 0"));
  EXPECT_TRUE(Contains(p, "trajectory.transition_fraction: found 2, expected in [0, 1]"));
  EXPECT_TRUE(Contains(p, "trajectory.section_lengths[2]: found 0, expected > 0"));
  EXPECT_THROW((void)GenerateIso3888(spec), InputError);
}

// ---------------------------------------------------------------------------------------------
// corner

TEST(CornerTest, QuarterCircleMatchesTheThesis) {
  // §4.4.3.1: corner at (15, 0), quarter circle about (10, −5) with r = 5 (a right turn)
  CornerSpec spec;
  spec.replacement = CornerReplacement::kQuarterCircle;
  const ReferenceTable table = BuildReference(GenerateCorner(spec));
  bool arc_seen = false;
  for (const ReferenceRow& r : PathRows(table)) {
    if (r.curvature == 0.0) continue;
    arc_seen = true;
    EXPECT_NEAR(r.curvature, -0.2, 1e-12);
    EXPECT_NEAR(r.cx, 10.0, 1e-9);
    EXPECT_NEAR(r.cy, -5.0, 1e-9);
    EXPECT_NEAR(std::hypot(r.x - 10.0, r.y + 5.0), 5.0, 1e-9);
  }
  EXPECT_TRUE(arc_seen);
  const ReferenceRow& last = table.rows()[table.user_rows().back()];
  EXPECT_NEAR(last.x, 15.0, 1e-9);
  EXPECT_NEAR(last.y, -15.0, 1e-9);
  EXPECT_NEAR(table.length(), 10.0 + 5.0 * kPi / 2.0 + 10.0, 1e-9);
  const FeasibilityReport report = CheckFeasibility(table);
  EXPECT_TRUE(report.feasible()) << report.ToString();
}

TEST(CornerTest, LeftTurnMirrorsTheCentre) {
  CornerSpec spec;
  spec.replacement = CornerReplacement::kQuarterCircle;
  spec.turn = TurnDirection::kLeft;
  const ReferenceTable table = BuildReference(GenerateCorner(spec));
  const ReferenceSegment& arc = table.segments()[2];
  EXPECT_NEAR(arc.piece.centre_W.x(), 10.0, 1e-9);
  EXPECT_NEAR(arc.piece.centre_W.y(), 5.0, 1e-9);
  const ReferenceRow& last = table.rows()[table.user_rows().back()];
  EXPECT_NEAR(last.y, 15.0, 1e-9);
}

TEST(CornerTest, KinkAndChamferPoints) {
  CornerSpec spec;
  spec.replacement = CornerReplacement::kNone;
  spec.mode = BodyMode::kRobot;
  TrajectorySpec kink = GenerateCorner(spec);
  ASSERT_EQ(kink.waypoints.size(), 5u);
  EXPECT_EQ(kink.waypoints[2].position_W, Vector2(15.0, 0.0));
  EXPECT_EQ(kink.waypoints[4].position_W, Vector2(15.0, -15.0));
  EXPECT_EQ(kink.waypoints[4].speed, 0.0);
  EXPECT_EQ(kink.body_mode, BodyMode::kRobot);

  spec.replacement = CornerReplacement::kChamfer;  // two chords of the quarter circle
  const TrajectorySpec chamfer = GenerateCorner(spec);
  ASSERT_EQ(chamfer.waypoints.size(), 7u);
  const double c = std::sqrt(0.5);
  EXPECT_NEAR(chamfer.waypoints[2].position_W.x(), 10.0, 1e-12);
  EXPECT_NEAR(chamfer.waypoints[2].position_W.y(), 0.0, 1e-12);
  EXPECT_NEAR(chamfer.waypoints[3].position_W.x(), 10.0 + 5.0 * c, 1e-12);
  EXPECT_NEAR(chamfer.waypoints[3].position_W.y(), -5.0 + 5.0 * c, 1e-12);
  EXPECT_NEAR(chamfer.waypoints[4].position_W.x(), 15.0, 1e-12);
  EXPECT_NEAR(chamfer.waypoints[4].position_W.y(), -5.0, 1e-12);
  const ReferenceTable table = BuildReference(chamfer);
  // 3 + 7 + 2 chords of 2·5·sin(22.5°) + 7 + 3
  EXPECT_NEAR(table.length(), 20.0 + 4.0 * 5.0 * std::sin(kPi / 8.0), 1e-9);
}

TEST(CornerTest, ValidateNamesTheKeys) {
  CornerSpec spec;
  spec.radius = -1.0;
  spec.chamfer_segments = 0;
  spec.speed = 0.0;
  const std::vector<std::string> p = Validate(spec);
  EXPECT_EQ(p.size(), 3u);
  EXPECT_TRUE(Contains(p, "trajectory.radius: found -1, expected > 0"));
  EXPECT_TRUE(Contains(p, "trajectory.chamfer_segments: found 0"));
  EXPECT_TRUE(Contains(p, "trajectory.speed_kmh: found 0, expected > 0"));
  spec = CornerSpec{};
  spec.radius = 12.5;  // 3 + 12.5 ≥ 15
  EXPECT_TRUE(Contains(Validate(spec), "trajectory.radius: found 12.5, expected accelerate"));
}

// ---------------------------------------------------------------------------------------------
// clothoid half circle

TEST(ClothoidHalfCircleTest, TurnsByPiWithContinuousCurvature) {
  const ClothoidHalfCircleSpec spec;
  const ReferenceTable table = BuildReference(GenerateClothoidHalfCircle(spec));
  const std::vector<ReferenceRow> rows = PathRows(table);
  const std::vector<double> psi = Headings(rows);
  EXPECT_NEAR(psi.back() - psi.front(), kPi, 1e-9);
  // κ changes by at most its clothoid slope (1/40)/20 per metre between rows
  const double slope = (1.0 / 40.0) / 20.0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_LE(std::abs(rows[i].curvature - rows[i - 1].curvature),
              slope * (rows[i].s - rows[i - 1].s) + 1e-12)
        << "s = " << rows[i].s;
  }
  EXPECT_NEAR(PeakCurvature(table), 1.0 / 40.0, 1e-12);
  // a_y = (50/3.6)²/40 = 4.8225 m/s² = 0.4918 g < 0.5 g
  const FeasibilityReport report = CheckFeasibility(table);
  EXPECT_NEAR(report.peak_lateral_acceleration, std::pow(50.0 / 3.6, 2) / 40.0, 1e-9);
  EXPECT_LT(report.peak_lateral_acceleration, 0.5 * kGravity);
  // length: 60 + 2·20 + (π·40 − 20) + 40
  EXPECT_NEAR(table.length(), 60.0 + 40.0 + kPi * 40.0 - 20.0 + 40.0, 1e-9);
}

TEST(ClothoidHalfCircleTest, SpeedChangeInTheMiddleThird) {
  ClothoidHalfCircleSpec spec;
  spec.speed_change = CurveSpeedChange::kBrake;
  const TrajectorySpec brake = GenerateClothoidHalfCircle(spec);
  // pieces: line, clothoid, arc ×3, clothoid, line
  ASSERT_EQ(brake.pieces.size(), 7u);
  EXPECT_NEAR(brake.pieces[2].speed, 50.0 / 3.6, 1e-12);
  EXPECT_NEAR(brake.pieces[3].speed, 30.0 / 3.6, 1e-12);
  spec.speed_change = CurveSpeedChange::kAccelerate;
  const TrajectorySpec accelerate = GenerateClothoidHalfCircle(spec);
  EXPECT_NEAR(accelerate.pieces[2].speed, 30.0 / 3.6, 1e-12);
  EXPECT_NEAR(accelerate.pieces[3].speed, 50.0 / 3.6, 1e-12);
}

// φ = ψ − β over the rows, unwrapped
std::vector<double> BodyYaw(const std::vector<ReferenceRow>& rows) {
  std::vector<double> phi = Headings(rows);
  for (std::size_t i = 0; i < rows.size(); ++i) phi[i] -= rows[i].beta;
  return phi;
}

TEST(ClothoidHalfCircleTest, FullAndThreeQuarterBodyTurn) {
  for (const auto& [turn, angle] :
       {std::pair{BodyTurn::kFull, 2.0 * kPi}, std::pair{BodyTurn::kThreeQuarter, 1.5 * kPi}}) {
    ClothoidHalfCircleSpec spec;
    spec.body_turn = turn;
    spec.mode = BodyMode::kWaypoints;
    const TrajectorySpec trajectory = GenerateClothoidHalfCircle(spec);
    EXPECT_EQ(trajectory.body_mode, BodyMode::kWaypoints);
    const ReferenceTable table = BuildReference(trajectory);
    const std::vector<ReferenceRow> rows = PathRows(table);
    const std::vector<double> phi = BodyYaw(rows);
    EXPECT_NEAR(phi.front(), 0.0, 1e-12);
    EXPECT_NEAR(phi.back(), angle, 1e-9);
    // β on the exit straight: ψ − φ = π − angle
    EXPECT_NEAR(rows.back().beta, kPi - angle, 1e-9);
    // the body turns one way only
    for (std::size_t i = 1; i < phi.size(); ++i) EXPECT_GE(phi[i], phi[i - 1] - 1e-9);
  }
}

TEST(ClothoidHalfCircleTest, ValidateNamesTheKeys) {
  ClothoidHalfCircleSpec spec;
  spec.radius = 5.0;
  spec.clothoid_length = 20.0;       // ≥ π·5
  spec.body_turn = BodyTurn::kFull;  // with car mode
  spec.speed_change = CurveSpeedChange::kBrake;
  spec.speed_change_amount = 60.0 / 3.6;
  const std::vector<std::string> p = Validate(spec);
  EXPECT_EQ(p.size(), 3u);
  EXPECT_TRUE(Contains(p, "trajectory.clothoid_length: found 20, expected < π·radius"));
  EXPECT_TRUE(Contains(p, "trajectory.mode: found 'car', expected 'waypoints'"));
  EXPECT_TRUE(Contains(p, "trajectory.speed_change_kmh: found 60"));
}

// ---------------------------------------------------------------------------------------------
// S-curve

TEST(SCurveTest, CurvatureJumpsWhereExpected) {
  const SCurveSpec spec;  // 20 m, left 90° R 15, right 90° R 15, 20 m
  const ReferenceTable table = BuildReference(GenerateSCurve(spec));
  ASSERT_EQ(table.segments().size(), 4u);
  EXPECT_EQ(table.segments()[0].piece.curvature_end, 0.0);
  EXPECT_NEAR(table.segments()[1].piece.curvature_start, 1.0 / 15.0, 1e-15);
  EXPECT_NEAR(table.segments()[2].piece.curvature_start, -1.0 / 15.0, 1e-15);
  EXPECT_EQ(table.segments()[3].piece.curvature_start, 0.0);
  // user points: (20, 0), (35, 15), (50, 30), goal (70, 30)
  const std::vector<std::size_t>& u = table.user_rows();
  ASSERT_EQ(u.size(), 5u);
  const double expected[4][3] = {
      {20.0, 0.0, 1.0 / 15.0}, {35.0, 15.0, -1.0 / 15.0}, {50.0, 30.0, 0.0}, {70.0, 30.0, 0.0}};
  for (int i = 0; i < 4; ++i) {
    const ReferenceRow& r = table.rows()[u[i + 1]];
    EXPECT_NEAR(r.x, expected[i][0], 1e-9) << i;
    EXPECT_NEAR(r.y, expected[i][1], 1e-9) << i;
    EXPECT_NEAR(r.curvature, expected[i][2], 1e-15) << i;  // the value leaving the point
  }
  // a_y = 8²/15 = 4.27 m/s² = 0.435 g
  EXPECT_NEAR(CheckFeasibility(table).peak_lateral_acceleration, 64.0 / 15.0, 1e-9);
}

TEST(SCurveTest, RobotModeKeepsTheBodyYaw) {
  SCurveSpec spec;
  spec.mode = BodyMode::kRobot;
  const ReferenceTable table = BuildReference(GenerateSCurve(spec));
  const std::vector<double> phi = BodyYaw(PathRows(table));
  for (const double p : phi) EXPECT_NEAR(p, 0.0, 1e-9);
}

TEST(SCurveTest, ValidateNamesTheKeys) {
  SCurveSpec spec;
  spec.arcs = {{-2.0, 0.5}, {10.0, 0.0}};
  const std::vector<std::string> p = Validate(spec);
  EXPECT_EQ(p.size(), 2u);
  EXPECT_TRUE(Contains(p, "trajectory.arcs[0].radius: found -2, expected > 0"));
  EXPECT_TRUE(Contains(p, "trajectory.arcs[1].angle_deg: found 0"));
  spec.arcs.clear();
  EXPECT_TRUE(Contains(Validate(spec), "trajectory.arcs: found an empty list"));
}

// ---------------------------------------------------------------------------------------------
// straights

TEST(GeneratorStraightTest, AccelerationBrakingAtOneG) {
  const AccelerationBrakingSpec spec;  // 30 km/h, 1 g, 5 m, 1 g
  const double v = 30.0 / 3.6;
  const double d = v * v / (2.0 * kGravity);
  const ReferenceTable table = BuildReference(GenerateAccelerationBraking(spec));
  ASSERT_EQ(table.segments().size(), 3u);
  EXPECT_NEAR(table.length(), 2.0 * d + 5.0, 1e-9);
  EXPECT_NEAR(table.segments()[0].acceleration, kGravity, 1e-9);
  EXPECT_NEAR(table.segments()[1].acceleration, 0.0, 1e-12);
  EXPECT_NEAR(table.segments()[2].acceleration, -kGravity, 1e-9);
  // duration v/g + 5/v + v/g
  EXPECT_NEAR(table.duration(), 2.0 * v / kGravity + 5.0 / v, 1e-9);
}

TEST(GeneratorStraightTest, MuSplitBrakingAtPointSevenG) {
  const MuSplitBrakingSpec spec;  // 29 km/h, 1.5 m/s², 10 m, 0.7 g
  const double v = 29.0 / 3.6;
  EXPECT_NEAR(BrakeStartDistance(spec), v * v / 3.0 + 10.0, 1e-12);
  const ReferenceTable table = BuildReference(GenerateMuSplitBraking(spec));
  EXPECT_NEAR(table.segments().back().acceleration, -0.7 * kGravity, 1e-9);
  EXPECT_NEAR(table.length(), v * v / 3.0 + 10.0 + v * v / (1.4 * kGravity), 1e-9);
}

TEST(GeneratorStraightTest, PhasesOfZeroLengthAreLeftOut) {
  StraightSpec spec;
  spec.accelerate_distance = 0.0;
  spec.brake_distance = 0.0;
  spec.speed = 2.0;
  const TrajectorySpec s = GenerateStraight(spec);
  ASSERT_EQ(s.pieces.size(), 1u);
  EXPECT_EQ(s.start.speed, 2.0);
  EXPECT_EQ(s.pieces[0].speed, 2.0);
}

TEST(GeneratorStraightTest, ValidateNamesTheKeys) {
  StraightSpec spec;
  spec.length = 15.0;  // 10 + 10 > 15
  spec.end_speed = -1.0;
  const std::vector<std::string> p = Validate(spec);
  EXPECT_EQ(p.size(), 2u);
  EXPECT_TRUE(Contains(p, "trajectory.end_speed_kmh: found -3.6, expected >= 0"));
  EXPECT_TRUE(Contains(p, "trajectory.accelerate_distance: found 10, expected"));
  AccelerationBrakingSpec a;
  a.deceleration = 0.0;
  EXPECT_TRUE(Contains(Validate(a), "trajectory.deceleration_g: found 0, expected > 0"));
}

// A generator's speeds are at most 100 m/s (360 km/h), as a user point's v in a trajectory file
// (a fuzzing input: mu_split_braking at 78746 km/h built a 162 633 km straight of 3 million rows).
TEST(GeneratorStraightTest, SpeedsAreAtMostAHundredMetresASecond) {
  MuSplitBrakingSpec mu;
  mu.speed = 78746.0 / 3.6;
  EXPECT_TRUE(Contains(Validate(mu),
                       "trajectory.speed_kmh: found 78746, expected > 0 and <= 360 "
                       "(100 m/s)"));
  EXPECT_THROW((void)GenerateMuSplitBraking(mu), InputError);
  StraightSpec straight;
  straight.speed = 100.0;
  straight.end_speed = 100.5;
  const std::vector<std::string> p = Validate(straight);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_TRUE(Contains(p, "trajectory.end_speed_kmh: found 361.8, expected >= 0 and <= 360"));
}

}  // namespace
}  // namespace omnisteer
