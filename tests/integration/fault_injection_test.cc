// Faults injected into the ISO 3888-2 double lane change (scenarios/thesis/iso3888_2_robot.yaml),
// one test per fault type: which monitor catches it, how late (the bounds of docs/closed_loop.md,
// "Fault injection"), and how the run ends. Run from the project root.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "omnisteer/motion_control/motion_controller.h"
#include "omnisteer/sim/closed_loop_run.h"
#include "omnisteer/sim/scenario_file.h"

namespace omnisteer {
namespace {

constexpr char kIso[] = "scenarios/thesis/iso3888_2_robot.yaml";

std::string IsoText() {
  std::ifstream in(kIso);
  EXPECT_TRUE(in.good()) << kIso;
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// every recorded sample's plant output and controller command, bit for bit
class Samples final : public sim::Recorder {
 public:
  void Begin(const plant::VehicleParams&, sim::RunKind) override {}
  void Record(const sim::RunSample& s) override {
    times.push_back(s.t);
    plants.push_back(*s.plant);
    controllers.push_back(*s.controller);
  }
  void End() override {}
  std::vector<double> times;
  std::vector<plant::VehicleOutput> plants;
  std::vector<motion_control::MotionControllerOutput> controllers;
};

// the recorded plant outputs agree, bit for bit, in the state and the applied torques
bool Same(const plant::VehicleOutput& a, const plant::VehicleOutput& b) {
  bool same = a.pose.x == b.pose.x && a.pose.y == b.pose.y && a.pose.theta == b.pose.theta &&
              a.twist_B.vx == b.twist_B.vx && a.twist_B.vy == b.twist_B.vy &&
              a.twist_B.omega == b.twist_B.omega && a.speed == b.speed &&
              a.wheel_count == b.wheel_count;
  for (int i = 0; i < a.wheel_count; ++i) {
    const plant::WheelOutput& u = a.wheels[i];
    const plant::WheelOutput& v = b.wheels[i];
    same = same && u.steer_angle == v.steer_angle && u.steer_rate == v.steer_rate &&
           u.spin_rate == v.spin_rate && u.fz == v.fz && u.fx == v.fx && u.fy == v.fy &&
           u.steer_torque == v.steer_torque && u.motor_torque == v.motor_torque &&
           u.mu == v.mu;
  }
  return same;
}

sim::ClosedLoopSummary RunIso(const std::string& faults, Samples* samples = nullptr) {
  const sim::ScenarioSpec spec =
      sim::ReadScenarioYaml(IsoText() + faults, "iso3888_2_robot_faults.yaml", "scenarios/thesis");
  const sim::ClosedLoopSetup setup = sim::MakeClosedLoopScenario(spec);
  return sim::RunClosedLoop(setup, samples);
}

struct Expected {
  const char* fault;    // the faults: element
  const char* monitor;  // the monitor that catches it
  double bound_s;       // latest detection after at_s
  int monitor_wheel;    // the monitor's wheel (−1: the vehicle)
};

// the fault at 5 s, mid lane change, is caught by `monitor` within the bound and the robot
// stops under control: a monitor_fault run that ends standing
void ExpectCaughtAndStopped(const Expected& e) {
  SCOPED_TRACE(e.fault);
  const sim::ClosedLoopSummary s = RunIso(std::string("faults:\n  - ") + e.fault + "\n");
  ASSERT_EQ(s.injected_faults.size(), 1u);
  const sim::InjectedFault& f = s.injected_faults[0];
  EXPECT_TRUE(f.applied);
  EXPECT_DOUBLE_EQ(f.fault.at_s, 5.0);
  ASSERT_GE(f.detected_at_s, 0.0) << "not detected; " << s.termination_detail;
  EXPECT_STREQ(motion_control::MonitorName(static_cast<motion_control::Monitor>(f.monitor)), e.monitor);
  EXPECT_EQ(f.monitor_wheel, e.monitor_wheel);
  EXPECT_GE(f.detected_at_s, f.fault.at_s);
  EXPECT_LE(f.detected_at_s - f.fault.at_s, e.bound_s);
  EXPECT_EQ(s.termination, sim::Termination::kMonitorFault) << s.termination_detail;
  EXPECT_NE(s.termination_detail.find("stopped at"), std::string::npos) << s.termination_detail;
  EXPECT_LT(s.run.final_speed_mps, 0.05);
}

TEST(FaultInjectionTest, ABlockedSteeringMotorIsCaughtWithinHalfASecondAndTheRobotStops) {
  ExpectCaughtAndStopped({"{type: steering_motor_blocked, wheel: 0, at_s: 5.0}",
                          "steering_response", 0.5, 0});
}

TEST(FaultInjectionTest, ALostSteeringMotorIsCaughtWithinHalfASecondAndTheRobotStops) {
  ExpectCaughtAndStopped({"{type: steering_motor_lost, wheel: 1, at_s: 5.0}",
                          "steering_torque_loss", 0.5, 1});
}

TEST(FaultInjectionTest, ALostDriveMotorIsCaughtWithinHalfASecondAndTheRobotStops) {
  ExpectCaughtAndStopped({"{type: drive_motor_lost, wheel: 2, at_s: 5.0}", "drive_torque_loss",
                          0.5, 2});
}

TEST(FaultInjectionTest, AFrozenWheelSpeedSensorIsCaughtWithinHalfASecondAndTheRobotStops) {
  ExpectCaughtAndStopped({"{type: wheel_speed_sensor_frozen, wheel: 3, at_s: 5.0}",
                          "wheel_speed_stale", 0.5, 3});
}

TEST(FaultInjectionTest, AFrozenSteeringAngleSensorIsCaughtWithinHalfASecondAndTheRobotStops) {
  ExpectCaughtAndStopped({"{type: steering_angle_sensor_frozen, wheel: 0, at_s: 5.0}",
                          "steering_response", 0.5, 0});
}

TEST(FaultInjectionTest, APoseDropoutIsCaughtAfterThePoseTimeoutAndTheRobotStops) {
  // pose_timeout_s (0.1 s) and one controller period
  ExpectCaughtAndStopped({"{type: pose_dropout, at_s: 5.0, duration_s: 0.5}", "pose_timeout",
                          0.1 + 0.005 + 1e-9, -1});
}

// A blocked joint or a frozen angle looks like a healthy joint that joint friction holds until
// the wheel is steered: injected on the straight entry (2 s), the fault is caught within 0.5 s of
// the lane change's first steering demand (the target moves > 1° at about 3.6 s).
TEST(FaultInjectionTest, ABlockedSteeringMotorOnTheStraightIsCaughtOnceTheWheelIsSteered) {
  const sim::ClosedLoopSummary s =
      RunIso("faults:\n  - {type: steering_motor_blocked, wheel: 0, at_s: 2.0}\n");
  ASSERT_EQ(s.injected_faults.size(), 1u);
  const sim::InjectedFault& f = s.injected_faults[0];
  ASSERT_GE(f.detected_at_s, 0.0);
  EXPECT_GT(f.detected_at_s, 3.5);
  EXPECT_LE(f.detected_at_s, 3.6 + 0.5);
  EXPECT_EQ(s.termination, sim::Termination::kMonitorFault);
}

// A friction drop to 0.1 under every wheel before the stop is caught only when the robot needs
// more friction than is there: braking for the goal, long after the drop (no bound); the robot
// still stops under control.
TEST(FaultInjectionTest, AFrictionDropThatTheBrakingNeedsIsCaughtLateAndTheRobotStops) {
  const sim::ClosedLoopSummary s = RunIso("faults:\n  - {type: mu_drop, at_s: 5.0, value: 0.1}\n");
  ASSERT_EQ(s.injected_faults.size(), 1u);
  const sim::InjectedFault& f = s.injected_faults[0];
  EXPECT_EQ(f.fault.wheel, -1);
  ASSERT_GE(f.detected_at_s, 0.0) << s.termination_detail;
  EXPECT_GT(f.detected_at_s - f.fault.at_s, 0.5);  // late: no bound for mu_drop
  EXPECT_EQ(s.termination, sim::Termination::kMonitorFault) << s.termination_detail;
}

// A friction drop the manoeuvre does not need (0.3 under one wheel) is not seen by any monitor:
// the robot reaches its goal, but the run is fault_undetected, not goal_reached.
TEST(FaultInjectionTest, AFrictionDropNoMonitorSeesEndsFaultUndetectedNotGoalReached) {
  const sim::ClosedLoopSummary s =
      RunIso("faults:\n  - {type: mu_drop, wheel: 0, at_s: 5.0, value: 0.3}\n");
  ASSERT_EQ(s.injected_faults.size(), 1u);
  EXPECT_TRUE(s.injected_faults[0].applied);
  EXPECT_LT(s.injected_faults[0].detected_at_s, 0.0);
  EXPECT_EQ(s.termination, sim::Termination::kFaultUndetected) << s.termination_detail;
  EXPECT_STREQ(sim::TerminationName(s.termination), "fault_undetected");
  EXPECT_NE(s.termination_detail.find("faults[0] mu_drop at t = 5.000 s was not detected"),
            std::string::npos)
      << s.termination_detail;
  EXPECT_NE(s.termination_detail.find("goal_reached"), std::string::npos);
}

// A fault that ends before it matters (a pose dropout shorter than the timeout) is not caught
// either: fault_undetected.
TEST(FaultInjectionTest, APoseDropoutShorterThanTheTimeoutEndsFaultUndetected) {
  const sim::ClosedLoopSummary s =
      RunIso("faults:\n  - {type: pose_dropout, at_s: 5.0, duration_s: 0.05}\n");
  ASSERT_EQ(s.injected_faults.size(), 1u);
  EXPECT_LT(s.injected_faults[0].detected_at_s, 0.0);
  EXPECT_EQ(s.termination, sim::Termination::kFaultUndetected) << s.termination_detail;
}

// The heaviest robot of the shipped speed-mass sweep at 35 km/h: its rear-right wheel stands
// still, held by the tyre, for 0.2 s with the target 1.6° away and 2–4 N m commanded. That is a
// healthy wheel: no fault monitor fires (a 2 N m threshold of steering_response did).
TEST(FaultInjectionTest, ATyreThatHoldsAHealthyWheelIsNoSteeringResponseFault) {
  std::string text = IsoText();
  const std::string speeds = "speed_kmh: 30\n  start_speed_kmh: 30";
  ASSERT_NE(text.find(speeds), std::string::npos);
  text.replace(text.find(speeds), speeds.size(), "speed_kmh: 35\n  start_speed_kmh: 35");
  text += "vehicle: {mass: 350}\n";
  const sim::ScenarioSpec spec = sim::ReadScenarioYaml(text, "iso_35_kmh_350_kg.yaml", ".");
  const sim::ClosedLoopSummary s = sim::RunClosedLoop(sim::MakeClosedLoopScenario(spec), nullptr);
  EXPECT_EQ(s.termination, sim::Termination::kGoalReached) << s.termination_detail;
  for (const motion_control::MonitorEvent& e : s.monitor_events) {
    EXPECT_FALSE(e.fault) << motion_control::MonitorName(e.monitor) << " at " << e.time;
  }
}

// An empty faults: list changes nothing: every recorded sample is the same, bit for bit, as the
// run without the section.
TEST(FaultInjectionTest, WithoutFaultsEverySampleIsTheSameBitForBit) {
  Samples plain, empty;
  const sim::ClosedLoopSummary a = RunIso("", &plain);
  const sim::ClosedLoopSummary b = RunIso("faults: []\n", &empty);
  EXPECT_EQ(a.termination, sim::Termination::kGoalReached);
  EXPECT_EQ(b.termination, a.termination);
  EXPECT_TRUE(a.injected_faults.empty());
  EXPECT_TRUE(b.injected_faults.empty());
  // no fault monitor fires (the circulating-energy warning of the braking to the goal may)
  for (const motion_control::MonitorEvent& e : a.monitor_events) {
    EXPECT_FALSE(e.fault) << motion_control::MonitorName(e.monitor) << " at " << e.time;
  }
  EXPECT_EQ(a.monitor_events.size(), b.monitor_events.size());
  ASSERT_EQ(plain.times.size(), empty.times.size());
  for (std::size_t i = 0; i < plain.times.size(); ++i) {
    ASSERT_TRUE(Same(plain.plants[i], empty.plants[i])) << "sample " << i;
    ASSERT_EQ(plain.controllers[i].commands.steer_torque, empty.controllers[i].commands.steer_torque);
    ASSERT_EQ(plain.controllers[i].commands.motor_torque, empty.controllers[i].commands.motor_torque);
  }
}

// Before its at_s a fault changes nothing: the samples up to 5 s of a run with a drive motor
// lost at 5 s are those of the run without faults.
TEST(FaultInjectionTest, TheRunIsUnchangedUpToTheFault) {
  Samples plain, faulted;
  (void)RunIso("", &plain);
  (void)RunIso("faults:\n  - {type: drive_motor_lost, wheel: 0, at_s: 5.0}\n", &faulted);
  std::size_t compared = 0;
  for (std::size_t i = 0; i < plain.times.size() && i < faulted.times.size(); ++i) {
    if (plain.times[i] > 5.0) break;
    ASSERT_TRUE(Same(plain.plants[i], faulted.plants[i])) << "t = " << plain.times[i];
    ++compared;
  }
  EXPECT_GT(compared, 400u);
}

}  // namespace
}  // namespace omnisteer
