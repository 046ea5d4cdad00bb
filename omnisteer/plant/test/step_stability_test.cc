#include "omnisteer/plant/step_stability.h"

#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <string>
#include <vector>

#include "omnisteer/plant/test/vehicle_test_util.h"

namespace omnisteer::plant {
namespace {

using testing::RobotTyre;

// The closed form h* = 2·(√(1+ζ²) − ζ)/ω against the step map itself: x advanced with the
// rate of the step's start, the rate with the new x and the damping of the start.
double AmplitudeAfter(double omega, double zeta, double h, int steps) {
  double x = 1.0;
  double v = 0.0;
  double peak = 0.0;
  for (int k = 0; k < steps; ++k) {
    const double v0 = v;
    x += h * v0;
    v = v0 + h * (-omega * omega * x - 2.0 * zeta * omega * v0);
    peak = std::max(peak, std::abs(x));
  }
  return peak;
}

TEST(StepStabilityTest, TheBoundIsTheJuryLimitOfTheSemiImplicitEulerMap) {
  EXPECT_DOUBLE_EQ(MaxStableStep(100.0, 0.0), 0.02);                              // 2/ω
  EXPECT_NEAR(MaxStableStep(100.0, 0.5), 2.0 * (std::sqrt(1.25) - 0.5) / 100.0, 1e-15);
  EXPECT_EQ(MaxStableStep(0.0, 0.5), HUGE_VAL);  // no stiffness: no bound
  for (double zeta : {0.0, 0.3, 0.5, 1.0}) {
    const double omega = 1000.0;
    const double h = MaxStableStep(omega, zeta);
    EXPECT_LT(AmplitudeAfter(omega, zeta, 0.99 * h, 20000), 20.0) << "zeta " << zeta;
    EXPECT_GT(AmplitudeAfter(omega, zeta, 1.01 * h, 20000), 1e6) << "zeta " << zeta;
  }
}

VehicleModel Robot(double spin_inertia, double steer_inertia) {
  VehicleParams p = ThesisRobotParams(RobotTyre());
  for (WheelParams& w : p.wheels) {
    w.spin_inertia = spin_inertia;
    w.steer_inertia = steer_inertia;
  }
  p.motor.rotor_inertia = 0.0;
  return VehicleModel(p);
}

struct Outcome {
  double speed = 0.0;      // at the end [m/s]
  double max_steer = 0.0;  // max |δ| of any wheel [rad] (the wheels are held straight by nothing
                           // but their tyres: it stays near 0 while the step is stable)
};

// 2 s from 5 m/s with 2 N m on every motor and no steering torque
Outcome Drive(const VehicleModel& p, double dt) {
  const Road road;
  VehicleState s = InitialState(p, road, Pose2{}, 5.0);
  VehicleInput in;
  for (std::size_t i = 0; i < p.wheel_count(); ++i) in.motor_torque[i] = 2.0;
  Outcome o;
  const long n = std::lround(2.0 / dt);
  for (long k = 0; k < n; ++k) {
    const VehicleOutput out = Step(p, road, in, dt, &s);
    if (!out.finite) return {HUGE_VAL, HUGE_VAL};
    o.speed = out.speed;
    for (int i = 0; i < out.wheel_count; ++i) {
      o.max_steer = std::max(o.max_steer, std::abs(out.wheels[i].steer_angle));
    }
  }
  return o;
}

TEST(StepStabilityTest, TheThesisRobotsFastestModeIsTheWheelSpinOnTheTyrePatch) {
  const std::vector<PlantMode> modes = PlantModes(testing::Robot());
  ASSERT_EQ(modes.size(), 4U * 4U + 3U);  // four modes per wheel, heave, pitch and roll
  for (std::size_t i = 1; i < modes.size(); ++i) {
    EXPECT_LE(modes[i - 1].max_stable_step, modes[i].max_stable_step);
  }
  const PlantMode& m = modes.front();
  EXPECT_EQ(m.name, "wheel spin on the longitudinal tyre patch");
  EXPECT_NE(m.keys.find("spin_inertia"), std::string::npos);
  // by hand from the printed values: Cκ/σκ = 1.438e4/0.4106 = 3.502e4 N/m between J/Re² =
  // (1.3154 + 7²·rotor)/0.2123² and the corner mass 74.3 kg
  const VehicleModel& p = testing::Robot();
  const double re = 0.2123;
  const double reduced = 1.0 / (re * re / p.derived().spin_inertia[m.wheel] + 1.0 / 74.33);
  EXPECT_NEAR(m.omega, std::sqrt(3.502e4 / reduced), 0.01 * m.omega);
  EXPECT_GT(m.max_stable_step, 0.02);  // the shipped 1 ms is far inside
}

// The bound of the spin mode is where the vehicle goes unstable: just below it the run is the
// run of a 20 times shorter step; just above it the wheels spin up against their patches, the
// patches twist the steering to its stops and the robot stops (the 1e-3 kg m² wheels of the
// reliability issue's D8 at plant_step 0.01 s: 0.38 km/h, 135° of steering).
TEST(StepStabilityTest, AboveTheSpinBoundTheVehicleGoesUnstableBelowItNot) {
  const VehicleModel p = Robot(1e-3, 1e-3);
  const PlantMode m = PlantModes(p).front();
  ASSERT_EQ(m.name, "wheel spin on the longitudinal tyre patch");
  EXPECT_NEAR(m.max_stable_step, 9.84e-4, 1e-5);
  const Outcome fine = Drive(p, m.max_stable_step / 20.0);
  const Outcome below = Drive(p, 0.95 * m.max_stable_step);
  const Outcome above = Drive(p, 1.05 * m.max_stable_step);
  EXPECT_NEAR(below.speed, fine.speed, 1e-3 * fine.speed);
  EXPECT_LT(below.max_steer, 1e-3);
  EXPECT_GT(above.max_steer, 1.0);
  EXPECT_LT(above.speed, 0.5 * fine.speed);
  // the thesis robot: the same below and above its 28 ms bound
  const PlantMode r = PlantModes(testing::Robot()).front();
  const Outcome robot_fine = Drive(testing::Robot(), 1e-3);
  EXPECT_NEAR(Drive(testing::Robot(), 0.9 * r.max_stable_step).speed, robot_fine.speed,
              5e-3 * robot_fine.speed);
  EXPECT_GT(std::abs(Drive(testing::Robot(), 2.0 * r.max_stable_step).speed - robot_fine.speed),
            0.1 * robot_fine.speed);
}

// Light steering joints: the patch-twist mode is the fastest. Its bound is on the safe side:
// stable up to 1.2 h*, unstable at 1.5 h* (the bore and aligning springs and the joint's own
// damping act together).
TEST(StepStabilityTest, LightSteeringJointsBoundTheStepByTheirPatchTwist) {
  const VehicleModel p = Robot(1.3154, 1e-3);
  const PlantMode m = PlantModes(p).front();
  ASSERT_EQ(m.name, "steering joint on the tyre patch's twist (bore torque)");
  EXPECT_NE(m.keys.find("steer_inertia"), std::string::npos);
  const Outcome fine = Drive(p, m.max_stable_step / 20.0);
  const Outcome below = Drive(p, 0.95 * m.max_stable_step);
  EXPECT_NEAR(below.speed, fine.speed, 1e-3 * fine.speed);
  EXPECT_LT(below.max_steer, 0.01);
  EXPECT_GT(Drive(p, 1.5 * m.max_stable_step).max_steer, 1.0);
}

}  // namespace
}  // namespace omnisteer::plant
