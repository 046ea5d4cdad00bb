#include "omnisteer/sim/open_loop.h"

#include <gtest/gtest.h>

#include <cmath>

#include "omnisteer/core/units.h"
#include "omnisteer/scenario/data_dir.h"
#include "omnisteer/scenario/vehicle_file.h"

namespace omnisteer::sim {
namespace {

const plant::VehicleParams& RobotSpec() {
  static const plant::VehicleParams robot =
      plant::ThesisRobotParams(LoadScenarioTyre("", "."));
  return robot;
}

const plant::VehicleModel& RobotModel() {
  static const plant::VehicleModel robot(RobotSpec());
  return robot;
}

TEST(ProfileTest, ClosedForms) {
  ProfileSpec step{.kind = ProfileSpec::Kind::kStep, .value = 1.0, .final_value = 3.0,
                   .start_time = 2.0};
  EXPECT_EQ(EvaluateProfile(step, 1.999).value, 1.0);
  EXPECT_EQ(EvaluateProfile(step, 2.0).value, 3.0);

  ProfileSpec ramp{.kind = ProfileSpec::Kind::kRamp, .value = 1.0, .final_value = 3.0,
                   .start_time = 2.0, .duration = 4.0};
  EXPECT_DOUBLE_EQ(EvaluateProfile(ramp, 0.0).value, 1.0);
  EXPECT_DOUBLE_EQ(EvaluateProfile(ramp, 3.0).value, 1.5);
  EXPECT_DOUBLE_EQ(EvaluateProfile(ramp, 3.0).rate, 0.5);
  EXPECT_DOUBLE_EQ(EvaluateProfile(ramp, 7.0).value, 3.0);

  // sine: value, rate and acceleration against the closed form at t = 1.5 s
  ProfileSpec sine{.kind = ProfileSpec::Kind::kSine, .value = 0.1, .start_time = 0.5,
                   .amplitude = 0.4, .period = 6.0};
  const double w = 2.0 * kPi / 6.0;
  const ProfileSample s = EvaluateProfile(sine, 1.5);
  EXPECT_NEAR(s.value, 0.1 + 0.4 * std::sin(w), 1e-12);
  EXPECT_NEAR(s.rate, 0.4 * w * std::cos(w), 1e-12);
  EXPECT_NEAR(s.acceleration, -0.4 * w * w * std::sin(w), 1e-12);
  EXPECT_DOUBLE_EQ(EvaluateProfile(sine, 0.4).value, 0.1);
}

TEST(OpenLoopTest, FrontAckermannMeetsTheAckermannConditionAndLocksTheRear) {
  plant::VehicleParams v = RobotSpec();
  OpenLoopSpec spec;
  spec.steer.layout = SteerLayout::kFrontAckermann;
  spec.steer.angle = ProfileSpec{.value = DegToRad(10.0)};
  ApplySteerLayout(spec, &v);
  EXPECT_FALSE(v.wheels[0].steer_locked);
  EXPECT_TRUE(v.wheels[2].steer_locked);
  EXPECT_TRUE(v.wheels[3].steer_locked);
  const OpenLoopParams p = MakeOpenLoopParams(spec, plant::VehicleModel(v));
  EXPECT_NEAR(p.wheelbase, 1.0, 1e-12);
  std::array<double, kMaxVehicleWheels> a{};
  SteerTargets(p, 0.0, a.data(), nullptr, nullptr);
  // turning left: the inner (left) wheel steers more; cot δo − cot δi = track/L
  EXPECT_GT(a[0], a[1]);
  EXPECT_NEAR(1.0 / std::tan(a[1]) - 1.0 / std::tan(a[0]), 1.0 / 1.0, 1e-12);
  // both wheels' normals meet on the rear-axle line at R = L/tan δ from the centre line
  const double radius = 1.0 / std::tan(DegToRad(10.0));
  EXPECT_NEAR(1.0 / std::tan(a[0]), radius - 0.5, 1e-12);
  EXPECT_EQ(a[2], 0.0);
  EXPECT_EQ(a[3], 0.0);

  // with a constant δ the map is computed once: the same numbers as computed at every step
  EXPECT_TRUE(p.wheels[0].ackermann_fixed);
  EXPECT_FALSE(p.wheels[2].ackermann_fixed);
  OpenLoopParams per_step = p;
  for (OpenLoopWheelParams& w : per_step.wheels) w.ackermann_fixed = false;
  std::array<double, kMaxVehicleWheels> rate{}, accel{}, b{}, b_rate{}, b_accel{};
  SteerTargets(p, 0.3, a.data(), rate.data(), accel.data());
  SteerTargets(per_step, 0.3, b.data(), b_rate.data(), b_accel.data());
  EXPECT_EQ(a, b);
  EXPECT_EQ(rate, b_rate);
  EXPECT_EQ(accel, b_accel);
}

TEST(OpenLoopTest, AckermannRatesAreTheDerivativesOfTheAngles) {
  const plant::VehicleModel& v = RobotModel();
  OpenLoopSpec spec;
  spec.steer.layout = SteerLayout::kFrontAckermann;
  spec.steer.angle = ProfileSpec{.kind = ProfileSpec::Kind::kSine,
                                 .amplitude = DegToRad(25.0), .period = 6.0};
  const OpenLoopParams p = MakeOpenLoopParams(spec, v);
  const double t = 0.9, h = 1e-5;
  std::array<double, kMaxVehicleWheels> a{}, r{}, acc{}, a_plus{}, a_minus{};
  SteerTargets(p, t, a.data(), r.data(), acc.data());
  SteerTargets(p, t + h, a_plus.data(), nullptr, nullptr);
  SteerTargets(p, t - h, a_minus.data(), nullptr, nullptr);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(r[i], (a_plus[i] - a_minus[i]) / (2 * h), 1e-8);
    EXPECT_NEAR(acc[i], (a_plus[i] - 2 * a[i] + a_minus[i]) / (h * h), 1e-4);
  }
}

TEST(OpenLoopTest, SteeringServoIsPdWithFeedForwardAndTorqueLimited) {
  const plant::VehicleModel& v = RobotModel();
  OpenLoopSpec spec;
  spec.steer.layout = SteerLayout::kAllWheels;
  spec.steer.angle = ProfileSpec{.value = 0.01};
  const OpenLoopParams p = MakeOpenLoopParams(spec, v);
  const double wn = 2.0 * kPi * 8.0, j = 3.2674;
  EXPECT_NEAR(p.wheels[0].steer_kp, j * wn * wn, 1e-9);
  EXPECT_NEAR(p.wheels[0].steer_kd, 2.0 * wn * j, 1e-9);
  plant::VehicleState state;
  state.wheels[0].steer_angle = 0.009;
  state.wheels[0].steer_rate = 0.001;
  OpenLoopState rig;
  const OpenLoopOutput out = StepOpenLoop(p, 0.0, state, 0.001, &rig);
  EXPECT_NEAR(out.input.steer_torque[0], j * wn * wn * 0.001 - 2.0 * wn * j * 0.001, 1e-9);
  EXPECT_FALSE(out.wheels[0].steer_saturated);
  // a large error saturates at 60 N m and reports the demand
  state.wheels[1].steer_angle = -1.0;
  const OpenLoopOutput big = StepOpenLoop(p, 0.0, state, 0.001, &rig);
  EXPECT_DOUBLE_EQ(big.input.steer_torque[1], 60.0);
  EXPECT_TRUE(big.wheels[1].steer_saturated);
  EXPECT_NEAR(big.wheels[1].steer_torque_demand, j * wn * wn * 1.01, 1e-6);
}

TEST(OpenLoopTest, SpeedServoIsLimitedByTheMotorAndDoesNotWindUp) {
  const plant::VehicleModel& v = RobotModel();
  OpenLoopSpec spec;
  DriveSpec servo;
  servo.mode = DriveMode::kSpeedServo;
  servo.speed.value = KmhToMps(50.0);
  spec.drive.assign(4, servo);
  const OpenLoopParams p = MakeOpenLoopParams(spec, v);
  plant::VehicleState state;  // at rest
  OpenLoopState rig;
  for (int k = 0; k < 1000; ++k) {
    const OpenLoopOutput out = StepOpenLoop(p, k * 0.001, state, 0.001, &rig);
    EXPECT_DOUBLE_EQ(out.input.motor_torque[0], 20.0);  // the peak torque at rest
    EXPECT_TRUE(out.wheels[0].drive_saturated);
  }
  // saturated all along: the integrator did not move
  EXPECT_EQ(rig.speed_integral[0], 0.0);
  // at the target wheel rate the output is the integral part only (zero here)
  state.wheels[0].spin_rate = KmhToMps(50.0) / p.rolling_radius;
  const OpenLoopOutput at = StepOpenLoop(p, 0.0, state, 0.001, &rig);
  EXPECT_NEAR(at.input.motor_torque[0], 0.0, 1e-12);
  EXPECT_NEAR(at.wheels[0].wheel_rate_target, state.wheels[0].spin_rate, 1e-12);
}

TEST(OpenLoopTest, KinematicSpeedTargetsFollowTheWheelsPath) {
  const plant::VehicleModel& v = RobotModel();
  OpenLoopSpec spec;
  DriveSpec servo;
  servo.mode = DriveMode::kSpeedServo;
  servo.speed.value = 10.0;
  spec.drive.assign(4, servo);
  const OpenLoopParams p = MakeOpenLoopParams(spec, v);
  plant::VehicleState state;
  state.velocity_B = Eigen::Vector3d(10.0, 0.0, 0.0);
  state.angular_velocity_B = Eigen::Vector3d(0.0, 0.0, 1.0);  // turning left at 1 rad/s
  OpenLoopState rig;
  const OpenLoopOutput out = StepOpenLoop(p, 0.0, state, 0.001, &rig);
  // straight wheels: the left track moves at v − ω·y = 9.5 m/s, the right at 10.5 m/s
  EXPECT_NEAR(out.wheels[0].wheel_rate_target * p.rolling_radius, 9.5, 1e-12);
  EXPECT_NEAR(out.wheels[1].wheel_rate_target * p.rolling_radius, 10.5, 1e-12);
}

TEST(OpenLoopTest, BadSpecsAreRejectedWithTheirKeys) {
  const plant::VehicleModel& v = RobotModel();
  OpenLoopSpec spec;
  spec.steer.layout = SteerLayout::kPerWheel;  // no angles
  spec.steer.servo.max_torque = -1.0;
  spec.drive.assign(5, DriveSpec{});
  const std::vector<std::string> problems = ValidateOpenLoopSpec(spec, v.params());
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_THROW((void)MakeOpenLoopParams(spec, v), InputError);
}

}  // namespace
}  // namespace omnisteer::sim
