#include "omnisteer/trajectory/feasibility.h"

#include <gtest/gtest.h>

#include <cmath>

#include "omnisteer/trajectory/reference_builder.h"

namespace omnisteer {
namespace {

PieceSpec Line(double length, double v, double beta_deg = 0.0) {
  PieceSpec p;
  p.kind = PieceSpecKind::kLine;
  p.length = length;
  p.speed = v;
  p.beta = DegToRad(beta_deg);
  return p;
}

PieceSpec Arc(double angle_deg, double radius, double v, double beta_deg = 0.0) {
  PieceSpec p;
  p.kind = PieceSpecKind::kArc;
  p.has_angle = true;
  p.angle = DegToRad(angle_deg);
  p.has_curvature = true;
  p.curvature = (angle_deg < 0 ? -1.0 : 1.0) / radius;
  p.speed = v;
  p.beta = DegToRad(beta_deg);
  return p;
}

TrajectorySpec Pieces(std::vector<PieceSpec> pieces, double v0, double beta0_deg = 0.0) {
  TrajectorySpec spec;
  spec.form = TrajectoryForm::kPieces;
  spec.start.speed = v0;
  spec.start.beta = DegToRad(beta0_deg);
  spec.pieces = std::move(pieces);
  return spec;
}

const Finding* Find(const FeasibilityReport& r, FindingKind kind) {
  for (const Finding& f : r.findings) {
    if (f.kind == kind) return &f;
  }
  return nullptr;
}

TEST(FeasibilityTest, LateralAccelerationOverTheLimitNamesTheWaypoint) {
  // v²/R = 25/3 m/s² on the arc from user point 1 to 2, limit 0.5 g = 4.903325 m/s²
  const ReferenceTable table =
      BuildReference(Pieces({Line(10, 5), Arc(90, 3, 5), Line(10, 5)}, 5.0));
  const FeasibilityReport report = CheckFeasibility(table);
  EXPECT_FALSE(report.feasible());
  const Finding* f = Find(report, FindingKind::kLateralAcceleration);
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->severity, Severity::kInfeasible);
  EXPECT_EQ(f->waypoint, 1);
  EXPECT_NEAR(f->value, 25.0 / 3.0, 1e-12);
  EXPECT_NEAR(f->limit, 0.5 * 9.80665, 1e-15);
  EXPECT_NE(f->message.find("waypoint 1 -> 2"), std::string::npos);
  EXPECT_NEAR(report.peak_lateral_acceleration, 25.0 / 3.0, 1e-12);
  EXPECT_NE(report.ToString().find("infeasible"), std::string::npos);
}

TEST(FeasibilityTest, LateralAccelerationBelowTheLimitIsFeasible) {
  // 5²/10 = 2.5 m/s² < 4.9 m/s²
  const ReferenceTable table =
      BuildReference(Pieces({Line(10, 5), Arc(90, 10, 5), Line(10, 5)}, 5.0));
  FeasibilityOptions options;
  options.check_kinematics = false;
  const FeasibilityReport report = CheckFeasibility(table, options);
  EXPECT_TRUE(report.feasible());
  EXPECT_EQ(Find(report, FindingKind::kLateralAcceleration), nullptr);
  EXPECT_NEAR(report.peak_lateral_acceleration, 2.5, 1e-12);
  // a lower limit makes it infeasible
  options.lateral_acceleration_limit = 2.0;
  EXPECT_FALSE(CheckFeasibility(table, options).feasible());
}

TEST(FeasibilityTest, RobotModeCrabAlongAStraightIsFeasible) {
  // body yaw fixed at 0 while the path goes 45° to the left: β = 45°, every wheel at +45°
  TrajectorySpec spec;
  spec.waypoints.resize(2);
  spec.waypoints[0].speed = 1.0;
  spec.waypoints[0].beta = DegToRad(45.0);
  spec.waypoints[1].position_W = {10.0, 10.0};
  spec.waypoints[1].speed = 1.0;
  spec.waypoints[1].beta = DegToRad(45.0);
  const FeasibilityReport report = CheckFeasibility(BuildReference(spec));
  EXPECT_TRUE(report.feasible()) << report.ToString();
  EXPECT_TRUE(report.findings.empty()) << report.ToString();
  EXPECT_NEAR(report.max_abs_steer_angle, DegToRad(45.0), 1e-12);
  EXPECT_NEAR(report.max_steering_rate, 0.0, 1e-9);
}

TEST(FeasibilityTest, RobotModeOnAnArcKeepsTheWheelsParallel) {
  // quarter circle r = 10 at 1 m/s with β from 0 to 90°: φ = ψ − β ≡ 0, ω = v/r − β̇ = 0,
  // the wheels follow β: up to 90° within ±135°, at β̇ = v/r = 0.1 rad/s
  const ReferenceTable table = BuildReference(Pieces({Arc(90, 10, 1.0, 90.0)}, 1.0));
  const FeasibilityReport report = CheckFeasibility(table);
  EXPECT_TRUE(report.feasible()) << report.ToString();
  EXPECT_NEAR(report.max_abs_steer_angle, kPi / 2.0, 1e-9);
  EXPECT_NEAR(report.max_steering_rate, 0.1, 1e-6);
  EXPECT_LT(report.min_icr_distance, 0.0);  // never rotates
}

TEST(FeasibilityTest, SteeringRangeExceededInRobotMode) {
  // β = 60°: every wheel at 60°, within ±135°; with stops of ±30° neither 60° nor its flip
  // −120° is reachable
  TrajectorySpec spec;
  spec.waypoints.resize(2);
  spec.waypoints[0].speed = 1.0;
  spec.waypoints[0].beta = DegToRad(60.0);
  spec.waypoints[1].position_W = {10.0, 0.0};
  spec.waypoints[1].speed = 1.0;
  spec.waypoints[1].beta = DegToRad(60.0);
  const ReferenceTable table = BuildReference(spec);
  EXPECT_TRUE(CheckFeasibility(table).feasible());
  FeasibilityOptions narrow;
  narrow.layout.min_steer_angle = DegToRad(-30.0);
  narrow.layout.max_steer_angle = DegToRad(30.0);
  const FeasibilityReport report = CheckFeasibility(table, narrow);
  EXPECT_FALSE(report.feasible());
  const Finding* f = Find(report, FindingKind::kSteeringRange);
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->waypoint, 0);
}

// A straight at 1 m/s while β goes from 0 to −200°: the body turns by +200° against its path,
// the wheel headings in the body sweep 0 → −200° and each wheel runs into the −135° stop once.
// There it flips (−135° → +45°, 180° of travel, driving the other way): four warnings' worth
// of flips in one finding, feasible, and the flips do not count as a steering rate.
TEST(FeasibilityTest, WheelFlipsAtTheStopsAreWarningsNotSteeringRates) {
  const ReferenceTable table = BuildReference(Pieces({Line(20, 1.0, -200.0)}, 1.0));
  const FeasibilityReport report = CheckFeasibility(table);
  EXPECT_TRUE(report.feasible()) << report.ToString();
  EXPECT_EQ(report.wheel_flips, 4) << report.ToString();
  const Finding* f = Find(report, FindingKind::kWheelFlip);
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->severity, Severity::kWarning);
  EXPECT_EQ(f->waypoint, 0);
  EXPECT_NEAR(f->value, kPi, 0.05);  // 180° of travel, give or take a row's sweep
  // between the flips the headings sweep at about dβ/dt = 200°/20 s
  EXPECT_LT(report.max_steering_rate, 2.0 * DegToRad(10.0));
  EXPECT_EQ(Find(report, FindingKind::kSteeringRate), nullptr);
}

TEST(FeasibilityTest, CornerIsAWarningAtTheWaypoint) {
  // robot-mode corner: the wheels re-steer by 90° at user point 1, a warning, not infeasible
  TrajectorySpec spec;
  spec.waypoints.resize(3);
  spec.waypoints[0].speed = 0.5;
  spec.waypoints[1].position_W = {15.0, 0.0};
  spec.waypoints[1].speed = 0.3;
  spec.waypoints[2].position_W = {15.0, 15.0};
  spec.waypoints[2].speed = 0.5;
  spec.waypoints[2].beta = DegToRad(90.0);
  spec.waypoints[2].shape = SegmentShape::kLine;
  const FeasibilityReport report = CheckFeasibility(BuildReference(spec));
  EXPECT_TRUE(report.feasible()) << report.ToString();
  const Finding* f = Find(report, FindingKind::kSteeringJump);
  ASSERT_NE(f, nullptr) << report.ToString();
  EXPECT_EQ(f->severity, Severity::kWarning);
  EXPECT_EQ(f->waypoint, 1);
  EXPECT_NEAR(f->value, kPi / 2.0, 1e-9);
}

TEST(FeasibilityTest, IcrNearAWheelIsAWarning) {
  // car mode with β chosen so that the ICR (−sin β, cos β)/κ sits at (0.5021, 0.45), 5 cm from
  // the front-left wheel centre (0.5021, 0.5)
  const Vector2 icr(0.5021, 0.45);
  const double radius = icr.norm();
  const double beta_deg = RadToDeg(std::atan2(-icr.x(), icr.y()));
  const ReferenceTable table =
      BuildReference(Pieces({Arc(90, radius, 0.2, beta_deg)}, 0.2, beta_deg));
  const FeasibilityReport report = CheckFeasibility(table);
  const Finding* f = Find(report, FindingKind::kIcrNearWheel);
  ASSERT_NE(f, nullptr) << report.ToString();
  EXPECT_EQ(f->severity, Severity::kWarning);
  EXPECT_EQ(f->waypoint, 0);
  EXPECT_EQ(f->wheel, 0);
  EXPECT_NEAR(f->value, 0.05, 1e-9);
  EXPECT_NEAR(report.min_icr_distance, 0.05, 1e-9);
}

TEST(FeasibilityTest, InvalidLayoutIsRejected) {
  const ReferenceTable table = BuildReference(Pieces({Line(10, 1)}, 1.0));
  FeasibilityOptions options;
  options.layout.wheel_radius = -1.0;
  EXPECT_THROW((void)CheckFeasibility(table, options), InputError);
}

TEST(FeasibilityTest, KinkOfAThreePointArcIsABodyYawWarning) {
  // straight to P2 = (20, 0), then the auto arc through P1, P2, P3 (P3 at 30° from P2): its tangent
  // at P2 deviates from the straight by the inscribed angle at P3 over the chord P1P2
  // (tangent–chord theorem); with β = 0 the body yaw jumps by that angle
  TrajectorySpec spec;
  const Vector2 p3 = Vector2(20.0, 0.0) + 8.0 * UnitVector(DegToRad(30.0));
  const Vector2 points[4] = {{0.0, 0.0}, {10.0, 0.0}, {20.0, 0.0}, p3};
  for (const Vector2& p : points) {
    Waypoint w;
    w.position_W = p;
    w.speed = 2.0;
    spec.waypoints.push_back(w);
  }
  const Vector2 a = points[1] - p3;
  const Vector2 b = points[2] - p3;
  const double inscribed = std::atan2(std::abs(Cross(a, b)), a.dot(b));
  const FeasibilityReport report = CheckFeasibility(BuildReference(spec));
  const Finding* f = Find(report, FindingKind::kBodyYawJump);
  ASSERT_NE(f, nullptr) << report.ToString();
  EXPECT_EQ(f->severity, Severity::kWarning);
  EXPECT_EQ(f->waypoint, 2);
  EXPECT_NEAR(f->value, inscribed, 1e-12);
  EXPECT_TRUE(report.feasible());
}

}  // namespace
}  // namespace omnisteer
