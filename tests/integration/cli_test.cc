// End-to-end tests of the omnisteer command-line tool: exit codes, output files and numbers.
// Run from the project root (CTest sets the working directory).

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "omnisteer/plant/tyre/test/mf61_text.h"
#include "tests/integration/cli_runner.h"

namespace {

namespace fs = std::filesystem;

using omnisteer::cli_test::Result;
using omnisteer::cli_test::RunCli;

fs::path TempDir(const std::string& name) { return omnisteer::cli_test::TempDir("cli_test", name); }

std::vector<std::string> ReadLines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<double> SplitNumbers(const std::string& line) {
  std::vector<double> v;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
  return v;
}

// `omnisteer tire`: the columns, a kappa range, the ISO signs, and a rerun that replaces the file
TEST(TireCliTest, WritesTheColumnsOfARangeAndReplacesAnEarlierFile) {
  const fs::path dir = TempDir("tire_range");
  const std::string csv = (dir / "tyre.csv").string();
  const std::string args =
      "tire data/tyres/robot_10in.tir --fz 726 --kappa \" 0:0.2:5\" "
      "--alpha +0.05 --csv " +
      csv;
  { std::ofstream(csv) << "an earlier file\n"; }
  for (int run = 0; run < 2; ++run) {
    const Result r = RunCli(args);
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  const std::vector<std::string> lines = ReadLines(csv);
  ASSERT_EQ(lines.size(), 6u);
  EXPECT_EQ(lines[0], "fz,kappa,alpha,gamma,vx,fx,fy,mz");
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 1; i < lines.size(); ++i) rows.push_back(SplitNumbers(lines[i]));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), 8u);
    EXPECT_EQ(rows[i][0], 726.0);
    EXPECT_NEAR(rows[i][1], 0.05 * static_cast<double>(i), 1e-12);  // 0, 0.05, …, 0.2
    EXPECT_EQ(rows[i][2], 0.05);
    EXPECT_LT(rows[i][6], 0.0);  // a positive slip angle: Fy towards −y (ISO)
  }
  EXPECT_GT(rows[1][5], rows[0][5]);  // driving slip: Fx forward and growing at first
  EXPECT_GT(rows[1][5], 0.0);
  EXPECT_FALSE(fs::exists(csv + ".tmp"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(TireCliTest, BadValuesAreNamedAtOnceAndTheEarlierFileStays) {
  const fs::path dir = TempDir("tire_bad");
  const std::string csv = (dir / "tyre.csv").string();
  { std::ofstream(csv) << "kept\n"; }
  const Result r = RunCli(
      "tire data/tyres/robot_10in.tir --fz 726 --kappa 0:0.2:x --alpha nan "
      "--csv " +
      csv);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--kappa"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--alpha"), std::string::npos) << r.output;
  EXPECT_EQ(ReadLines(csv), std::vector<std::string>{"kept"});
  // a folder that does not exist: the --csv option is named
  const Result missing = RunCli(
      "tire data/tyres/robot_10in.tir --fz 726 --kappa 0 --alpha 0 "
      "--csv " +
      (dir / "no" / "tyre.csv").string());
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("--csv"), std::string::npos) << missing.output;
  EXPECT_FALSE(fs::exists(dir / "no"));
}

// `--pressure` on an MF 6.1 file with NOMPRES (the shared file turned into one, PPX3 = −0.2):
// 0.3 above NOMPRES the longitudinal friction falls by 6 %, at NOMPRES it is the file's; a
// PAC2002 file has no pressure terms: exit 2 naming the option.
TEST(TireCliTest, PressureActsOnAnMf61FileAndIsRefusedForAPac2002One) {
  const fs::path dir = TempDir("tire_pressure");
  {
    const std::string tir = omnisteer::test_support::Mf61Text(
        2e5, 2e5, {{"LONGITUDINAL_COEFFICIENTS", "PPX3 = -0.2\n"}});
    ASSERT_FALSE(tir.empty());
    std::ofstream(dir / "mf61.tir") << tir;
  }
  const auto peak_fx = [&](const std::string& pressure) {
    const std::string csv = (dir / ("fx" + pressure + ".csv")).string();
    const Result r = RunCli("tire " + (dir / "mf61.tir").string() +
                            " --fz 3800 --kappa 0:0.3:301 --alpha 0 --pure --pressure " + pressure +
                            " --csv " + csv);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("pressure " + pressure + " Pa"), std::string::npos) << r.output;
    double peak = 0.0;
    const std::vector<std::string> lines = ReadLines(csv);
    for (std::size_t i = 1; i < lines.size(); ++i) peak = std::max(peak, SplitNumbers(lines[i])[5]);
    return peak;
  };
  const double nominal = peak_fx("200000");
  const double pumped = peak_fx("260000");
  // μx·(1 + PPX3·dpi) = μx·0.94 (the peak of a 0.001 grid, within 1e-4 of the curve's)
  EXPECT_NEAR(pumped / nominal, 1.0 - 0.2 * 0.3, 1e-4);

  const Result pac = RunCli(
      "tire data/tyres/robot_10in.tir --fz 726 --kappa 0 --alpha 0 --pressure 220000 --csv " +
      (dir / "pac.csv").string());
  EXPECT_EQ(pac.exit_code, 2) << pac.output;
  EXPECT_NE(pac.output.find("--pressure"), std::string::npos) << pac.output;
  EXPECT_NE(pac.output.find("no pressure terms"), std::string::npos) << pac.output;
  EXPECT_FALSE(fs::exists(dir / "pac.csv"));
}

TEST(KinematicsCliTest, StrafeJsonGivesNinetyDegreesOnEveryWheel) {
  const Result r = RunCli("kinematics --twist 0,1.5,0 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  ASSERT_EQ(j.at("wheels").size(), 4u);
  for (const auto& w : j.at("wheels")) {
    EXPECT_NEAR(w.at("steer_angle").get<double>(), M_PI / 2, 1e-12);
    EXPECT_NEAR(w.at("speed").get<double>(), 1.5, 1e-12);
  }
}

TEST(KinematicsCliTest, SpinAboutGivenCentreOfRotation) {
  // two wheels at (1,0) and (-1,0), rotation 1 rad/s about (1,0): wheel 0 stands still,
  // wheel 1 moves at 2 m/s perpendicular to the x-axis (velocity (0,-2): heading -90 deg).
  const Result r = RunCli("kinematics --wheels \"1,0;-1,0\" --twist 0,0,1 --cor 1,0 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  ASSERT_EQ(j.at("wheels").size(), 2u);
  EXPECT_NEAR(j["wheels"][0]["speed"].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(j["wheels"][1]["speed"].get<double>()), 2.0, 1e-12);
  const double a = j["wheels"][1]["steer_angle"].get<double>();
  const double s = j["wheels"][1]["speed"].get<double>();
  EXPECT_NEAR(s * std::cos(a), 0.0, 1e-12);
  EXPECT_NEAR(s * std::sin(a), -2.0, 1e-12);
}

TEST(KinematicsCliTest, BadTwistIsExitTwoWithMessage) {
  const Result r = RunCli("kinematics --twist 1,abc");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--twist"), std::string::npos) << r.output;
}

TEST(TrajectoryCliTest, WritesTableWithExactHeaderAndReportsFeasible) {
  const fs::path dir = TempDir("corner");
  const fs::path csv = dir / "corner.csv";
  const Result r = RunCli("trajectory scenarios/examples/corner_robot.yaml --csv " + csv.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto lines = ReadLines(csv);
  ASSERT_GT(lines.size(), 100u);
  EXPECT_EQ(lines[0], "x,y,s,beta,v,t,tx,ty,curvature,cx,cy,a,user_point");
  int user_points = 0;
  double last_t = -1e9;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto v = SplitNumbers(lines[i]);
    ASSERT_EQ(v.size(), 13u) << "row " << i;
    for (double x : v) ASSERT_TRUE(std::isfinite(x)) << "row " << i;
    EXPECT_GT(v[5], last_t) << "time must increase, row " << i;
    last_t = v[5];
    EXPECT_NEAR(std::hypot(v[6], v[7]), 1.0, 1e-9) << "unit tangent, row " << i;
    user_points += v[12] == 1.0 ? 1 : 0;
  }
  EXPECT_GE(user_points, 3);
}

TEST(TrajectoryCliTest, InfeasibleTurnIsExitThreeAndNamesTheWaypoint) {
  const Result r = RunCli("trajectory scenarios/examples/infeasible_tight_turn.yaml");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("waypoint"), std::string::npos) << r.output;
}

TEST(TrajectoryCliTest, BadFileReportsEveryProblemAndKeepsExistingOutput) {
  const fs::path dir = TempDir("bad");
  const fs::path yaml = dir / "bad.yaml";
  std::ofstream(yaml) << "waypoints:\n"
                         "  - {x: 0, y: 0, v: 2.0}\n"
                         "  - {x: abc, y: 0, v: 2.0}\n"
                         "  - {x: 20, y: 0, v: -1}\n"
                         "  - {x: 30, y: 0, v: 2.0, colour: red}\n";
  const fs::path csv = dir / "keep.csv";
  std::ofstream(csv) << "previous results\n";
  const Result r = RunCli("trajectory " + yaml.string() + " --csv " + csv.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("bad.yaml:3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("waypoints[1].x"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("waypoints[2].v"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("waypoints[3].colour"), std::string::npos) << r.output;
  const auto lines = ReadLines(csv);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0], "previous results");
}

TEST(TrajectoryCliTest, MissingFileIsExitTwo) {
  const Result r = RunCli("trajectory no/such/file.yaml");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no/such/file.yaml"), std::string::npos) << r.output;
}

// The vehicle in the feasibility check: 0 → 90 m/s within 2 m (2025 m/s²) and a 40 m/s cruise
// are beyond the thesis robot (top speed 66 rad/s × 0.2123 m = 14.0 m/s, 2.5 kN of drive force);
// `trajectory` checks the thesis robot, `validate` the scenario's vehicle.
constexpr char kZeroToNinety[] =
    "waypoints:\n"
    "  - {x: 0, y: 0, v: 0}\n"
    "  - {x: 2, y: 0, v: 90}\n";
constexpr char kCruiseForty[] =
    "waypoints:\n"
    "  - {x: 0, y: 0, v: 40}\n"
    "  - {x: 100, y: 0, v: 40}\n";

// a closed-loop scenario around a waypoint list (indented under `trajectory:`) and a vehicle
std::string Scenario(const std::string& waypoints, const std::string& vehicle = "") {
  std::string out = "name: feasibility\nduration: 10\n" + vehicle + "trajectory:\n";
  std::istringstream in(waypoints);
  for (std::string line; std::getline(in, line);) out += "  " + line + "\n";
  return out;
}

void ExpectAccelerationMessages(const Result& r) {
  EXPECT_EQ(r.exit_code, 3) << r.output;
  // the worst row of the drive check is just below the top speed, where the motors give least
  EXPECT_NE(r.output.find("infeasible: waypoint 0 -> 1 (s = "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("longitudinal acceleration 2025.000 m/s^2 at "), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("N of drive force (412.8 kg with the wheels' spin inertia x 2025.000 "
                          "m/s^2 + 38.2 N rolling and air resistance); the motors give at most "),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("x gear 7.00 x efficiency 0.95 / 0.2123 m)"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("(s = 2.000 m, t = 0.044 s): speed 90.000 m/s needs a wheel speed of "
                          "423.86 rad/s; the motors reach at most 14.014 m/s (wheel speed limit "
                          "66.00 rad/s x 0.2123 m)"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("lifts off"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("verdict: infeasible"), std::string::npos) << r.output;
}

void ExpectCruiseMessage(const Result& r) {
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("infeasible: waypoint 0 -> 1 (s = 0.000 m, t = 0.000 s): speed 40.000 "
                          "m/s needs a wheel speed of 188.38 rad/s; the motors reach at most "
                          "14.014 m/s (wheel speed limit 66.00 rad/s x 0.2123 m)"),
            std::string::npos)
      << r.output;
}

TEST(FeasibilityCliTest, TrajectoryZeroToNinetyWithinTwoMetresIsExitThree) {
  const fs::path file = TempDir("zero_to_ninety") / "zero_to_ninety.yaml";
  std::ofstream(file) << kZeroToNinety;
  const Result r = RunCli("trajectory " + file.string());
  ExpectAccelerationMessages(r);
  EXPECT_NE(r.output.find("vehicle: the thesis robot (top speed 14.014 m/s"), std::string::npos)
      << r.output;
}

TEST(FeasibilityCliTest, TrajectoryFortyMetresPerSecondIsExitThree) {
  const fs::path file = TempDir("cruise_forty") / "cruise_forty.yaml";
  std::ofstream(file) << kCruiseForty;
  ExpectCruiseMessage(RunCli("trajectory " + file.string()));
}

TEST(FeasibilityCliTest, ValidateZeroToNinetyWithinTwoMetresIsExitThree) {
  const fs::path file = TempDir("validate_zero_to_ninety") / "scenario.yaml";
  std::ofstream(file) << Scenario(kZeroToNinety);
  ExpectAccelerationMessages(RunCli("validate " + file.string()));
}

TEST(FeasibilityCliTest, RunWarnsOfAnInfeasibleReferenceOnStderrAndRunsIt) {
  const fs::path dir = TempDir("run_cruise_forty");
  std::ofstream(dir / "robot.yaml") << Scenario(kCruiseForty);
  const Result r = RunCli("run " + (dir / "robot.yaml").string() + " -q --no-time-series -o " +
                          (dir / "out").string());
  EXPECT_NE(r.output.find("warning: the reference is infeasible for this vehicle (omnisteer "
                          "validate prints the whole report); running it anyway:\n  waypoint 0 "
                          "-> 1 (s = 0.000 m, t = 0.000 s): speed 40.000 m/s needs a wheel speed "
                          "of 188.38 rad/s"),
            std::string::npos)
      << r.output;
  EXPECT_TRUE(fs::exists(dir / "out" / "summary.json")) << r.output;
  // a feasible reference runs without it
  const Result ok = RunCli("run scenarios/thesis/corner_car.yaml -q --no-time-series -o " +
                           (dir / "corner").string());
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_EQ(ok.output.find("infeasible"), std::string::npos) << ok.output;
}

TEST(FeasibilityCliTest, ValidateFortyMetresPerSecondChecksTheScenariosVehicle) {
  const fs::path dir = TempDir("validate_cruise_forty");
  std::ofstream(dir / "robot.yaml") << Scenario(kCruiseForty);
  ExpectCruiseMessage(RunCli("validate " + (dir / "robot.yaml").string()));
  // a motor geared for 200 km/h: 40 m/s at 188.4 rad/s with 800 W left per motor, 533 N at the
  // wheels against 38 N of rolling resistance
  std::ofstream(dir / "fast.yaml") << Scenario(
      kCruiseForty, "vehicle:\n  motor: {top_speed_kmh: 200}\n");
  const Result fast = RunCli("validate " + (dir / "fast.yaml").string());
  EXPECT_EQ(fast.exit_code, 0) << fast.output;
  EXPECT_NE(fast.output.find("verdict: feasible"), std::string::npos) << fast.output;
  // the same with 1 N m of peak torque: 0.21 N m at 188.4 rad/s, 27 N at the wheels, less than
  // the rolling resistance
  std::ofstream(dir / "weak.yaml") << Scenario(
      kCruiseForty, "vehicle:\n  motor: {top_speed_kmh: 200, peak_torque_nm: 1}\n");
  const Result weak = RunCli("validate " + (dir / "weak.yaml").string());
  EXPECT_EQ(weak.exit_code, 3) << weak.output;
  EXPECT_NE(weak.output.find("N of drive force"), std::string::npos) << weak.output;
}

}  // namespace
