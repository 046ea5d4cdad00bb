#include "omnisteer/sim/scenario_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "omnisteer/core/units.h"

namespace omnisteer::sim {
namespace {

std::vector<Problem> Problems(const std::string& text) {
  try {
    (void)ReadScenarioYaml(text, "s.yaml", ".");
  } catch (const InputError& e) {
    return e.problems();
  }
  ADD_FAILURE() << "expected InputError for:\n" << text;
  return {};
}

bool Has(const std::vector<Problem>& p, const std::string& key, const std::string& text, int line) {
  for (const Problem& q : p) {
    if (q.key_path == key && q.message.find(text) != std::string::npos && q.line == line) return true;
  }
  return false;
}

std::string Dump(const std::vector<Problem>& problems) {
  std::string s;
  for (const Problem& p : problems) s += p.ToString() + "\n";
  return s;
}

TEST(ScenarioFileTest, ReadsEverySection) {
  const ScenarioSpec s = ReadScenarioYaml(
      "name: study\n"
      "description: a test\n"
      "duration: 4\n"
      "plant_step: 0.002\n"
      "output_step: 0.01\n"
      "seed: 9\n"
      "vehicle: {mass: 250}\n"
      "road: {type: iso8608, class: B}\n"
      "initial: {x: 1, y: 2, yaw_deg: 90, speed_kmh: 36}\n"
      "inputs:\n"
      "  drive:\n"
      "    - {type: torque, motor_torque_nm: {type: ramp, value: 0, final_value: 20, duration: 2},"
      " wheels: [rl, rr]}\n"
      "    - {type: speed_servo, speed_kmh: 36, servo: {kp: 50}, wheels: [fl, fr]}\n"
      "  steer: {layout: front_ackermann, angle_deg: {type: sine, amplitude: 25, period: 6}}\n"
      "  brake: {torque_nm: {type: step, final_value: 100, start_time: 3}, wheels: [fl]}\n",
      "s.yaml", ".");
  EXPECT_EQ(s.name, "study");
  EXPECT_DOUBLE_EQ(s.duration, 4.0);
  EXPECT_DOUBLE_EQ(s.plant_step, 0.002);
  EXPECT_DOUBLE_EQ(s.output_step, 0.01);
  EXPECT_DOUBLE_EQ(s.vehicle.mass, 250.0);
  EXPECT_TRUE(s.road.rough);
  EXPECT_EQ(s.road.roughness.seed, 9u);  // the top-level seed
  EXPECT_DOUBLE_EQ(s.initial.yaw, kPi / 2.0);
  EXPECT_DOUBLE_EQ(s.initial.speed, 10.0);
  ASSERT_EQ(s.inputs.drive.size(), 4u);
  EXPECT_EQ(s.inputs.drive[0].mode, DriveMode::kSpeedServo);
  EXPECT_DOUBLE_EQ(s.inputs.drive[0].speed.value, 10.0);
  EXPECT_DOUBLE_EQ(s.inputs.drive[0].gains.kp, 50.0);
  EXPECT_EQ(s.inputs.drive[3].mode, DriveMode::kTorque);
  EXPECT_EQ(s.inputs.drive[3].motor_torque.kind, ProfileSpec::Kind::kRamp);
  EXPECT_EQ(s.inputs.steer.layout, SteerLayout::kFrontAckermann);
  EXPECT_NEAR(s.inputs.steer.angle.amplitude, DegToRad(25.0), 1e-15);
  EXPECT_DOUBLE_EQ(s.inputs.brake[0].final_value, 100.0);
  EXPECT_DOUBLE_EQ(s.inputs.brake[1].final_value, 0.0);
}

TEST(ScenarioFileTest, DefaultsAndTheNameFromTheFile) {
  const ScenarioSpec s = ReadScenarioYaml("duration: 1\n", "dir/my_run.yaml", ".");
  EXPECT_EQ(s.name, "my_run");
  EXPECT_DOUBLE_EQ(s.plant_step, 0.001);
  EXPECT_DOUBLE_EQ(s.output_step, 0.005);
  EXPECT_EQ(s.vehicle.wheels.size(), 4u);
}

// A plant step that does not divide the default controller period, with no `controller:` section:
// a problem at plant_step's line naming controller.period_s (it used to be yaml-cpp's "invalid
// node" from asking a missing node whether it is a map, exit 1 and no line).
TEST(ScenarioFileTest, APlantStepOffTheDefaultControllerPeriodNamesBothKeys) {
  const std::vector<Problem> p = Problems(
      "duration: 5\n"
      "plant_step: 0.01\n"
      "trajectory: {generator: straight}\n");
  ASSERT_EQ(p.size(), 1u) << Dump(p);
  EXPECT_TRUE(Has(p, "controller.period_s",
                  "must be a whole multiple of plant_step (0.01 s), found 0.005 s (the default; "
                  "set controller.period_s or plant_step)",
                  2))
      << Dump(p);
}

// A plant step of 1e-300 s overflowed the step count and ran no step ("completed", exit 0); the
// step is bounded to [1 µs, 10 ms] and the steps of a run to kMaxPlantSteps.
TEST(ScenarioFileTest, AbsurdPlantStepsAreProblemsAtTheKey) {
  const std::vector<Problem> tiny = Problems("duration: 5\nplant_step: 1e-300\noutput_step: 0.01\n");
  EXPECT_TRUE(Has(tiny, "plant_step", "1e-300", 2)) << Dump(tiny);
  const std::vector<Problem> many =
      Problems("duration: 100000\nplant_step: 0.00001\noutput_step: 0.01\n");
  EXPECT_TRUE(Has(many, "plant_step", "duration / plant_step = 1e+10 steps, more than 1e+09", 2))
      << Dump(many);
  EXPECT_NO_THROW((void)ReadScenarioYaml("duration: 1000\nplant_step: 0.000001\noutput_step: 0.01\n",
                                          "ok.yaml", "."));
}

// A vehicle with 1 g·m² wheels (spin and steering): its fastest mode, the wheel spin on the
// longitudinal tyre patch, is unstable beyond 0.98 ms (plant/step_stability.h)
std::string LightWheels(const std::string& step) {
  std::string wheels;
  for (const char* w : {"{name: fl, x: 0.5021, y: 0.5", "{name: fr, x: 0.5021, y: -0.5",
                        "{name: rl, x: -0.4979, y: 0.5", "{name: rr, x: -0.4979, y: -0.5"}) {
    wheels += std::string("    - ") + w + ", spin_inertia: 0.001, steer_inertia: 0.001}\n";
  }
  return "duration: 2\nplant_step: " + step + "\noutput_step: 0.01\nvehicle:\n  wheels:\n" + wheels;
}

TEST(ScenarioFileTest, APlantStepBeyondTheFastestModesBoundIsAProblemNearItAWarning) {
  const std::vector<Problem> beyond = Problems(LightWheels("0.002"));
  ASSERT_EQ(beyond.size(), 1U) << Dump(beyond);
  EXPECT_TRUE(Has(beyond, "plant_step", "found 0.002 s, expected at most 0.00098", 2))
      << Dump(beyond);
  EXPECT_NE(beyond[0].message.find("wheel spin on the longitudinal tyre patch"),
            std::string::npos);
  EXPECT_NE(beyond[0].message.find("vehicle.wheels[2].spin_inertia"), std::string::npos)
      << beyond[0].message;
  // 0.5 ms: stable, half of the bound: a warning at the key
  const ScenarioSpec near = ReadScenarioYaml(LightWheels("0.0005"), "s.yaml", ".");
  ASSERT_EQ(near.warnings.size(), 1U);
  EXPECT_EQ(near.warnings[0].key_path, "plant_step");
  EXPECT_EQ(near.warnings[0].line, 2);
  EXPECT_NE(near.warnings[0].message.find("0.0005 s is 51 % of the largest stable step 0.00098"), std::string::npos)
      << near.warnings[0].message;
  EXPECT_TRUE(ReadScenarioYaml(LightWheels("0.0002"), "s.yaml", ".").warnings.empty());
  // the thesis robot at the longest step the file allows (10 ms): far inside its 28 ms bound
  EXPECT_TRUE(
      ReadScenarioYaml("duration: 2\nplant_step: 0.01\noutput_step: 0.01\n", "s.yaml", ".")
          .warnings.empty());
}

TEST(ScenarioFileTest, EveryProblemOfTheFileAtOnce) {
  const std::vector<Problem> p = Problems(
      "name: bad/name\n"                                       // 1
      "duraton: 5\n"                                           // 2: misspelt (and duration missing)
      "output_step: 0.0015\n"                                  // 3: not a multiple
      "vehicle: {mass: -1}\n"                                  // 4
      "road: {type: iso8608, class: Q}\n"                      // 5
      "inputs:\n"
      "  drive: {type: torq}\n"                                // 7
      "  steer: {layout: front_ackermann, angle_deg: 2, servo: {max_torque_nm: 0}}\n"  // 8
      "  brake: {torque_nm: -3, wheels: [xx]}\n"               // 9
      "trajectory: {}\n");                                     // 10: empty, and with inputs
  EXPECT_TRUE(Has(p, "name", "expected letters", 1)) << Dump(p);
  EXPECT_TRUE(Has(p, "duraton", "unknown key", 2)) << Dump(p);
  EXPECT_TRUE(Has(p, "duration", "required key is missing", 1)) << Dump(p);
  EXPECT_TRUE(Has(p, "output_step", "whole multiple", 3)) << Dump(p);
  EXPECT_TRUE(Has(p, "vehicle.mass", "must be > 0", 4)) << Dump(p);
  EXPECT_TRUE(Has(p, "road.class", "ISO 8608", 5)) << Dump(p);
  EXPECT_TRUE(Has(p, "inputs.drive.type", "expected one of: torque, speed_servo, none", 7))
      << Dump(p);
  EXPECT_TRUE(Has(p, "inputs.steer.servo.max_torque_nm", "must be > 0", 8)) << Dump(p);
  EXPECT_TRUE(Has(p, "inputs.brake.torque_nm", "must be >= 0", 9)) << Dump(p);
  EXPECT_TRUE(Has(p, "inputs.brake.wheels[0]", "expected a wheel name: fl, fr, rl, rr", 9))
      << Dump(p);
  EXPECT_TRUE(Has(p, "trajectory", "no trajectory", 10)) << Dump(p);
  EXPECT_TRUE(Has(p, "inputs", "either `trajectory:` or `command:` (closed loop) or `inputs:`", 7)) << Dump(p);
  EXPECT_EQ(p.size(), 12u) << Dump(p);
}

TEST(ScenarioFileTest, ProfilesNeedTheirKeys) {
  const std::vector<Problem> p = Problems(
      "duration: 1\n"
      "inputs:\n"
      "  steer: {layout: all_wheels, angle_deg: {type: sine, amplitude: 5, period: 0}}\n"
      "  drive: {type: speed_servo}\n");
  EXPECT_TRUE(Has(p, "inputs.steer.angle_deg.period", "must be > 0", 3)) << Dump(p);
  EXPECT_TRUE(Has(p, "inputs.drive.speed_kmh", "required key is missing", 4)) << Dump(p);
  EXPECT_EQ(p.size(), 2u) << Dump(p);
}

// faults: (sim/faults.h): every problem of the list at once, each at its key and line, with
// what was found and what was expected
TEST(ScenarioFileTest, AFaultListsProblemsAreNamedAtTheirKeysAndLines) {
  const std::vector<Problem> p = Problems(
      "duration: 10\n"                                                  // 1
      "trajectory: {generator: straight}\n"                             // 2
      "faults:\n"                                                       // 3
      "  - {type: steering_motor_jammed, wheel: 0, at_s: 1}\n"          // 4: unknown type
      "  - {type: drive_motor_lost, wheel: 4, at_s: 1}\n"               // 5: wheel 4 of 4
      "  - {type: drive_motor_lost, wheel: 0, at_s: -1}\n"              // 6: negative
      "  - {type: drive_motor_lost, wheel: 0, at_s: 12}\n"              // 7: after the end
      "  - {type: mu_drop, at_s: 1, value: 3}\n"                        // 8: μ out of range
      "  - {type: steering_motor_lost, at_s: 1}\n"                      // 9: no wheel
      "  - {type: pose_dropout, wheel: 1, at_s: 1}\n"                   // 10: wheel, no duration
      "  - {type: wheel_speed_sensor_frozen, wheel: 0, at_s: 1, value: 2}\n"  // 11: a value
      "  - {type: mu_drop, wheel: 0}\n"                                 // 12: at_s, value missing
      "  - {type: drive_motor_lost, wheel: 0, at_s: 1, duration_s: 0, colour: red}\n");  // 13
  EXPECT_TRUE(Has(p, "faults[0].type",
                  "found 'steering_motor_jammed', expected one of: steering_motor_blocked, "
                  "steering_motor_lost, drive_motor_lost, wheel_speed_sensor_frozen, "
                  "steering_angle_sensor_frozen, pose_dropout, mu_drop",
                  4))
      << Dump(p);
  EXPECT_TRUE(Has(p, "faults[1].wheel", "4", 5)) << Dump(p);
  EXPECT_TRUE(Has(p, "faults[1].wheel", "3", 5)) << Dump(p);
  EXPECT_TRUE(Has(p, "faults[2].at_s", "-1", 6)) << Dump(p);
  EXPECT_TRUE(Has(p, "faults[3].at_s", "12", 7)) << Dump(p);
  EXPECT_TRUE(Has(p, "faults[3].at_s", "10", 7)) << Dump(p);
  EXPECT_TRUE(Has(p, "faults[4].value", "3", 8)) << Dump(p);
  EXPECT_TRUE(Has(p, "faults[5].wheel", "required key is missing", 9)) << Dump(p);
  EXPECT_TRUE(Has(p, "faults[6].wheel", "expected none: pose_dropout acts on the whole vehicle",
                  10))
      << Dump(p);
  EXPECT_TRUE(Has(p, "faults[6].duration_s", "required key is missing", 10)) << Dump(p);
  EXPECT_TRUE(Has(p, "faults[7].value", "expected none: only mu_drop takes one", 11)) << Dump(p);
  EXPECT_TRUE(Has(p, "faults[8].at_s", "required key is missing", 12)) << Dump(p);
  EXPECT_TRUE(Has(p, "faults[8].value", "required key is missing", 12)) << Dump(p);
  EXPECT_TRUE(Has(p, "faults[9].duration_s", "0", 13)) << Dump(p);
  EXPECT_TRUE(Has(p, "faults[9].colour", "unknown key", 13)) << Dump(p);
  EXPECT_EQ(p.size(), 13u) << Dump(p);
  for (const Problem& q : p) EXPECT_EQ(q.file, "s.yaml");
}

TEST(ScenarioFileTest, AFaultListIsReadWithItsDefaults) {
  const ScenarioSpec spec = ReadScenarioYaml(
      "duration: 10\n"
      "trajectory: {generator: straight}\n"
      "faults:\n"
      "  - {type: steering_motor_blocked, wheel: 2, at_s: 1.5}\n"
      "  - {type: pose_dropout, at_s: 3, duration_s: 0.25}\n"
      "  - {type: mu_drop, at_s: 4, value: 0.2}\n",
      "s.yaml", ".");
  ASSERT_TRUE(spec.closed_loop.has_value());
  const std::vector<FaultSpec>& f = spec.closed_loop->faults;
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[0].type, FaultType::kSteeringMotorBlocked);
  EXPECT_EQ(f[0].wheel, 2);
  EXPECT_DOUBLE_EQ(f[0].at_s, 1.5);
  EXPECT_TRUE(std::isinf(f[0].duration_s));
  EXPECT_EQ(f[1].type, FaultType::kPoseDropout);
  EXPECT_EQ(f[1].wheel, -1);
  EXPECT_DOUBLE_EQ(f[1].duration_s, 0.25);
  EXPECT_EQ(f[2].type, FaultType::kMuDrop);
  EXPECT_EQ(f[2].wheel, -1);  // every wheel
  EXPECT_DOUBLE_EQ(f[2].value, 0.2);
  // an open-loop scenario has no controller to catch a fault
  const std::vector<Problem> open = Problems(
      "duration: 1\ninputs: {drive: {type: none}}\nfaults: [{type: pose_dropout, at_s: 0, "
      "duration_s: 1}]\n");
  EXPECT_TRUE(Has(open, "faults", "applies to a closed-loop scenario only", 3)) << Dump(open);
}

// The controller's keys come from its schema: a key renamed to carry its unit is read under its
// older name too, to exactly the same value; a misspelt key is named with the nearest one; a
// value out of range is a problem at its line.
TEST(ScenarioFileTest, ControllerKeysByTheirNewAndOlderNames) {
  const std::string head = "duration: 5\ntrajectory: {generator: straight}\ncontroller:\n";
  const ScenarioSpec renamed = ReadScenarioYaml(
      head + "  t_pt1_v_s: 0.2\n  stop_distance_m: 0.7\n  t_csim_s: 0.01\n", "new.yaml", ".");
  const ScenarioSpec older = ReadScenarioYaml(
      head + "  t_pt1_v: 0.2\n  stop_distance: 0.7\n  t_csim: 0.01\n", "old.yaml", ".");
  const TwistControllerParams& a = renamed.closed_loop->controller.twist;
  const TwistControllerParams& b = older.closed_loop->controller.twist;
  EXPECT_EQ(a.speed.t_pt1_v, 0.2);
  EXPECT_EQ(a.speed.stop_distance, 0.7);
  EXPECT_EQ(a.body_angle.t_csim, 0.01);
  EXPECT_EQ(a.speed.t_pt1_v, b.speed.t_pt1_v);
  EXPECT_EQ(a.speed.stop_distance, b.speed.stop_distance);
  EXPECT_EQ(a.body_angle.t_csim, b.body_angle.t_csim);

  const std::vector<Problem> p = Problems(head +
                                          "  perod_s: 0.01\n"               // 4
                                          "  t_pt1_v: 0\n"                  // 5
                                          "  steering: {p: -1}\n"           // 6
                                          "  t_pt2_v_s: 0.1\n"              // 7
                                          "  t_pt2_v: 0.2\n"                // 8
                                          "sensors: {yaw: {noise_dge: 1}}\n");  // 9
  EXPECT_TRUE(Has(p, "controller.perod_s", "unknown key; did you mean 'period_s'?", 4)) << Dump(p);
  EXPECT_TRUE(Has(p, "controller.t_pt1_v", "must be > 0, found 0", 5)) << Dump(p);
  EXPECT_TRUE(Has(p, "controller.steering.p", "must be > 0, found -1", 6)) << Dump(p);
  EXPECT_TRUE(Has(p, "controller.t_pt2_v", "both spell the key t_pt2_v_s", 8)) << Dump(p);
  EXPECT_TRUE(Has(p, "sensors.yaw.noise_dge", "did you mean 'noise_deg'?", 9)) << Dump(p);
  EXPECT_EQ(p.size(), 5U) << Dump(p);
}

}  // namespace
}  // namespace omnisteer::sim
