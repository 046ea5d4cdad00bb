// Tests of the composed motion controller: the steering-law decision on the wheel model of
// eq. 4.38, the monitors and the controlled stop, parameter validation, determinism.

#include "omnisteer/motion_control/motion_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/core/units.h"
#include "omnisteer/trajectory/generators.h"
#include "omnisteer/trajectory/reference_builder.h"

namespace omnisteer::motion_control {
namespace {

ReferenceTable StraightTable() {
  StraightSpec spec;
  spec.length = 20.0;
  spec.speed = 2.0;
  spec.accelerate_distance = 2.0;
  spec.brake_distance = 2.0;
  return BuildReference(GenerateStraight(spec));
}

// J·δ̈ = M − M_r (eq. 4.38) with a constant restoring torque the observer does not know at
// the start; the steering loop of the motion controller (observer + super-twisting) at 5 ms,
// the wheel integrated exactly at 1 ms with the torque held. Returns |e| at t_end and the
// largest |e| after t_settle.
struct WheelRun {
  double final_error = 0.0;
  double max_error_after = 0.0;
};
WheelRun RunSteeringWheel(SteeringLaw law, double p, double U_s, double restoring_torque,
                          double target, double t_end, double t_settle) {
  MotionControllerParams params;
  params.steering.p = p;
  params.steering.U_s = U_s;
  const SteeringObserverModel observer = MakeSteeringObserverModel(params.steering_observer);
  const double J = params.steering.inertia;
  SteeringObserverState so;
  SteeringControllerState sc;
  double delta = 0.0, rate = 0.0, torque = 0.0;
  WheelRun run;
  const int ticks = static_cast<int>(std::lround(t_end / 0.001));
  for (int k = 0; k < ticks; ++k) {
    if (k % 5 == 0) {
      const SteeringObserverOutput o = Step(observer, {delta, torque}, 0.005, &so);
      double feed_forward = o.restoring_torque;
      if (law == SteeringLaw::kEquivalentControl) feed_forward += J * p * (0.0 - o.rate);
      torque = Step(params.steering, {target, 0.0, delta, o.rate, feed_forward}, 0.005, &sc).torque;
    }
    const double acceleration = (torque - restoring_torque) / J;
    delta += rate * 0.001 + 0.5 * acceleration * 0.001 * 0.001;
    rate += acceleration * 0.001;
    if (k * 0.001 >= t_settle) {
      run.max_error_after = std::max(run.max_error_after, std::abs(target - delta));
    }
  }
  run.final_error = std::abs(target - delta);
  return run;
}

// The decision of docs/closed_loop.md: with the thesis gains (p = 1, U_s = 0.409) and an
// unknown restoring torque of 15 N m, a 1 rad step converges with the equivalent-control
// term; the printed law (eq. 4.41) is recorded next to it.
TEST(MotionControllerTest, SteeringLawFromLargeErrorWithUnknownRestoringTorque) {
  for (double restoring : {0.0, 15.0}) {
    const WheelRun thesis =
        RunSteeringWheel(SteeringLaw::kThesis, 1.0, 0.409, restoring, 1.0, 20.0, 15.0);
    const WheelRun equivalent =
        RunSteeringWheel(SteeringLaw::kEquivalentControl, 1.0, 0.409, restoring, 1.0, 20.0, 15.0);
    std::printf(
        "M_r = %4.1f N m: thesis law |e(20 s)| = %.4g rad (max after 15 s %.4g), "
        "equivalent control |e(20 s)| = %.4g rad (max after 15 s %.4g)\n",
        restoring, thesis.final_error, thesis.max_error_after, equivalent.final_error,
        equivalent.max_error_after);
    EXPECT_LT(equivalent.max_error_after, 0.01) << "M_r = " << restoring;
  }
  // the tuned gains of the shipped scenarios (p = 20, U_s = 100): both laws converge fast
  for (SteeringLaw law : {SteeringLaw::kThesis, SteeringLaw::kEquivalentControl}) {
    const WheelRun tuned = RunSteeringWheel(law, 20.0, 100.0, 15.0, 1.0, 5.0, 2.5);
    std::printf("tuned, %s: max |e| after 2.5 s %.4g rad\n",
                law == SteeringLaw::kThesis ? "thesis law" : "equivalent control",
                tuned.max_error_after);
    EXPECT_LT(tuned.max_error_after, 0.01);
  }
}

MotionControllerModel DefaultModel() { return MakeMotionController({}); }

// The synthetic measurements of some tests stand still (a wheel that never moves, a speed that
// jumps once): the monitors of blocked joints and frozen channels (steering_response,
// wheel_speed_stale) would take them for the faults they are and stop the robot first, so the
// tests of the other monitors switch them off.
MotionControllerParams WithoutStaleMonitors(MotionControllerParams params = {}) {
  params.monitors.steering_response_time = 0.0;
  params.monitors.wheel_speed_stale_time = 0.0;
  return params;
}

RobotMeasurement AtStart(double yaw_offset) {
  RobotMeasurement m;
  m.pose_W = Pose2{0.0, 0.0, yaw_offset};
  return m;
}

TEST(MotionControllerTest, BodyAngleFaultStartsControlledStopAndIsLogged) {
  const ReferenceTable table = StraightTable();
  const MotionControllerModel model = DefaultModel();
  MotionControllerState state;
  // a yaw 1 rad off the reference: |e| > max_phi_error = 0.5 rad (Tab. B.1)
  RobotMeasurement m = AtStart(1.0);
  MotionControllerOutput out;
  bool first_fault = false;
  for (int k = 0; k < 5; ++k) {
    m.time = 0.005 * k;
    out = Step(model, table, m, &state);
    if (k == 0) first_fault = out.fault;  // at once, on the first step
  }
  EXPECT_TRUE(first_fault);
  EXPECT_EQ(state.mode, ControlMode::kStopped);  // standing already: stopped at once
  ASSERT_GE(state.log.count, 1u);
  EXPECT_EQ(state.log.events[0].monitor, Monitor::kBodyAngleError);
  EXPECT_TRUE(state.log.events[0].fault);
  EXPECT_NEAR(std::abs(state.log.events[0].value), 1.0, 0.05);
  // one event per rising edge, not one per step
  std::size_t body_events = 0;
  for (std::size_t i = 0; i < state.log.count; ++i) {
    body_events += state.log.events[i].monitor == Monitor::kBodyAngleError ? 1u : 0u;
  }
  EXPECT_EQ(body_events, 1u);
  // nothing else: the steering targets start where the wheels are, no angle-error fault
  EXPECT_EQ(state.log.count, 1u);
  // stopped: holding brake on every wheel, no drive torque
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(out.commands.brake_torque[i], model.params.monitors.stop_brake_torque);
    EXPECT_EQ(out.commands.drive_torque[i], 0.0);
  }
}

TEST(MotionControllerTest, StoppingRampsWheelSpeedTargetsAndFreezesSteering) {
  const ReferenceTable table = StraightTable();
  const MotionControllerModel model = DefaultModel();
  MotionControllerState state;
  RobotMeasurement m = AtStart(0.0);
  m.pose_W.x = 10.0;  // mid-way, where the reference drives at 2 m/s
  m.velocity_W = Vector2(2.0, 0.0);
  for (std::size_t i = 0; i < 4; ++i) m.wheel_speed[i] = 2.0 / model.params.layout.wheel_radius;
  (void)Step(model, table, m, &state);
  ASSERT_GT(state.wheels[0].speed_target, 1.0);
  RequestStop(&state, 0.005);
  const double before = state.wheels[0].speed_target;
  m.time = 0.005;
  const MotionControllerOutput out = Step(model, table, m, &state);
  EXPECT_EQ(out.mode, ControlMode::kStopping);
  const double slope = model.params.monitors.stop_deceleration / model.params.layout.wheel_radius;
  EXPECT_NEAR(before - out.wheels[0].speed_target, slope * 0.005, 1e-12);
  EXPECT_EQ(out.wheels[0].steer_target_rate, 0.0);
}

// A robot standing 5 cm from the goal (the end of the 20 m straight, within the default 0.1 m)
// has arrived: no fault, drive torques 0, the holding brake on, the wheel integrators cleared —
// and it stays so. 15 cm away it is still tracking; with arrival_distance 0 there is no hold.
TEST(MotionControllerTest, StandingAtTheGoalHoldsWithTheBrakesAndNoFault) {
  const ReferenceTable table = StraightTable();
  const MotionControllerModel model = DefaultModel();
  RobotMeasurement m = AtStart(0.0);
  m.pose_W = Pose2{19.95, 0.0, 0.0};
  MotionControllerState state;
  MotionControllerOutput out;
  for (int k = 0; k < 20; ++k) {
    m.time = 0.005 * k;
    out = Step(model, table, m, &state);
    ASSERT_EQ(state.mode, ControlMode::kArrived) << k;
    EXPECT_FALSE(out.fault);
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_EQ(out.commands.drive_torque[i], 0.0);
      EXPECT_EQ(out.commands.brake_torque[i], model.params.monitors.stop_brake_torque);
      EXPECT_EQ(out.wheels[i].speed_target, 0.0);
      EXPECT_EQ(state.wheels[i].wheel.integral, 0.0);
    }
  }
  EXPECT_EQ(state.log.count, 0u);

  m.pose_W = Pose2{19.85, 0.0, 0.0};
  MotionControllerState short_of_it;
  (void)Step(model, table, m, &short_of_it);
  EXPECT_EQ(short_of_it.mode, ControlMode::kTracking);

  MotionControllerParams params;
  params.monitors.arrival_distance = 0.0;
  m.pose_W = Pose2{19.95, 0.0, 0.0};
  MotionControllerState no_hold;
  (void)Step(MakeMotionController(params), table, m, &no_hold);
  EXPECT_EQ(no_hold.mode, ControlMode::kTracking);
}

TEST(MotionControllerTest, NonFiniteMeasurementIsAFaultWithZeroTorques) {
  const ReferenceTable table = StraightTable();
  const MotionControllerModel model = DefaultModel();
  MotionControllerState state;
  RobotMeasurement m = AtStart(0.0);
  m.steer_angle[2] = std::nan("");
  const MotionControllerOutput out = Step(model, table, m, &state);
  EXPECT_TRUE(out.fault);
  EXPECT_EQ(state.log.events[0].monitor, Monitor::kNonFinite);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(out.commands.steer_torque[i], 0.0);
}

TEST(MotionControllerTest, CommandedTwistGivesTheInverseKinematicsTargets) {
  const MotionControllerModel model = MakeMotionController(WithoutStaleMonitors());
  const double r = model.params.layout.wheel_radius;
  MotionControllerState state;
  RobotMeasurement m = AtStart(0.0);
  // crab at 20° with 2 m/s: every wheel at 20°, wheel rate 2/r (robot mode, Fig. 2.9)
  const double angle = 20.0 * kPi / 180.0;
  const Twist2 twist{2.0 * std::cos(angle), 2.0 * std::sin(angle), 0.0};
  MotionControllerOutput out;
  for (int k = 0; k < 200; ++k) {  // 1 s = 20 T_steering_angle: the PT1 has settled
    m.time = 0.005 * k;
    out = StepTwist(model, twist, m, &state);
  }
  EXPECT_FALSE(out.fault);
  EXPECT_EQ(out.twist_B.vx, twist.vx);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(out.wheels[i].steer_target, angle, 1e-8) << i;
    EXPECT_NEAR(out.wheels[i].speed_target, 2.0 / r, 1e-12) << i;
    EXPECT_GT(out.commands.drive_torque[i], 0.0) << i;  // the wheels stand: the PI accelerates
  }
  // the first step of a PT1 from 0: δ_t = angle·(1 − e^(−dt/T))
  MotionControllerState fresh;
  m.time = 0.0;
  const MotionControllerOutput first = StepTwist(model, twist, m, &fresh);
  EXPECT_NEAR(first.wheels[0].steer_target, angle * (1.0 - std::exp(-0.005 / 0.05)), 1e-12);
}

// A wheel at −130° asked to point at −140° (outside the ±135° stops) flips to +40° and drives
// backwards: a 170° re-orientation. The steering-angle monitor holds while it lasts and judges
// again after max_reorientation_time (the wheel here never moves: the measurement is fixed).
TEST(MotionControllerTest, IkFlipIsAReorientationNotAFaultUntilItTakesTooLong) {
  MotionControllerParams params = WithoutStaleMonitors();
  params.monitors.max_reorientation_time = 1.0;
  const MotionControllerModel model = MakeMotionController(params);
  RobotMeasurement m = AtStart(0.0);
  for (std::size_t i = 0; i < 4; ++i) m.steer_angle[i] = DegToRad(-130.0);
  const double heading = DegToRad(-140.0);
  const Twist2 twist{std::cos(heading), std::sin(heading), 0.0};
  MotionControllerState state;
  double first_fault = -1.0;
  bool reorienting_seen = false;
  for (int k = 0; k < 400 && first_fault < 0.0; ++k) {
    m.time = 0.005 * k;
    const MotionControllerOutput out = StepTwist(model, twist, m, &state);
    if (k == 0) {
      // the flipped target drives backwards, scaled by cos of the wheel's error (≈ 0 here)
      EXPECT_NEAR(state.wheels[0].ik_angle, DegToRad(40.0), 1e-9);
    }
    reorienting_seen = reorienting_seen || out.wheels[0].reorienting;
    if (out.wheels[0].reorienting) {
      EXPECT_LT(std::abs(out.wheels[0].speed_target), 1.0 / model.params.layout.wheel_radius);
    }
    for (std::size_t e = 0; e < state.log.count; ++e) {
      if (state.log.events[e].fault && first_fault < 0.0) first_fault = state.log.events[e].time;
    }
  }
  EXPECT_TRUE(reorienting_seen);
  // no fault during the allowed second, the angle-error fault right after it
  EXPECT_GT(first_fault, 1.0 - 0.005 - 1e-9);  // within one controller period
  EXPECT_LT(first_fault, 1.1);
  EXPECT_EQ(state.log.events[0].monitor, Monitor::kSteeringAngleError);
}

// The super-twisting integral holds its value over a re-orientation: the slew is far from the
// sliding surface (|σ| ≫ ε for most of it), and integrating W·sign(σ) over it would wind the
// integral up by W·T ≈ 110 rad/s² per second of slew and overshoot the new angle. Without the
// flip (the same wheel, a target 10° away) the integral moves at once.
TEST(MotionControllerTest, SteeringIntegralHoldsDuringAReorientation) {
  const MotionControllerModel model = DefaultModel();
  RobotMeasurement m = AtStart(0.0);
  for (std::size_t i = 0; i < 4; ++i) m.steer_angle[i] = DegToRad(-130.0);
  const double flip_heading = DegToRad(-140.0);  // beyond the stop: flips to +40°
  MotionControllerState state;
  for (int k = 0; k < 40; ++k) {
    m.time = 0.005 * k;
    const MotionControllerOutput out =
        StepTwist(model, Twist2{std::cos(flip_heading), std::sin(flip_heading), 0.0}, m, &state);
    ASSERT_TRUE(out.wheels[0].reorienting) << k;
    EXPECT_EQ(state.wheels[0].steering.integral, 0.0) << k;
  }
  const double near_heading = DegToRad(-120.0);  // 10° away, within the stops: no flip
  MotionControllerState plain;
  m.time = 0.0;
  const MotionControllerOutput out =
      StepTwist(model, Twist2{std::cos(near_heading), std::sin(near_heading), 0.0}, m, &plain);
  EXPECT_FALSE(out.wheels[0].reorienting);
  EXPECT_GT(plain.wheels[0].steering.integral, 0.0);  // W·dt·sign(σ), σ > 0
}

// Staggered flips (off by default): wheel i flips once |δ_IK| passes
// first + i/(n−1)·(last − first), one wheel at a time. All four wheels asked to point at 112°
// (every flipped angle, −68°, lies within the ±135° stops): with thresholds 100°…130° wheels 0
// (100°) and 1 (110°) are past theirs, wheels 2 (120°) and 3 (130°) are not; wheel 0 flips first,
// wheel 1 waits until wheel 0 has re-oriented.
TEST(MotionControllerTest, StaggeredFlipsFlipOneWheelAtATimePastItsThreshold) {
  MotionControllerParams params;
  params.flips.staggered = true;
  params.flips.diagonal_pairs = false;
  params.flips.first_angle = DegToRad(100.0);
  params.flips.last_angle = DegToRad(130.0);
  const MotionControllerModel model = MakeMotionController(params);
  RobotMeasurement m = AtStart(0.0);
  const double heading = DegToRad(112.0);
  for (std::size_t i = 0; i < 4; ++i) m.steer_angle[i] = heading;
  const Twist2 twist{std::cos(heading), std::sin(heading), 0.0};
  MotionControllerState state;
  MotionControllerOutput out = StepTwist(model, twist, m, &state);
  EXPECT_NEAR(state.wheels[0].ik_angle, heading - kPi, 1e-9);
  EXPECT_TRUE(out.wheels[0].reorienting);
  for (std::size_t i = 1; i < 4; ++i) EXPECT_NEAR(state.wheels[i].ik_angle, heading, 1e-9) << i;
  // wheel 0 "arrives" (the measurement jumps to its new angle): wheel 1 flips, 2 and 3 stay
  m.steer_angle[0] = heading - kPi;
  for (int k = 1; k < 100 && state.wheels[1].ik_angle > 0.0; ++k) {
    m.time = 0.005 * k;
    out = StepTwist(model, twist, m, &state);
  }
  EXPECT_NEAR(state.wheels[0].ik_angle, heading - kPi, 1e-9);
  EXPECT_NEAR(state.wheels[1].ik_angle, heading - kPi, 1e-9);
  EXPECT_NEAR(state.wheels[2].ik_angle, heading, 1e-9);
  EXPECT_NEAR(state.wheels[3].ik_angle, heading, 1e-9);
  // the default: no early flip at all
  MotionControllerState plain;
  m = AtStart(0.0);
  for (std::size_t i = 0; i < 4; ++i) m.steer_angle[i] = heading;
  (void)StepTwist(DefaultModel(), twist, m, &plain);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(plain.wheels[i].ik_angle, heading, 1e-9) << i;
}

// With diagonal pairs (the default) the thesis robot's fl flips with rr and fr with rl: the
// wheels opposite each other through the CoG. All four at 112°, thresholds 100°…130°: the pair
// (fl, rr) takes fl's 100° and flips at once, the pair (fr, rl) waits for it.
TEST(MotionControllerTest, StaggeredFlipsFlipDiagonalPairsTogether) {
  MotionControllerParams params;
  params.flips.staggered = true;
  params.flips.first_angle = DegToRad(100.0);
  params.flips.last_angle = DegToRad(130.0);
  ASSERT_TRUE(params.flips.diagonal_pairs);
  const MotionControllerModel model = MakeMotionController(params);
  RobotMeasurement m = AtStart(0.0);
  const double heading = DegToRad(112.0);
  for (std::size_t i = 0; i < 4; ++i) m.steer_angle[i] = heading;
  const Twist2 twist{std::cos(heading), std::sin(heading), 0.0};
  MotionControllerState state;
  (void)StepTwist(model, twist, m, &state);
  EXPECT_NEAR(state.wheels[0].ik_angle, heading - kPi, 1e-9);  // fl
  EXPECT_NEAR(state.wheels[3].ik_angle, heading - kPi, 1e-9);  // rr, its diagonal
  EXPECT_NEAR(state.wheels[1].ik_angle, heading, 1e-9);        // fr waits
  EXPECT_NEAR(state.wheels[2].ik_angle, heading, 1e-9);        // rl waits
  // the pair arrives: fr and rl flip together (slot of fr, 110° < 112°)
  m.steer_angle[0] = m.steer_angle[3] = heading - kPi;
  for (int k = 1; k < 100 && state.wheels[1].ik_angle > 0.0; ++k) {
    m.time = 0.005 * k;
    (void)StepTwist(model, twist, m, &state);
  }
  EXPECT_NEAR(state.wheels[1].ik_angle, heading - kPi, 1e-9);
  EXPECT_NEAR(state.wheels[2].ik_angle, heading - kPi, 1e-9);
}

TEST(MotionControllerTest, StaggeredFlipAnglesAreChecked) {
  MotionControllerParams params;
  params.flips.staggered = true;
  params.flips.first_angle = DegToRad(80.0);  // not above 90°: a flipped wheel would flip back
  params.flips.last_angle = DegToRad(140.0);  // beyond the 135° stop
  const std::vector<std::string> problems = Validate(params);
  ASSERT_EQ(problems.size(), 2u) << ::testing::PrintToString(problems);
  EXPECT_NE(problems[0].find("controller.flips.first_angle_deg: found 80"), std::string::npos)
      << problems[0];
  EXPECT_NE(problems[1].find("controller.flips.last_angle_deg: found 140"), std::string::npos)
      << problems[1];
}

TEST(MotionControllerTest, NonFiniteCommandedTwistIsAFault) {
  const MotionControllerModel model = DefaultModel();
  MotionControllerState state;
  const MotionControllerOutput out =
      StepTwist(model, Twist2{std::nan(""), 0.0, 0.0}, AtStart(0.0), &state);
  EXPECT_TRUE(out.fault);
  EXPECT_EQ(state.log.events[0].monitor, Monitor::kNonFinite);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(out.commands.drive_torque[i], 0.0);
}

TEST(MotionControllerTest, InvalidParametersAreReportedTogether) {
  MotionControllerParams params;
  params.steering_target_filter.time_constant = 0.0;  // non-positive time constant
  params.steering_observer.poles[1] = 2.0;            // right half-plane
  params.twist.direction.look_ahead_points = 0;       // look-ahead of zero points
  const std::vector<std::string> problems = Validate(params);
  auto has = [&](const std::string& text) {
    for (const std::string& p : problems) {
      if (p.find(text) != std::string::npos) return true;
    }
    return false;
  };
  EXPECT_TRUE(has("controller.t_steering_angle_s")) << ::testing::PrintToString(problems);
  EXPECT_TRUE(has("controller.steering.observer_poles[1]")) << ::testing::PrintToString(problems);
  EXPECT_TRUE(has("look_ahead_points")) << ::testing::PrintToString(problems);
  EXPECT_THROW((void)MakeMotionController(params), InputError);
}

// The first logged event of `monitor` (any wheel), or nullptr.
const MonitorEvent* FirstEvent(const MotionControllerState& state, Monitor monitor) {
  for (std::size_t e = 0; e < state.log.count; ++e) {
    if (state.log.events[e].monitor == monitor) return &state.log.events[e];
  }
  return nullptr;
}

bool AnyFaultLogged(const MotionControllerState& state) {
  for (std::size_t e = 0; e < state.log.count; ++e) {
    if (state.log.events[e].fault) return true;
  }
  return false;
}

// The robot measured at the reference's speed at the start (standing), then 12 m/s: once the
// filtered speeds differ by more than max_velocity_deviation_error (5 m/s, Tab. B.1) the speed
// monitor faults. A jump to 4.5 m/s stays below the bound: no event.
TEST(MotionControllerTest, SpeedDeviationBeyondItsLimitIsAFault) {
  const ReferenceTable table = StraightTable();
  const MotionControllerModel model = MakeMotionController(WithoutStaleMonitors());
  const double r = model.params.layout.wheel_radius;
  const double step_fraction = 1.0 - std::exp(-0.005 / model.params.twist.speed.t_pt2_v);
  for (const double jump : {12.0, 4.5}) {
    MotionControllerState state;
    RobotMeasurement m = AtStart(0.0);
    for (int k = 0; k < 200; ++k) {
      m.time = 0.005 * k;
      const double v = k < 100 ? 0.0 : jump;
      m.velocity_W = Vector2(v, 0.0);
      for (std::size_t i = 0; i < 4; ++i) m.wheel_speed[i] = v / r;
      (void)Step(model, table, m, &state);
    }
    const MonitorEvent* e = FirstEvent(state, Monitor::kSpeedDeviation);
    if (jump == 12.0) {
      ASSERT_NE(e, nullptr);
      EXPECT_TRUE(e->fault);
      EXPECT_EQ(e->wheel, -1);
      EXPECT_GE(e->time, 0.5);
      // the filtered reference minus the filtered measurement, just past −5 m/s: the PT1 of
      // the measurement moves by at most jump·(1 − e^(−dt/T)) per step
      EXPECT_LT(e->value, -5.0);
      EXPECT_GT(e->value, -5.0 - jump * step_fraction);
      EXPECT_NE(state.mode, ControlMode::kTracking);
    } else {
      EXPECT_EQ(e, nullptr) << e->value;
      EXPECT_EQ(state.mode, ControlMode::kTracking);
    }
  }
}

// A wheel held at 0 asked for 60°, with the angle monitor's bound out of the way: the
// steering torque saturates at once, falls back below the limit as the observer takes the
// blocked wheel for a restoring torque, and saturates again. The fault comes when one run of
// saturated periods has lasted steering_saturation_time (0.3 s), not on the shorter first run.
TEST(MotionControllerTest, SteeringTorqueSaturationFaultsAfterItsPersistenceTime) {
  MotionControllerParams params = WithoutStaleMonitors();
  params.steering.p = 20.0;
  params.steering.U_s = 100.0;
  params.steering.max_angle_error = 3.0;  // [rad]: the angle-error monitor stays quiet
  const MotionControllerModel model = MakeMotionController(params);
  const double heading = DegToRad(60.0);
  const Twist2 twist{std::cos(heading), std::sin(heading), 0.0};
  const double dt = params.period;
  const long long periods = std::llround(params.monitors.steering_saturation_time / dt);
  MotionControllerState state;
  RobotMeasurement m = AtStart(0.0);  // the wheels stand at 0 and stay there
  long long run = 0;
  long long longest_earlier_run = 0;  // of the runs that ended before the faulting one
  double expected_fault = -1.0;
  for (int k = 0; k < 200; ++k) {
    m.time = dt * k;
    const MotionControllerOutput out = StepTwist(model, twist, m, &state);
    if (!out.wheels[0].steer_saturated && expected_fault < 0.0) {
      longest_earlier_run = std::max(longest_earlier_run, run);
    }
    run = out.wheels[0].steer_saturated ? run + 1 : 0;
    if (expected_fault < 0.0) {
      if (run == periods) expected_fault = m.time;  // the run's 60th period
      // no fault while no run has lasted 0.3 s
      if (expected_fault < 0.0) {
        EXPECT_FALSE(out.fault) << m.time;
      }
    }
  }
  ASSERT_GT(expected_fault, 0.0);
  const MonitorEvent* e = FirstEvent(state, Monitor::kSteeringTorqueSaturation);
  ASSERT_NE(e, nullptr);
  EXPECT_TRUE(e->fault);
  EXPECT_EQ(e->time, expected_fault);
  EXPECT_GT(std::abs(e->value), params.steering.max_torque);  // the unsaturated demand
  EXPECT_EQ(FirstEvent(state, Monitor::kSteeringAngleError), nullptr);
  EXPECT_NE(state.mode, ControlMode::kTracking);
  // the first run was saturated too, and shorter: it did not fault
  EXPECT_GT(e->time, static_cast<double>(periods) * dt);
  EXPECT_GT(longest_earlier_run, 0);
  EXPECT_LT(longest_earlier_run, periods);
}

// Stops at ±30°: a crab at 60° is outside them, and so is its flipped angle (−120°), so every
// wheel reports a steering-range fault at once; a crab at 20° is within and reports none.
TEST(MotionControllerTest, ATargetOutsideTheSteeringStopsIsARangeFault) {
  MotionControllerParams params;
  params.layout.min_steer_angle = DegToRad(-30.0);
  params.layout.max_steer_angle = DegToRad(30.0);
  const MotionControllerModel model = MakeMotionController(params);
  for (const double degrees : {60.0, 20.0}) {
    const double heading = DegToRad(degrees);
    const Twist2 twist{std::cos(heading), std::sin(heading), 0.0};
    MotionControllerState state;
    RobotMeasurement m = AtStart(0.0);
    const MotionControllerOutput out = StepTwist(model, twist, m, &state);
    std::size_t range_faults = 0;
    for (std::size_t e = 0; e < state.log.count; ++e) {
      if (state.log.events[e].monitor == Monitor::kSteeringRange) {
        EXPECT_TRUE(state.log.events[e].fault);
        EXPECT_EQ(state.log.events[e].time, 0.0);
        ++range_faults;
      }
    }
    if (degrees == 60.0) {
      EXPECT_TRUE(out.fault);
      EXPECT_EQ(range_faults, 4u);
    } else {
      EXPECT_FALSE(out.fault);
      EXPECT_EQ(range_faults, 0u);
    }
  }
}

// Wheels held at standstill under a 3 m/s command: the PI drives the motors to their limit, and
// after warning_delay (0.2 s) the drive-torque monitor warns; a warning does not stop the robot
// (§4.3.5.3).
TEST(MotionControllerTest, DriveTorqueSaturationWarnsWithoutStopping) {
  const MotionControllerModel model = DefaultModel();
  const Twist2 twist{3.0, 0.0, 0.0};
  MotionControllerState state;
  RobotMeasurement m = AtStart(0.0);
  MotionControllerOutput out;
  for (int k = 0; k < 200; ++k) {
    m.time = 0.005 * k;
    out = StepTwist(model, twist, m, &state);
  }
  const MonitorEvent* e = FirstEvent(state, Monitor::kDriveTorqueSaturation);
  ASSERT_NE(e, nullptr);
  EXPECT_FALSE(e->fault);
  EXPECT_GE(e->time, model.params.wheel.warning_delay - 0.005 - 1e-9);
  EXPECT_GT(std::abs(e->value),
            model.params.wheel.gear_ratio * model.params.wheel.motor_max_torque);
  EXPECT_TRUE(out.warning);
  EXPECT_FALSE(out.fault);
  EXPECT_FALSE(AnyFaultLogged(state));
  EXPECT_EQ(state.mode, ControlMode::kTracking);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(out.commands.drive_torque[i],
              model.params.wheel.gear_ratio * model.params.wheel.motor_max_torque);
    EXPECT_EQ(out.commands.brake_torque[i], 0.0);
  }
}

// A yaw that jumps between on and 1 rad off the reference every step, with the stop switched
// off: every second step is a rising edge of the body-angle monitor. The log keeps the first
// kCapacity events and counts the rest.
TEST(MotionControllerTest, TheEventLogKeepsItsCapacityAndCountsWhatItDrops) {
  MotionControllerParams params;
  params.monitors.stop_on_fault = false;
  const MotionControllerModel model = MakeMotionController(params);
  const ReferenceTable table = StraightTable();
  MotionControllerState state;
  constexpr int kSteps = 300;
  for (int k = 0; k < kSteps; ++k) {
    RobotMeasurement m = AtStart(k % 2 == 1 ? 1.0 : 0.0);
    m.time = 0.005 * k;
    (void)Step(model, table, m, &state);
  }
  EXPECT_EQ(state.mode, ControlMode::kTracking);
  EXPECT_EQ(state.log.count, MonitorLog::kCapacity);
  std::size_t body = 0;
  for (std::size_t e = 0; e < state.log.count; ++e) {
    if (state.log.events[e].monitor != Monitor::kBodyAngleError) continue;
    // at the odd steps, one per edge
    EXPECT_EQ(std::lround(state.log.events[e].time / 0.005) % 2, 1) << e;
    ++body;
  }
  // kSteps/2 edges of the body-angle monitor alone; the log holds or counts every one
  EXPECT_GE(static_cast<long long>(state.log.count) + state.log.dropped, kSteps / 2);
  EXPECT_GT(state.log.dropped, 0);
  EXPECT_GT(body, 0u);
}

TEST(MotionControllerTest, SameInputsGiveIdenticalOutputs) {
  const ReferenceTable table = StraightTable();
  const MotionControllerModel model = DefaultModel();
  MotionControllerState a, b;
  for (int k = 0; k < 400; ++k) {
    RobotMeasurement m = AtStart(0.01 * std::sin(0.1 * k));
    m.time = 0.005 * k;
    m.pose_W.x = 0.01 * k;
    m.pose_W.y = 0.05 * std::sin(0.05 * k);
    m.velocity_W = Vector2(2.0, 0.1);
    for (std::size_t i = 0; i < 4; ++i) {
      m.steer_angle[i] = 0.02 * std::cos(0.07 * k + static_cast<double>(i));
      m.wheel_speed[i] = 9.0;
    }
    const MotionControllerOutput x = Step(model, table, m, &a);
    const MotionControllerOutput y = Step(model, table, m, &b);
    for (std::size_t i = 0; i < 4; ++i) {
      ASSERT_EQ(x.commands.steer_torque[i], y.commands.steer_torque[i]);
      ASSERT_EQ(x.commands.drive_torque[i], y.commands.drive_torque[i]);
    }
  }
}

// The monitors of injected faults (docs/closed_loop.md, "Fault injection") judge only the
// measurement: the first step that sees `monitor` fire, or -1 when none does in `steps`.
template <typename Measurement>
int FirstEvent(Monitor monitor, int steps, Measurement measurement) {
  const ReferenceTable table = StraightTable();
  const MotionControllerModel model = DefaultModel();
  MotionControllerState state;
  MotionControllerOutput out;
  for (int k = 0; k < steps; ++k) {
    out = Step(model, table, measurement(k, out), &state);
    for (std::size_t e = 0; e < state.log.count; ++e) {
      if (state.log.events[e].monitor == monitor) return k;
    }
  }
  return -1;
}

TEST(MotionControllerTest, APoseStampThatStopsIsAPoseTimeoutAfterItsTime) {
  const auto stamped = [](bool stops) {
    return [stops](int k, const MotionControllerOutput&) {
      RobotMeasurement m = AtStart(0.0);
      m.time = 0.005 * k;
      m.pose_time = stops && k >= 10 ? 0.05 : m.time;
      return m;
    };
  };
  // the stamp stands from step 10: 0.1 s (20 periods) later
  EXPECT_EQ(FirstEvent(Monitor::kPoseTimeout, 100, stamped(true)), 30);
  EXPECT_EQ(FirstEvent(Monitor::kPoseTimeout, 100, stamped(false)), -1);
  // an unstamped measurement (NaN, the default) is not judged
  EXPECT_EQ(FirstEvent(Monitor::kPoseTimeout, 100,
                       [](int k, const MotionControllerOutput&) {
                         RobotMeasurement m = AtStart(0.0);
                         m.time = 0.005 * k;
                         return m;
                       }),
            -1);
}

TEST(MotionControllerTest, AWheelSpeedThatDoesNotChangeWhileTheWheelTurnsIsStale) {
  const auto speeds = [](bool frozen, double omega) {
    return [frozen, omega](int k, const MotionControllerOutput&) {
      RobotMeasurement m = AtStart(0.0);
      m.time = 0.005 * k;
      m.pose_time = m.time;
      for (std::size_t i = 0; i < 4; ++i) m.wheel_speed[i] = omega + (frozen ? 0.0 : 1e-9 * k);
      return m;
    };
  };
  // 0.05 s (10 periods) of the same value
  EXPECT_EQ(FirstEvent(Monitor::kWheelSpeedStale, 50, speeds(true, 5.0)), 10);
  EXPECT_EQ(FirstEvent(Monitor::kWheelSpeedStale, 50, speeds(false, 5.0)), -1);
  // a standing wheel (|Ω| ≤ 1 rad/s) reads the same value without a fault
  EXPECT_EQ(FirstEvent(Monitor::kWheelSpeedStale, 50, speeds(true, 0.0)), -1);
}

TEST(MotionControllerTest, AMotorThatReportsNoTorqueWhileCommandedHasLostItsTorque) {
  // the drive motors report what was commanded over the last period, or nothing
  const auto efforts = [](bool lost) {
    return [lost](int k, const MotionControllerOutput& last) {
      RobotMeasurement m = AtStart(0.0);
      m.time = 0.005 * k;
      m.pose_time = m.time;
      for (std::size_t i = 0; i < 4; ++i) {
        m.drive_effort[i] = lost && i == 1 ? 0.0 : last.commands.motor_torque[i];
        m.steer_effort[i] = last.commands.steer_torque[i];
      }
      return m;
    };
  };
  const int k = FirstEvent(Monitor::kDriveTorqueLoss, 200, efforts(true));
  EXPECT_GT(k, 0);
  EXPECT_LT(k, 40);
  EXPECT_EQ(FirstEvent(Monitor::kDriveTorqueLoss, 200, efforts(false)), -1);
  EXPECT_EQ(FirstEvent(Monitor::kSteeringTorqueLoss, 200, efforts(false)), -1);
}

}  // namespace
}  // namespace omnisteer::motion_control
