// The sensor stage: exact by default, deterministic noise for a seed, quantisation, delay.

#include "omnisteer/sim/sensors.h"

#include <gtest/gtest.h>

#include <cmath>

namespace omnisteer::sim {
namespace {

plant::VehicleOutput Output(double x) {
  plant::VehicleOutput o;
  o.pose = Pose2{x, 2.0, 0.5};
  o.twist_B = Twist2{3.0, 0.5, 0.1};
  o.wheel_count = 4;
  for (int i = 0; i < 4; ++i) {
    o.wheels[i].steer_angle = 0.1 * i;
    o.wheels[i].spin_rate = 10.0 + i;
  }
  return o;
}

TEST(SensorsTest, OffByDefaultGivesThePlantValues) {
  SensorState state;
  const control::RobotMeasurement m = Measure({}, Output(1.0), 0.25, &state);
  EXPECT_EQ(m.time, 0.25);
  EXPECT_EQ(m.pose_W.x, 1.0);
  EXPECT_EQ(m.pose_W.theta, 0.5);
  // body velocity rotated by the yaw into W
  EXPECT_NEAR(m.velocity_W.x(), 3.0 * std::cos(0.5) - 0.5 * std::sin(0.5), 1e-15);
  EXPECT_NEAR(m.velocity_W.y(), 3.0 * std::sin(0.5) + 0.5 * std::cos(0.5), 1e-15);
  EXPECT_EQ(m.steer_angle[3], 0.1 * 3);
  EXPECT_EQ(m.wheel_speed[2], 12.0);
}

TEST(SensorsTest, SameSeedSameNoiseAndStatisticsMatch) {
  SensorParams params;
  params.position.noise = 0.1;
  params.seed = 42;
  SensorState a, b;
  double sum = 0.0, sum_sq = 0.0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const control::RobotMeasurement ma = Measure(params, Output(0.0), 0.0, &a);
    const control::RobotMeasurement mb = Measure(params, Output(0.0), 0.0, &b);
    ASSERT_EQ(ma.pose_W.x, mb.pose_W.x);
    sum += ma.pose_W.x;
    sum_sq += ma.pose_W.x * ma.pose_W.x;
  }
  const double mean = sum / n;
  const double sd = std::sqrt(sum_sq / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 4.0 * 0.1 / std::sqrt(n));  // 4 standard errors
  EXPECT_NEAR(sd, 0.1, 0.005);
}

TEST(SensorsTest, QuantisationRoundsToTheQuantum) {
  SensorParams params;
  params.wheel_speed.quantum = 0.5;
  SensorState state;
  plant::VehicleOutput o = Output(0.0);
  o.wheels[0].spin_rate = 10.26;
  EXPECT_EQ(Measure(params, o, 0.0, &state).wheel_speed[0], 10.5);
}

TEST(SensorsTest, DelayReturnsTheSampleFromThatManyPeriodsAgo) {
  SensorParams params;
  params.delay_periods = 3;
  SensorState state;
  for (int k = 0; k < 10; ++k) {
    const control::RobotMeasurement m = Measure(params, Output(k), 0.005 * k, &state);
    EXPECT_EQ(m.pose_W.x, std::max(0, k - 3)) << k;
    EXPECT_EQ(m.time, 0.005 * k);
  }
}

TEST(SensorsTest, ValidateRejectsNegativeNoiseAndTooLongDelay) {
  SensorParams params;
  params.yaw.noise = -1.0;
  params.delay_periods = kMaxSensorDelay + 1;
  EXPECT_EQ(Validate(params).size(), 2u);
}

}  // namespace
}  // namespace omnisteer::sim
