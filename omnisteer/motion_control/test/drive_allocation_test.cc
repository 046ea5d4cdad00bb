// The drive allocation against statics and linear algebra worked by hand (drive_allocation.h).

#include "omnisteer/motion_control/drive_allocation.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numeric>

namespace omnisteer::motion_control {
namespace {

// a rectangle: wheelbase 2·a, track 2·b, wheels fl, fr, rl, rr
constexpr double kA = 0.6;
constexpr double kB = 0.5;
const std::array<Vector2, 4> kWheels = {Vector2(kA, kB), Vector2(kA, -kB), Vector2(-kA, kB),
                                        Vector2(-kA, -kB)};
const std::array<double, 4> kStraight = {0.0, 0.0, 0.0, 0.0};
const std::array<double, 4> kEqual = {1.0, 1.0, 1.0, 1.0};
const Eigen::Vector3d kForward(1.0, 0.0, 0.0);

std::array<double, 4> Apply(const DriveProjection& p, std::array<double, 4> x) {
  p.Apply(x);
  return x;
}

TEST(DriveAllocationTest, LoadsAreTheStaticsOfTheRigidBodyWithLoadTransfer) {
  DriveAllocationParams params;
  params.mass = 300.0;
  params.cog_height = 0.25;
  params.gravity = 10.0;
  std::array<double, 4> loads{};
  EstimateWheelLoads(params, MakeWheelLoadModel(kWheels), kWheels, Vector2::Zero(), loads);
  for (double f : loads) EXPECT_NEAR(f, 750.0, 1e-9);  // m·g/4
  // braking at 5 m/s²: the axle load moves by m·a·h/L = 300·5·0.25/1.2 = 312.5 N to the front
  EstimateWheelLoads(params, MakeWheelLoadModel(kWheels), kWheels, Vector2(-5.0, 0.0), loads);
  EXPECT_NEAR(loads[0], 750.0 + 312.5 / 2.0, 1e-9);
  EXPECT_NEAR(loads[1], 750.0 + 312.5 / 2.0, 1e-9);
  EXPECT_NEAR(loads[2], 750.0 - 312.5 / 2.0, 1e-9);
  EXPECT_NEAR(std::accumulate(loads.begin(), loads.end(), 0.0), 3000.0, 1e-9);
  // cornering to the left at 4 m/s²: m·a·h/T = 300·4·0.25/1.0 = 300 N to the right side
  EstimateWheelLoads(params, MakeWheelLoadModel(kWheels), kWheels, Vector2(0.0, 4.0), loads);
  EXPECT_NEAR(loads[1] - loads[0], 300.0, 1e-9);
  EXPECT_NEAR(loads[3] - loads[2], 300.0, 1e-9);
  // a load that would be negative is held at its floor
  EstimateWheelLoads(params, MakeWheelLoadModel(kWheels), kWheels, Vector2(40.0, 0.0), loads);
  EXPECT_NEAR(loads[0], params.min_load_share * 750.0, 1e-9);
}

TEST(DriveAllocationTest, FightingPatternsMakeNoWrenchAndAreDropped) {
  const DriveProjection along(kWheels, kStraight, kEqual, kForward);
  const DriveProjection full(kWheels, kStraight, kEqual);
  // front braking against the driving rear, and the diagonal pattern
  for (const std::array<double, 4>& fight : {std::array<double, 4>{-140.0, -140.0, 140.0, 140.0},
                                             std::array<double, 4>{50.0, -50.0, -50.0, 50.0}}) {
    EXPECT_NEAR(along.Wrench(fight).norm(), 0.0, 1e-12);
    for (double x : Apply(along, fight)) EXPECT_NEAR(x, 0.0, 1e-12);
    for (double x : Apply(full, fight)) EXPECT_NEAR(x, 0.0, 1e-12);
  }
  // four equal torques are what they ask for
  for (double x : Apply(along, {30.0, 30.0, 30.0, 30.0})) EXPECT_NEAR(x, 30.0, 1e-12);
}

TEST(DriveAllocationTest, TheDriveForceIsSplitByLoadAndKeepsItsWrench) {
  // loads 1 : 1 : 3 : 3, 160 N m asked in all, however the loops asked for it
  const std::array<double, 4> loads = {1.0, 1.0, 3.0, 3.0};
  const DriveProjection p(kWheels, kStraight, loads, kForward);
  const std::array<double, 4> split = Apply(p, {100.0, 60.0, 0.0, 0.0});
  EXPECT_NEAR(split[0], 20.0, 1e-12);
  EXPECT_NEAR(split[1], 20.0, 1e-12);
  EXPECT_NEAR(split[2], 60.0, 1e-12);
  EXPECT_NEAR(split[3], 60.0, 1e-12);
  EXPECT_NEAR(p.Wrench(split).x(), 160.0, 1e-12);
  // a projection: applied twice, it changes nothing more
  const std::array<double, 4> again = Apply(p, split);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(again[i], split[i], 1e-12);
  // without a direction the yaw moment of the torques is kept too: left against right
  const DriveProjection full(kWheels, kStraight, kEqual);
  const std::array<double, 4> yaw = {-10.0, 10.0, -10.0, 10.0};  // right wheels push: yaw left
  const std::array<double, 4> kept = Apply(full, yaw);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(kept[i], yaw[i], 1e-12);
  for (double x : Apply(p, yaw)) EXPECT_NEAR(x, 0.0, 1e-12);  // along the motion: no work
}

TEST(DriveAllocationTest, TurningOnTheSpotKeepsTheYawMoment) {
  // wheels tangential to their circle about the CoG, the motion a pure rotation
  std::array<double, 4> headings{};
  for (int i = 0; i < 4; ++i) headings[i] = std::atan2(kWheels[i].x(), -kWheels[i].y());
  const double l = DriveLength(kWheels);
  EXPECT_NEAR(l, std::hypot(kA, kB), 1e-12);
  const DriveProjection p(kWheels, headings, kEqual, Eigen::Vector3d(0.0, 0.0, 1.0));
  const std::array<double, 4> spin = Apply(p, {40.0, 0.0, 0.0, 0.0});
  for (double x : spin) EXPECT_NEAR(x, 10.0, 1e-12);  // the moment shared by four
  EXPECT_NEAR(p.Wrench(spin).z(), 40.0, 1e-12);       // every wheel at the same arm ℓ
}

WheelSpeedControllerParams Loop() {
  WheelSpeedControllerParams w;
  w.inertia = 1.0;
  w.P_motion = 10.0;
  w.I_motion = 20.0;
  w.a_w_motion = 0.0;
  w.gear_ratio = 1.0;
  w.motor_max_torque = 100.0;
  w.motor_min_torque = -100.0;
  return w;
}

TEST(DriveAllocationTest, TheLoopsSplitTheirDemandAndKeepNoFightInTheirIntegrals) {
  const WheelSpeedControllerParams w = Loop();
  // the front wheels 1 rad/s too slow, the rear 1 rad/s too fast: a pure fight, no body demand
  std::array<WheelSpeedControllerInput, 4> in = {
      {{41.0, 40.0, 0.0}, {41.0, 40.0, 0.0}, {39.0, 40.0, 0.0}, {39.0, 40.0, 0.0}}};
  std::array<WheelSpeedControllerState, 4> states{};
  std::array<WheelSpeedControllerOutput, 4> out{};
  const std::array<double, 4> ground = {40.0, 40.0, 40.0, 40.0};
  const std::array<bool, 4> free{};
  for (int k = 0; k < 100; ++k) {
    StepAllocatedWheels(w, kWheels, kStraight, kEqual, kForward, SlipBand{}, ground, free, in, 0.01,
                        states, out);
  }
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(out[i].torque, 0.0, 1e-9);       // the per-wheel loops would give ±J·(P + I·t)
    EXPECT_NEAR(states[i].integral, 0.0, 1e-9);  // and wind up ±20 rad/s² in a second
  }
  // one rad/s too slow everywhere: J·(P·e + u) on each wheel, u = I·e·t
  in = {{{41.0, 40.0, 0.0}, {41.0, 40.0, 0.0}, {41.0, 40.0, 0.0}, {41.0, 40.0, 0.0}}};
  states = {};
  StepAllocatedWheels(w, kWheels, kStraight, kEqual, kForward, SlipBand{}, ground, free, in, 0.01,
                      states, out);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(out[i].torque, 10.0, 1e-9);
    EXPECT_NEAR(states[i].integral, 0.2, 1e-12);
  }
}

TEST(DriveAllocationTest, AWheelBeyondItsSlipBandIsHeldBackAndAFreeWheelRollsWithoutTorque) {
  const WheelSpeedControllerParams w = Loop();
  const std::array<double, 4> ground = {40.0, 40.0, 40.0, 40.0};
  // wheel 0 spins at 48 rad/s on 40 rad/s of ground: band 0.1·40 + 1 = 5 rad/s, 3 rad/s beyond
  std::array<WheelSpeedControllerInput, 4> in = {
      {{45.0, 48.0, 0.0}, {45.0, 44.0, 0.0}, {45.0, 44.0, 0.0}, {45.0, 44.0, 0.0}}};
  std::array<WheelSpeedControllerState, 4> states{};
  std::array<WheelSpeedControllerOutput, 4> out{};
  std::array<bool, 4> free{};
  StepAllocatedWheels(w, kWheels, kStraight, kEqual, kForward, SlipBand{}, ground, free, in, 0.0,
                      states, out);
  // demand J·P·Σe = 10·(−3 + 1 + 1 + 1) = 0 split equally, and −J·P·3 on the spinning wheel
  EXPECT_NEAR(out[0].torque, -30.0, 1e-9);
  for (int i = 1; i < 4; ++i) EXPECT_NEAR(out[i].torque, 0.0, 1e-9);
  // wheel 3 re-orienting: no torque; the others carry the demand, split among three
  free[3] = true;
  in = {{{41.0, 40.0, 0.0}, {41.0, 40.0, 0.0}, {41.0, 40.0, 0.0}, {0.0, 40.0, 0.0}}};
  states[3].integral = 7.0;
  StepAllocatedWheels(w, kWheels, kStraight, kEqual, kForward, SlipBand{}, ground, free, in, 0.01,
                      states, out);
  EXPECT_EQ(out[3].torque, 0.0);
  EXPECT_EQ(states[3].integral, 0.0);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(out[i].torque, 10.0, 1e-9);
}

TEST(DriveAllocationTest, WhatAMotorCannotGiveGoesToTheOthers) {
  WheelSpeedControllerParams w = Loop();
  w.P_motion = 1.0;
  w.I_motion = 1.0;
  // loads 1 : 1 : 3 : 3 and 480 N m asked: 60, 60, 180, 180, but the limit is 100
  const std::array<double, 4> loads = {1.0, 1.0, 3.0, 3.0};
  const std::array<double, 4> ground = {40.0, 40.0, 40.0, 40.0};
  std::array<WheelSpeedControllerInput, 4> in{};
  for (auto& x : in) x = {40.0, 40.0, 120.0};  // no speed error, 120 N m restoring each
  std::array<WheelSpeedControllerState, 4> states{};
  std::array<WheelSpeedControllerOutput, 4> out{};
  const std::array<bool, 4> free{};
  StepAllocatedWheels(w, kWheels, kStraight, loads, kForward, SlipBand{}, ground, free, in, 0.01,
                      states, out);
  EXPECT_NEAR(out[2].torque, 100.0, 1e-9);
  EXPECT_NEAR(out[3].torque, 100.0, 1e-9);
  EXPECT_NEAR(out[0].torque, 100.0, 1e-9);  // 60 + the 80 the rear could not give, to the limit
  EXPECT_NEAR(out[1].torque, 100.0, 1e-9);
  EXPECT_TRUE(out[0].saturated && out[2].saturated);
  // with room left, the wrench is kept: 320 N m asked, 40 40 120 120 → 80 80 80 80
  for (auto& x : in) x = {40.0, 40.0, 80.0};
  StepAllocatedWheels(w, kWheels, kStraight, loads, kForward, SlipBand{}, ground, free, in, 0.01,
                      states, out);
  double total = 0.0;
  for (const auto& o : out) total += o.torque;
  EXPECT_NEAR(total, 320.0, 1e-6);
  EXPECT_NEAR(out[2].torque, 100.0, 1e-9);
  EXPECT_NEAR(out[0].torque, 60.0, 1e-9);
}

TEST(DriveAllocationTest, AWheelsFrictionEstimateFallsWhenItSlipsAndRecoversAfter) {
  DriveAllocationParams p;  // μ₀ 1.0, recovery 1 s
  // inside the band: 40 rad/s on 40.5 of ground (band 0.1·40.5 + 1)
  EXPECT_FALSE(BeyondSlipBand(p.slip, 40.0, 40.5));
  EXPECT_TRUE(BeyondSlipBand(p.slip, 30.0, 40.5));  // locking
  EXPECT_TRUE(BeyondSlipBand(p.slip, 3.0, 0.0));    // spinning at standstill
  // slipping with 107.5 N m of tyre torque on 1000 N at R = 0.215 m: μ = 0.5
  double mu =
      UpdateFrictionEstimate(p, 1.0, true, -107.5, 0.215, 1000.0, FrictionRecoveryGain(p, 0.005));
  EXPECT_NEAR(mu, 0.5, 1e-12);
  // a lower reading lowers it further, a higher one while slipping does not raise it
  EXPECT_NEAR(
      UpdateFrictionEstimate(p, mu, true, 200.0, 0.215, 1000.0, FrictionRecoveryGain(p, 0.005)),
      0.5, 1e-12);
  // gripping again: first order back to μ₀, 1 − e⁻¹ of the way in one time constant
  for (int k = 0; k < 200; ++k)
    mu = UpdateFrictionEstimate(p, mu, false, 0.0, 0.215, 1000.0, FrictionRecoveryGain(p, 0.005));
  EXPECT_NEAR(mu, 1.0 - 0.5 * std::exp(-1.0), 1e-9);
  // never below its floor
  EXPECT_EQ(
      UpdateFrictionEstimate(p, 1.0, true, 0.0, 0.215, 1000.0, FrictionRecoveryGain(p, 0.005)),
      p.min_friction);
}

TEST(DriveAllocationTest, ValidateNamesTheKey) {
  DriveAllocationParams p;
  p.min_load_share = 0.0;
  p.slip.band = -1.0;
  const std::vector<std::string> problems = Validate(p);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_NE(problems[0].find("controller.drive.slip_band"), std::string::npos);
  EXPECT_NE(problems[1].find("controller.drive.min_load_share"), std::string::npos);
}

}  // namespace
}  // namespace omnisteer::motion_control
