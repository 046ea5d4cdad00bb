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
// --- the vehicle checks, against hand calculations with the thesis robot's defaults ---------

// the thesis robot as VehicleLimits has it
const VehicleLimits kRobot;
const double kRe = kRobot.wheel_radius;
// m + ΣJ/Re²: the wheels spin up at a/Re
const double kEffectiveMass = 296.09 + 4.0 * 1.3154 / (kRe * kRe);
// rolling resistance R0·QSY1·m·g/Re
const double kRolling = 0.215 * 0.013 * 296.09 * 9.80665 / kRe;
// below the base speed every motor gives 20 N m, 133 N m at the wheel
const double kDriveForce = 4.0 * 20.0 * 7.0 * 0.95 / kRe;

// the vehicle checks alone (no lateral limit, no kinematics)
FeasibilityOptions VehicleOnly() {
  FeasibilityOptions o;
  o.lateral_acceleration_limit = 100.0;
  o.check_kinematics = false;
  return o;
}

// a straight from v0 to v1 over `length` (constant a = (v1² − v0²)/(2·length), eq. 4.7)
ReferenceTable StraightTable(double v0, double v1, double length, double beta_deg = 0.0) {
  return BuildReference(Pieces({Line(length, v1, beta_deg)}, v0, beta_deg));
}

const ReferenceRow& RowAt(const ReferenceTable& table, double t) {
  for (const ReferenceRow& r : table.rows()) {
    if (!r.padding && r.t == t) return r;
  }
  ADD_FAILURE() << "no row at t = " << t;
  return table.rows().front();
}

TEST(FeasibilityVehicleTest, TheThesisRobotsFiguresByHand) {
  // Re at the static load: 0.215 − 0.00726·(0.25·atan(7) + 0.01) m (sim test: equal to the plant)
  EXPECT_NEAR(kRe, 0.21233, 1e-5);
  EXPECT_NEAR(66.0 * kRe, 14.014, 1e-3);             // top speed [m/s]
  EXPECT_NEAR(kDriveForce, 2505.5, 0.1);             // [N]
  EXPECT_NEAR(kEffectiveMass, 412.80, 0.01);         // [kg]
  EXPECT_NEAR(kRolling, 38.22, 0.01);                // [N]
  EXPECT_NEAR((kDriveForce - kRolling) / kEffectiveMass, 5.977, 1e-3);  // max a [m/s²]
  // the torque–speed curve: constant torque to 40 rad/s, constant power 800 W to 66 rad/s
  EXPECT_EQ(MotorTorqueAt(kRobot, 0.0), 20.0);
  EXPECT_EQ(MotorTorqueAt(kRobot, -40.0), 20.0);
  EXPECT_NEAR(MotorTorqueAt(kRobot, 50.0), 16.0, 1e-12);
  EXPECT_NEAR(MotorTorqueAt(kRobot, 66.0) * 66.0, 800.0, 1e-9);
  EXPECT_EQ(MotorTorqueAt(kRobot, 66.0 + 1e-9), 0.0);
  EXPECT_EQ(MotorTorqueAt(kRobot, std::nan("")), 0.0);
}

TEST(FeasibilityVehicleTest, TopSpeedIsTheWheelSpeedLimitTimesTheRadius) {
  const double top = 66.0 * kRe;
  const FeasibilityReport inside = CheckFeasibility(StraightTable(top - 0.001, top - 0.001, 50), VehicleOnly());
  EXPECT_TRUE(inside.feasible()) << inside.ToString();
  EXPECT_NEAR(inside.peak_wheel_speed, (top - 0.001) / kRe, 1e-9);
  const FeasibilityReport outside = CheckFeasibility(StraightTable(top + 0.001, top + 0.001, 50), VehicleOnly());
  EXPECT_FALSE(outside.feasible());
  const Finding* f = Find(outside, FindingKind::kTopSpeed);
  ASSERT_NE(f, nullptr) << outside.ToString();
  EXPECT_NEAR(f->value, (top + 0.001) / kRe, 1e-9);
  EXPECT_EQ(f->limit, 66.0);
  // above the top speed the motors give nothing: no second finding for the drive force
  EXPECT_EQ(Find(outside, FindingKind::kDriveForce), nullptr) << outside.ToString();
}

TEST(FeasibilityVehicleTest, FortyMetresPerSecondNamesTheSpeedAndTheLimit) {
  const FeasibilityReport r = CheckFeasibility(StraightTable(40, 40, 100), VehicleOnly());
  const Finding* f = Find(r, FindingKind::kTopSpeed);
  ASSERT_NE(f, nullptr) << r.ToString();
  EXPECT_EQ(f->waypoint, 0);
  EXPECT_NEAR(f->value, 40.0 / kRe, 1e-9);
  EXPECT_EQ(f->message,
            "waypoint 0 -> 1 (s = 0.000 m, t = 0.000 s): speed 40.000 m/s needs a wheel speed of "
            "188.38 rad/s; the motors reach at most 14.014 m/s (wheel speed limit 66.00 rad/s x "
            "0.2123 m)");
}

TEST(FeasibilityVehicleTest, AnOuterWheelBeyondTheTopSpeedIsAWarning) {
  // car mode on a left arc of 40 m at 13.9 m/s (under the 14.01 m/s top speed, 0.49 g): the body
  // turns at ω = v/R, and the front right wheel rolls at v·|(1 − κ·y, κ·x)| = 14.075 m/s
  const double v = 13.9;
  const double kappa = 1.0 / 40.0;
  const ReferenceTable table = BuildReference(Pieces({Arc(30, 40, v)}, v));
  const FeasibilityReport r = CheckFeasibility(table, VehicleOnly());
  EXPECT_TRUE(r.feasible()) << r.ToString();
  const Finding* f = Find(r, FindingKind::kWheelTopSpeed);
  ASSERT_NE(f, nullptr) << r.ToString();
  EXPECT_EQ(f->severity, Severity::kWarning);
  EXPECT_EQ(f->wheel, 1);  // fr
  EXPECT_NEAR(f->value, v * std::hypot(1.0 + kappa * 0.5, kappa * 0.5021) / kRe, 1e-6);
  EXPECT_NE(f->message.find("wheel fr rolls at"), std::string::npos) << f->message;
  EXPECT_EQ(Find(r, FindingKind::kTopSpeed), nullptr);
}

TEST(FeasibilityVehicleTest, DriveForceBelowTheBaseSpeedJustInsideAndJustOutside) {
  // 1 → 5 m/s: the wheels stay below 40 rad/s (8.49 m/s), every motor gives its 20 N m
  const double a_max = (kDriveForce - kRolling) / kEffectiveMass;
  const double dv2 = 25.0 - 1.0;
  const FeasibilityReport inside =
      CheckFeasibility(StraightTable(1, 5, dv2 / (2.0 * a_max * 0.999)), VehicleOnly());
  EXPECT_TRUE(inside.feasible()) << inside.ToString();
  // (m_eff·a + rolling)/F with m_eff·a = 0.999·(F − rolling)
  EXPECT_NEAR(inside.peak_drive_use, 0.999 + 0.001 * kRolling / kDriveForce, 1e-12);
  const FeasibilityReport outside =
      CheckFeasibility(StraightTable(1, 5, dv2 / (2.0 * a_max * 1.001)), VehicleOnly());
  const Finding* f = Find(outside, FindingKind::kDriveForce);
  ASSERT_NE(f, nullptr) << outside.ToString();
  EXPECT_NEAR(f->value, kEffectiveMass * a_max * 1.001 + kRolling, 1e-6);
  EXPECT_NEAR(f->limit, kDriveForce, 1e-9);
  EXPECT_NE(f->message.find("(4 x 20.00 N m x gear 7.00 x efficiency 0.95 / 0.2123 m)"),
            std::string::npos)
      << f->message;
}

TEST(FeasibilityVehicleTest, DriveForceOnTheConstantPowerPartIsWorstAtTheTopOfTheSegment) {
  // 10 → 13 m/s: 47 … 61 rad/s, 800 W per motor: 4·800·7·0.95/v N at the wheels
  const double limit_13 = 4.0 * 800.0 * 7.0 * 0.95 / 13.0;
  const double a_max = (limit_13 - kRolling) / kEffectiveMass;
  const double dv2 = 169.0 - 100.0;
  EXPECT_TRUE(CheckFeasibility(StraightTable(10, 13, dv2 / (2.0 * a_max * 0.999)), VehicleOnly())
                  .feasible());
  const FeasibilityReport outside =
      CheckFeasibility(StraightTable(10, 13, dv2 / (2.0 * a_max * 1.001)), VehicleOnly());
  const Finding* f = Find(outside, FindingKind::kDriveForce);
  ASSERT_NE(f, nullptr) << outside.ToString();
  EXPECT_NEAR(f->limit, limit_13, 1e-9);
  EXPECT_NE(f->message.find("at 13.000 m/s"), std::string::npos) << f->message;
}

TEST(FeasibilityVehicleTest, ZeroToNinetyWithinTwoMetres) {
  // a = 90²/(2·2) = 2025 m/s²
  const FeasibilityReport r = CheckFeasibility(StraightTable(0, 90, 2), VehicleOnly());
  EXPECT_FALSE(r.feasible());
  const Finding* drive = Find(r, FindingKind::kDriveForce);
  ASSERT_NE(drive, nullptr) << r.ToString();
  EXPECT_NE(drive->message.find("longitudinal acceleration 2025.000 m/s^2"), std::string::npos)
      << drive->message;
  const Finding* top = Find(r, FindingKind::kTopSpeed);
  ASSERT_NE(top, nullptr) << r.ToString();
  EXPECT_NEAR(top->value, 90.0 / kRe, 1e-9);  // at the goal
  EXPECT_NEAR(top->s, 2.0, 1e-12);
  // 2025 m/s² at 0.2536 m unloads the front wheels: m·a·h/l = 1.5e5 N against 723 N each
  const Finding* lift = Find(r, FindingKind::kWheelLift);
  ASSERT_NE(lift, nullptr) << r.ToString();
  EXPECT_LT(lift->value, 0.0);
  EXPECT_NE(lift->message.find("wheel f"), std::string::npos) << lift->message;
}

TEST(FeasibilityVehicleTest, StraightBrakingIsLimitedByTheTyresPeakFriction) {
  // all four tyres alike: |a| ≤ μx·g = 1.09·9.80665 m/s² (the brakes give 10.3 kN, far more)
  const double a_max = 1.09 * 9.80665;
  const double dv2 = 100.0 - 1.0;  // 10 → 1 m/s
  const FeasibilityReport inside =
      CheckFeasibility(StraightTable(10, 1, dv2 / (2.0 * a_max * 0.999)), VehicleOnly());
  EXPECT_TRUE(inside.feasible()) << inside.ToString();
  EXPECT_NEAR(inside.peak_friction_use, 0.999, 1e-9);
  // the most at 10 m/s, 47.1 rad/s, where each motor regenerates at most 800 W / 47.1 rad/s
  EXPECT_NEAR(inside.peak_brake_use,
              (kEffectiveMass * a_max * 0.999 - kRolling) /
                  (4.0 * (400.0 + 800.0 / (10.0 / kRe) * 7.0 / 0.95) / kRe),
              1e-9);
  const FeasibilityReport outside =
      CheckFeasibility(StraightTable(10, 1, dv2 / (2.0 * a_max * 1.001)), VehicleOnly());
  const Finding* f = Find(outside, FindingKind::kFriction);
  ASSERT_NE(f, nullptr) << outside.ToString();
  EXPECT_NEAR(f->value, 1.001, 1e-9);
  EXPECT_EQ(Find(outside, FindingKind::kBrakeForce), nullptr);
  // half the road friction doubles the share used
  FeasibilityOptions wet = VehicleOnly();
  wet.vehicle.road_mu = 0.5;
  EXPECT_NEAR(
      CheckFeasibility(StraightTable(10, 1, dv2 / (2.0 * a_max * 0.999)), wet).peak_friction_use,
      2.0 * 0.999, 1e-9);
}

TEST(FeasibilityVehicleTest, BrakingForceOfTheBrakesAndTheRegeneratingMotors) {
  // on ice-free but brake-weak terms: 10 N m brakes, no regeneration, a road of μ = 3
  FeasibilityOptions o = VehicleOnly();
  o.vehicle.brake_torque = 10.0;
  o.vehicle.regenerative = false;
  o.vehicle.road_mu = 3.0;
  const double limit = 4.0 * 10.0 / kRe;
  const double a_max = (limit + kRolling) / kEffectiveMass;
  const double dv2 = 25.0 - 1.0;  // 5 → 1 m/s
  EXPECT_TRUE(CheckFeasibility(StraightTable(5, 1, dv2 / (2.0 * a_max * 0.999)), o).feasible());
  const FeasibilityReport outside = CheckFeasibility(StraightTable(5, 1, dv2 / (2.0 * a_max * 1.001)), o);
  const Finding* f = Find(outside, FindingKind::kBrakeForce);
  ASSERT_NE(f, nullptr) << outside.ToString();
  EXPECT_NEAR(f->limit, limit, 1e-9);
  EXPECT_NE(f->message.find("the motors do not regenerate"), std::string::npos) << f->message;
  // regenerating, the motors add 20 N m·7/0.95 at each wheel
  o.vehicle.regenerative = true;
  const FeasibilityReport regen = CheckFeasibility(StraightTable(5, 1, dv2 / (2.0 * a_max * 1.001)), o);
  EXPECT_TRUE(regen.feasible()) << regen.ToString();
  EXPECT_NEAR(regen.peak_brake_use,
              (kEffectiveMass * a_max * 1.001 - kRolling) /
                  (4.0 * (10.0 + 20.0 * 7.0 / 0.95) / kRe),
              1e-9);
}

TEST(FeasibilityVehicleTest, RearWheelsLiftWhenTheLoadTransferExceedsTheirStaticLoad) {
  // braking: the rear axle carries m·(g·x_front − h·|a|)/l, zero at |a| = g·0.5021/0.2536
  FeasibilityOptions o = VehicleOnly();
  o.vehicle.road_mu = 3.0;  // friction aside
  const double a_lift = 9.80665 * 0.5021 / 0.2536;
  const double dv2 = 100.0 - 1.0;
  const FeasibilityReport inside = CheckFeasibility(StraightTable(10, 1, dv2 / (2.0 * a_lift * 0.999)), o);
  EXPECT_TRUE(inside.feasible()) << inside.ToString();
  EXPECT_NEAR(inside.min_wheel_load, 296.09 * 9.80665 * 0.5021 * 0.001 / 2.0, 1e-6);
  const FeasibilityReport outside = CheckFeasibility(StraightTable(10, 1, dv2 / (2.0 * a_lift * 1.001)), o);
  const Finding* f = Find(outside, FindingKind::kWheelLift);
  ASSERT_NE(f, nullptr) << outside.ToString();
  EXPECT_NEAR(f->value, -296.09 * 9.80665 * 0.5021 * 0.001 / 2.0, 1e-6);
  EXPECT_TRUE(f->wheel == 2 || f->wheel == 3) << f->wheel;  // rl or rr
}

TEST(FeasibilityVehicleTest, LateralFrictionOnAnArcIsTheTyresPeakAcross) {
  // robot mode at a constant speed on an arc: the body does not turn (β̇ = v·κ), every wheel
  // rolls along the path and carries its share of m·v²/R across it: v²/R ≤ μy·g
  const double radius = 10.0;
  const double v_max = std::sqrt(0.94002 * 9.80665 * radius);
  for (double scale : {0.999, 1.001}) {
    const double v = v_max * std::sqrt(scale);
    TrajectorySpec spec = Pieces({Arc(60, radius, v)}, v);
    spec.body_mode = BodyMode::kRobot;
    const FeasibilityReport r = CheckFeasibility(BuildReference(spec), VehicleOnly());
    EXPECT_NEAR(r.peak_friction_use, scale, 1e-9);
    EXPECT_EQ(r.feasible(), scale < 1.0) << r.ToString();
  }
}

TEST(FeasibilityVehicleTest, CombinedFrictionOnABrakingArc) {
  // braking on an arc with a round friction limit (μx = μy = 1): the share of every wheel is
  // m·(a, v²κ)·Fz_i/(m·g), so the use is hypot(a, v²/R)/g whatever the wheel's direction; the
  // worst row is the first (the highest speed, the same deceleration throughout)
  const double radius = 10.0;
  FeasibilityOptions o = VehicleOnly();
  o.vehicle.tyre_friction_x = 1.0;
  o.vehicle.tyre_friction_y = 1.0;
  for (double v0 : {9.5, 8.0}) {  // use 1.12 and 0.76
    const ReferenceTable table = BuildReference(Pieces({Arc(30, radius, 5.0)}, v0));
    const FeasibilityReport r = CheckFeasibility(table, o);
    const ReferenceRow& first = RowAt(table, 0.0);
    const double a_n = first.v * first.v / radius;
    const double use = std::hypot(first.a, a_n) / 9.80665;
    EXPECT_NEAR(r.peak_friction_use, use, 1e-9) << "v0 " << v0;
    // each alone is within the limit
    EXPECT_LT(std::abs(first.a), 9.80665);
    EXPECT_LT(a_n, 9.80665);
    const Finding* f = Find(r, FindingKind::kFriction);
    ASSERT_EQ(f != nullptr, use > 1.0) << r.ToString();
    if (f != nullptr) {
      EXPECT_NEAR(f->value, use, 1e-9);
      EXPECT_EQ(f->time, 0.0);
    }
  }
}

TEST(FeasibilityVehicleTest, FrictionIsReadAtEachContactPoint) {
  // a μ-split road: μ = 0.5 on the right (y < 0); braking at 0.6 g exceeds only the right wheels
  FeasibilityOptions o = VehicleOnly();
  o.vehicle.road_mu_at = [](double, double y) { return y < 0.0 ? 0.5 : 1.0; };
  const double a = 0.6 * 9.80665;
  const FeasibilityReport r = CheckFeasibility(StraightTable(10, 1, 99.0 / (2.0 * a)), o);
  const Finding* f = Find(r, FindingKind::kFriction);
  ASSERT_NE(f, nullptr) << r.ToString();
  EXPECT_NEAR(f->value, 0.6 / (0.5 * 1.09), 1e-9);
  EXPECT_TRUE(f->wheel == 1 || f->wheel == 3) << f->wheel;  // fr or rr
  EXPECT_NE(f->message.find("road mu 0.500"), std::string::npos) << f->message;
}

TEST(FeasibilityVehicleTest, InvalidVehicleIsRejectedWithTheField) {
  FeasibilityOptions o;
  o.vehicle.mass = -1.0;
  o.vehicle.gear_efficiency = 1.5;
  try {
    (void)CheckFeasibility(StraightTable(1, 1, 10), o);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("vehicle.mass: found -1, expected > 0 [kg]"), std::string::npos) << what;
    EXPECT_NE(what.find("vehicle.gear_efficiency: found 1.5, expected in (0, 1]"),
              std::string::npos)
        << what;
  }
  // switched off, the vehicle is not looked at
  o.check_vehicle = false;
  EXPECT_TRUE(CheckFeasibility(StraightTable(1, 1, 10), o).feasible());
}

}  // namespace omnisteer
