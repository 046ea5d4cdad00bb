// The four design studies of thesis §3.2 run end to end with asserted engineering outcomes
// (docs/design_studies.md explains each band), and the bad-input contract of `omnisteer run`.
// Run from the project root (CTest sets the working directory).

#include <gtest/gtest.h>

#include "tests/integration/cli_runner.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "omnisteer/core/units.h"
#include "omnisteer/sim/scenario_file.h"
#include "omnisteer/sim/scenario_run.h"

namespace omnisteer {
namespace {

namespace fs = std::filesystem;

// keeps the speed and lateral acceleration of every recorded sample
class Trace final : public sim::Recorder {
 public:
  void Begin(const plant::VehicleParams&, sim::RunKind) override {}
  void Record(const sim::RunSample& s) override {
    time.push_back(s.t);
    speed.push_back(s.plant->speed);
    ay.push_back(s.plant->acceleration_B.y());
  }
  void End() override {}
  std::vector<double> time, speed, ay;
};

struct Study {
  sim::ScenarioSetup setup;
  sim::RunSummary summary;
  Trace trace;
};

Study RunStudy(const std::string& name) {
  Study s;
  s.setup = sim::MakeScenarioSetup(sim::ReadScenarioFile("scenarios/design/" + name + ".yaml"));
  s.summary = sim::RunScenario(s.setup, {}, &s.trace);
  EXPECT_EQ(s.summary.termination, sim::Termination::kCompleted) << s.summary.termination_detail;
  return s;
}

double MeanOver(const Trace& tr, const std::vector<double>& v, double t0, double t1) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (tr.time[i] >= t0 && tr.time[i] <= t1) {
      sum += v[i];
      ++n;
    }
  }
  return n > 0 ? sum / n : NAN;
}

TEST(DesignStudiesTest, FullAccelerationIsBoundByMotorWheelInertiaAndFrontGrip) {
  const Study s = RunStudy("full_acceleration");
  const plant::VehicleParams& v = s.setup.vehicle.params();
  const double g = kGravity;
  const double re = s.setup.rig.rolling_radius;
  const double wheel_torque = v.motor.peak_torque * v.motor.gear_ratio * v.motor.gear_efficiency;
  const double j = v.wheels[0].spin_inertia;
  // hand bounds: all four wheels at the motor limit, accelerating their own spin inertia,
  // a = 4·T/Re/(m + 4·J/Re²); and the rear axle alone doing so
  const double upper = 4.0 * wheel_torque / re / (v.mass + 4.0 * j / (re * re)) / g;
  const double lower = 2.0 * wheel_torque / re / (v.mass + 4.0 * j / (re * re)) / g;
  // the thesis's figure, 4·T·η/R0/(m·g) without wheel inertia or grip limits
  const double thesis = 4.0 * wheel_torque / 0.215 / (v.mass * g);
  EXPECT_NEAR(thesis, 0.852, 0.002);
  // mean acceleration from rest to 40 km/h
  double t40 = -1.0;
  for (std::size_t i = 0; i < s.trace.speed.size(); ++i) {
    if (s.trace.speed[i] >= KmhToMps(40.0)) {
      t40 = s.trace.time[i];
      break;
    }
  }
  ASSERT_GT(t40, 0.0);
  const double mean = KmhToMps(40.0) / t40 / g;
  EXPECT_GT(mean, lower);
  EXPECT_LT(mean, upper);
  // the filtered peak stays below the no-inertia figure of the thesis
  EXPECT_LT(s.summary.max_longitudinal_acceleration_filtered_g, thesis);
  // load transfer: the front wheels go past the friction peak (κ ≈ 0.1) and spin up, to
  // κ ≈ 0.8 (docs/design_studies.md: 133 N m of drive against ≈ 0.9·Fz of grip on the unloaded
  // front), while the rear stay below the peak
  EXPECT_GT(s.summary.max_abs_slip_ratio_front, 0.1);
  EXPECT_LT(s.summary.max_abs_slip_ratio_front, 1.0);
  EXPECT_LT(s.summary.max_abs_slip_ratio_rear, 0.1);
  // the motor's top speed ends the acceleration
  EXPECT_NEAR(MpsToKmh(s.summary.final_speed_mps), 50.0, 1.5);
  EXPECT_EQ(s.summary.wheel_lift_time_s, 0.0);
}

TEST(DesignStudiesTest, RoughRoadClassCLiftsWheelsAndTheLightVehicleMore) {
  const Study full = RunStudy("rough_road_c_full_mass");
  const Study half = RunStudy("rough_road_c_half_mass");
  // the speed servo holds 50 km/h
  EXPECT_NEAR(MpsToKmh(full.summary.final_speed_mps), 50.0, 1.0);
  EXPECT_NEAR(MpsToKmh(half.summary.final_speed_mps), 50.0, 1.0);
  // without suspension the body modes (≈ 4–6 Hz, tyre damping ≈ 5 % of critical) are excited
  // by the 2–4 m wavelengths of the road at 14 m/s: wheels lift at both masses (the thesis saw
  // no lift at 296 kg; docs/design_studies.md), and the half mass spends more time lifted
  EXPECT_GT(full.summary.wheel_lift_time_s, 0.0);
  EXPECT_GT(half.summary.wheel_lift_time_s, full.summary.wheel_lift_time_s);
  // the peak loads reach several times the static load
  EXPECT_GT(full.summary.max_wheel_load_n, 2.0 * 296.09 * kGravity / 4.0);
}

TEST(DesignStudiesTest, ConstantSteerTwoDegreesReachesTheHalfGRegionAndStaysThere) {
  const Study s = RunStudy("constant_steer_2deg");
  // kinematic limit: v²·tan δ/L
  const double v = KmhToMps(50.0);
  const double kinematic = v * v * std::tan(DegToRad(2.0)) / s.setup.rig.wheelbase / kGravity;
  EXPECT_NEAR(kinematic, 0.687, 0.01);
  const double steady = std::abs(MeanOver(s.trace, s.trace.ay, 15.0, 20.0)) / kGravity;
  EXPECT_GT(steady, 0.4);
  EXPECT_LT(steady, 0.6);
  EXPECT_LT(steady, kinematic);  // the tyres' slip angles open the radius
  // steady: the last 5 s vary by less than 2 %
  double lo = 1e9, hi = -1e9;
  for (std::size_t i = 0; i < s.trace.ay.size(); ++i) {
    if (s.trace.time[i] < 15.0) continue;
    lo = std::min(lo, std::abs(s.trace.ay[i]));
    hi = std::max(hi, std::abs(s.trace.ay[i]));
  }
  EXPECT_LT(hi - lo, 0.02 * steady * kGravity);
  EXPECT_EQ(s.summary.wheel_lift_time_s, 0.0);
}

TEST(DesignStudiesTest, SlalomAtWalkingPaceCostsTheBoreTorqueOfThePatch) {
  const Study s = RunStudy("slalom_1kmh");
  const plant::VehicleDerived& v = s.setup.vehicle.derived();
  // a steered patch at walking pace is a torsion spring relaxing over its length σ = a as the
  // tyre rolls (brush model): σ·dφ/dt + |Vx|·φ = σ·δ̇, so in quasi-steady state the bore torque is
  // k·σ·δ̇/|Vx| — set by the steering rate, as §3.2.4 says — capped by sliding at μ·Fz·r_bore
  double max_rate = 0.0;
  for (double t = 0.0; t < 6.0; t += 0.001) {
    std::array<double, plant::kMaxVehicleWheels> rate{};
    sim::SteerTargets(s.setup.rig, t, nullptr, rate.data(), nullptr);
    max_rate = std::max({max_rate, std::abs(rate[0]), std::abs(rate[1])});
  }
  double max_static = 0.0;
  for (std::size_t i = 0; i < 2; ++i) max_static = std::max(max_static, v.static_load[i]);
  const double sliding = 1.0 * max_static * v.bore_radius;
  const double spring = v.bore_stiffness * v.bore_relaxation_length * max_rate /
                        KmhToMps(1.0);
  // the spring estimate is a lower bound (the patch damping and Mz add to it), sliding the cap
  const double expected = std::min(spring, sliding);
  EXPECT_GT(s.summary.max_abs_tyre_steering_moment_nm, 0.9 * expected);
  EXPECT_LT(s.summary.max_abs_tyre_steering_moment_nm, 1.05 * sliding);
  // the servo delivers that (plus inertia and joint losses), below its 60 N m limit
  EXPECT_GT(s.summary.max_abs_steering_torque_nm, 0.8 * expected);
  EXPECT_LT(s.summary.max_abs_steering_torque_nm, 60.0);
  EXPECT_EQ(s.summary.steering_saturation_time_s, 0.0);
  EXPECT_LT(s.summary.max_abs_steering_error_deg, 0.5);
  EXPECT_NEAR(MpsToKmh(s.summary.final_speed_mps), 1.0, 0.1);
}

// ---- the command line: exit codes and files ----

using omnisteer::cli_test::Result;
using omnisteer::cli_test::RunCli;

fs::path TempDir(const std::string& name) { return omnisteer::cli_test::TempDir("design_test", name); }

// the README's main job: `omnisteer run` without a file is the ISO 3888-2 double lane change
TEST(RunCliTest, WithoutAScenarioRunsTheIso3888DoubleLaneChange) {
  const fs::path dir = TempDir("default");
  const Result r = RunCli("run -o " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("iso3888_2_robot"), std::string::npos);
  std::ifstream in(dir / "out" / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["termination"], "goal_reached");
  EXPECT_EQ(j["cones_hit"], 0);
  for (const char* key :
       {"termination", "max_abs_cross_track_error_m", "rms_cross_track_error_m",
        "final_position_error_m", "max_abs_body_angle_error_rad", "max_lateral_acceleration_g",
        "max_longitudinal_acceleration_g", "max_abs_steering_torque_nm", "min_wheel_load_n",
        "wheel_lift_time_s", "monitor_events", "cones_hit"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  std::ifstream csv(dir / "out" / "timeseries.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("t[s],x_ref[m],y_ref[m]", 0), 0u);
  EXPECT_NE(header.find("fz_fl[N]"), std::string::npos);
  EXPECT_NE(header.find("steer_restoring_fl[Nm]"), std::string::npos);
}

// a commanded twist (the steering step of §4.4.1): no reference, so the tracking metrics are null
TEST(RunCliTest, CommandedTwistScenarioWritesNullTrackingMetrics) {
  const fs::path dir = TempDir("command");
  const Result r = RunCli("run scenarios/thesis/steering_step.yaml -o " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("commanded twist"), std::string::npos) << r.output;
  std::ifstream in(dir / "out" / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["control"], "commanded_twist");
  EXPECT_EQ(j["termination"], "duration");
  EXPECT_TRUE(j["max_abs_cross_track_error_m"].is_null());
  EXPECT_TRUE(j["final_position_error_m"].is_null());
  EXPECT_GT(j["max_abs_steering_torque_nm"].get<double>(), 0.0);
  const Result v = RunCli("validate scenarios/thesis/steering_step.yaml");
  EXPECT_EQ(v.exit_code, 0) << v.output;
  EXPECT_NE(v.output.find("commanded twist"), std::string::npos) << v.output;
}

TEST(RunCliTest, ValidatePrintsTheFeasibilityReportWithoutRunning) {
  const Result ok = RunCli("validate scenarios/thesis/iso3888_2_robot.yaml");
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_NE(ok.output.find("feasible"), std::string::npos) << ok.output;
  EXPECT_NE(ok.output.find("30 cones"), std::string::npos) << ok.output;
  const fs::path dir = TempDir("validate");
  {
    std::ofstream bad(dir / "bad.yaml");
    bad << "duration: 5\ntrajectory: {generator: straight}\ncontroller: {look_ahead_points: 0}\n";
  }
  const Result bad = RunCli("validate " + (dir / "bad.yaml").string());
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("look_ahead_points"), std::string::npos) << bad.output;
}

// A waypoint file or a sweep file given to `run` or `validate`: exit 2, saying which kind of
// file it is and which command reads it.
TEST(RunCliTest, AWaypointOrSweepFileIsNamedForWhatItIs) {
  const Result waypoints = RunCli("validate scenarios/examples/corner_robot.yaml");
  EXPECT_EQ(waypoints.exit_code, 2) << waypoints.output;
  EXPECT_NE(waypoints.output.find("a waypoint file, not a scenario: `omnisteer trajectory"),
            std::string::npos)
      << waypoints.output;
  const Result sweep = RunCli("validate scenarios/sweeps/iso3888_2_speed_mass.yaml");
  EXPECT_EQ(sweep.exit_code, 2) << sweep.output;
  EXPECT_NE(sweep.output.find("a sweep file, not a scenario: `omnisteer sweep"), std::string::npos)
      << sweep.output;
}

TEST(RunCliTest, BadScenarioGivesEveryProblemAndExitTwo) {
  const fs::path dir = TempDir("bad");
  {
    std::ofstream tir(dir / "broken.tir");
    tir << "[MODEL]\nFITTYP = 7\n";
  }
  {
    std::ofstream out(dir / "bad.yaml");
    out << "duration: 5\n"
           "vehicle:\n"
           "  mass: -296\n"
           "  inertia: {ixx: 1, iyy: 1, izz: 1, ixy: 3}\n"
           "  tyre_file: broken.tir\n"
           "road: {type: iso8608, class: J}\n"
           "inputs: {drive: {type: torque, motor_torqe_nm: 20}}\n";
  }
  const Result r = RunCli("run " + (dir / "bad.yaml").string() + " -o " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("vehicle.mass"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("vehicle.inertia"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("road.class"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("motor_torqe_nm: unknown key"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("broken.tir"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "summary.json"));
}

TEST(RunCliTest, NonPositiveDefiniteInertiaAndAMissingTyreFileExitTwo) {
  const fs::path dir = TempDir("inertia");
  {
    std::ofstream out(dir / "s.yaml");
    out << "duration: 1\nvehicle:\n  inertia: {ixx: 1, iyy: 1, izz: 1, ixy: 3}\n";
  }
  Result r = RunCli("run " + (dir / "s.yaml").string() + " -o " + (dir / "o").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("positive definite"), std::string::npos) << r.output;
  {
    std::ofstream out(dir / "t.yaml");
    out << "duration: 1\nvehicle: {tyre_file: missing.tir}\n";
  }
  r = RunCli("run " + (dir / "t.yaml").string() + " -o " + (dir / "o").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("t.yaml:2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("missing.tir"), std::string::npos) << r.output;
  r = RunCli("run " + (dir / "nope.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

// A plant that blows up (0.5 kg on the robot's tyres at a 10 ms step), open and closed loop:
// exit 3, the reason in summary.json, and the time series kept up to the step that went
// non-finite (its row included, so the blow-up can be seen).
// A 0.5 kg vehicle on the robot's tyres: its pitch on the tyres is stable up to 66 µs. At
// plant_step 0.01 its state became non-finite; a scenario file cannot ask for that step any
// more (bad input naming the mode), a spec made in code still ends non-finite with its reason
// (the time series kept: ClosedLoopTest and the recorder tests).
TEST(RunCliTest, AStepTheVehicleCannotTakeIsRefusedAndOneMadeInCodeEndsNonFinite) {
  const fs::path dir = TempDir("non_finite");
  const std::string tiny =
      "duration: 5\n"
      "plant_step: 0.01\n"
      "output_step: 0.01\n"
      "vehicle:\n"
      "  mass: 0.5\n"
      "  inertia: {ixx: 0.01, iyy: 0.01, izz: 0.01, ixz: 0}\n";
  const std::string open_inputs =
      "initial: {speed_kmh: 30}\n"
      "inputs:\n  drive: {type: torque, motor_torque_nm: 20}\n"
      "  steer: {layout: all_wheels, angle_deg: {type: sine, amplitude: 60, period: 0.5}}\n";
  {
    std::ofstream open_loop(dir / "open.yaml");
    open_loop << tiny << open_inputs;
    std::ofstream closed_loop(dir / "closed.yaml");
    closed_loop << tiny << "controller: {period_s: 0.01}\n"
                << "trajectory: {generator: straight, length: 20, speed_kmh: 5}\n";
  }
  for (const char* name : {"open", "closed"}) {
    const fs::path out = dir / (std::string(name) + "_out");
    const Result r =
        RunCli("run " + (dir / (std::string(name) + ".yaml")).string() + " -o " + out.string());
    EXPECT_EQ(r.exit_code, 2) << name << ": " << r.output;
    EXPECT_NE(r.output.find(":2:13: plant_step: found 0.01 s, expected at most 6.594"),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("chassis pitch on the tyres"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
  }
  std::string at_a_fine_step = tiny + open_inputs;
  at_a_fine_step.replace(at_a_fine_step.find("0.01\n"), 5, "0.00001\n");
  sim::ScenarioSpec spec = sim::ReadScenarioYaml(at_a_fine_step, "open.yaml", dir);
  spec.plant_step = 0.01;
  const sim::RunSummary s = sim::RunScenario(spec);
  EXPECT_EQ(s.termination, sim::Termination::kNonFinite);
  EXPECT_NE(s.termination_detail.find("non-finite at t = "), std::string::npos)
      << s.termination_detail;
  EXPECT_GT(s.simulated_time_s, 0.0);
  EXPECT_LT(s.simulated_time_s, 5.0);
}

TEST(RunCliTest, ATimeLimitExitsThree) {
  const fs::path dir = TempDir("limit");
  {
    std::ofstream out(dir / "long.yaml");
    out << "duration: 100000\n";
  }
  const Result r = RunCli("run " + (dir / "long.yaml").string() + " -o " +
                          (dir / "o").string() + " --time-limit 0.05 --no-time-series");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  std::ifstream in(dir / "o" / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["termination"], "wall_time_limit");
}

}  // namespace
}  // namespace omnisteer
