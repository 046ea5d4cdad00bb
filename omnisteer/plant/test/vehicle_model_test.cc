#include "omnisteer/plant/vehicle_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <iterator>
#include <string>
#include <vector>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/core/internal/lanes.h"
#include "omnisteer/core/units.h"
#include "omnisteer/plant/internal/vehicle_lanes.h"
#include "omnisteer/plant/test/vehicle_test_util.h"

namespace omnisteer::plant {
namespace {

using testing::Robot;
using testing::RobotParams;

constexpr double kDt = 1e-3;
// thesis Tab. B.4 in ISO axes (docs/conventions.md)
constexpr double kFrontX = 0.5021;
constexpr double kRearX = -0.4979;
constexpr double kWheelbase = kFrontX - kRearX;

/// Runs `steps` steps with constant input; returns the last output.
VehicleOutput RunSteps(const VehicleModel& m, const Road& road, const VehicleInput& in, int steps,
                       VehicleState* s) {
  VehicleOutput out;
  for (int k = 0; k < steps; ++k) out = Step(m, road, in, kDt, s);
  return out;
}

double SumFz(const VehicleOutput& out) {
  double sum = 0.0;
  for (int i = 0; i < out.wheel_count; ++i) sum += out.wheels[i].fz;
  return sum;
}

TEST(VehicleModelTest, ThesisRobotIsValidWithIsoInertia) {
  const VehicleModel& m = Robot();
  const VehicleParams& p = m.params();
  EXPECT_TRUE(ValidateVehicleParams(p).empty());
  // the model is made: four wheels, their static loads carry the weight, the wheel centres sit
  // the loaded radius R0 − ρ above the road, below the CoG at cog_height
  ASSERT_EQ(m.wheel_count(), 4u);
  double load = 0.0;
  for (std::size_t i = 0; i < 4; ++i) load += m.derived().static_load[i];
  EXPECT_NEAR(load, p.mass * p.gravity, 1e-9 * p.mass * p.gravity);
  ASSERT_TRUE(std::isfinite(m.derived().wheel_centre_z_B));
  EXPECT_NEAR(m.derived().wheel_centre_z_B,
              p.tyre.dimension.unloaded_radius - m.derived().static_deflection[0] - p.cog_height,
              1e-3);
  // Fig. 3.5 translated to ISO axes: the product entry keeps its sign (docs/vehicle_model.md)
  EXPECT_NEAR(p.inertia_B(0, 2), 37.56, 0.01);
  EXPECT_NEAR(p.inertia_B(2, 0), 37.56, 0.01);
  EXPECT_NEAR(p.inertia_B(0, 0), 134.02, 0.01);
  // right-hand wheels carry the mirrored (left-measured) tyre
  EXPECT_FALSE(p.wheels[0].mirror_tyre);
  EXPECT_TRUE(p.wheels[1].mirror_tyre);
}

TEST(VehicleModelTest, StaticEquilibriumCarriesWeightSplitByCogPosition) {
  const VehicleModel& m = Robot();
  const VehicleParams& p = m.params();
  const Road road;
  VehicleState s = InitialState(m, road, Pose2{}, 0.0);
  const VehicleOutput out = RunSteps(m, road, VehicleInput{}, 3000, &s);
  const double weight = p.mass * p.gravity;
  EXPECT_NEAR(SumFz(out), weight, 1e-3 * weight);
  // lever rule: front axle carries m·g·|x_rear|/L, rear m·g·x_front/L, halves left/right
  const double front = out.wheels[0].fz + out.wheels[1].fz;
  const double rear = out.wheels[2].fz + out.wheels[3].fz;
  EXPECT_NEAR(front, weight * -kRearX / kWheelbase, 1e-3 * front);
  EXPECT_NEAR(rear, weight * kFrontX / kWheelbase, 1e-3 * rear);
  EXPECT_NEAR(out.wheels[0].fz, out.wheels[1].fz, 1e-3 * out.wheels[0].fz);
  // the CoG rests at the CoG height of Fig. 3.5
  EXPECT_NEAR(out.z, p.cog_height, 1e-4);
  EXPECT_EQ(out.wheels_lifted, 0);
}

// vehicles whose wheels do not fill the lane batches (3, 5, 6 wheels) and one that fills
// two (8): wheels on a regular polygon around the CoG (turned by half a step, so that an even
// count pairs each wheel with its mirror image across the x-axis, the right one on the
// mirrored tyre), the inertia tensor diagonal. At rest every wheel carries m·g/n; driven
// straight ahead with equal torque the vehicle accelerates by Σ Fx = m·a, and a mirror-
// symmetric one stays symmetric (no side speed, no yaw)
TEST(VehicleModelTest, PartlyFilledWheelBatchesCarryTheirShareAndDriveStraight) {
  for (const int n : {3, 5, 6, 8}) {
    VehicleParams p = RobotParams();
    p.inertia_B = Eigen::Vector3d(120.0, 120.0, 150.0).asDiagonal();
    const WheelParams wheel = p.wheels[0];
    p.wheels.clear();
    for (int i = 0; i < n; ++i) {
      WheelParams w = wheel;
      const double angle = 2.0 * kPi * (i + 0.5) / n;
      w.position_B = Eigen::Vector2d(0.55 * std::cos(angle), 0.55 * std::sin(angle));
      w.mirror_tyre = w.position_B.y() < -1e-9;
      p.wheels.push_back(w);
    }
    ASSERT_TRUE(ValidateVehicleParams(p).empty()) << n;
    const VehicleModel m(p);
    ASSERT_EQ(m.wheel_count(), static_cast<std::size_t>(n));
    const Road road;
    VehicleState s = InitialState(m, road, Pose2{}, 0.0);
    const VehicleOutput rest = RunSteps(m, road, VehicleInput{}, 3000, &s);
    ASSERT_EQ(rest.wheel_count, n);
    const double weight = p.mass * p.gravity;
    EXPECT_NEAR(SumFz(rest), weight, 1e-3 * weight) << n;
    for (int i = 0; i < n; ++i) EXPECT_NEAR(rest.wheels[i].fz, weight / n, 2e-3 * weight / n) << n;

    VehicleInput in;
    for (int i = 0; i < n; ++i) in.motor_torque[i] = 3.0;
    VehicleState moving = InitialState(m, road, Pose2{}, 2.0);
    const VehicleOutput before = RunSteps(m, road, in, 2000, &moving);
    const VehicleOutput after = RunSteps(m, road, in, 500, &moving);
    const double a = (after.twist_B.vx - before.twist_B.vx) / 0.5;
    double fx = 0.0;
    for (int i = 0; i < n; ++i) fx += after.wheels[i].fx;
    EXPECT_GT(a, 0.1) << n;
    EXPECT_NEAR(fx, p.mass * a, 0.05 * p.mass * a) << n;  // less the rolling resistance
    if (n % 2 == 0) {
      EXPECT_LT(std::abs(after.twist_B.vy), 1e-9) << n;
      EXPECT_LT(std::abs(after.twist_B.omega), 1e-9) << n;
    }
    EXPECT_EQ(after.wheels_lifted, 0) << n;
  }
}

TEST(VehicleModelTest, SteadyAccelerationTransfersLoadByMomentBalance) {
  VehicleParams p = RobotParams();
  p.tyre.rolling.present = false;  // no rolling resistance moment in the balance
  p.tyre.rolling.qsy1 = 0.0;
  const VehicleModel m(p);
  const Road road;
  VehicleState s0 = InitialState(m, road, Pose2{}, 0.0);
  const VehicleOutput rest = RunSteps(m, road, VehicleInput{}, 2000, &s0);
  VehicleState s = InitialState(m, road, Pose2{}, 2.0);
  VehicleInput in;
  for (int i = 0; i < 4; ++i) in.motor_torque[i] = 5.0;  // 33 N m at each wheel
  RunSteps(m, road, in, 3000, &s);  // the pitch transient decays (5 % damped, ≈ 5 Hz)
  double a = 0.0;
  double transfer = 0.0;
  double re = 0.0;
  const int samples = 500;
  for (int k = 0; k < samples; ++k) {
    const VehicleOutput out = Step(m, road, in, kDt, &s);
    a += out.acceleration_B.x() / samples;
    transfer +=
        (out.wheels[2].fz + out.wheels[3].fz - rest.wheels[2].fz - rest.wheels[3].fz) / samples;
    re += out.wheels[2].effective_radius / samples;
  }
  ASSERT_GT(a, 1.0);
  // pitch balance about the CoG in steady state: the contact forces at ground level act at
  // the CoG height h below it, and the spinning-up wheels need Σ J·Ω̇ = Σ J·a/Re more:
  // ΔFz_rear·L = m·a·h + Σ J·a/Re
  double spin_momentum_rate = 0.0;
  for (int i = 0; i < 4; ++i) spin_momentum_rate += p.wheels[i].spin_inertia * a / re;
  const double expected = (p.mass * a * p.cog_height + spin_momentum_rate) / kWheelbase;
  EXPECT_NEAR(transfer, expected, 0.03 * expected);
  // and the acceleration is the drive force over mass and the reflected wheel inertia
  const double wheel_torque = 4.0 * 5.0 * p.motor.gear_ratio * p.motor.gear_efficiency;
  const double a_expected =
      wheel_torque / re / (p.mass + 4.0 * p.wheels[0].spin_inertia / (re * re));
  EXPECT_NEAR(a, a_expected, 0.01 * a_expected);
}

TEST(VehicleModelTest, CoastDownLosesKineticEnergyToDissipation) {
  const VehicleModel& m = Robot();
  const Road road;
  VehicleState s = InitialState(m, road, Pose2{}, 10.0);
  VehicleOutput out = Step(m, road, VehicleInput{}, kDt, &s);
  const double e0 = out.kinetic_energy + out.potential_energy;
  const double ke0 = out.kinetic_energy;
  double dissipated = out.dissipated_power * kDt;
  for (int k = 1; k < 10000; ++k) {
    out = Step(m, road, VehicleInput{}, kDt, &s);
    if (k < 9999) dissipated += out.dissipated_power * kDt;
  }
  // the last output holds the energy of the state after 9999 steps
  const double e1 = out.kinetic_energy + out.potential_energy;
  const double ke_lost = ke0 - out.kinetic_energy;
  ASSERT_GT(ke_lost, 1000.0);  // rolling resistance 4·QSY1·R0·Fz/Re ≈ 38 N over ≈ 95 m
  EXPECT_NEAR(e0 - e1, dissipated, 0.01 * ke_lost);
  // the potential energy hardly changes: the lost kinetic energy is the dissipated work
  EXPECT_NEAR(ke_lost, dissipated, 0.01 * ke_lost);
  EXPECT_LT(out.speed, 10.0);
  EXPECT_GT(out.speed, 8.0);
}

TEST(VehicleModelTest, StandstillSixtySecondsNoDriftNoNaN) {
  const VehicleModel& m = Robot();
  const Road road;
  VehicleState s = InitialState(m, road, Pose2{1.0, 2.0, 0.3}, 0.0);
  VehicleOutput out;
  bool finite = true;
  double max_drift = 0.0;
  for (int k = 0; k < 60000; ++k) {
    out = Step(m, road, VehicleInput{}, kDt, &s);
    finite = finite && out.finite;
    max_drift = std::max(max_drift, std::hypot(out.pose.x - 1.0, out.pose.y - 2.0));
  }
  EXPECT_TRUE(finite);
  EXPECT_LT(max_drift, 1e-3);
  EXPECT_NEAR(out.pose.theta, 0.3, 1e-5);
  EXPECT_LT(out.speed, 1e-6);
  for (int i = 0; i < 4; ++i) EXPECT_LT(std::abs(out.wheels[i].spin_rate), 1e-5);
}

// No chatter at standstill: over the last of 60 s the tyre forces and torques of a standing,
// steered robot settle to constants (step-to-step changes below 1e-6 N, N m) instead of
// switching between the friction bounds of the discrete-time Coulomb terms. Steered 10° and
// braked against a drive torque, so the bore torque, the brake and the joint friction are all in
// their sticking branches, and the gear must not switch between its driving and regenerating
// efficiency with the sign of the held wheel's rounding noise (it did: the drive torque jumped
// between 6.65 and 7.37 N m every step).
TEST(VehicleModelTest, StandstillHasNoChatterInTheStickingFrictions) {
  const VehicleModel& m = Robot();
  const VehicleParams& p = m.params();
  const Road road;
  const double steer[4] = {0.17, 0.17, 0.17, 0.17};
  VehicleState s = InitialState(m, road, Pose2{}, 0.0, steer);
  VehicleInput in;
  for (int i = 0; i < 4; ++i) {
    in.brake_torque[i] = 50.0;
    in.motor_torque[i] = 1.0;  // held by the brake
    in.steer_torque[i] = 0.5;  // held by the joint friction (1 N m) and the bore torque
  }
  VehicleOutput previous = Step(m, road, in, kDt, &s);
  double max_change = 0.0;
  for (int k = 1; k < 60000; ++k) {
    const VehicleOutput out = Step(m, road, in, kDt, &s);
    if (k >= 59000) {
      for (int i = 0; i < 4; ++i) {
        const WheelOutput& a = out.wheels[i];
        const WheelOutput& b = previous.wheels[i];
        for (const double change :
             {a.fx - b.fx, a.fy - b.fy, a.fz - b.fz, a.mz - b.mz, a.bore_torque - b.bore_torque,
              a.brake_torque - b.brake_torque, a.drive_torque - b.drive_torque}) {
          max_change = std::max(max_change, std::abs(change));
        }
      }
    }
    previous = out;
  }
  EXPECT_LT(max_change, 1e-6);
  EXPECT_LT(previous.speed, 1e-6);
  // the brake holds the drive torque (ratio·η of the motor's): it carries it, not its bound
  for (int i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(previous.wheels[i].drive_torque,
                     p.motor.gear_ratio * p.motor.gear_efficiency * 1.0)
        << i;
    EXPECT_LT(std::abs(previous.wheels[i].spin_rate), 1e-6) << i;
    EXPECT_LT(std::abs(previous.wheels[i].brake_torque), 50.0) << i;
    EXPECT_GT(std::abs(previous.wheels[i].brake_torque), 0.0) << i;
  }
}

TEST(VehicleModelTest, SpinInPlaceStanceAtZeroTorqueStaysPut) {
  const VehicleModel& m = Robot();
  const VehicleParams& p = m.params();
  const Road road;
  // wheels tangent to circles about the CoG: heading ⟂ position, folded into (−90°, 90°]
  std::vector<double> angles;
  for (const WheelParams& w : p.wheels) {
    double a = std::atan2(w.position_B.x(), -w.position_B.y());
    if (a > kPi / 2) a -= kPi;
    if (a <= -kPi / 2) a += kPi;
    angles.push_back(a);
  }
  VehicleState s = InitialState(m, road, Pose2{}, 0.0, angles);
  const VehicleOutput mid = RunSteps(m, road, VehicleInput{}, 10000, &s);
  const VehicleOutput out = RunSteps(m, road, VehicleInput{}, 10000, &s);
  EXPECT_TRUE(out.finite);
  EXPECT_LT(std::hypot(out.pose.x, out.pose.y), 1e-3);
  EXPECT_LT(std::abs(out.pose.theta), 1e-5);
  for (int i = 0; i < 4; ++i) {
    // the aligning-moment offset of the tyre (SHy, SVy) twists the free joint elastically
    // against the patch (a few mrad) and then nothing moves
    EXPECT_NEAR(out.wheels[i].steer_angle, angles[i], 5e-3);
    EXPECT_NEAR(out.wheels[i].steer_angle, mid.wheels[i].steer_angle, 1e-7);
  }
}

TEST(VehicleModelTest, DroppedVehicleLiftsOffAndTouchesDown) {
  const VehicleModel& m = Robot();
  const VehicleParams& p = m.params();
  const Road road;
  VehicleState s = InitialState(m, road, Pose2{}, 0.0);
  const double lift = 0.05;
  s.position_W.z() += lift;
  // free fall until the lowest wheel meets the road: gap = lift − static deflection
  const double gap = lift - m.derived().static_deflection[0];
  const double t_contact = std::sqrt(2.0 * gap / p.gravity);
  double first_contact = -1.0;
  int airborne_steps = 0;
  VehicleOutput out;
  for (int k = 0; k < 8000; ++k) {
    out = Step(m, road, VehicleInput{}, kDt, &s);
    if (first_contact < 0.0) {
      if (out.wheels_lifted == 4) {
        ++airborne_steps;
        EXPECT_EQ(SumFz(out), 0.0);
        for (int i = 0; i < 4; ++i) EXPECT_FALSE(out.wheels[i].in_contact);
      } else {
        first_contact = k * kDt;
      }
    }
  }
  EXPECT_NEAR(first_contact, t_contact, 3e-3);
  EXPECT_GT(airborne_steps, 80);
  // after bouncing it rests on all four wheels
  EXPECT_EQ(out.wheels_lifted, 0);
  EXPECT_NEAR(SumFz(out), p.mass * p.gravity, 2e-3 * p.mass * p.gravity);
}

TEST(VehicleModelTest, SteeringStandingVehicleCostsBoreTorqueWithoutCreep) {
  const VehicleModel& m = Robot();
  const VehicleParams& p = m.params();
  const Road road;
  const double fz = m.derived().static_load[0];
  const double bore_limit = 1.0 * fz * m.derived().bore_radius;  // μ = 1
  const double friction = p.wheels[0].steer_friction;
  // a torque below the bore limit twists the patch elastically and stops: no creep
  {
    VehicleState s = InitialState(m, road, Pose2{}, 0.0);
    VehicleInput in;
    in.steer_torque[0] = 0.5 * bore_limit;
    RunSteps(m, road, in, 3000, &s);
    const double angle_3s = s.wheels[0].steer_angle;
    RunSteps(m, road, in, 3000, &s);
    EXPECT_GT(angle_3s, 0.0);
    EXPECT_LT(angle_3s, (0.5 * bore_limit) / m.derived().bore_stiffness * 1.2);
    EXPECT_LT(std::abs(s.wheels[0].steer_angle - angle_3s), 1e-6);
  }
  // a torque above it turns the wheel, against a sliding bore torque of μ·Fz·r_bore
  {
    VehicleState s = InitialState(m, road, Pose2{}, 0.0);
    VehicleInput in;
    in.steer_torque[0] = bore_limit + friction + 4.0;
    VehicleOutput out = RunSteps(m, road, in, 2000, &s);
    EXPECT_GT(s.wheels[0].steer_angle, 0.5);
    EXPECT_GT(out.wheels[0].steer_rate, 0.3);
    EXPECT_NEAR(out.wheels[0].bore_torque, -bore_limit, 0.05 * bore_limit);
    EXPECT_NEAR(out.wheels[0].fz, fz, 0.05 * fz);
  }
}

TEST(VehicleModelTest, BrakedWheelsHoldAgainstDriveTorqueAtStandstill) {
  const VehicleModel& m = Robot();
  const Road road;
  VehicleState s = InitialState(m, road, Pose2{}, 0.0);
  VehicleInput in;
  for (int i = 0; i < 4; ++i) {
    in.brake_torque[i] = 200.0;
    in.motor_torque[i] = 5.0;  // 33 N m at the wheel, less than the brake
  }
  VehicleOutput out;
  double max_spin = 0.0;
  for (int k = 0; k < 10000; ++k) {
    out = Step(m, road, in, kDt, &s);
    for (int i = 0; i < 4; ++i) max_spin = std::max(max_spin, std::abs(out.wheels[i].spin_rate));
  }
  EXPECT_LT(max_spin, 1e-9);
  EXPECT_LT(std::hypot(out.pose.x, out.pose.y), 1e-3);
  EXPECT_LT(std::abs(out.wheels[0].brake_torque), 200.0);
}

TEST(VehicleModelTest, MotorTorqueLimitIsConstantTorqueThenConstantPower) {
  MotorParams m;
  m.peak_torque = 20.0;
  m.base_wheel_speed = 40.0;
  m.max_wheel_speed = 66.0;
  EXPECT_EQ(MotorTorqueLimit(m, 0.0), 20.0);
  EXPECT_EQ(MotorTorqueLimit(m, 40.0), 20.0);
  EXPECT_EQ(MotorTorqueLimit(m, -40.0), 20.0);
  // constant power T·ω = 20·40 between base and top speed
  EXPECT_NEAR(MotorTorqueLimit(m, 50.0) * 50.0, 800.0, 1e-9);
  EXPECT_NEAR(MotorTorqueLimit(m, 66.0) * 66.0, 800.0, 1e-9);
  EXPECT_NEAR(MotorTorqueLimit(m, -60.0), 800.0 / 60.0, 1e-12);
  EXPECT_EQ(MotorTorqueLimit(m, 66.1), 0.0);
  EXPECT_EQ(MotorTorqueLimit(m, std::nan("")), 0.0);
}

// The gear both ways: driving, the wheel gets ratio·η of the motor torque; regenerating
// (torque against the rotation), the motor sees the wheel's torque times η/ratio, so the wheel
// gets ratio/η of it, and the drive power is negative (returned). Without regeneration a
// braking demand gives no motor torque at all.
TEST(VehicleModelTest, RegenerativeBrakingReturnsPowerThroughTheGearAndIsOffWhenDisabled) {
  const Road road;
  const VehicleModel& m = Robot();
  const VehicleParams& p = m.params();
  const double ratio = p.motor.gear_ratio;
  const double eta = p.motor.gear_efficiency;
  for (const double demand : {6.0, -6.0}) {
    VehicleState s = InitialState(m, road, Pose2{}, 5.0);  // ≈ 24 rad/s, below base speed
    VehicleInput in;
    for (int i = 0; i < 4; ++i) in.motor_torque[i] = demand;
    VehicleOutput out;
    Step(m, road, in, kDt, &s, &out, Energies::kComputed);
    for (int i = 0; i < 4; ++i) {
      EXPECT_EQ(out.wheels[i].motor_torque, demand) << i;
      EXPECT_DOUBLE_EQ(out.wheels[i].drive_torque,
                       demand > 0.0 ? demand * ratio * eta : demand * ratio / eta)
          << i;
    }
    EXPECT_EQ(out.drive_power > 0.0, demand > 0.0) << out.drive_power;
  }
  // a second of regeneration slows the robot more than coasting does
  const auto speed_after = [&](const VehicleModel& params, double demand) {
    VehicleState s = InitialState(params, road, Pose2{}, 5.0);
    VehicleInput in;
    for (int i = 0; i < 4; ++i) in.motor_torque[i] = demand;
    VehicleOutput out;
    for (int k = 0; k < 1000; ++k) out = Step(params, road, in, kDt, &s);
    return out.speed;
  };
  const double coasting = speed_after(m, 0.0);
  EXPECT_LT(speed_after(m, -6.0), coasting - 0.5);
  VehicleParams spec = p;
  spec.motor.regenerative = false;
  const VehicleModel without(spec);
  VehicleState s = InitialState(without, road, Pose2{}, 5.0);
  VehicleInput in;
  for (int i = 0; i < 4; ++i) in.motor_torque[i] = -6.0;
  const VehicleOutput out = Step(without, road, in, kDt, &s);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(out.wheels[i].motor_torque, 0.0) << i;
    EXPECT_EQ(out.wheels[i].drive_torque, 0.0) << i;
  }
  EXPECT_EQ(speed_after(without, -6.0), coasting);
}

TEST(VehicleModelTest, EffectiveRollingRadiusIsThePac2002Curve) {
  const VehicleModel& m = Robot();
  const VehicleParams& p = m.params();
  const TyreVerticalParams& v = p.tyre.vertical;
  const double r0 = p.tyre.dimension.unloaded_radius;
  ASSERT_TRUE(EffectiveRollingRadiusHasAtan(p));
  const Lanes deflection{0.0, 0.002, 0.008, -0.001};
  // by hand: Re = R0 − (Fz0/Cz)·(DREFF·atan(BREFF·ρd) + FREFF·ρd), ρd = ρ·Cz/Fz0, ρ ≥ 0
  const Lanes atan_argument = EffectiveRollingRadiusAtanArgument(p, deflection);
  const Lanes whole = EffectiveRollingRadius(p, deflection);
  const Lanes from_parts = EffectiveRollingRadius(p, deflection, lanes::Atan(atan_argument));
  for (int k = 0; k < kLaneWidth; ++k) {
    const double rho_d = std::max(deflection[k], 0.0) * v.vertical_stiffness / v.fnomin;
    EXPECT_NEAR(atan_argument[k], v.breff * rho_d, 1e-15);
    const double re = r0 - v.fnomin / v.vertical_stiffness *
                               (v.dreff * std::atan(v.breff * rho_d) + v.freff * rho_d);
    EXPECT_NEAR(whole[k], re, 1e-15);
    EXPECT_EQ(from_parts[k], whole[k]);  // the parts are the same evaluation
    EXPECT_EQ(EffectiveRollingRadius(p, deflection[k]), whole[k]);
  }
  EXPECT_EQ(whole[0], r0);
  EXPECT_LT(whole[2], whole[1]);
  // without BREFF, DREFF, FREFF: Re = R0 − ρ/3
  VehicleParams plain = p;
  plain.tyre.vertical.breff = plain.tyre.vertical.dreff = plain.tyre.vertical.freff = 0.0;
  EXPECT_FALSE(EffectiveRollingRadiusHasAtan(plain));
  EXPECT_NEAR(EffectiveRollingRadius(plain, 0.009), r0 - 0.003, 1e-15);
}

TEST(VehicleModelTest, SteadyLowSpeedCorneringHasLateralAccelerationVSquaredOverR) {
  VehicleParams p = RobotParams();
  for (WheelParams& w : p.wheels) w.steer_locked = true;
  const VehicleModel m(p);
  const Road road;
  const double radius = 10.0;  // turn centre at (0, R) in B
  std::vector<double> angles;
  for (const WheelParams& w : p.wheels) {
    angles.push_back(std::atan2(w.position_B.x(), radius - w.position_B.y()));
  }
  VehicleState s = InitialState(m, road, Pose2{}, 3.0, angles);
  VehicleInput in;
  for (int i = 0; i < 4; ++i) in.motor_torque[i] = 0.4;  // about the rolling resistance
  RunSteps(m, road, in, 4000, &s);
  const VehicleOutput out = Step(m, road, in, kDt, &s);
  const double v = std::hypot(s.velocity_B.x(), s.velocity_B.y());
  // path radius from the planar kinematics: R = v/ψ̇; the ICR geometry sets it at low speed
  EXPECT_NEAR(v / out.twist_B.omega, radius, 0.02 * radius);
  EXPECT_NEAR(out.acceleration_B.y(), v * v / radius, 0.03 * v * v / radius);
  // 4 s of turning at 0.3 rad/s: the orientation stays a unit quaternion, and the output yaw is
  // the yaw of that final orientation
  EXPECT_NEAR(s.orientation_WB.norm(), 1.0, 1e-14);
  EXPECT_NEAR(out.pose.theta,
              std::atan2(2.0 * (s.orientation_WB.w() * s.orientation_WB.z() +
                                s.orientation_WB.x() * s.orientation_WB.y()),
                         1.0 - 2.0 * (s.orientation_WB.y() * s.orientation_WB.y() +
                                      s.orientation_WB.z() * s.orientation_WB.z())),
              1e-12);
  EXPECT_GT(out.pose.theta, 0.9);  // 4 s at ≈ 0.3 rad/s
}

// a step's turn far beyond the series range of the exponential map (a flying, tumbling
// chassis): the orientation turns by |ω|·dt about ω and stays a unit quaternion; and the same
// for a turn inside the series range (|ω|·dt = 0.01 rad), against the closed form
TEST(VehicleModelTest, LargeTurnInOneStepIsTheExactRotation) {
  const VehicleModel& m = Robot();
  const Road road;
  for (const double rate : {50.0, 10.0}) {  // 0.05 rad (closed form), 0.01 rad (series)
    VehicleState s = InitialState(m, road, Pose2{}, 0.0);
    s.position_W.z() += 5.0;  // in the air: no tyre forces
    s.angular_velocity_B = Eigen::Vector3d(0.0, 0.0, rate);
    const Eigen::Quaterniond q0 = s.orientation_WB;
    const VehicleOutput out = Step(m, road, VehicleInput{}, kDt, &s);
    EXPECT_NEAR(s.orientation_WB.norm(), 1.0, 1e-15) << rate;
    const double turned = 2.0 * std::atan2((q0.conjugate() * s.orientation_WB).vec().norm(),
                                           (q0.conjugate() * s.orientation_WB).w());
    EXPECT_NEAR(turned, s.angular_velocity_B.norm() * kDt, 1e-9) << rate;
    // the yaw: the turn's z part (Izx couples a little roll and pitch rate into ω)
    EXPECT_NEAR(out.pose.theta, s.angular_velocity_B.z() * kDt, 1e-7) << rate;
  }
}

TEST(VehicleModelTest, ValidationReportsEveryProblemAtOnce) {
  VehicleParams p = RobotParams();
  p.mass = -1.0;
  p.inertia_B(2, 2) = -5.0;
  p.wheels[2].steer_inertia = 0.0;
  p.motor.gear_efficiency = 1.5;
  p.contact_samples = 0;
  p.wheels[3].steer_damping = -1.0;
  const std::vector<std::string> problems = ValidateVehicleParams(p);
  auto has = [&](const std::string& key) {
    for (const std::string& text : problems) {
      if (text.rfind(key + ":", 0) == 0) return true;
    }
    return false;
  };
  EXPECT_TRUE(has("vehicle.mass"));
  EXPECT_TRUE(has("vehicle.inertia"));
  EXPECT_TRUE(has("vehicle.wheels[2].steer_inertia"));
  EXPECT_TRUE(has("vehicle.motor.gear_efficiency"));
  EXPECT_TRUE(has("vehicle.contact_samples"));
  EXPECT_TRUE(has("vehicle.wheels[3].steer_damping"));
  EXPECT_EQ(problems.size(), 6u);
  EXPECT_THROW((void)VehicleModel(p), InputError);

  // CoG outside the wheels, and a tensor that breaks the triangle inequality
  VehicleParams q = RobotParams();
  for (WheelParams& w : q.wheels) w.position_B.x() += 2.0;
  q.inertia_B = Eigen::Vector3d(1.0, 1.0, 5.0).asDiagonal();
  const std::vector<std::string> q_problems = ValidateVehicleParams(q);
  ASSERT_EQ(q_problems.size(), 2u);
  EXPECT_NE(q_problems[0].find("triangle"), std::string::npos);
  EXPECT_NE(q_problems[1].find("convex hull"), std::string::npos);

  // too few wheels, and coincident wheels
  VehicleParams r = RobotParams();
  r.wheels.resize(2);
  EXPECT_FALSE(ValidateVehicleParams(r).empty());
  VehicleParams c = RobotParams();
  c.wheels[1].position_B = c.wheels[0].position_B;
  bool coincident = false;
  for (const std::string& text : ValidateVehicleParams(c)) {
    coincident = coincident || text.find("distinct") != std::string::npos;
  }
  EXPECT_TRUE(coincident);
}

TEST(VehicleModelTest, WithoutTheTyreTheChecksLeaveOutTheTyreDataAndTheStatics) {
  // a tyre without data (as when its file could not be read) on the thesis robot's body
  VehicleParams p = ThesisRobotParams(MagicFormulaParams{});
  p.tyre.vertical.vertical_stiffness = 0.0;
  const std::vector<std::string> all = ValidateVehicleParams(p);
  bool tyre_problem = false;
  for (const std::string& text : all) {
    tyre_problem = tyre_problem || text.rfind("vehicle.tyre.VERTICAL_STIFFNESS:", 0) == 0;
  }
  EXPECT_TRUE(tyre_problem);
  EXPECT_TRUE(ValidateVehicleParams(p, VehicleChecks::kWithoutTyre).empty());
  // the body's own problems stay
  p.mass = 0.0;
  const std::vector<std::string> body = ValidateVehicleParams(p, VehicleChecks::kWithoutTyre);
  ASSERT_EQ(body.size(), 1u);
  EXPECT_EQ(body[0].rfind("vehicle.mass:", 0), 0u) << body[0];
  // the spec is what ThesisRobotModel makes
  const VehicleModel made = ThesisRobotModel(RobotParams().tyre);
  EXPECT_EQ(made.params().mass, RobotParams().mass);
  EXPECT_EQ(made.derived().wheel_centre_z_B, Robot().derived().wheel_centre_z_B);
  EXPECT_EQ(VehicleModel(ThesisRobotParams(RobotParams().tyre)).derived().wheel_centre_z_B,
            Robot().derived().wheel_centre_z_B);
}

/// An ISO 8608 class C road (the default seed).
Road RoughRoad() {
  RoadSpec spec;
  spec.rough = true;
  return Road(spec);
}

/// Drive and steering torques that vary over the steps, the brakes on after step 2000.
VehicleInput VaryingInput(int k, double motor_amplitude) {
  VehicleInput in;
  for (int i = 0; i < 4; ++i) {
    in.motor_torque[i] = motor_amplitude * std::sin(0.003 * k + i);
    in.steer_torque[i] = 20.0 * std::cos(0.002 * k);
    in.brake_torque[i] = k > 2000 ? 50.0 : 0.0;
  }
  return in;
}

TEST(VehicleModelTest, SameInputsGiveBitIdenticalStates) {
  const VehicleModel& m = Robot();
  const Road road = RoughRoad();
  VehicleState a = InitialState(m, road, Pose2{}, 5.0);
  VehicleState b = a;
  for (int k = 0; k < 3000; ++k) {
    const VehicleInput in = VaryingInput(k, 10.0);
    const VehicleOutput oa = Step(m, road, in, kDt, &a);
    const VehicleOutput ob = Step(m, road, in, kDt, &b);
    ASSERT_TRUE(oa.finite);
    ASSERT_EQ(oa.dissipated_power, ob.dissipated_power);
  }
  EXPECT_EQ(a.position_W, b.position_W);
  EXPECT_EQ(a.velocity_B, b.velocity_B);
  EXPECT_EQ(a.angular_velocity_B, b.angular_velocity_B);
  EXPECT_EQ(a.orientation_WB.coeffs(), b.orientation_WB.coeffs());
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(a.wheels[i].steer_angle, b.wheels[i].steer_angle);
    EXPECT_EQ(a.wheels[i].spin_rate, b.wheels[i].spin_rate);
    EXPECT_EQ(a.wheels[i].slip.kappa, b.wheels[i].slip.kappa);
    EXPECT_EQ(a.wheels[i].bore_angle, b.wheels[i].bore_angle);
  }
}

// the step that writes into a kept output gives the returned output's every field, to the bit,
// also into an output that holds garbage from before (here: NaN in every byte pattern) and
// through a lift-off (a wheel's slip and outputs drop to zero)
TEST(VehicleModelTest, StepIntoAKeptOutputGivesTheReturnedOutput) {
  const VehicleModel& m = Robot();
  const Road road = RoughRoad();
  VehicleState a = InitialState(m, road, Pose2{}, 5.0);
  VehicleState b = a;
  VehicleOutput kept;
  std::memset(static_cast<void*>(&kept), 0xff, sizeof(kept));
  int lifted_steps = 0;
  for (int k = 0; k < 3000; ++k) {
    const VehicleInput in = VaryingInput(k, 20.0);
    if (k == 1000) a.velocity_B.z() = b.velocity_B.z() = 1.5;  // a hop: the wheels lift
    const VehicleOutput returned = Step(m, road, in, kDt, &a);
    Step(m, road, in, kDt, &b, &kept);
    lifted_steps += returned.wheels_lifted > 0 ? 1 : 0;
    ASSERT_EQ(returned.wheel_count, kept.wheel_count);
    // every field but the padding and the wheels beyond wheel_count
    const auto same = [](double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; };
    ASSERT_TRUE(same(returned.pose.x, kept.pose.x) && same(returned.pose.y, kept.pose.y) &&
                same(returned.pose.theta, kept.pose.theta) && same(returned.z, kept.z) &&
                same(returned.roll, kept.roll) && same(returned.pitch, kept.pitch) &&
                same(returned.speed, kept.speed))
        << k;
    ASSERT_TRUE(same(returned.twist_B.vx, kept.twist_B.vx) &&
                same(returned.twist_B.vy, kept.twist_B.vy) &&
                same(returned.twist_B.omega, kept.twist_B.omega))
        << k;
    for (int j = 0; j < 3; ++j)
      ASSERT_TRUE(same(returned.acceleration_B(j), kept.acceleration_B(j)));
    ASSERT_TRUE(same(returned.kinetic_energy, kept.kinetic_energy) &&
                same(returned.potential_energy, kept.potential_energy) &&
                same(returned.dissipated_power, kept.dissipated_power) &&
                same(returned.drive_power, kept.drive_power))
        << k;
    ASSERT_EQ(returned.wheels_lifted, kept.wheels_lifted) << k;
    ASSERT_EQ(returned.finite, kept.finite) << k;
    for (int i = 0; i < returned.wheel_count; ++i) {
      const WheelOutput& r = returned.wheels[i];
      const WheelOutput& q = kept.wheels[i];
      const double rv[] = {r.steer_angle,  r.steer_rate,   r.spin_rate,    r.fz,
                           r.fx,           r.fy,           r.mz,           r.bore_torque,
                           r.slip_ratio,   r.slip_angle,   r.camber,       r.motor_torque,
                           r.drive_torque, r.brake_torque, r.steer_torque, r.effective_radius,
                           r.mu,           r.contact_x,    r.contact_y};
      const double qv[] = {q.steer_angle,  q.steer_rate,   q.spin_rate,    q.fz,
                           q.fx,           q.fy,           q.mz,           q.bore_torque,
                           q.slip_ratio,   q.slip_angle,   q.camber,       q.motor_torque,
                           q.drive_torque, q.brake_torque, q.steer_torque, q.effective_radius,
                           q.mu,           q.contact_x,    q.contact_y};
      for (std::size_t f = 0; f < std::size(rv); ++f)
        ASSERT_TRUE(same(rv[f], qv[f])) << k << " " << f;
      ASSERT_EQ(r.in_contact, q.in_contact);
      ASSERT_EQ(r.motor_saturated, q.motor_saturated);
    }
  }
  EXPECT_GT(lifted_steps, 0);  // the hop lifted the wheels
  EXPECT_EQ(a.position_W, b.position_W);
  EXPECT_EQ(a.orientation_WB.coeffs(), b.orientation_WB.coeffs());
}

// skipping the energy terms changes no bit of the motion, and leaves those terms at 0
TEST(VehicleModelTest, SkippedEnergiesLeaveTheMotionAsItIs) {
  const VehicleModel& m = Robot();
  const Road road = RoughRoad();
  VehicleState a = InitialState(m, road, Pose2{}, 5.0);
  VehicleState b = a;
  VehicleOutput computed;
  VehicleOutput skipped;
  for (int k = 0; k < 3000; ++k) {
    const VehicleInput in = VaryingInput(k, 20.0);
    if (k == 1000) a.velocity_B.z() = b.velocity_B.z() = 1.5;  // a hop: the wheels lift
    Step(m, road, in, kDt, &a, &computed, Energies::kComputed);
    Step(m, road, in, kDt, &b, &skipped, Energies::kSkipped);
    ASSERT_EQ(std::memcmp(a.position_W.data(), b.position_W.data(), 3 * sizeof(double)), 0) << k;
    ASSERT_EQ(std::memcmp(a.orientation_WB.coeffs().data(), b.orientation_WB.coeffs().data(),
                          4 * sizeof(double)),
              0)
        << k;
    ASSERT_EQ(std::memcmp(a.velocity_B.data(), b.velocity_B.data(), 3 * sizeof(double)), 0) << k;
    ASSERT_EQ(
        std::memcmp(a.angular_velocity_B.data(), b.angular_velocity_B.data(), 3 * sizeof(double)),
        0)
        << k;
    ASSERT_EQ(std::memcmp(a.wheels.data(), b.wheels.data(), sizeof(a.wheels)), 0) << k;
    for (int i = 0; i < computed.wheel_count; ++i) {  // the doubles, then the flags
      ASSERT_EQ(
          std::memcmp(&computed.wheels[i], &skipped.wheels[i], offsetof(WheelOutput, in_contact)),
          0)
          << k;
      ASSERT_EQ(computed.wheels[i].in_contact, skipped.wheels[i].in_contact);
      ASSERT_EQ(computed.wheels[i].motor_saturated, skipped.wheels[i].motor_saturated);
    }
    ASSERT_EQ(skipped.kinetic_energy, 0.0);
    ASSERT_EQ(skipped.potential_energy, 0.0);
    ASSERT_EQ(skipped.dissipated_power, 0.0);
    ASSERT_EQ(skipped.drive_power, 0.0);
    ASSERT_EQ(computed.finite, skipped.finite);
  }
  EXPECT_GT(computed.kinetic_energy, 0.0);  // the computed ones are there
  EXPECT_GT(computed.potential_energy, 0.0);
}

// a uniform road (flat, one μ) skips the per-wheel road queries; a friction patch the vehicle
// never reaches makes them run, and the states are the same to the bit
TEST(VehicleModelTest, UniformRoadShortcutGivesTheQueriedRoadsStates) {
  const VehicleModel& m = Robot();
  RoadSpec uniform_spec;
  uniform_spec.friction.mu = 0.8;
  RoadSpec patched_spec = uniform_spec;
  patched_spec.friction.patches.push_back(FrictionPatch{1e5, 1e5 + 1.0, -1.0, 1.0, 0.1});
  const Road uniform(uniform_spec);
  const Road patched(patched_spec);
  ASSERT_TRUE(uniform.IsUniform());
  ASSERT_FALSE(patched.IsUniform());
  VehicleState a = InitialState(m, uniform, Pose2{}, 6.0);
  VehicleState b = InitialState(m, patched, Pose2{}, 6.0);
  for (int k = 0; k < 2000; ++k) {
    VehicleInput in;
    for (int i = 0; i < 4; ++i) {
      in.motor_torque[i] = 15.0 * std::sin(0.004 * k + i);
      in.steer_torque[i] = 25.0 * std::cos(0.003 * k);
    }
    const VehicleOutput oa = Step(m, uniform, in, kDt, &a);
    const VehicleOutput ob = Step(m, patched, in, kDt, &b);
    ASSERT_EQ(oa.wheels[0].mu, 0.8);
    ASSERT_EQ(oa.wheels[2].fx, ob.wheels[2].fx) << "step " << k;
  }
  EXPECT_EQ(a.position_W, b.position_W);
  EXPECT_EQ(a.orientation_WB.coeffs(), b.orientation_WB.coeffs());
  for (int i = 0; i < 4; ++i) EXPECT_EQ(a.wheels[i].road_height, b.wheels[i].road_height);
}

TEST(VehicleModelTest, StepRefusesNoVehicleAndBadStep) {
  const VehicleModel none;  // no vehicle: no wheels
  EXPECT_EQ(none.wheel_count(), 0u);
  const Road road;
  VehicleState s = InitialState(Robot(), road, Pose2{}, 0.0);
  EXPECT_TRUE(Step(Robot(), road, VehicleInput{}, kDt, &s).finite);
  EXPECT_FALSE(Step(none, road, VehicleInput{}, kDt, &s).finite);
  VehicleOutput out;
  Step(none, road, VehicleInput{}, kDt, &s, &out);
  EXPECT_FALSE(out.finite);
  EXPECT_EQ(out.wheel_count, 0);
  EXPECT_FALSE(Step(Robot(), road, VehicleInput{}, 0.0, &s).finite);
  VehicleState bad = s;
  bad.velocity_B.x() = std::nan("");
  EXPECT_FALSE(Step(Robot(), road, VehicleInput{}, kDt, &bad).finite);
}

}  // namespace
}  // namespace omnisteer::plant
