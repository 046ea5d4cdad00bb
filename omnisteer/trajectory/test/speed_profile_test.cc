#include "omnisteer/trajectory/speed_profile.h"

#include <gtest/gtest.h>

#include <cmath>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/trajectory/generators.h"
#include "omnisteer/trajectory/reference_builder.h"

namespace omnisteer {
namespace {

PieceSpec StraightOf(double length, double v) {
  PieceSpec p;
  p.kind = PieceSpecKind::kLine;
  p.length = length;
  p.speed = v;
  return p;
}

PieceSpec ArcOf(double length, double radius, double v) {
  PieceSpec p;
  p.kind = PieceSpecKind::kArc;
  p.length = length;
  p.has_curvature = true;
  p.curvature = 1.0 / radius;
  p.speed = v;
  return p;
}

TrajectorySpec PathOf(std::vector<PieceSpec> pieces, double v0) {
  TrajectorySpec spec;
  spec.form = TrajectoryForm::kPieces;
  spec.start.speed = v0;
  spec.pieces = std::move(pieces);
  spec.body_mode = BodyMode::kCar;
  return spec;
}

// a vehicle whose limits have closed forms: no resistance, no spin inertia, no load transfer,
// constant motor torque up to a high top speed, no regeneration
SpeedProfileOptions PlainVehicle() {
  SpeedProfileOptions o;
  VehicleLimits& v = o.limits.vehicle;
  v.mass = 200.0;
  v.cog_height = 0.0;
  v.gravity = 9.81;
  v.wheel_radius = 0.25;
  v.spin_inertia = 0.0;
  v.motor_peak_torque = 10.0;
  v.gear_ratio = 5.0;
  v.gear_efficiency = 1.0;
  v.base_wheel_speed = 400.0;
  v.max_wheel_speed = 400.0;  // 100 m/s
  v.regenerative = false;
  v.brake_torque = 1000.0;
  v.rolling_resistance_arm = 0.0;
  v.air_drag_area = 0.0;
  v.tyre_friction_x = 1.0;
  v.tyre_friction_y = 1.0;
  v.road_mu = 0.8;
  o.limits.lateral_acceleration_limit = 4.0;
  o.reserve = 0.0;
  o.grid_step = 0.05;
  return o;
}

// 4 motors x 10 N m x gear 5 / 0.25 m / 200 kg
constexpr double kMotorAcceleration = 4.0 * 10.0 * 5.0 / 0.25 / 200.0;  // 4 m/s²
// μ·g: the tyres' limit along the path (the brakes give 4 x 1000 / 0.25 / 200 = 80 m/s²)
constexpr double kFrictionDeceleration = 0.8 * 9.81;

TEST(SpeedProfileTest, AStraightIsTheMotorLimitedRunUpAndTheFrictionLimitedStop) {
  const double length = 100.0;
  const TrajectorySpec spec = PathOf({StraightOf(50.0, 40.0), StraightOf(50.0, 0.0)}, 0.0);
  const SpeedProfile profile = FastestSpeedProfile(spec, PlainVehicle());
  ASSERT_GT(profile.samples.size(), 1000u);
  // the two parabolas meet where 2·a_m·s = 2·a_b·(L − s)
  const double s_meet = length * kFrictionDeceleration / (kMotorAcceleration + kFrictionDeceleration);
  for (const SpeedProfileSample& q : profile.samples) {
    const double run_up = std::sqrt(2.0 * kMotorAcceleration * q.s);
    const double stop = std::sqrt(2.0 * kFrictionDeceleration * std::max(0.0, length - q.s));
    ASSERT_NEAR(q.v, std::min(run_up, stop), 1e-9 * (1.0 + q.v)) << "s = " << q.s;
    if (q.s > 1.0 && q.s < s_meet - 1.0) {
      EXPECT_EQ(q.limit, SpeedLimit::kMotor) << "s = " << q.s;
      EXPECT_NEAR(q.a, kMotorAcceleration, 1e-9);
    }
    if (q.s > s_meet + 1.0 && q.s < length - 1.0) {
      EXPECT_EQ(q.limit, SpeedLimit::kFriction) << "s = " << q.s;
      EXPECT_NEAR(q.a, -kFrictionDeceleration, 1e-9);
    }
  }
  // time: √(2·s/a) up and down
  const double t = std::sqrt(2.0 * s_meet / kMotorAcceleration) +
                   std::sqrt(2.0 * (length - s_meet) / kFrictionDeceleration);
  EXPECT_NEAR(profile.duration(), t, 1e-3 * t);
}

TEST(SpeedProfileTest, AnArcAtTheLateralLimitIsDrivenAtTheRootOfAR) {
  const double radius = 20.0;
  const TrajectorySpec spec =
      PathOf({StraightOf(60.0, 50.0), ArcOf(60.0, radius, 50.0), StraightOf(60.0, 0.0)}, 0.0);
  SpeedProfileOptions options = PlainVehicle();
  options.limits.vehicle.road_mu = 5.0;  // the tyres are not the limit here
  const SpeedProfile profile = FastestSpeedProfile(spec, options);
  const double v_arc = std::sqrt(4.0 * radius);
  int on_arc = 0;
  for (const SpeedProfileSample& q : profile.samples) {
    if (q.s <= 60.0 || q.s >= 120.0) continue;
    ++on_arc;
    EXPECT_NEAR(q.v, v_arc, 1e-9) << "s = " << q.s;
    EXPECT_EQ(q.limit, SpeedLimit::kLateral);
  }
  EXPECT_GT(on_arc, 1000);
}

TEST(SpeedProfileTest, ACornerIsBrakedForWhereAHandCalculationPuts) {
  // 40 m/s asked on the straight; the arc of 25 m at 4 m/s² allows 10 m/s. The brakes alone:
  // 4 x 100 N m / 0.25 m / 200 kg = 8 m/s², so braking starts (40² − 10²)/(2·8) = 93.75 m before
  // the arc, at s = 150 − 93.75 = 56.25 m.
  const TrajectorySpec spec = PathOf({StraightOf(150.0, 40.0), ArcOf(30.0, 25.0, 40.0)}, 40.0);
  SpeedProfileOptions options = PlainVehicle();
  options.limits.vehicle.brake_torque = 100.0;
  options.limits.vehicle.road_mu = 5.0;
  const SpeedProfile profile = FastestSpeedProfile(spec, options);
  const double braking_point = 150.0 - (40.0 * 40.0 - 10.0 * 10.0) / (2.0 * 8.0);
  double last_at_speed = 0.0;
  for (const SpeedProfileSample& q : profile.samples) {
    if (q.v >= 40.0 - 1e-9) last_at_speed = q.s;
    if (q.s > braking_point + 0.1 && q.s < 150.0 - 0.1) {
      EXPECT_EQ(q.limit, SpeedLimit::kBrake);
      EXPECT_NEAR(q.v, std::sqrt(100.0 + 2.0 * 8.0 * (150.0 - q.s)), 1e-9);
    }
  }
  EXPECT_NEAR(last_at_speed, braking_point, options.grid_step);
  // the goal's 40 m/s is a cap like the others: the arc allows 10 m/s up to the goal
  EXPECT_NEAR(profile.samples.back().v, 10.0, 1e-9);
}

TEST(SpeedProfileTest, TheUserPointsSpeedsAreCapsAndTheEndsAreKept) {
  // 0 → 8 m/s at 50 m → 0 at 100 m: the cap of both segments is 8 m/s
  const TrajectorySpec spec = PathOf({StraightOf(50.0, 8.0), StraightOf(50.0, 0.0)}, 0.0);
  const SpeedProfile profile = FastestSpeedProfile(spec, PlainVehicle());
  double peak = 0.0;
  for (const SpeedProfileSample& q : profile.samples) peak = std::max(peak, q.v);
  EXPECT_DOUBLE_EQ(peak, 8.0);
  EXPECT_EQ(profile.samples.front().v, 0.0);
  EXPECT_EQ(profile.samples.back().v, 0.0);
  ASSERT_EQ(profile.user_samples.size(), 3u);
  EXPECT_DOUBLE_EQ(profile.samples[profile.user_samples[1]].s, 50.0);
  // faster than the given speeds (linear in time: 0 → 8 → 0 over 100 m takes 25 s)
  EXPECT_LT(profile.duration(), 25.0 * 0.6);
}

TEST(SpeedProfileTest, TheTableOfTheProfileRunsOnItsSpeeds) {
  const TrajectorySpec spec = PathOf({StraightOf(30.0, 20.0), ArcOf(40.0, 15.0, 20.0), StraightOf(30.0, 0.0)}, 0.0);
  const SpeedProfile profile = FastestSpeedProfile(spec, PlainVehicle());
  const ReferenceTable table = BuildReference(spec, profile);
  EXPECT_NEAR(table.duration(), profile.duration(), 1e-9);
  EXPECT_NEAR(table.length(), 100.0, 1e-9);
  ASSERT_EQ(table.user_point_count(), 4u);
  // every row: its speed is the profile's at its arc length, and v·Δt = Δs between rows
  std::size_t j = 0;
  const std::vector<SpeedProfileSample>& p = profile.samples;
  for (std::size_t k = 0; k + 1 < table.size(); ++k) {
    const ReferenceRow& r = table.rows()[k];
    if (r.padding) continue;
    while (j + 2 < p.size() && p[j + 1].s <= r.s) ++j;
    const double v2 = p[j].v * p[j].v + 2.0 * p[j].a * (r.s - p[j].s);
    ASSERT_NEAR(r.v, std::sqrt(std::max(0.0, v2)), 1e-6) << "row " << k;
  }
}

// the fastest table passes the feasibility report of its limits, by construction
void ExpectFeasible(const TrajectorySpec& spec, const SpeedProfileOptions& options,
                    const char* name) {
  const SpeedProfile profile = FastestSpeedProfile(spec, options);
  TrajectorySpec at_step = spec;
  const ReferenceTable table = BuildReference(at_step, profile);
  const FeasibilityReport report = CheckFeasibility(table, options.limits);
  EXPECT_TRUE(report.feasible()) << name << ":\n" << report.ToString();
  // and no limit is used beyond what the profile allows
  EXPECT_LE(report.peak_lateral_acceleration, options.limits.lateral_acceleration_limit * (1 + 1e-9))
      << name;
  EXPECT_LE(report.peak_drive_use, 1.0 - options.reserve + 0.01) << name;
  EXPECT_LE(report.peak_brake_use, 1.0 - options.reserve + 0.01) << name;
  EXPECT_LE(report.peak_friction_use, 1.0 - options.reserve + 0.01) << name;
  EXPECT_LE(report.max_steering_rate, options.limits.max_steering_rate) << name;
  for (const SpeedProfileSample& q : profile.samples) {
    ASSERT_LE(q.v, q.v_max + 1e-12) << name << " at s = " << q.s;
  }
}

TEST(SpeedProfileTest, TheFastestTableOfEveryGeneratorPassesTheFeasibilityReport) {
  // the thesis robot (the options' defaults) on the generators' paths, asked far too fast
  SpeedProfileOptions robot;
  robot.limits.lateral_acceleration_limit = 0.5 * kGravity;
  for (BodyMode mode : {BodyMode::kCar, BodyMode::kRobot}) {
    const char* m = mode == BodyMode::kCar ? "car" : "robot";
    ClothoidHalfCircleSpec clothoid;
    clothoid.mode = mode;
    clothoid.speed = 20.0;
    TrajectorySpec spec = GenerateClothoidHalfCircle(clothoid);
    spec.time_step = 0.005;
    ExpectFeasible(spec, robot, (std::string("clothoid ") + m).c_str());
    SCurveSpec s_curve;
    s_curve.mode = mode;
    s_curve.speed = 20.0;
    spec = GenerateSCurve(s_curve);
    spec.time_step = 0.005;
    ExpectFeasible(spec, robot, (std::string("s-curve ") + m).c_str());
    Iso3888Spec iso;
    iso.mode = mode;
    iso.speed = 20.0;
    iso.start_speed = 10.0;
    spec = GenerateIso3888(iso);
    spec.time_step = 0.005;
    ExpectFeasible(spec, robot, (std::string("iso3888-2 ") + m).c_str());
  }
  // a μ of 0.3 and a turn of the body on the way: friction binds
  SpeedProfileOptions slippery = robot;
  slippery.limits.vehicle.road_mu = 0.3;
  SCurveSpec s_curve;
  s_curve.speed = 20.0;
  TrajectorySpec spec = GenerateSCurve(s_curve);
  ExpectFeasible(spec, slippery, "s-curve on mu 0.3");
}

TEST(SpeedProfileTest, BadOptionsAreReportedByName) {
  const TrajectorySpec spec = PathOf({StraightOf(50.0, 8.0), StraightOf(50.0, 0.0)}, 0.0);
  SpeedProfileOptions options;
  options.grid_step = 0.0;
  options.reserve = 1.0;
  try {
    (void)FastestSpeedProfile(spec, options);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("speed_profile.grid_step: found 0"), std::string::npos) << what;
    EXPECT_NE(what.find("speed_profile.reserve: found 1"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace omnisteer
