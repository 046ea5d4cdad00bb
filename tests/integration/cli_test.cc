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

// A twist, a wheel position or a centre of rotation beyond what a wheeled vehicle can have is
// bad input naming the option and the component: 1e200 rad/s used to overflow the wheel speeds to
// inf and answer every wheel "held" with exit 0.
TEST(KinematicsCliTest, ATwistOrAPositionBeyondItsRangeIsExitTwoNamingTheOption) {
  const std::string twist_expected =
      "; expected 3 comma-separated finite numbers vx,vy,omega with |vx| <= 1000 m/s, |vy| <= "
      "1000 m/s, |omega| <= 1000 rad/s";
  const std::string point_expected =
      "; expected 2 comma-separated finite numbers x,y with |x| <= 1000 m, |y| <= 1000 m";
  Result r = RunCli("kinematics --twist 1,0,1e200");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--twist: found \"1,0,1e200\" with omega = 1e+200 rad/s, more than "
                          "1000 rad/s in magnitude" +
                          twist_expected),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("held"), std::string::npos) << r.output;

  r = RunCli("kinematics --twist 1e300,1e300,0");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  for (const char* name : {"vx", "vy"}) {
    EXPECT_NE(r.output.find("--twist: found \"1e300,1e300,0\" with " + std::string(name) +
                            " = 1e+300 m/s, more than 1000 m/s in magnitude" + twist_expected),
              std::string::npos)
        << r.output;
  }

  r = RunCli("kinematics --wheels \"1e300,0;0,1;-1,0\" --twist 1,0,0");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--wheels (wheel 0): found \"1e300,0\" with x = 1e+300 m, more than "
                          "1000 m in magnitude" +
                          point_expected),
            std::string::npos)
      << r.output;

  r = RunCli("kinematics --twist 1,0,0 --cor 0,-1001");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--cor: found \"0,-1001\" with y = -1001 m, more than 1000 m in "
                          "magnitude" +
                          point_expected),
            std::string::npos)
      << r.output;

  for (const char* radius : {"1e300", "0", "0.0009"}) {
    r = RunCli("kinematics --twist 1,0,0 --radius " + std::string(radius));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("--radius: found \"" + std::string(radius) +
                            "\"; expected a wheel radius within [0.001, 10] m"),
              std::string::npos)
        << r.output;
  }
}

// Every option at its limit is accepted and the speeds stay finite: wheel 0 at (1000, 0) m,
// the twist (1000, −1000) m/s, 1000 rad/s about (1000, −1000) m moves it at
// v + ω × (r − c) = (1000, −1000) + 1000·(−1000, 0) = (−999000, −1000) m/s.
TEST(KinematicsCliTest, EveryOptionAtItsLimitIsAccepted) {
  const Result r = RunCli(
      "kinematics --wheels \"1000,0;0,1000;-1000,-1000\" --twist 1000,-1000,1000 "
      "--cor 1000,-1000 --radius 0.001 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  const double speed = j.at("wheels").at(0).at("speed").get<double>();
  EXPECT_NEAR(std::abs(speed), std::hypot(999000.0, 1000.0), 1e-6) << r.output;
  EXPECT_NEAR(j["wheels"][0]["wheel_rate"].get<double>(), speed / 0.001, 1e-3) << r.output;
}

// `omnisteer validate` on a vehicle its tyres cannot carry: the message names vehicle.mass
// (the key in the file) with the static deflection; 35000·9.80665/4 N on a 1e5 N/m tyre is
// 858.1 mm against R0/2 = 107.5 mm (docs/scenario_files.md).
TEST(ValidateCliTest, AMassTheTyresCannotCarryIsNamedAtItsKey) {
  const fs::path file = TempDir("heavy") / "heavy.yaml";
  std::ofstream(file) << "duration: 1\nvehicle:\n  mass: 35000\n";
  const Result r = RunCli("validate " + file.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(file.string() +
                          ":3:9: vehicle.mass: 35000 kg puts 85.8 kN on each of the 4 tyres, a "
                          "static deflection of 858.1 mm, more than the tyre allows; expected a "
                          "mass below 4384.8 kg (a deflection below R0/2 = 107.5 mm at "
                          "VERTICAL_STIFFNESS 100 kN/m), or a stiffer tyre (vehicle.tyre_file, "
                          "vehicle.tyre_pressure_bar)"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("wheels[0]"), std::string::npos) << r.output;
}

// A binary file and a UTF-16 file given as a scenario: what the file is, exit 2, and no raw byte
// of the file in the message.
TEST(ValidateCliTest, ABinaryOrUtf16FileIsNamedForWhatItIs) {
  const fs::path dir = TempDir("encodings");
  const fs::path binary = dir / "binary.yaml";
  std::ofstream(binary, std::ios::binary) << std::string(
      "\x7F"
      "ELF\x02\x01\x01\0\0\0\"\\\xE9\xFF",
      14);
  Result r = RunCli("validate " + binary.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(binary.string() + ": is a binary file (control byte 0x02 at offset 4), "
                                            "expected UTF-8 YAML"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find('\xE9'), std::string::npos) << r.output;

  const fs::path utf16 = dir / "utf16.yaml";
  std::string text = "\xFF\xFE";
  for (char c : std::string("duration: 1\n")) text += std::string{c, '\0'};
  std::ofstream(utf16, std::ios::binary) << text;
  r = RunCli("validate " + utf16.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(utf16.string() + ": is UTF-16 text (little-endian, by its byte-order "
                                           "mark), expected UTF-8 YAML (save it as UTF-8)"),
            std::string::npos)
      << r.output;
}

// A monitor of the whole vehicle (the body 60° off a robot-mode path's constant yaw: the
// body-angle monitor at t = 0) is printed at "vehicle", not at "wheel -1", and its wheel in
// summary.json is null.
TEST(RunCliTest, AVehicleMonitorEventIsPrintedWithoutAWheel) {
  const fs::path dir = TempDir("vehicle_event");
  const fs::path file = dir / "fault.yaml";
  std::ofstream(file)
      << "duration: 10\ninitial: {yaw_deg: 60}\n"
         "trajectory: {generator: straight, length: 20, speed_kmh: 5, mode: robot}\n";
  const Result r =
      RunCli("run " + file.string() + " -o " + (dir / "out").string() + " --no-time-series");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("    t = 0.000 s  body_angle_error             vehicle   value "),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("wheel -1"), std::string::npos) << r.output;
  std::ifstream in(dir / "out" / "summary.json");
  const auto j = nlohmann::json::parse(in);
  ASSERT_FALSE(j.at("monitor_events").empty());
  EXPECT_EQ(j["monitor_events"][0].at("monitor"), "body_angle_error");
  EXPECT_TRUE(j["monitor_events"][0].at("wheel").is_null());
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

}  // namespace
