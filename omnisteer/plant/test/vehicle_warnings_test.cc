// The step's warning counters (VehicleState::warnings): each counts the wheel-steps whose input
// the step had to correct, and counting changes nothing of the motion.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "omnisteer/plant/road/road.h"
#include "omnisteer/plant/tyre/magic_formula_params.h"
#include "omnisteer/plant/vehicle_model.h"

namespace omnisteer::plant {
namespace {

constexpr double kDt = 1e-3;

const MagicFormulaParams& Tyre() {
  static const MagicFormulaParams tyre = LoadMagicFormulaParams("data/tyres/robot_10in.tir");
  return tyre;
}

const VehicleModel& Robot() {
  static const VehicleModel model = ThesisRobotModel(Tyre());
  return model;
}

// the motion of a state, bit for bit (the counters aside)
bool SameMotion(const VehicleState& a, const VehicleState& b) {
  if (a.position_W != b.position_W || a.velocity_B != b.velocity_B ||
      a.angular_velocity_B != b.angular_velocity_B ||
      a.orientation_WB.coeffs() != b.orientation_WB.coeffs()) {
    return false;
  }
  for (std::size_t i = 0; i < kMaxVehicleWheels; ++i) {
    const WheelState& x = a.wheels[i];
    const WheelState& y = b.wheels[i];
    if (std::memcmp(&x.steer_angle, &y.steer_angle, sizeof(double)) != 0 ||
        std::memcmp(&x.steer_rate, &y.steer_rate, sizeof(double)) != 0 ||
        std::memcmp(&x.spin_rate, &y.spin_rate, sizeof(double)) != 0 ||
        std::memcmp(&x.slip, &y.slip, sizeof(x.slip)) != 0 ||
        std::memcmp(&x.bore_angle, &y.bore_angle, sizeof(double)) != 0) {
      return false;
    }
  }
  return true;
}

TEST(VehicleWarningsTest, AHealthyRunCountsNothing) {
  const Road road{RoadSpec{}};
  VehicleState s = InitialState(Robot(), road, Pose2{}, 2.0);
  VehicleInput in;
  for (int i = 0; i < 4; ++i) {
    in.motor_torque[i] = 5.0;
    in.steer_torque[i] = i < 2 ? 2.0 : -2.0;
  }
  for (int k = 0; k < 500; ++k) ASSERT_TRUE(Step(Robot(), road, in, kDt, &s).finite);
  EXPECT_EQ(s.warnings.tyre_input_clamped, 0);
  EXPECT_EQ(s.warnings.non_finite_input_zeroed, 0);
  EXPECT_EQ(s.warnings.wheel_lifted, 0);
}

// NaN and ±∞ torques are applied as 0: the motion is that of zero torques, and each wheel-step
// with one is counted once
TEST(VehicleWarningsTest, NonFiniteTorquesAreZeroedAndCountedPerWheelStep) {
  const Road road{RoadSpec{}};
  VehicleState bad = InitialState(Robot(), road, Pose2{}, 1.0);
  VehicleState zero = bad;
  VehicleInput with_nan;
  with_nan.steer_torque[0] = std::numeric_limits<double>::quiet_NaN();
  with_nan.motor_torque[0] = std::numeric_limits<double>::infinity();  // the same wheel
  with_nan.brake_torque[2] = -std::numeric_limits<double>::infinity();
  with_nan.motor_torque[3] = 4.0;
  VehicleInput zeros;
  zeros.motor_torque[3] = 4.0;
  constexpr int kSteps = 37;
  for (int k = 0; k < kSteps; ++k) {
    ASSERT_TRUE(Step(Robot(), road, with_nan, kDt, &bad).finite);
    ASSERT_TRUE(Step(Robot(), road, zeros, kDt, &zero).finite);
  }
  EXPECT_TRUE(SameMotion(bad, zero));
  EXPECT_EQ(bad.warnings.non_finite_input_zeroed, 2 * kSteps);  // wheels 0 and 2
  EXPECT_EQ(zero.warnings.non_finite_input_zeroed, 0);
}

// FZMAX below the static load: every loaded wheel's Fz is clamped in every step
TEST(VehicleWarningsTest, ALoadAboveTheTyreFilesRangeIsCountedForEveryLoadedWheel) {
  VehicleParams spec = ThesisRobotParams(Tyre());
  spec.tyre.ranges.fzmax = 0.5 * Robot().derived().static_load[0];
  const VehicleModel clamped(spec);
  const Road road{RoadSpec{}};
  VehicleState s = InitialState(clamped, road, Pose2{}, 1.0);
  constexpr int kSteps = 25;
  for (int k = 0; k < kSteps; ++k) ASSERT_TRUE(Step(clamped, road, VehicleInput{}, kDt, &s).finite);
  EXPECT_EQ(s.warnings.tyre_input_clamped, 4 * kSteps);
  // a slip ratio beyond KPUMAX: one wheel spinning at 50 rad/s while the robot rolls at 1 m/s
  // (steady slip (50·Re − 1)/1 ≈ 9), its transient slip already at 3: the relaxation holds it
  // at the bound, one wheel-step
  VehicleState spinning = InitialState(Robot(), road, Pose2{}, 1.0);
  spinning.wheels[0].spin_rate = 50.0;
  spinning.wheels[0].slip.kappa = 3.0;
  ASSERT_TRUE(Step(Robot(), road, VehicleInput{}, kDt, &spinning).finite);
  ASSERT_GT(3.0, Tyre().ranges.kpumax);
  EXPECT_EQ(spinning.wheels[0].slip.kappa, Tyre().ranges.kpumax);
  EXPECT_EQ(spinning.warnings.tyre_input_clamped, 1);
  EXPECT_EQ(s.warnings.non_finite_input_zeroed, 0);
}

// dropped from 0.2 m above its rest height, the robot flies with all four wheels off the ground
// until the tyres touch: each step in the air counts four lifted wheels, as the output says
TEST(VehicleWarningsTest, LiftedWheelsAreCountedAsTheOutputCountsThem) {
  const Road road{RoadSpec{}};
  VehicleState s = InitialState(Robot(), road, Pose2{}, 0.0);
  s.position_W.z() += 0.2;
  long long lifted = 0;
  int first_contact = -1;
  for (int k = 0; k < 400; ++k) {
    const VehicleOutput out = Step(Robot(), road, VehicleInput{}, kDt, &s);
    ASSERT_TRUE(out.finite);
    lifted += out.wheels_lifted;
    if (first_contact < 0 && out.wheels_lifted < 4) first_contact = k;
  }
  EXPECT_EQ(s.warnings.wheel_lifted, lifted);
  EXPECT_GE(lifted, 4LL * first_contact);
  // the tyres touch after a free fall over 0.2 m less their static deflection ρ:
  // t = √(2·(0.2 − ρ)/g)
  const double rho = Robot().derived().static_deflection[0];
  const double fall_time = std::sqrt(2.0 * (0.2 - rho) / Robot().params().gravity);
  EXPECT_NEAR(first_contact * kDt, fall_time, 3 * kDt);
}

// the counters are kept by the state the steps are given: a refused step counts nothing
TEST(VehicleWarningsTest, ARefusedStepCountsNothing) {
  const Road road{RoadSpec{}};
  VehicleState s = InitialState(Robot(), road, Pose2{}, 0.0);
  VehicleInput with_nan;
  with_nan.steer_torque[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(Step(VehicleModel{}, road, with_nan, kDt, &s).finite);
  EXPECT_FALSE(Step(Robot(), road, with_nan, 0.0, &s).finite);
  EXPECT_EQ(s.warnings.non_finite_input_zeroed, 0);
}

}  // namespace
}  // namespace omnisteer::plant
