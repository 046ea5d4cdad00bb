// The cone check of the ISO 3888-2 track (closed_loop.h) on hand-built tracks and poses; the
// vehicle as the controller's layout and the feasibility check see it.

#include "omnisteer/sim/closed_loop.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "omnisteer/core/units.h"
#include "omnisteer/scenario/vehicle_file.h"

namespace omnisteer::sim {
namespace {

// one lane from x = 0 to 10 between y = −1 and y = +1, cones every 2.5 m on both lines
Iso3888Track OneLane() {
  Iso3888Track t;
  t.lanes.push_back(LaneBoundary{0.0, 10.0, 1.0, -1.0});
  for (double y : {-1.0, 1.0}) {
    for (double x = 0.0; x <= 10.0 + 1e-9; x += 2.5) t.cones.push_back(Cone{x, y});
  }
  return t;
}

// a 1.4 m × 1.0 m footprint centred on the CoG
constexpr Footprint kBox{0.7, -0.7, 0.5, -0.5};

TEST(IsWholeMultipleTest, CountsInPlantTicksWithinRounding) {
  EXPECT_TRUE(IsWholeMultiple(0.005, 0.001));
  EXPECT_TRUE(IsWholeMultiple(0.001, 0.001));
  EXPECT_TRUE(IsWholeMultiple(0.3, 0.1));  // 2.9999999999999996 ticks in doubles
  EXPECT_FALSE(IsWholeMultiple(0.0033, 0.001));
  EXPECT_FALSE(IsWholeMultiple(0.0005, 0.001));  // less than one tick
  EXPECT_FALSE(IsWholeMultiple(0.0, 0.001));
  EXPECT_FALSE(IsWholeMultiple(0.005, 0.0));
  EXPECT_FALSE(IsWholeMultiple(std::nan(""), 0.001));
}

TEST(VehicleLayoutTest, TakesTheWheelsAndTheirStopsAndKeepsTheRest) {
  plant::VehicleParams vehicle;
  vehicle.wheels.resize(3);
  const char* names[] = {"a", "b", "c"};
  for (std::size_t i = 0; i < 3; ++i) {
    vehicle.wheels[i].name = names[i];
    vehicle.wheels[i].position_B = Vector2(0.5 * static_cast<double>(i), -0.25);
    vehicle.wheels[i].min_steer_angle = DegToRad(-90.0 - static_cast<double>(i));
    vehicle.wheels[i].max_steer_angle = DegToRad(80.0 + static_cast<double>(i));
  }
  WheelLayout base = ThesisRobotLayout();  // four wheels, to be replaced
  base.wheel_radius = 0.3;
  base.hold_speed = 0.01;
  const WheelLayout layout = VehicleLayout(vehicle, base);
  ASSERT_EQ(layout.positions_B.size(), 3u);
  ASSERT_EQ(layout.names.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(layout.names[i], names[i]);
    EXPECT_EQ(layout.positions_B[i], vehicle.wheels[i].position_B);
  }
  EXPECT_EQ(layout.min_steer_angle, DegToRad(-90.0));  // the first wheel's range
  EXPECT_EQ(layout.max_steer_angle, DegToRad(80.0));
  EXPECT_EQ(layout.wheel_radius, 0.3);
  EXPECT_EQ(layout.hold_speed, 0.01);
}

TEST(VehicleLimitsOfTest, TheThesisRobotIsTheDefaultOfTheFeasibilityCheck) {
  // VehicleLimits' defaults are literals (the trajectory library knows no plant): they must be
  // what the plant makes of the thesis robot on the shipped tyre
  const plant::VehicleModel robot = plant::ThesisRobotModel(LoadScenarioTyre("", "."));
  const VehicleLimits made =
      VehicleLimitsOf(robot, std::make_shared<const plant::Road>(plant::RoadSpec{}));
  const VehicleLimits defaults;
  EXPECT_EQ(made.mass, defaults.mass);
  EXPECT_EQ(made.cog_height, defaults.cog_height);
  EXPECT_EQ(made.gravity, defaults.gravity);
  EXPECT_NEAR(made.wheel_radius, defaults.wheel_radius, 1e-15);
  EXPECT_NEAR(made.spin_inertia, defaults.spin_inertia, 1e-12);
  EXPECT_EQ(made.motor_peak_torque, defaults.motor_peak_torque);
  EXPECT_EQ(made.gear_ratio, defaults.gear_ratio);
  EXPECT_EQ(made.gear_efficiency, defaults.gear_efficiency);
  EXPECT_EQ(made.base_wheel_speed, defaults.base_wheel_speed);
  EXPECT_EQ(made.max_wheel_speed, defaults.max_wheel_speed);
  EXPECT_EQ(made.regenerative, defaults.regenerative);
  EXPECT_EQ(made.brake_torque, defaults.brake_torque);
  EXPECT_NEAR(made.rolling_resistance_arm, defaults.rolling_resistance_arm, 1e-15);
  EXPECT_EQ(made.air_drag_area, defaults.air_drag_area);
  EXPECT_EQ(made.air_density, defaults.air_density);
  EXPECT_EQ(made.tyre_friction_x, defaults.tyre_friction_x);
  EXPECT_EQ(made.tyre_friction_y, defaults.tyre_friction_y);
  EXPECT_EQ(made.road_mu, 1.0);
  EXPECT_FALSE(made.road_mu_at);  // a uniform road: one μ
  // the motor curve is the plant's
  for (double w : {0.0, 20.0, 40.0, 40.5, 55.0, 66.0, 66.1, 100.0, -50.0}) {
    EXPECT_EQ(MotorTorqueAt(made, w), plant::MotorTorqueLimit(robot.params().motor, w)) << w;
  }
}

TEST(VehicleLimitsOfTest, TakesTheScenariosVehicleAndReadsAMuSplitAtTheWheels) {
  plant::VehicleParams v = plant::ThesisRobotParams(LoadScenarioTyre("", "."));
  v.mass = 150.0;
  v.motor.peak_torque = 30.0;
  v.motor.regenerative = false;
  v.motor.rotor_inertia = 0.001;
  v.brake.max_torque = 100.0;
  v.air_drag_area = 0.4;
  plant::RoadSpec road;
  road.friction.split = true;
  road.friction.mu_left = 1.0;
  road.friction.mu_right = 0.5;
  const VehicleLimits limits =
      VehicleLimitsOf(plant::VehicleModel(v), std::make_shared<const plant::Road>(road));
  EXPECT_EQ(limits.mass, 150.0);
  EXPECT_EQ(limits.motor_peak_torque, 30.0);
  EXPECT_FALSE(limits.regenerative);
  EXPECT_NEAR(limits.spin_inertia, 4.0 * (1.3154 + 49.0 * 0.001), 1e-12);
  EXPECT_EQ(limits.brake_torque, 100.0);
  EXPECT_EQ(limits.air_drag_area, 0.4);
  ASSERT_TRUE(limits.road_mu_at);
  EXPECT_EQ(limits.road_mu_at(3.0, 1.0), 1.0);
  EXPECT_EQ(limits.road_mu_at(3.0, -1.0), 0.5);
}

TEST(ConeCheckTest, WindowsAreHalfTheSpacingClippedToTheLane) {
  const std::vector<ConeWindow> w = MakeConeWindows(OneLane());
  ASSERT_EQ(w.size(), 10u);
  EXPECT_TRUE(w[0].on_lane);
  EXPECT_FALSE(w[0].left);            // y = −1 is the right line
  EXPECT_DOUBLE_EQ(w[0].x_min, 0.0);  // clipped at the lane's start
  EXPECT_DOUBLE_EQ(w[0].x_max, 1.25);
  EXPECT_DOUBLE_EQ(w[2].x_min, 3.75);
  EXPECT_DOUBLE_EQ(w[2].x_max, 6.25);
  EXPECT_TRUE(w[7].left);
}

TEST(ConeCheckTest, SortedWindowsAscendInXAndKeepTheirCones) {
  Iso3888Track track = OneLane();
  track.cones.push_back(Cone{5.0, 3.0});  // on no lane line: left out
  const std::vector<ConeWindow> w = MakeConeWindows(track);
  const SortedConeWindows sorted = SortConeWindows(w);
  ASSERT_EQ(sorted.windows.size(), 10u);
  ASSERT_EQ(sorted.cone.size(), 10u);
  double widest = 0.0;
  for (std::size_t k = 0; k < sorted.windows.size(); ++k) {
    const ConeWindow& original = w[sorted.cone[k]];
    EXPECT_EQ(sorted.windows[k].x_min, original.x_min);
    EXPECT_EQ(sorted.windows[k].y, original.y);
    if (k > 0) {
      EXPECT_LE(sorted.windows[k - 1].x_min, sorted.windows[k].x_min);
    }
    widest = std::max(widest, original.x_max - original.x_min);
  }
  EXPECT_DOUBLE_EQ(sorted.max_width, 2.5);
  EXPECT_EQ(sorted.max_width, widest);
}

TEST(ConeCheckTest, CentredInTheLaneHitsNothing) {
  const SortedConeWindows w = SortConeWindows(MakeConeWindows(OneLane()));
  std::vector<char> hit(OneLane().cones.size(), 0);
  for (double x = 0.0; x <= 10.0; x += 0.1) {
    EXPECT_EQ(CountConesHit(w, kBox, Pose2{x, 0.0, 0.0}, &hit), 0) << x;
  }
}

TEST(ConeCheckTest, ReachingAcrossALineHitsTheConesOfItsWindowOnly) {
  const SortedConeWindows w = SortConeWindows(MakeConeWindows(OneLane()));
  std::vector<char> hit(OneLane().cones.size(), 0);
  // at y = 0.6 the left edge is at 1.1 > 1: across the left line, x from 4.3 to 5.7, which
  // overlaps the window of the cone at x = 5 ([3.75, 6.25]) only
  EXPECT_EQ(CountConesHit(w, kBox, Pose2{5.0, 0.6, 0.0}, &hit), 1);
  EXPECT_EQ(hit[5 + 2], 1);  // the left line's cones are 5..9; x = 5 is index 7
  // the same pose again: nothing newly hit
  EXPECT_EQ(CountConesHit(w, kBox, Pose2{5.0, 0.6, 0.0}, &hit), 0);
  // touching exactly (edge at y = 1) does not count; 1 mm more does
  std::vector<char> fresh(hit.size(), 0);
  EXPECT_EQ(CountConesHit(w, kBox, Pose2{1.0, 0.5, 0.0}, &fresh), 0);
  // x from 0.3 to 1.7 overlaps the windows of the cones at 0 ([0, 1.25]) and 2.5 ([1.25, 3.75])
  EXPECT_EQ(CountConesHit(w, kBox, Pose2{1.0, 0.501, 0.0}, &fresh), 2);
}

TEST(ConeCheckTest, AYawedBodyReachesFartherWithItsCorner) {
  const SortedConeWindows w = SortConeWindows(MakeConeWindows(OneLane()));
  std::vector<char> hit(OneLane().cones.size(), 0);
  // centred at y = 0: straight the edge is at 0.5; yawed by 45° the corner reaches
  // (0.7 + 0.5)/√2 = 0.849 < 1 (no hit); at y = 0.2 it reaches 1.049 > 1
  EXPECT_EQ(CountConesHit(w, kBox, Pose2{5.0, 0.0, kPi / 4.0}, &hit), 0);
  EXPECT_GE(CountConesHit(w, kBox, Pose2{5.0, 0.2, kPi / 4.0}, &hit), 1);
  EXPECT_EQ(hit[7], 1);
  // within the circumcircle (radius 0.860) of the line but 0.5 mm short of it with the corner,
  // then 0.5 mm across
  std::vector<char> fresh(hit.size(), 0);
  const double corner = 1.2 / std::sqrt(2.0);
  EXPECT_EQ(CountConesHit(w, kBox, Pose2{5.0, 1.0 - corner - 5e-4, kPi / 4.0}, &fresh), 0);
  EXPECT_EQ(CountConesHit(w, kBox, Pose2{5.0, 1.0 - corner + 5e-4, kPi / 4.0}, &fresh), 1);
}

}  // namespace
}  // namespace omnisteer::sim
