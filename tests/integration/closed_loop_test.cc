// Closed-loop manoeuvres end to end (vehicle model + motion controller) with asserted
// engineering outcomes; docs/closed_loop.md explains each band. Run from the project root.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/core/units.h"
#include "omnisteer/sim/closed_loop_run.h"
#include "omnisteer/sim/scenario_file.h"

namespace omnisteer {
namespace {

// the tuned controller of the shipped scenarios (docs/closed_loop.md, "Tuning")
constexpr char kTunedController[] = R"(
controller:
  look_ahead_points: 80
  epsilon: 0.1
  steering: {p: 20, U_s: 100}
  wheel: {P_motion: 10, I_motion: 25}
)";

sim::ClosedLoopSummary RunScenario(const sim::ScenarioSpec& spec) {
  const sim::ClosedLoopSetup setup = sim::MakeClosedLoopScenario(spec);
  return sim::RunClosedLoop(setup, nullptr);
}

// The message of the InputError that reading `yaml` (as file `name`) throws; a test failure
// and "" when it reads without one.
std::string ReadError(const std::string& yaml, const std::string& name) {
  try {
    (void)sim::ReadScenarioYaml(yaml, name, ".");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << name << ": expected an InputError";
  return "";
}

// the recorded samples' times and the first sample's state and reference
class FirstRow final : public sim::Recorder {
 public:
  void Begin(const plant::VehicleParams&, sim::RunKind) override {}
  void Record(const sim::RunSample& s) override {
    if (times.empty()) {
      plant = *s.plant;
      reference = s.reference;
      cross_track = s.cross_track_error;
    }
    times.push_back(s.t);
  }
  void End() override {}
  std::vector<double> times;
  plant::VehicleOutput plant;
  ReferenceSample reference;
  double cross_track = -1.0;
};

bool AnyFault(const sim::ClosedLoopSummary& s) {
  for (const motion_control::MonitorEvent& e : s.monitor_events) {
    if (e.fault) return true;
  }
  return false;
}

TEST(ClosedLoopTest, Iso3888DoubleLaneChangeRobotModeAt30KmhHitsNoCone) {
  const sim::ScenarioSpec spec = sim::ReadScenarioFile("scenarios/thesis/iso3888_2_robot.yaml");
  ASSERT_TRUE(spec.closed_loop.has_value());
  ASSERT_TRUE(spec.closed_loop->track.has_value());
  const sim::ClosedLoopSummary s = RunScenario(spec);
  EXPECT_EQ(s.termination, sim::Termination::kGoalReached) << s.termination_detail;
  EXPECT_EQ(s.cones_hit, 0);
  EXPECT_FALSE(AnyFault(s));
  // bands: docs/closed_loop.md
  EXPECT_LT(s.max_abs_cross_track_error_m, 0.20);
  EXPECT_LT(s.rms_cross_track_error_m, 0.06);
  EXPECT_LE(s.final_position_error_m, spec.closed_loop->goal_tolerance + 1e-9);
  EXPECT_LT(s.max_abs_body_angle_error_rad, 0.05);
  EXPECT_LE(s.run.max_abs_steering_torque_nm, 60.0 + 1e-9);
  EXPECT_GT(s.run.min_wheel_load_n, 0.0);
  EXPECT_EQ(s.run.wheel_lift_time_s, 0.0);
  EXPECT_GT(s.run.max_lateral_acceleration_g, 0.25);  // it did change lanes
  EXPECT_LT(s.run.max_lateral_acceleration_g, 0.6);
}

TEST(ClosedLoopTest, StraightCarModeReachesGoal) {
  const std::string yaml = std::string(R"(
name: straight_10kmh
duration: 30
trajectory: {generator: straight, length: 20, speed_kmh: 10, start_speed_kmh: 2,
             accelerate_distance: 4, brake_distance: 4, mode: car}
)") + kTunedController;
  const sim::ScenarioSpec spec = sim::ReadScenarioYaml(yaml, "straight.yaml", ".");
  const sim::ClosedLoopSummary s = RunScenario(spec);
  EXPECT_EQ(s.termination, sim::Termination::kGoalReached) << s.termination_detail;
  EXPECT_LE(s.final_position_error_m, 0.1 + 1e-9);
  EXPECT_LT(s.max_abs_cross_track_error_m, 0.02);
  EXPECT_FALSE(AnyFault(s));
}

// the thesis's corner at (15, 0) (§4.4.3.2, robot mode: the body keeps its yaw, the wheels turn
// by 90° at the kink), starting at 0.5 m/s as the thesis's waypoint lists do
TEST(ClosedLoopTest, CornerRobotModeReachesGoal) {
  const std::string yaml = std::string(R"(
name: corner_robot
duration: 60
trajectory:
  mode: robot
  waypoints:
    - {x: 0, y: 0, v: 0.5}
    - {x: 3, y: 0, v: 1.5, shape: line}
    - {x: 15, y: 0, v: 1.5, shape: line}
    - {x: 15, y: -12, v: 1.5, shape: line}
    - {x: 15, y: -15, v: 0, shape: line}
controller:
  look_ahead_points: 120
  epsilon: 0.1
  steering: {p: 20, U_s: 100}
  wheel: {P_motion: 10, I_motion: 25}
)");
  // a longer look-ahead than the lane change's 80 rows, as the thesis does in robot mode (Fig.
  // 4.49): with 80 rows (0.6 m at 1.5 m/s) the 90° re-steer of all wheels at the kink saturates
  // the steering for the whole 0.3 s of the saturation monitor
  const sim::ScenarioSpec spec = sim::ReadScenarioYaml(yaml, "corner.yaml", ".");
  const sim::ClosedLoopSummary s = RunScenario(spec);
  EXPECT_EQ(s.termination, sim::Termination::kGoalReached) << s.termination_detail;
  EXPECT_LE(s.final_position_error_m, 0.1 + 1e-9);
  // the wheels need ~0.6 s to turn by 90° at the 60 N m limit, 0.9 m of travel at 1.5 m/s
  EXPECT_LT(s.max_abs_cross_track_error_m, 0.8);
  EXPECT_FALSE(AnyFault(s));
}

// The noise of docs/closed_loop.md ("With sensor noise on the lane change"), read from a
// `sensors:` section: the lane change still hits no cone, stays within the noiseless band and
// holds at the goal within the goal tolerance plus three standard deviations of the position
// noise (the controller's arrival judges the noisy position, the run's goal the true one); the
// same seed repeats the run to the bit, another seed does not.
TEST(ClosedLoopTest, NoisySensorsFromTheFileStillChangeLanesWithoutHittingACone) {
  std::ifstream in("scenarios/thesis/iso3888_2_robot.yaml");
  ASSERT_TRUE(in.good());
  std::stringstream text;
  text << in.rdbuf();
  const auto with_seed = [&text](int seed) {
    return text.str() + R"(
sensors:
  position: {noise_m: 0.01}
  yaw: {noise_deg: 0.1}
  velocity: {noise_mps: 0.02}
  steer_angle: {noise_deg: 0.1, quantum_deg: 0.01}
  wheel_speed: {noise_rad_s: 0.1}
  delay_periods: 1
  seed: )" +
           std::to_string(seed) + "\n";
  };
  const sim::ScenarioSpec spec =
      sim::ReadScenarioYaml(with_seed(7), "iso_noisy.yaml", "scenarios/thesis");
  const sim::SensorParams& sensors = spec.closed_loop->sensors;
  EXPECT_DOUBLE_EQ(sensors.steer_angle.noise, 0.1 * kPi / 180.0);
  EXPECT_DOUBLE_EQ(sensors.steer_angle.quantum, 0.01 * kPi / 180.0);
  EXPECT_DOUBLE_EQ(sensors.yaw.noise, 0.1 * kPi / 180.0);
  EXPECT_EQ(sensors.position.noise, 0.01);
  EXPECT_EQ(sensors.wheel_speed.noise, 0.1);
  EXPECT_EQ(sensors.delay_periods, 1);
  EXPECT_EQ(sensors.seed, 7u);

  const sim::ClosedLoopSummary noisy = RunScenario(spec);
  EXPECT_NE(noisy.termination, sim::Termination::kMonitorFault)
      << noisy.termination_detail;
  EXPECT_NE(noisy.termination, sim::Termination::kNonFinite);
  EXPECT_LT(noisy.final_position_error_m, spec.closed_loop->goal_tolerance + 3.0 * 0.01);
  EXPECT_EQ(noisy.cones_hit, 0);
  EXPECT_FALSE(AnyFault(noisy));
  EXPECT_LT(noisy.max_abs_cross_track_error_m, 0.20);  // the noiseless test's band
  const sim::ClosedLoopSummary again = RunScenario(spec);
  EXPECT_EQ(again.max_abs_cross_track_error_m, noisy.max_abs_cross_track_error_m);
  EXPECT_EQ(again.rms_cross_track_error_m, noisy.rms_cross_track_error_m);
  const sim::ClosedLoopSummary other =
      RunScenario(sim::ReadScenarioYaml(with_seed(8), "iso_noisy.yaml", "scenarios/thesis"));
  EXPECT_NE(other.rms_cross_track_error_m, noisy.rms_cross_track_error_m);
  const sim::ClosedLoopSummary clean =
      RunScenario(sim::ReadScenarioFile("scenarios/thesis/iso3888_2_robot.yaml"));
  EXPECT_NE(clean.rms_cross_track_error_m, noisy.rms_cross_track_error_m);
}

// Sensor settings and the controller period are checked in the file, each at its key and in
// the file's unit, together with every other problem.
TEST(ClosedLoopTest, BadSensorsAndAPeriodOffThePlantStepAreReportedAtTheirKeys) {
  const std::string yaml = R"(duration: 10
trajectory: {generator: straight, length: 20}
controller:
  period_s: 0.0033
  look_ahead_points: 0
sensors:
  steer_angle: {noise_deg: -1}
  position: {quantum_m: -0.5}
)";
  const std::string what = ReadError(yaml, "bad.yaml");
  EXPECT_NE(what.find("bad.yaml:4:13: controller.period_s: must be a whole multiple of "
                      "plant_step (0.001 s), found 0.0033 s"),
            std::string::npos)
      << what;
  EXPECT_NE(what.find("bad.yaml:7:28: sensors.steer_angle.noise_deg: must be >= 0, found -1"),
            std::string::npos)
      << what;
  EXPECT_NE(what.find("bad.yaml:8:25: sensors.position.quantum_m: must be >= 0, found -0.5"),
            std::string::npos)
      << what;
  EXPECT_NE(what.find("look_ahead_points"), std::string::npos) << what;
}

// The ends of a closed-loop run other than the goal: a fault (the body 60° off a robot-mode
// path's constant yaw), a plant that blows up (0.5 kg on the robot's tyres at a 10 ms step),
// and the wall-clock limit.
TEST(ClosedLoopTest, AFaultANonFiniteStateAndTheWallClockLimitEndTheRunWithTheirReason) {
  const sim::ClosedLoopSummary fault = RunScenario(sim::ReadScenarioYaml(R"(
duration: 10
initial: {yaw_deg: 60}
trajectory: {generator: straight, length: 20, speed_kmh: 5, mode: robot}
)",
                                                                         "fault.yaml", "."));
  EXPECT_EQ(fault.termination, sim::Termination::kMonitorFault);
  EXPECT_NE(fault.termination_detail.find("fault at t = 0.000 s"), std::string::npos)
      << fault.termination_detail;
  ASSERT_FALSE(fault.monitor_events.empty());
  EXPECT_EQ(fault.monitor_events[0].monitor, motion_control::Monitor::kBodyAngleError);
  EXPECT_LT(fault.run.simulated_time_s, 1.0);  // standing: stopped at once

  // a 0.5 kg vehicle, whose pitch on its tyres is stable up to 66 µs, stepped at 10 ms: a
  // scenario file cannot ask for it (plant_step beyond the bound is bad input), a spec made in
  // code can
  sim::ScenarioSpec tiny = sim::ReadScenarioYaml(R"(
duration: 5
plant_step: 0.00001
output_step: 0.01
controller: {period_s: 0.01}
vehicle:
  mass: 0.5
  inertia: {ixx: 0.01, iyy: 0.01, izz: 0.01, ixz: 0}
trajectory: {generator: straight, length: 20, speed_kmh: 5}
)",
                                                 "blown.yaml", ".");
  tiny.plant_step = 0.01;
  const sim::ClosedLoopSummary blown = RunScenario(tiny);
  EXPECT_EQ(blown.termination, sim::Termination::kNonFinite);
  EXPECT_NE(blown.termination_detail.find(" non-finite at t = "), std::string::npos)
      << blown.termination_detail;
  EXPECT_LT(blown.run.simulated_time_s, 5.0);

  sim::ClosedLoopSetup setup =
      sim::MakeClosedLoopScenario(sim::ReadScenarioFile("scenarios/thesis/iso3888_2_robot.yaml"));
  setup.wall_time_limit = 1e-9;  // [s]: over at the first check, after 1000 plant steps
  const sim::ClosedLoopSummary limited = sim::RunClosedLoop(setup, nullptr);
  EXPECT_EQ(limited.termination, sim::Termination::kWallTimeLimit);
  EXPECT_EQ(limited.run.step_count, 1000);
  EXPECT_NE(limited.termination_detail.find("wall-clock limit"), std::string::npos);
}

TEST(ClosedLoopTest, BadControllerParametersAreInputErrorsListingEveryProblem) {
  const std::string yaml = R"(
duration: 10
trajectory: {generator: straight, length: 20}
controller:
  look_ahead_points: 0
  t_steering_angle_s: -0.05
  steering: {observer_poles: [-5, 3, -5]}
)";
  const std::string what = ReadError(yaml, "bad.yaml");
  EXPECT_NE(what.find("look_ahead_points"), std::string::npos) << what;
  EXPECT_NE(what.find("t_steering_angle_s"), std::string::npos) << what;
  EXPECT_NE(what.find("observer_poles[1]"), std::string::npos) << what;
}

TEST(ClosedLoopTest, TheTrackerKeysAreReadAndBothPresetsKeepTheThesisTracker) {
  const std::string head = "duration: 10\ntrajectory: {generator: straight, length: 20}\n";
  for (const char* preset : {"default", "thesis"}) {
    const sim::ScenarioSpec s = sim::ReadScenarioYaml(
        head + "controller: {preset: " + preset + "}\n", "preset.yaml", ".");
    EXPECT_EQ(s.closed_loop->controller.twist.tracker, TrackerLaw::kThesis) << preset;
  }
  const sim::ScenarioSpec s = sim::ReadScenarioYaml(head + R"(controller:
  preset: thesis
  tracker: improved
  look_ahead_time_s: 0.2
  look_ahead_min_m: 0.4
  path_window_m: 0.6
  cross_track_gain_per_m: 0.7
  cross_track_damping_s: 0.1
  heading_gain_per_s: 3
  heading_look_ahead_time_s: 0.3
  slip_gain_rad_per_mps2: 0.01
  max_direction_rate_rad_s: off
  hold_compensation: false
)",
                                                    "improved.yaml", ".");
  const TwistControllerParams& t = s.closed_loop->controller.twist;
  EXPECT_EQ(t.tracker, TrackerLaw::kImproved);
  EXPECT_DOUBLE_EQ(t.path.look_ahead_time, 0.2);
  EXPECT_DOUBLE_EQ(t.path.look_ahead_min, 0.4);
  EXPECT_DOUBLE_EQ(t.path.path_window, 0.6);
  EXPECT_DOUBLE_EQ(t.path.cross_track_gain, 0.7);
  EXPECT_DOUBLE_EQ(t.path.cross_track_damping, 0.1);
  EXPECT_DOUBLE_EQ(t.path.heading_gain, 3.0);
  EXPECT_DOUBLE_EQ(t.path.heading_look_ahead_time, 0.3);
  EXPECT_DOUBLE_EQ(t.path.slip_gain, 0.01);
  EXPECT_TRUE(std::isinf(t.path.max_direction_rate));
  EXPECT_FALSE(t.path.hold_compensation);

  const std::string what = ReadError(head + R"(controller:
  tracker: better
  cross_track_gain_per_m: -1
  max_direction_rate_rad_s: 0
)",
                                     "bad_tracker.yaml");
  EXPECT_NE(what.find("controller.tracker"), std::string::npos) << what;
  EXPECT_NE(what.find("controller.cross_track_gain_per_m"), std::string::npos) << what;
  EXPECT_NE(what.find("controller.max_direction_rate_rad_s"), std::string::npos) << what;
}

TEST(ClosedLoopTest, Iso3888TrackIsLaidOutForTheScenariosVehicle) {
  // track 1.4 m + the 0.105 m tyre: W = 1.505 m, lanes 1.1·W + 0.25, W + 1, 1.3·W + 0.25 ≥ 3 m
  const std::string yaml = R"(
duration: 30
vehicle:
  wheels:
    - {name: fl, x: 0.5021, y: 0.7}
    - {name: fr, x: 0.5021, y: -0.7}
    - {name: rl, x: -0.4979, y: 0.7}
    - {name: rr, x: -0.4979, y: -0.7}
trajectory: {generator: iso3888_2, speed_kmh: 20, mode: robot}
)";
  const sim::ScenarioSpec spec = sim::ReadScenarioYaml(yaml, "wide.yaml", ".");
  ASSERT_TRUE(spec.closed_loop->track.has_value());
  const double w = 1.4 + 0.105;
  EXPECT_NEAR(spec.closed_loop->track->lane_width[0], 1.1 * w + 0.25, 1e-9);
  EXPECT_NEAR(spec.closed_loop->track->lane_width[1], w + 1.0, 1e-9);
  EXPECT_NEAR(spec.closed_loop->track->lane_width[2], 3.0, 1e-9);  // 1.3·W + 0.25 < 3 m
  // an explicit vehicle_width wins
  const sim::ScenarioSpec given = sim::ReadScenarioYaml(
      std::string(yaml).replace(yaml.find("mode: robot"), 11, "mode: robot, vehicle_width: 2"),
      "given.yaml", ".");
  EXPECT_NEAR(given.closed_loop->track->lane_width[0], 1.1 * 2.0 + 0.25, 1e-9);
}

TEST(ClosedLoopTest, BadCommandSectionListsEveryProblem) {
  const std::string yaml = R"(
duration: 10
trajectory: {generator: straight, length: 20}
command:
  direction_deg: {type: step, value: 0, final_value: 1000, start_time: 1}
  speed_filter_s: -1
  yaw_rate: 3
controller:
  speed_reference_lead_s: -0.1
  stop_deceleration_mps2: 0
  monitors: {max_reorientation_time_s: -2}
  flips: {staggered: true, first_angle_deg: 45, last_angle_deg: 125, early: 1}
  body_angle_feed_forward: maybe
)";
  const std::string what = ReadError(yaml, "command.yaml");
  for (const char* key :
       {"command.speed_kmh", "command.direction_deg.final_value", "command.speed_filter_s",
        "command.yaw_rate", "either a `trajectory:` or a `command:`",
        "controller.speed_reference_lead_s", "controller.stop_deceleration_mps2",
        "controller.monitors.max_reorientation_time_s", "controller.flips.first_angle_deg",
        "controller.flips.early", "controller.body_angle_feed_forward"}) {
    EXPECT_NE(what.find(key), std::string::npos) << key << "\n" << what;
  }
  EXPECT_NE(what.find("command.yaml:"), std::string::npos) << what;
}

TEST(ClosedLoopTest, TrajectoryAndInputsTogetherAreAnError) {
  const std::string yaml = R"(
duration: 10
trajectory: {generator: straight, length: 20}
inputs: {drive: {type: torque, motor_torque_nm: 5}}
)";
  EXPECT_THROW((void)sim::ReadScenarioYaml(yaml, "both.yaml", "."), InputError);
}

TEST(ClosedLoopTest, TheFirstRowIsTheInitialStateAtTimeZero) {
  // tracking: the robot starts on the table's first user point at its speed
  const sim::ScenarioSpec spec = sim::ReadScenarioFile("scenarios/thesis/iso3888_2_robot.yaml");
  const sim::ClosedLoopSetup setup = sim::MakeClosedLoopScenario(spec);
  FirstRow rec;
  const sim::ClosedLoopSummary s = sim::RunClosedLoop(setup, &rec);
  ASSERT_GE(rec.times.size(), 3u);
  EXPECT_EQ(rec.times[0], 0.0);
  EXPECT_NEAR(rec.times[1], 0.01, 1e-12);  // then every output_step
  EXPECT_NEAR(rec.times.back(), s.run.simulated_time_s, 1e-9);
  const ReferenceRow& start = setup.spec.table.rows()[setup.spec.table.user_rows().front()];
  EXPECT_EQ(rec.plant.pose.x, start.x);
  EXPECT_EQ(rec.plant.pose.y, start.y);
  EXPECT_EQ(rec.plant.twist_B.vx, setup.initial_state.velocity_B.x());
  EXPECT_NEAR(rec.plant.speed, 30.0 / 3.6, 1e-6);
  EXPECT_EQ(rec.plant.pose.x, setup.initial_state.position_W.x());
  EXPECT_EQ(rec.reference.t, 0.0);
  EXPECT_NEAR(rec.reference.x, start.x, 1e-12);
  EXPECT_NEAR(rec.cross_track, 0.0, 1e-9);  // on the path
  double load = 0.0;
  for (int i = 0; i < 4; ++i) load += rec.plant.wheels[i].fz;
  EXPECT_NEAR(load, setup.vehicle.params().mass * kGravity,
              1e-3 * setup.vehicle.params().mass * kGravity);

  // a commanded twist from rest at the origin: the duration in output steps, + 1 row
  const sim::ScenarioSpec step = sim::ReadScenarioFile("scenarios/thesis/steering_step.yaml");
  FirstRow twist;
  const sim::ClosedLoopSummary t = sim::RunClosedLoop(sim::MakeClosedLoopScenario(step), &twist);
  ASSERT_EQ(t.termination, sim::Termination::kDuration) << t.termination_detail;
  EXPECT_EQ(twist.times.size(), 8u * 200u + 1u);  // 8 s at 5 ms
  EXPECT_EQ(twist.times[0], 0.0);
  EXPECT_NEAR(twist.times.back(), 8.0, 1e-9);
  EXPECT_EQ(twist.plant.pose.x, 0.0);
  EXPECT_EQ(twist.plant.pose.y, 0.0);
  EXPECT_EQ(twist.plant.speed, 0.0);
  EXPECT_EQ(twist.reference.v, 0.0);
}

// The circulating-energy warning, on the robot's own measurements: acceleration_braking with the
// thesis's four independent wheel-speed loops (controller.drive.allocation: per_wheel), whose
// front wheels brake against the driving rear from about t = 2 s on (52 % of its motor energy
// circulates), warns then; with the load allocation (the default) it does not, nor does the
// S-curve in robot mode; a bound above what the run reaches silences it.
std::vector<double> CirculatingWarnings(const std::string& file, bool per_wheel,
                                        double share = -1.0) {
  sim::ScenarioSpec spec = sim::ReadScenarioFile(file);
  motion_control::MotionControllerParams& c = spec.closed_loop->controller;
  if (share >= 0.0) c.monitors.circulating_energy_share = share;
  if (per_wheel) c.drive.mode = motion_control::DriveAllocation::kPerWheel;
  std::vector<double> times;
  for (const motion_control::MonitorEvent& e : RunScenario(spec).monitor_events) {
    if (e.monitor == motion_control::Monitor::kCirculatingEnergy) {
      EXPECT_FALSE(e.fault);
      EXPECT_GT(e.value, c.monitors.circulating_energy_share);
      times.push_back(e.time);
    }
  }
  return times;
}

TEST(ClosedLoopTest, WheelsFightingEachOtherRaiseTheCirculatingEnergyWarning) {
  const std::string braking = "scenarios/thesis/acceleration_braking.yaml";
  const std::vector<double> fight = CirculatingWarnings(braking, true);
  ASSERT_EQ(fight.size(), 1U);
  EXPECT_GT(fight[0], 1.5);
  EXPECT_LT(fight[0], 3.0);
  EXPECT_TRUE(CirculatingWarnings(braking, false).empty());
  EXPECT_TRUE(CirculatingWarnings("scenarios/thesis/s_curve_robot.yaml", false).empty());
  EXPECT_TRUE(CirculatingWarnings(braking, true, 0.99).empty());
}

// Every shipped closed-loop manoeuvre reaches its goal (or its duration, for the commanded
// twists) with at most 3 % of its motor energy circulating between the wheels. The same
// manoeuvres with four independent wheel-speed loops (the thesis) circulate up to 61 %.
TEST(ClosedLoopTest, NoShippedManoeuvreHasItsWheelsFightingEachOther) {
  const char* names[] = {"acceleration_braking", "clothoid", "clothoid_accelerate",
                         "clothoid_brake", "clothoid_full_turn", "clothoid_three_quarter_turn",
                         "corner_car", "corner_robot", "iso3888_2_robot", "mu_split_braking",
                         "s_curve_car", "s_curve_robot", "steering_step",
                         "wheel_speed_step_filtered", "wheel_speed_step_unfiltered"};
  double worst_per_wheel = 0.0;
  for (const char* name : names) {
    sim::ScenarioSpec spec = sim::ReadScenarioFile(std::string("scenarios/thesis/") + name + ".yaml");
    const sim::ClosedLoopSummary s = RunScenario(spec);
    EXPECT_TRUE(s.termination == sim::Termination::kGoalReached ||
                s.termination == sim::Termination::kDuration)
        << name << ": " << s.termination_detail;
    EXPECT_GT(s.run.drive_energy_wh, 0.0) << name;
    EXPECT_LE(s.run.circulating_energy_share, 0.03) << name;
    if (std::string(name) == "wheel_speed_step_unfiltered" ||
        std::string(name) == "acceleration_braking") {
      spec.closed_loop->controller.drive.mode = motion_control::DriveAllocation::kPerWheel;
      worst_per_wheel = std::max(worst_per_wheel, RunScenario(spec).run.circulating_energy_share);
    }
  }
  EXPECT_GT(worst_per_wheel, 0.5);  // the thesis's loops: the fight the allocation removes
}

// With `trajectory.speed_profile: fastest` every shipped path is driven at the fastest speeds its
// vehicle allows: the reference passes the feasibility report for the scenario's vehicle, the run
// reaches the goal without a fault, and in less time than with the given speeds. The one
// exception is acceleration_braking, whose given speeds ask 1 g of braking (more than the motors
// give): the fastest feasible profile brakes at 80 % of the motors and arrives within 2 %.
TEST(ClosedLoopTest, TheFastestProfileDrivesEveryShippedPathFasterWithoutAFault) {
  const char* names[] = {"acceleration_braking", "clothoid", "clothoid_accelerate",
                         "clothoid_brake", "clothoid_full_turn", "clothoid_three_quarter_turn",
                         "corner_car", "corner_robot", "iso3888_2_robot", "mu_split_braking",
                         "s_curve_car", "s_curve_robot"};
  for (const char* name : names) {
    sim::ScenarioSpec spec =
        sim::ReadScenarioFile(std::string("scenarios/thesis/") + name + ".yaml");
    const sim::ClosedLoopSummary given = RunScenario(spec);
    spec.closed_loop->trajectory.speed_profile = SpeedProfileKind::kFastest;
    const sim::ClosedLoopSetup setup = sim::MakeClosedLoopScenario(spec);
    ASSERT_FALSE(setup.spec.speed_profile.samples.empty()) << name;
    const FeasibilityReport report = sim::CheckScenarioFeasibility(spec, setup);
    EXPECT_TRUE(report.feasible()) << name << ":\n" << report.ToString();
    const sim::ClosedLoopSummary fastest = RunScenario(spec);
    EXPECT_EQ(fastest.termination, sim::Termination::kGoalReached)
        << name << ": " << fastest.termination_detail;
    for (const motion_control::MonitorEvent& e : fastest.monitor_events) {
      EXPECT_FALSE(e.fault) << name << " at " << e.time;
    }
    if (std::string(name) == "acceleration_braking") {
      EXPECT_LT(fastest.time_to_goal_s, 1.02 * given.time_to_goal_s) << name;
    } else {
      EXPECT_LT(fastest.time_to_goal_s, given.time_to_goal_s) << name;
    }
  }
}

// Thesis §4.4.8 asks 1 g of acceleration and 1 g of braking, more than the motors give: the robot
// rides the motor limit (warnings, no fault) and comes to rest at the goal, not beyond it.
TEST(ClosedLoopTest, OneGOfAccelerationAndBrakingIsRiddenOutAtTheMotorLimit) {
  const std::string yaml = R"(
name: one_g
duration: 30
plant_step: 0.001
output_step: 0.005
trajectory: {generator: acceleration_braking, mode: car, speed_kmh: 30, acceleration_g: 1.0,
             deceleration_g: 1.0, cruise_length: 20}
goal_tolerance: 0.1
)";
  const sim::ScenarioSpec spec = sim::ReadScenarioYaml(yaml, "one_g.yaml", ".");
  const sim::ClosedLoopSetup setup = sim::MakeClosedLoopScenario(spec);
  class Furthest final : public sim::Recorder {
   public:
    void Begin(const plant::VehicleParams&, sim::RunKind) override {}
    void Record(const sim::RunSample& s) override {
      x = std::max(x, s.plant->pose.x);
    }
    void End() override {}
    double x = -1e9;
  } furthest;
  const sim::ClosedLoopSummary s = sim::RunClosedLoop(setup, &furthest);
  ASSERT_EQ(s.termination, sim::Termination::kGoalReached) << s.termination_detail;
  bool saturated = false;
  for (const motion_control::MonitorEvent& e : s.monitor_events) {
    EXPECT_FALSE(e.fault) << motion_control::MonitorName(e.monitor) << " at " << e.time;
    saturated = saturated || e.monitor == motion_control::Monitor::kDriveTorqueSaturation;
  }
  EXPECT_TRUE(saturated);  // it did run at the motor limit
  const ReferenceTable& table = setup.spec.table;
  const double goal_x = table.rows()[table.user_rows().back()].x;
  EXPECT_LE(furthest.x - goal_x, 0.1);  // never more than 0.1 m past the goal
  EXPECT_LE(s.final_position_error_m, 0.1);
  EXPECT_LT(s.run.min_longitudinal_acceleration_g, -0.6);  // it braked hard, at the limit
}

// A scenario without a controller section drives a circle and a corner in car and in robot
// mode, for vehicles of 150 and 500 kg, and the ISO 3888-2 lane change at 30 km/h at 150 and
// 500 kg (the shipped scenario runs it at 296 kg).
TEST(ClosedLoopTest, TheDefaultControllerDrivesPlainPathsForLightAndHeavyVehicles) {
  const std::string circle = R"(
    - {line: 5, v: 2.0}
    - {arc_deg: 360, radius: 5, v: 2.0}
    - {line: 5, v: 0.0}
)";
  const std::string corner = R"(
    - {line: 10, v: 3.0}
    - {arc_deg: 90, radius: 4, v: 2.0}
    - {line: 10, v: 0.0}
)";
  struct Case {
    std::string name, mode, pieces;
    double mass;
  };
  std::vector<Case> cases;
  for (const double mass : {150.0, 500.0}) {
    cases.push_back({"circle", "car", circle, mass});
    cases.push_back({"corner", "car", corner, mass});
    cases.push_back({"corner", "robot", corner, mass});
  }
  // at a constant body yaw every wheel passes its ±135° stops twice a lap (8 flips): the robot
  // slows through them (controller.flips.slow_margin_deg) and keeps to its path, the thesis's
  // 296 kg robot too (it faulted at 12 s before); from 400 kg on its 60 N m steering motors cannot
  // turn the loaded tyres at the slow speed (docs/closed_loop.md, "Left open")
  cases.push_back({"circle", "robot", circle, 150.0});
  cases.push_back({"circle", "robot", circle, 296.09});
  for (const Case& c : cases) {
    const std::string yaml = "name: " + c.name + "\nduration: 60\nvehicle: {mass: " +
                             std::to_string(c.mass) + "}\ntrajectory:\n  mode: " + c.mode +
                             "\n  start: {x: 0, y: 0, heading_deg: 0, v: 0.5}\n  pieces:" +
                             c.pieces;
    const sim::ClosedLoopSummary s = RunScenario(sim::ReadScenarioYaml(yaml, c.name, "."));
    const std::string what = c.name + " " + c.mode + " " + std::to_string(c.mass);
    EXPECT_EQ(s.termination, sim::Termination::kGoalReached)
        << what << ": " << s.termination_detail;
    // the flips of the robot-mode circle cost 0.29 m (1.63 m without slowing through them)
    EXPECT_LT(s.max_abs_cross_track_error_m, c.mode == "robot" && c.name == "circle" ? 0.35 : 0.2)
        << what;
    EXPECT_LE(s.run.circulating_energy_share, 0.03) << what;
  }
  for (const char* mode : {"car", "robot"}) {
    for (const char* mass : {"150", "500"}) {
      const std::string yaml = std::string("name: lane\nduration: 60\nvehicle: {mass: ") + mass +
                               "}\ntrajectory: {generator: iso3888_2, mode: " + mode +
                               ", speed_kmh: 30}\n";
      const sim::ClosedLoopSummary s = RunScenario(sim::ReadScenarioYaml(yaml, "lane", "."));
      EXPECT_EQ(s.termination, sim::Termination::kGoalReached)
          << mode << " " << mass << ": " << s.termination_detail;
      // the 500 kg car brushes one cone: its body lags 0.46 rad at 30 km/h
      EXPECT_LE(s.cones_hit, std::string(mass) == "500" && std::string(mode) == "car" ? 1 : 0)
          << mode << " " << mass;
    }
  }
}

// controller.preset: thesis restores Tab. B.1-B.3, and with them the ISO 3888-2 lane change at
// 30 km/h hits cones and faults (docs/closed_loop.md, "Presets").
TEST(ClosedLoopTest, TheThesisPresetIsTabB1ToB3) {
  const std::string yaml = R"(
name: lane
duration: 40
trajectory: {generator: iso3888_2, mode: robot, speed_kmh: 30}
controller: {preset: thesis}
)";
  const sim::ScenarioSpec spec = sim::ReadScenarioYaml(yaml, "thesis.yaml", ".");
  const motion_control::MotionControllerParams& c = spec.closed_loop->controller;
  EXPECT_EQ(c.twist.direction.look_ahead_points, 250);
  EXPECT_EQ(c.twist.body_angle.epsilon, 0.01);
  EXPECT_EQ(c.steering.p, 1.0);
  EXPECT_EQ(c.steering.U_s, 0.409);
  EXPECT_EQ(c.wheel.P_motion, 2.0);
  EXPECT_EQ(c.wheel.I_motion, 0.5);
  EXPECT_EQ(c.steering_law, motion_control::SteeringLaw::kThesis);
  EXPECT_EQ(c.drive.mode, motion_control::DriveAllocation::kPerWheel);
  EXPECT_FALSE(c.twist.body_angle.feed_forward);
  const sim::ClosedLoopSummary s = RunScenario(spec);
  EXPECT_EQ(s.termination, sim::Termination::kMonitorFault) << s.termination_detail;
  EXPECT_GT(s.cones_hit, 0);
  // a key after the preset changes it
  const sim::ScenarioSpec tuned = sim::ReadScenarioYaml(
      "duration: 5\ntrajectory: {generator: straight, length: 40}\n"
      "controller: {preset: thesis, wheel: {P_motion: 10}}\n",
      "t.yaml", ".");
  EXPECT_EQ(tuned.closed_loop->controller.wheel.P_motion, 10.0);
  EXPECT_EQ(tuned.closed_loop->controller.wheel.I_motion, 0.5);
}

}  // namespace
}  // namespace omnisteer
