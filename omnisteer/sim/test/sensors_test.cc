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
  const motion_control::RobotMeasurement m = Measure({}, Output(1.0), 0.25, &state);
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
    const motion_control::RobotMeasurement ma = Measure(params, Output(0.0), 0.0, &a);
    const motion_control::RobotMeasurement mb = Measure(params, Output(0.0), 0.0, &b);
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
    const motion_control::RobotMeasurement m = Measure(params, Output(k), 0.005 * k, &state);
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

// Sensor faults (faults.h): a frozen channel delivers the value it delivered last, a pose
// dropout the last pose, velocity and stamp; the other channels, and the noise of every
// channel, run on as without the fault.
TEST(SensorsTest, AFrozenChannelAndAPoseDropoutHoldTheLastDeliveredValue) {
  SensorParams params;
  params.steer_angle.noise = 0.01;
  SensorState plain, faulted;
  SensorFaults none;
  (void)Measure(params, Output(1.0), 0.0, &plain);
  (void)Measure(params, Output(1.0), 0.0, &faulted, &none);
  plant::VehicleOutput moved = Output(2.0);
  for (int i = 0; i < 4; ++i) {
    moved.wheels[i].steer_angle += 0.5;
    moved.wheels[i].spin_rate += 5.0;
    moved.wheels[i].steer_torque = 7.0;
    moved.wheels[i].motor_torque = 3.0;
  }
  SensorFaults faults;
  faults.steer_angle_frozen[1] = true;
  faults.wheel_speed_frozen[2] = true;
  faults.pose_dropout = true;
  const motion_control::RobotMeasurement a = Measure(params, moved, 0.005, &plain);
  const motion_control::RobotMeasurement b = Measure(params, moved, 0.005, &faulted, &faults);
  EXPECT_EQ(b.time, 0.005);
  EXPECT_EQ(a.pose_time, 0.005);
  EXPECT_EQ(b.pose_time, 0.0);  // the old stamp
  EXPECT_EQ(b.pose_W.x, 1.0);
  EXPECT_EQ(a.pose_W.x, 2.0);
  EXPECT_NE(b.steer_angle[1], a.steer_angle[1]);
  EXPECT_NEAR(b.steer_angle[1], 0.1, 0.05);  // the first sample's, with its noise
  EXPECT_EQ(b.steer_angle[0], a.steer_angle[0]);  // the same noise as without faults
  EXPECT_EQ(b.steer_angle[3], a.steer_angle[3]);
  EXPECT_EQ(b.wheel_speed[2], 12.0);
  EXPECT_EQ(a.wheel_speed[2], 17.0);
  EXPECT_EQ(b.wheel_speed[1], 16.0);
  // the motors' reported torques are not faulted by a sensor fault
  EXPECT_EQ(b.steer_effort[1], 7.0);
  EXPECT_EQ(b.drive_effort[2], 3.0);
  // once the fault is over, the channels follow the plant again
  const motion_control::RobotMeasurement c = Measure(params, moved, 0.01, &faulted, &none);
  EXPECT_EQ(c.wheel_speed[2], 17.0);
  EXPECT_EQ(c.pose_W.x, 2.0);
  EXPECT_EQ(c.pose_time, 0.01);
}

}  // namespace
}  // namespace omnisteer::sim
