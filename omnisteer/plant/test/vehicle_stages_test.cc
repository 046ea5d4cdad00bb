// Each stage of the vehicle step (omnisteer/plant/internal/vehicle_stages.h) on its own, against
// statics, the closed forms of one semi-implicit Euler step and the single-tyre Magic Formula.

#include "omnisteer/plant/internal/vehicle_stages.h"

#include <gtest/gtest.h>

#include <cmath>

#include "omnisteer/plant/tyre/magic_formula_params.h"

namespace omnisteer::plant::stages {
namespace {

constexpr double kDt = 1e-3;

const VehicleModel& Robot() {
  static const VehicleModel model =
      ThesisRobotModel(LoadMagicFormulaParams("data/tyres/robot_10in.tir"));
  return model;
}

const Road& Flat() {
  static const Road road{RoadSpec{}};
  return road;
}

// the batch of the four wheels of `s` with no input
WheelBatch BatchOf(const VehicleState& s) {
  WheelBatch in;
  for (int k = 0; k < 4; ++k) {
    in.delta[k] = s.wheels[k].steer_angle;
    in.rate[k] = s.wheels[k].steer_rate;
    in.omega[k] = s.wheels[k].spin_rate;
    in.kappa0[k] = s.wheels[k].slip.kappa;
    in.tan_alpha0[k] = s.wheels[k].slip.tan_alpha;
    in.bore0[k] = s.wheels[k].bore_angle;
    in.road_height0[k] = s.wheels[k].road_height;
    in.friction_override[k] = std::nan("");
  }
  in.steer_free = Robot().derived().wheel_lanes[0].steer_free;
  return in;
}

// at rest in its static pose each wheel carries its static load, Fz = kz·ρ, at a contact point
// R0 − ρ below the wheel centre, and the loads carry the weight
TEST(VehicleStagesTest, ContactAtRestGivesTheStaticLoads) {
  const VehicleModel& m = Robot();
  const VehicleState s = InitialState(m, Flat(), Pose2{0.0, 0.0, 0.3}, 0.0);
  const StepContext c = MakeStepContext(m, Flat(), s, kDt);
  const ContactLanes k = Contact(c, m.derived().wheel_lanes[0], BatchOf(s), 4);
  double sum = 0.0;
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(k.fz[i], m.derived().static_load[i], 1e-6 * m.derived().static_load[i]) << i;
    EXPECT_NEAR(k.rho[i], m.derived().static_deflection[i], 1e-9) << i;
    EXPECT_NEAR(k.contact_W.z[i], 0.0, 1e-9) << i;
    // the wheel heading is the body's: yaw 0.3 rad, wheels straight
    EXPECT_NEAR(k.ex_x[i], std::cos(0.3), 1e-12);
    EXPECT_NEAR(k.ex_y[i], std::sin(0.3), 1e-12);
    EXPECT_EQ(k.vx[i], 0.0);
    EXPECT_TRUE(k.in_contact[i] != 0);
    sum += k.fz[i];
  }
  EXPECT_NEAR(sum, m.params().mass * m.params().gravity, 1e-6 * sum);
}

// rolling at 2 m/s with a wheel steered 0.2 rad: the wheel-centre speed along its heading is
// v·cos δ, across it −v·sin δ (the contact point moves with the centre without yaw rate)
TEST(VehicleStagesTest, ContactVelocitiesAreThoseOfTheWheelFrame) {
  const VehicleModel& m = Robot();
  const VehicleState s = InitialState(m, Flat(), Pose2{}, 2.0);
  WheelBatch in = BatchOf(s);
  in.delta[1] = 0.2;
  const ContactLanes k = Contact(MakeStepContext(m, Flat(), s, kDt), m.derived().wheel_lanes[0],
                                 in, 4);
  EXPECT_NEAR(k.vx[1], 2.0 * std::cos(0.2), 1e-9);
  EXPECT_NEAR(k.vsy[1], -2.0 * std::sin(0.2), 1e-9);
  EXPECT_NEAR(k.vx[0], 2.0, 1e-9);
  EXPECT_NEAR(k.vsy[0], 0.0, 1e-9);
}

// a free-rolling wheel (Ω·Re = Vx) keeps κ' = 0; the lifted lane (no load) is not loaded
TEST(VehicleStagesTest, SlipsOfAFreeRollingWheelStayZero) {
  const VehicleModel& m = Robot();
  VehicleState s = InitialState(m, Flat(), Pose2{}, 3.0);
  const StepContext c = MakeStepContext(m, Flat(), s, kDt);
  WheelBatch in = BatchOf(s);
  const ContactLanes k = Contact(c, m.derived().wheel_lanes[0], in, 4);
  SlipLanes sl = Slips(c, in, k);
  for (int i = 0; i < 4; ++i) in.omega[i] = k.vx[i] / sl.re[i];
  in.kappa0 = Lanes{};
  sl = Slips(c, in, k);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(sl.kappa[i], 0.0, 1e-12) << i;
    EXPECT_NEAR(sl.alpha[i], 0.0, 1e-12) << i;
    EXPECT_TRUE(sl.loaded[i] != 0);
    // Re between the loaded radius R0 − ρ and R0
    EXPECT_LT(sl.re[i], m.derived().unloaded_radius);
    EXPECT_GT(sl.re[i], m.derived().unloaded_radius - k.rho[i]);
  }
}

// with the slips as they were at the start (no patch deflection rate) the forces are the Magic
// Formula's own, lane by lane, for the mirrored tyre of the right-hand wheels too
TEST(VehicleStagesTest, TyreForcesWithoutDeflectionRateAreTheMagicFormulas) {
  const VehicleModel& m = Robot();
  const VehicleState s = InitialState(m, Flat(), Pose2{}, 2.0);
  const StepContext c = MakeStepContext(m, Flat(), s, kDt);
  const WheelLanes& wl = m.derived().wheel_lanes[0];
  WheelBatch in = BatchOf(s);
  const ContactLanes k = Contact(c, wl, in, 4);
  SlipLanes sl = Slips(c, in, k);
  sl.kappa = Lanes{0.05, -0.03, 0.0, 0.1};
  sl.alpha = Lanes{0.02, -0.04, 0.01, 0.0};
  for (int i = 0; i < 4; ++i) sl.tan_alpha[i] = std::tan(sl.alpha[i]);
  in.kappa0 = sl.kappa;
  in.tan_alpha0 = sl.tan_alpha;
  const TyreForceLanes f = TyreForces(c, wl, in, k, sl);
  for (int i = 0; i < 4; ++i) {
    MagicFormulaInput x;
    x.fz = k.fz[i];
    x.kappa = sl.kappa[i];
    x.alpha = wl.mirror[i] * sl.alpha[i];
    x.gamma = wl.mirror[i] * sl.gamma[i];
    x.vx = k.vx[i];
    x.friction_scale = k.mu[i];
    const MagicFormulaOutput one = EvaluateMagicFormula(m.derived().tyre, x);
    EXPECT_NEAR(f.fx[i], one.fx, 1e-9 * std::abs(one.fx) + 1e-9) << i;
    EXPECT_NEAR(f.fy[i], wl.mirror[i] * one.fy, 1e-9 * std::abs(one.fy) + 1e-9) << i;
    EXPECT_NEAR(f.mz[i], wl.mirror[i] * one.mz, 1e-9 * std::abs(one.mz) + 1e-9) << i;
    EXPECT_TRUE(f.clamped[i] == 0);
  }
}

// a change of κ' over the step adds the carcass damping c_x·σκ·Δκ'/dt to Fx
TEST(VehicleStagesTest, TyreForcesAddTheCarcassDampingOfTheDeflectionRate) {
  const VehicleModel& m = Robot();
  const VehicleState s = InitialState(m, Flat(), Pose2{}, 2.0);
  const StepContext c = MakeStepContext(m, Flat(), s, kDt);
  const WheelLanes& wl = m.derived().wheel_lanes[0];
  WheelBatch in = BatchOf(s);
  const ContactLanes k = Contact(c, wl, in, 4);
  SlipLanes sl = Slips(c, in, k);
  sl.kappa = Lanes{0.01, 0.01, 0.01, 0.01};
  in.kappa0 = sl.kappa;
  const TyreForceLanes still = TyreForces(c, wl, in, k, sl);
  in.kappa0 = Lanes{0.0099, 0.0099, 0.0099, 0.0099};
  const TyreForceLanes moving = TyreForces(c, wl, in, k, sl);
  for (int i = 0; i < 4; ++i) {
    const double sigma = std::max(sl.sigma_kappa[i], m.params().relaxation.min_length);
    const double damping = m.derived().patch_damping_x * sigma * 1e-4 / kDt;
    EXPECT_NEAR(moving.fx[i] - still.fx[i], damping, 1e-6 * damping) << i;
  }
}

// no tyre force, no brake: Ω grows by dt·(drive torque)/J with the drive torque
// ratio·η·T_motor; the steering joint, free of friction here, moves by
// δ̇' = δ̇ + dt·(T − c·δ̇)/J_s and δ' = δ + dt·δ̇'
TEST(VehicleStagesTest, WheelDynamicsIsOneSemiImplicitEulerStep) {
  const VehicleModel& m = Robot();
  const VehicleState s = InitialState(m, Flat(), Pose2{}, 0.0);
  StepContext c = MakeStepContext(m, Flat(), s, kDt);
  WheelLanes wl = m.derived().wheel_lanes[0];
  wl.steer_friction = Lanes{};
  WheelBatch in = BatchOf(s);
  in.motor_in = Lanes{5.0, -5.0, 1e3, 0.0};  // the third beyond the motor's peak torque
  in.steer_in = Lanes{2.0, 0.0, 0.0, 0.0};
  in.rate = Lanes{0.0, 0.5, 0.0, 0.0};
  ContactLanes k = Contact(c, wl, in, 4);
  k.fz = Lanes{};  // no rolling resistance
  k.vx = Lanes{10.0, 10.0, 10.0, 10.0};
  const SlipLanes sl = Slips(c, in, k);
  const TyreForceLanes f{};  // no tyre force or moment
  const WheelMotionLanes w = WheelDynamics(c, wl, in, k, sl, f);
  const MotorParams& motor = m.params().motor;
  const double gain = motor.gear_ratio * motor.gear_efficiency;
  EXPECT_DOUBLE_EQ(w.drive_torque[0], 5.0 * gain);
  EXPECT_DOUBLE_EQ(w.drive_torque[1], -5.0 * gain);
  EXPECT_DOUBLE_EQ(w.motor_torque[2], motor.peak_torque);
  for (int i = 0; i < 3; ++i) {
    // from rest: Ω' = dt·T_drive/J
    EXPECT_NEAR(w.omega_new[i], kDt * w.drive_torque[i] / m.derived().spin_inertia[i], 1e-12)
        << i;
  }
  const double js = wl.steer_inertia[0];
  EXPECT_NEAR(w.rate_new[0], kDt * 2.0 / js, 1e-12);
  EXPECT_NEAR(w.angle_new[0], kDt * w.rate_new[0], 1e-15);
  const double rate1 = 0.5 + kDt * (-wl.steer_damping[1] * 0.5) / wl.steer_inertia[1];
  EXPECT_NEAR(w.rate_new[1], rate1, 1e-12);
  EXPECT_TRUE(w.non_finite_input[0] == 0);
}

// a torque below the joint's Coulomb friction leaves a standing joint standing; a joint at its
// stop keeps the stop and no rate into it
TEST(VehicleStagesTest, WheelDynamicsHoldsAStuckJointAndTheStops) {
  const VehicleModel& m = Robot();
  const VehicleState s = InitialState(m, Flat(), Pose2{}, 0.0);
  const StepContext c = MakeStepContext(m, Flat(), s, kDt);
  const WheelLanes& wl = m.derived().wheel_lanes[0];
  WheelBatch in = BatchOf(s);
  in.steer_in = Lanes{0.5 * wl.steer_friction[0], 1e4, 0.0, 0.0};
  in.delta[1] = wl.max_steer_angle[1];
  const ContactLanes k = Contact(c, wl, in, 4);
  const SlipLanes sl = Slips(c, in, k);
  const WheelMotionLanes w = WheelDynamics(c, wl, in, k, sl, TyreForceLanes{});
  // (to the rounding of rate − dt·friction/J)
  EXPECT_NEAR(w.rate_new[0], 0.0, 1e-15);
  EXPECT_NEAR(w.angle_new[0], in.delta[0], 1e-18);
  EXPECT_NEAR(std::abs(w.joint_friction[0]), 0.5 * wl.steer_friction[0], 1e-12);
  EXPECT_EQ(w.angle_new[1], wl.max_steer_angle[1]);
  EXPECT_EQ(w.rate_new[1], 0.0);
  // a held joint does not move whatever the torque
  in.steer_free[1] = 0;
  in.delta[1] = 0.0;
  const WheelMotionLanes held = WheelDynamics(c, wl, in, k, sl, TyreForceLanes{});
  EXPECT_EQ(held.angle_new[1], 0.0);
  EXPECT_EQ(held.rate_new[1], 0.0);
}

// one wheel's longitudinal force F at the contact point r: the chassis gets F and r × F, plus
// Re·F about the spin axis (the part the spin DOF passes on)
TEST(VehicleStagesTest, WheelLoadsAreTheForceAtTheContactPointAndTheJointReactions) {
  const VehicleModel& m = Robot();
  const VehicleState s = InitialState(m, Flat(), Pose2{}, 0.0);
  const StepContext c = MakeStepContext(m, Flat(), s, kDt);
  ContactLanes k;
  k.ex_x = Lanes{1.0, 1.0, 1.0, 1.0};
  k.ey_y = Lanes{1.0, 1.0, 1.0, 1.0};
  k.spin_B = Vec3Lanes{Lanes{}, Lanes{1.0, 1.0, 1.0, 1.0}, Lanes{}};
  k.r_contact_B = Vec3Lanes{Lanes{0.5, 0, 0, 0}, Lanes{0.4, 0, 0, 0}, Lanes{-0.25, 0, 0, 0}};
  SlipLanes sl;
  sl.re = Lanes{0.2, 0.2, 0.2, 0.2};
  TyreForceLanes f;
  f.fx = Lanes{100.0, 0.0, 0.0, 0.0};
  WheelMotionLanes w;
  ChassisLoadLanes loads;
  // the identity rotation of a state at rest is within 1e-3 rad of the static pitch and roll;
  // take it exactly
  StepContext flat = c;
  flat.rotation = Eigen::Matrix3d::Identity();
  AddWheelLoads(flat, k, sl, f, w, &loads);
  EXPECT_EQ(loads.force_B.x[0], 100.0);
  EXPECT_EQ(loads.force_B.y[0], 0.0);
  // r × F = (ry·Fz − rz·Fy, rz·Fx − rx·Fz, rx·Fy − ry·Fx) = (0, −0.25·100, −0.4·100), plus
  // Re·Fx = 20 N m about the spin axis (body y)
  EXPECT_DOUBLE_EQ(loads.moment_B.x[0], 0.0);
  EXPECT_DOUBLE_EQ(loads.moment_B.y[0], -0.25 * 100.0 + 0.2 * 100.0);
  EXPECT_DOUBLE_EQ(loads.moment_B.z[0], -0.4 * 100.0);
}

// no force, no moment, no spin: the chassis moves on at v (position + dt·v, orientation kept);
// a force F adds dt·F/m to the velocity and moves the position by dt·(v + dt·F/m)
TEST(VehicleStagesTest, IntegrateChassisIsSemiImplicitEuler) {
  const VehicleModel& m = Robot();
  VehicleState s;
  s.velocity_B = Eigen::Vector3d(2.0, -1.0, 0.0);
  const StepContext c = MakeStepContext(m, Flat(), s, kDt);
  const Eigen::Vector3d a0 =
      IntegrateChassis(c, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), &s);
  EXPECT_EQ(a0, Eigen::Vector3d::Zero());
  EXPECT_NEAR(s.position_W.x(), 2.0 * kDt, 1e-15);
  EXPECT_NEAR(s.position_W.y(), -1.0 * kDt, 1e-15);
  EXPECT_EQ(s.orientation_WB.coeffs(), Eigen::Quaterniond::Identity().coeffs());
  EXPECT_DOUBLE_EQ(s.time, kDt);
  VehicleState t;
  const StepContext ct = MakeStepContext(m, Flat(), t, kDt);
  const Eigen::Vector3d force(296.09, 0.0, 0.0);  // 1 m/s² for the robot's mass
  const Eigen::Vector3d a = IntegrateChassis(ct, force, Eigen::Vector3d::Zero(), &t);
  EXPECT_NEAR(a.x(), force.x() / m.params().mass, 1e-15);
  EXPECT_NEAR(t.velocity_B.x(), kDt * a.x(), 1e-18);
  EXPECT_NEAR(t.position_W.x(), kDt * kDt * a.x(), 1e-18);
}

}  // namespace
}  // namespace omnisteer::plant::stages
