// End-to-end tests of the omnisteer command-line tool: exit codes, output files and numbers.
// Run from the project root (CTest sets the working directory).

#include <gtest/gtest.h>
#include <sys/wait.h>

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
  // a folder that does not exist: the output cannot be written (exit 4), the file named
  const Result missing = RunCli(
      "tire data/tyres/robot_10in.tir --fz 726 --kappa 0 --alpha 0 "
      "--csv " +
      (dir / "no" / "tyre.csv").string());
  EXPECT_EQ(missing.exit_code, 4) << missing.output;
  EXPECT_NE(missing.output.find("error: cannot write the output: cannot create " +
                                (dir / "no" / "tyre.csv.tmp").string() +
                                ": No such file or directory"),
            std::string::npos)
      << missing.output;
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

std::string ReadText(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// The shipped robot tyre with `edit` applied to its text: each {from, to} replaced once.
std::string RobotTyreWith(const std::vector<std::pair<std::string, std::string>>& edits) {
  std::string text = ReadText("data/tyres/robot_10in.tir");
  for (const auto& [from, to] : edits) {
    const std::size_t at = text.find(from);
    if (at == std::string::npos) return "";
    text.replace(at, from.size(), to);
  }
  return text;
}

// The line of `text` (1-based) on which `what` starts.
int LineOf(const std::string& text, const std::string& what) {
  const std::size_t at = text.find(what);
  return at == std::string::npos
             ? -1
             : 1 + static_cast<int>(
                       std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

// the robot tyre written in millimetres (radius 215 mm, stiffness in N/mm, damping in N s/mm,
// speeds in mm/s) gives the SI file's R0 and its forces, to the 10 digits of the CSV
TEST(TireCliTest, AFileInMillimetresGivesTheSameTyreAsTheFileInMetres) {
  const fs::path dir = TempDir("tire_mm");
  const std::string mm = RobotTyreWith({
      {"LENGTH                   ='meter'", "LENGTH                   ='mm'"},
      {"VXLOW                    = 0.1 ", "VXLOW                    = 100 "},
      {"LONGVL                   = 16.7 ", "LONGVL                   = 16700 "},
      {"UNLOADED_RADIUS          = 0.215 ", "UNLOADED_RADIUS          = 215 "},
      {"WIDTH                    = 0.105 ", "WIDTH                    = 105 "},
      {"RIM_RADIUS               = 0.127 ", "RIM_RADIUS               = 127 "},
      {"RIM_WIDTH                = 0.0762 ", "RIM_WIDTH                = 76.2 "},
      {"VERTICAL_STIFFNESS       = 1.0e+005 ", "VERTICAL_STIFFNESS       = 100 "},
      {"VERTICAL_DAMPING         = 300 ", "VERTICAL_DAMPING         = 0.3 "},
  });
  ASSERT_FALSE(mm.empty());
  std::ofstream(dir / "robot_mm.tir") << mm;
  const std::string sweep = " --fz 726 --kappa -0.3:0.3:13 --alpha -0.2:0.2:5 --gamma 0.02 --csv ";
  const Result si = RunCli("tire data/tyres/robot_10in.tir" + sweep + (dir / "si.csv").string());
  const Result r =
      RunCli("tire " + (dir / "robot_mm.tir").string() + sweep + (dir / "mm.csv").string());
  ASSERT_EQ(si.exit_code, 0) << si.output;
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("R0 0.215 m"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  const std::vector<std::string> a = ReadLines(dir / "si.csv");
  const std::vector<std::string> b = ReadLines(dir / "mm.csv");
  ASSERT_EQ(a.size(), 66u);
  EXPECT_EQ(a, b);
}

// the same 215 in a file in metres: exit 2, naming the file, line, key, value, unit and range
TEST(TireCliTest, ARadiusOf215MetresIsRefused) {
  const fs::path dir = TempDir("tire_215");
  const std::string text =
      RobotTyreWith({{"UNLOADED_RADIUS          = 0.215 ", "UNLOADED_RADIUS          = 215 "}});
  ASSERT_FALSE(text.empty());
  const fs::path tir = dir / "robot_215.tir";
  std::ofstream(tir) << text;
  const Result r = RunCli("tire " + tir.string() + " --fz 726 --kappa 0 --alpha 0 --csv " +
                          (dir / "out.csv").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(tir.string() + ":" + std::to_string(LineOf(text, "UNLOADED_RADIUS")) +
                          ": [DIMENSION].UNLOADED_RADIUS: found 215 m (`215` with [UNITS] LENGTH "
                          "= 'meter'), expected 0.02 m to 2.5 m"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir / "out.csv"));
}

TEST(TireCliTest, AnUnknownUnitIsRefusedNamingTheUnitsItTakes) {
  const fs::path dir = TempDir("tire_furlong");
  const std::string text =
      RobotTyreWith({{"LENGTH                   ='meter'", "LENGTH                   ='furlong'"}});
  ASSERT_FALSE(text.empty());
  const fs::path tir = dir / "robot.tir";
  std::ofstream(tir) << text;
  const Result r = RunCli("tire " + tir.string() + " --fz 726 --kappa 0 --alpha 0 --csv " +
                          (dir / "out.csv").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(tir.string() + ":" + std::to_string(LineOf(text, "LENGTH")) +
                          ": [UNITS].LENGTH: unknown length unit 'furlong', expected one of "
                          "'meter'"),
            std::string::npos)
      << r.output;
}

// a typo is a warning on stderr naming file, line, key and the nearest known key; the run goes on
TEST(TireCliTest, ATypoInAKeyIsAWarningAndTheRunGoesOn) {
  const fs::path dir = TempDir("tire_typo");
  const std::string text = RobotTyreWith({{"PDX3 ", "PDXX3"}});
  ASSERT_FALSE(text.empty());
  const fs::path tir = dir / "robot.tir";
  std::ofstream(tir) << text;
  const Result r = RunCli("tire " + tir.string() + " --fz 726 --kappa 0 --alpha 0 --csv " +
                          (dir / "out.csv").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: " + tir.string() + ":" + std::to_string(LineOf(text, "PDXX3")) +
                          ": [LONGITUDINAL_COEFFICIENTS].PDXX3: unknown key, ignored; the nearest "
                          "known key of [LONGITUDINAL_COEFFICIENTS] is PDX3"),
            std::string::npos)
      << r.output;
  EXPECT_TRUE(fs::exists(dir / "out.csv"));
  // the shipped file gives no warning
  const Result clean = RunCli("tire data/tyres/robot_10in.tir --fz 726 --kappa 0 --alpha 0 --csv " +
                              (dir / "clean.csv").string());
  EXPECT_EQ(clean.exit_code, 0) << clean.output;
  EXPECT_EQ(clean.output.find("warning"), std::string::npos) << clean.output;
}

// Inputs that ended in yaml-cpp's "invalid node" (exit 1, no line) or in an int conversion of a
// huge tyre code: each is exit 2 with the file, line and key.
TEST(InputEdgeCliTest, MissingSectionsAndHugeCodesAreExitTwoAtTheirKeys) {
  const fs::path dir = TempDir("input_edges");
  std::ofstream(dir / "d1.yaml") << "duration: 5\nplant_step: 0.01\ntrajectory: {generator: straight}\n";
  for (const std::string& args : {"validate " + (dir / "d1.yaml").string(),
                                  "run -q " + (dir / "d1.yaml").string() + " -o " + (dir / "d1").string()}) {
    const Result r = RunCli(args);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find((dir / "d1.yaml").string() +
                            ":2:13: controller.period_s: must be a whole multiple of plant_step "
                            "(0.01 s), found 0.005 s (the default"),
              std::string::npos)
        << r.output;
  }
  std::ofstream(dir / "d3.yaml") << "polar:\n  start: {x: 0, y: 0, v: 1}\n";
  const Result d3 = RunCli("trajectory " + (dir / "d3.yaml").string());
  EXPECT_EQ(d3.exit_code, 2) << d3.output;
  EXPECT_NE(d3.output.find(":2:3: polar.points: required key is missing"), std::string::npos)
      << d3.output;
  const Result d3v = RunCli("validate " + (dir / "d3.yaml").string());
  EXPECT_EQ(d3v.exit_code, 2) << d3v.output;
  EXPECT_EQ(d3v.output.find("invalid node"), std::string::npos) << d3v.output;
  const std::string tyre = RobotTyreWith({{"USE_MODE                 = 4", "USE_MODE                 = 1e308"}});
  ASSERT_FALSE(tyre.empty());
  std::ofstream(dir / "d2.tir") << tyre;
  const Result t = RunCli("tire " + (dir / "d2.tir").string() + " --fz 726 --kappa 0 --alpha 0 --csv " +
                          (dir / "d2.csv").string());
  EXPECT_EQ(t.exit_code, 2) << t.output;
  EXPECT_NE(t.output.find("[MODEL].USE_MODE: found `1e308`, expected an integer 0 to 4"),
            std::string::npos)
      << t.output;
}

// the same warning from a scenario that names the tyre file: validate and run print it and go on
TEST(TireCliTest, ATypoInAScenariosTyreFileIsAWarningOfValidateAndRun) {
  const fs::path dir = TempDir("scenario_tyre_typo");
  const std::string text = RobotTyreWith({{"PDX3 ", "PDXX3"}});
  ASSERT_FALSE(text.empty());
  std::ofstream(dir / "robot.tir") << text;
  std::ofstream(dir / "typo.yaml")
      << "name: typo\nduration: 0.2\nvehicle: {tyre_file: robot.tir}\n"
         "inputs:\n  drive: {type: torque, motor_torque_nm: 5}\n"
         "  steer: {layout: front_ackermann, angle_deg: 0}\n";
  const std::string expected = "warning: " + (dir / "robot.tir").string() + ":" +
                               std::to_string(LineOf(text, "PDXX3")) +
                               ": [LONGITUDINAL_COEFFICIENTS].PDXX3: unknown key, ignored; the "
                               "nearest known key of [LONGITUDINAL_COEFFICIENTS] is PDX3";
  const Result v = RunCli("validate " + (dir / "typo.yaml").string());
  EXPECT_EQ(v.exit_code, 0) << v.output;
  EXPECT_NE(v.output.find(expected), std::string::npos) << v.output;
  const Result r = RunCli("run -q " + (dir / "typo.yaml").string() + " -o " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(expected), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir / "out" / "summary.json"));
}

// `--alpha 3deg` is 3·π/180 rad, a range takes a unit on each end, `--gamma` and `--fz` too:
// the same CSV as the bare SI numbers
TEST(TireCliTest, UnitSuffixesGiveTheSameRowsAsBareSiNumbers) {
  const fs::path dir = TempDir("tire_units");
  const auto csv_of = [&](const std::string& name, const std::string& options) {
    const std::string csv = (dir / (name + ".csv")).string();
    const Result r =
        RunCli("tire data/tyres/robot_10in.tir --kappa 0:0.1:3 " + options + " --csv " + csv);
    EXPECT_EQ(r.exit_code, 0) << options << "\n" << r.output;
    return ReadLines(csv);
  };
  char alpha[64];
  std::snprintf(alpha, sizeof alpha, "%.17g:%.17g:5", -4.0 * (M_PI / 180.0), 4.0 * (M_PI / 180.0));
  char gamma[64];
  std::snprintf(gamma, sizeof gamma, "%.17g", -1.5 * (M_PI / 180.0));
  const std::vector<std::string> bare =
      csv_of("bare", std::string("--fz 726 --alpha ") + alpha + " --gamma " + gamma + " --vx 10");
  const std::vector<std::string> units =
      csv_of("units", "--fz 0.726kN --alpha -4deg:4deg:5 --gamma \"-1.5 deg\" --vx 36km/h");
  ASSERT_EQ(bare.size(), 16u);
  EXPECT_EQ(units, bare);
  EXPECT_EQ(SplitNumbers(bare[2])[2], -0.03490658504);  // −2° in radians, 10 digits
  EXPECT_EQ(csv_of("rad", "--fz 726N --alpha 0.05rad --gamma 0"),
            csv_of("plain", "--fz 726 --alpha 0.05 --gamma 0"));
}

TEST(TireCliTest, AnUnknownUnitSuffixIsBadInputNamingTheOption) {
  const fs::path dir = TempDir("tire_suffix");
  const Result r =
      RunCli("tire data/tyres/robot_10in.tir --fz 3kg --kappa 0 --alpha 3dgr --gamma 1grad --csv " +
             (dir / "out.csv").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  for (const std::string expected :
       {"--fz: found \"3kg\"; expected a vertical load in [0, 1e7] N; a bare number is N, or "
        "give a unit: N, kN (e.g. 3kN)",
        "--alpha: found \"3dgr\"", "a bare number is rad, or give a unit: rad, deg (e.g. 3deg)",
        "--gamma: found \"1grad\""}) {
    EXPECT_NE(r.output.find(expected), std::string::npos) << expected << "\n" << r.output;
  }
  EXPECT_FALSE(fs::exists(dir / "out.csv"));
  const Result pressure = RunCli(
      "tire data/tyres/robot_10in.tir --fz 726 --kappa 0 --alpha 0 "
      "--pressure 2.2atm --csv " +
      (dir / "out.csv").string());
  EXPECT_EQ(pressure.exit_code, 2) << pressure.output;
  EXPECT_NE(pressure.output.find("--pressure: found \"2.2atm\""), std::string::npos)
      << pressure.output;
  EXPECT_NE(pressure.output.find("Pa, kPa, bar, psi"), std::string::npos) << pressure.output;
}

TEST(TireCliTest, HelpNamesTheUnits) {
  const Result r = RunCli("tire --help");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const char* expected : {"3deg", "2.2bar", "rad, deg", "Pa, kPa, bar, psi", "[UNITS]"}) {
    EXPECT_NE(r.output.find(expected), std::string::npos) << expected << "\n" << r.output;
  }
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

// A scenario's faults: the run prints each injected fault with its monitor and latency, writes
// them to summary.json's injected_faults, and exits 3 whether a monitor caught the fault (a
// controlled stop) or none did (fault_undetected: the robot reached its goal, but not
// unscathed); a bad fault is exit 2 at its key and line.
TEST(RunCliTest, InjectedFaultsAreInTheSummaryAndAnUnseenOneIsNotASuccess) {
  const fs::path dir = TempDir("faults");
  std::ifstream iso("scenarios/thesis/iso3888_2_robot.yaml");
  ASSERT_TRUE(iso.good());
  const std::string base((std::istreambuf_iterator<char>(iso)), std::istreambuf_iterator<char>());
  const auto run = [&](const std::string& name, const std::string& faults) {
    std::ofstream(dir / (name + ".yaml")) << base << "faults:\n" << faults;
    return RunCli("run " + (dir / (name + ".yaml")).string() + " -o " + (dir / name).string() +
                  " --no-time-series");
  };
  const Result caught = run("caught", "  - {type: drive_motor_lost, wheel: 1, at_s: 5.0}\n");
  EXPECT_EQ(caught.exit_code, 3) << caught.output;
  EXPECT_NE(caught.output.find("injected fault                     drive_motor_lost wheel fr at "
                               "5.000 s: detected at 5."),
            std::string::npos)
      << caught.output;
  std::ifstream in(dir / "caught" / "summary.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("termination"), "monitor_fault");
  ASSERT_EQ(j.at("injected_faults").size(), 1u);
  const auto& f = j["injected_faults"][0];
  EXPECT_EQ(f.at("type"), "drive_motor_lost");
  EXPECT_EQ(f.at("wheel"), "fr");
  EXPECT_EQ(f.at("at_s"), 5.0);
  EXPECT_EQ(f.at("monitor"), "drive_torque_loss");
  EXPECT_LE(f.at("latency_s").get<double>(), 0.5);
  EXPECT_NEAR(f.at("detected_at_s").get<double>() - 5.0, f.at("latency_s").get<double>(), 1e-12);
  EXPECT_EQ(j.at("fault_detection").at("undetected"), 0);

  const Result unseen = run("unseen", "  - {type: mu_drop, wheel: 0, at_s: 5.0, value: 0.3}\n");
  EXPECT_EQ(unseen.exit_code, 3) << unseen.output;
  EXPECT_NE(unseen.output.find("run ended early: fault_undetected (faults[0] mu_drop at t = "
                               "5.000 s was not detected; goal_reached"),
            std::string::npos)
      << unseen.output;
  std::ifstream in2(dir / "unseen" / "summary.json");
  const auto u = nlohmann::json::parse(in2);
  EXPECT_EQ(u.at("termination"), "fault_undetected");
  EXPECT_TRUE(u["injected_faults"][0].at("detected_at_s").is_null());
  EXPECT_TRUE(u["injected_faults"][0].at("monitor").is_null());
  EXPECT_TRUE(u["injected_faults"][0].at("latency_s").is_null());
  EXPECT_EQ(u.at("fault_detection").at("undetected"), 1);

  const Result bad = run("bad", "  - {type: drive_motor_lost, wheel: 4, at_s: 5.0}\n");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("bad.yaml:" + std::to_string(std::count(base.begin(), base.end(),
                                                                       '\n') + 2) +
                            ":"),
            std::string::npos)
      << bad.output;
  EXPECT_NE(bad.output.find("faults[0].wheel"), std::string::npos) << bad.output;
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

// the rows of a --csv table (without the header) whose user_point or padding state does not
// matter here: every row with |curvature| > 0, i.e. all but the four padding rows on a circle
std::vector<std::vector<double>> CurvedRows(const fs::path& csv) {
  const auto lines = ReadLines(csv);
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::vector<double> v = SplitNumbers(lines[i]);
    if (v.size() == 13u && v[8] != 0.0) rows.push_back(std::move(v));
  }
  return rows;
}

// three points on the circle r = 10 about the origin: two quarter circles, no kink at waypoint 1
// (the first segment is fitted to the circle through the first three points, docs/trajectory.md)
TEST(TrajectoryCliTest, ThreePointsOnACircleGiveThatCircleWithoutAWarning) {
  const fs::path dir = TempDir("circle3");
  const fs::path yaml = dir / "circle3.yaml";
  std::ofstream(yaml) << "waypoints:\n"
                         "  - {x: 10,  y: 0,  v: 2.0}\n"
                         "  - {x: 0,   y: 10, v: 2.0}\n"
                         "  - {x: -10, y: 0,  v: 2.0}\n";
  const fs::path csv = dir / "circle3.csv";
  const Result r = RunCli("trajectory " + yaml.string() + " --csv " + csv.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // length 2·5π = 31.416 m at 2 m/s: 15.708 s, per segment 7.854 s: the user point and 1570
  // rows at 5 ms, twice, the goal and four padding rows
  EXPECT_NE(r.output.find("3 user points, 3147 rows, length 31.416 m, duration 15.708 s"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("verdict: feasible"), std::string::npos) << r.output;
  const auto rows = CurvedRows(csv);
  ASSERT_EQ(rows.size(), 3147u - 4u);
  for (const auto& v : rows) {
    EXPECT_NEAR(std::hypot(v[0], v[1]), 10.0, 1e-9);
    EXPECT_NEAR(v[8], 0.1, 1e-10);
    EXPECT_NEAR(v[0] * v[6] + v[1] * v[7], 0.0, 1e-9);  // tangent ⟂ radius
  }
}

// the polar form of the same: four chords of 45° on the circle r = 10 about (0, 10), a half
// circle to the left; chord 2·10·sin(22.5°), directions 22.5°, 67.5°, 112.5°, 157.5°
TEST(TrajectoryCliTest, PolarChordsOfAHalfCircleGiveTheHalfCircle) {
  const fs::path dir = TempDir("polar_half_circle");
  const fs::path yaml = dir / "half.yaml";
  std::ofstream(yaml) << "polar:\n"
                         "  start: {x: 0, y: 0, v: 2.0}\n"
                         "  points:\n"
                         "    - {distance: 7.653668647301796, direction_deg: 22.5,  v: 2.0}\n"
                         "    - {distance: 7.653668647301796, direction_deg: 67.5,  v: 2.0}\n"
                         "    - {distance: 7.653668647301796, direction_deg: 112.5, v: 2.0}\n"
                         "    - {distance: 7.653668647301796, direction_deg: 157.5, v: 2.0}\n";
  const fs::path csv = dir / "half.csv";
  const Result r = RunCli("trajectory " + yaml.string() + " --csv " + csv.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("length 31.416 m"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  const auto rows = CurvedRows(csv);
  ASSERT_GT(rows.size(), 3000u);
  for (const auto& v : rows) {
    EXPECT_NEAR(std::hypot(v[0], v[1] - 10.0), 10.0, 1e-9);
    EXPECT_NEAR(v[8], 0.1, 1e-10);
  }
}

// 'arc' into waypoint 1 of a two-point file: no third point for the circle, exit 2 naming the
// line and key
TEST(TrajectoryCliTest, ArcIntoTheFirstWaypointOfTwoIsExitTwo) {
  const fs::path dir = TempDir("arc_two_points");
  const fs::path yaml = dir / "two.yaml";
  std::ofstream(yaml) << "waypoints:\n"
                         "  - {x: 0, y: 0, v: 1}\n"
                         "  - {x: 5, y: 0, v: 1, shape: arc}\n";
  const Result r = RunCli("trajectory " + yaml.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("two.yaml:3:5: waypoints[1].shape: 'arc' into waypoint 1 needs a "
                          "waypoint 2 (the first segment is the arc of the circle through "
                          "waypoints 0, 1 and 2); found 2 waypoints; use 'line' or 'auto'"),
            std::string::npos)
      << r.output;
}

// the `radius:` example of docs/scenario_files.md as written: a quarter circle of 8 m between two
// straights reaches its goal (18, 18); the reference holds κ = 1/8 on the arc and is
// 10 + 4π + 10 m long
TEST(RunCliTest, PiecesWithARadiusAsInTheScenarioDocs) {
  const fs::path dir = TempDir("quarter_turn_r8");
  const fs::path yaml = dir / "quarter_turn_r8.yaml";
  std::ofstream(yaml) << "name: quarter_turn_r8\n"
                         "duration: 40\n"
                         "trajectory:\n"
                         "  mode: car\n"
                         "  start: {x: 0, y: 0, heading_deg: 0, v: 0.5}\n"
                         "  pieces:\n"
                         "    - {line: 10, v: 2.0}\n"
                         "    - {arc_deg: 90, radius: 8, v: 2.0}   # κ = 1/8 1/m\n"
                         "    - {line: 10, v: 0.0}\n"
                         "controller:\n"
                         "  period_s: 0.005\n"
                         "  look_ahead_points: 80\n"
                         "  epsilon: 0.1\n"
                         "  steering: {p: 20, U_s: 100}\n"
                         "  wheel: {P_motion: 10, I_motion: 25}\n";
  const Result v = RunCli("validate " + yaml.string());
  EXPECT_EQ(v.exit_code, 0) << v.output;
  EXPECT_NE(v.output.find("32.57 m"), std::string::npos) << v.output;
  const fs::path out = dir / "out";
  const Result r = RunCli("run " + yaml.string() + " -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(out / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["termination"], "goal_reached");
  const auto lines = ReadLines(out / "reference.csv");
  ASSERT_GT(lines.size(), 100u);
  int arc_rows = 0;
  std::vector<double> goal;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto row = SplitNumbers(lines[i]);
    ASSERT_EQ(row.size(), 13u);
    if (row[8] != 0.0) {
      EXPECT_EQ(row[8], 0.125) << "row " << i;
      // (reference.csv has 9 significant digits)
      EXPECT_NEAR(std::hypot(row[0] - 10.0, row[1] - 8.0), 8.0, 1e-7) << "row " << i;
      ++arc_rows;
    }
    if (row[12] == 1.0) goal = row;
  }
  EXPECT_GT(arc_rows, 1000);  // 4π m at 2 m/s in 5 ms steps: 1257
  ASSERT_EQ(goal.size(), 13u);
  EXPECT_NEAR(goal[0], 18.0, 1e-7);
  EXPECT_NEAR(goal[1], 18.0, 1e-7);
  EXPECT_NEAR(goal[2], 20.0 + 4.0 * std::acos(-1.0), 1e-7);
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

// The tool under a file-size limit of 16 KiB (RLIMIT_FSIZE; SIGXFSZ ignored, so a write past it
// fails with EFBIG as on a full disk): a file beyond 16 KiB cannot be written.
Result RunCliWithSmallFiles(const std::string& args) {
  return RunCli(args, "trap '' XFSZ; ulimit -f 32; exec ");
}

// Output that cannot be written is exit 4 from every command, with the first failure's file
// named; the earlier results stay as they were.
TEST(OutputFailureTest, EveryCommandExitsFourNamingTheFile) {
  const fs::path dir = TempDir("cannot_write");
  const fs::path run = dir / "run";
  // a good run first
  Result r = RunCli("run -q scenarios/thesis/iso3888_2_robot.yaml -o " + run.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string summary_before = [&] {
    std::ifstream in(run / "summary.json");
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  // an open-loop run: the time series (megabytes) fails first
  r = RunCliWithSmallFiles("run -q scenarios/design/full_acceleration.yaml -o " + run.string());
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("error: cannot write the output: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("timeseries.csv.tmp: File too large"), std::string::npos) << r.output;
  // without the time series the first file to fail is the reference table (run.json and
  // reference.csv are written first, while the loop runs), not summary.json after it
  r = RunCliWithSmallFiles("run -q --no-time-series scenarios/thesis/s_curve_robot.yaml -o " +
                           run.string());
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("reference.csv"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("summary.json"), std::string::npos) << r.output;
  // the earlier run is intact, and no debris is left beside it
  {
    std::ifstream in(run / "summary.json");
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), summary_before);
  }
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"run"});
  // trajectory --csv and tire --csv: the same exit code
  r = RunCliWithSmallFiles("trajectory scenarios/examples/generator_s_curve.yaml --csv " +
                           (dir / "ref.csv").string());
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("--csv: cannot write " + (dir / "ref.csv.tmp").string()),
            std::string::npos)
      << r.output;
  r = RunCliWithSmallFiles("tire data/tyres/robot_10in.tir --fz 726 --kappa -1:1:4001 "
                           "--alpha 0 --csv " + (dir / "tyre.csv").string());
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find((dir / "tyre.csv.tmp").string() + ": File too large"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir / "ref.csv"));
  EXPECT_FALSE(fs::exists(dir / "tyre.csv"));
}

// D8 of the reliability issue: 1 g·m² wheels at plant_step 0.01 ran "completed" at 0.38 km/h
// with 135° of steering error; now `validate` and `run` refuse the step, naming the mode and
// the largest stable step, and write nothing
TEST(ValidateCliTest, AnUnstablePlantStepIsBadInputNamingTheFastestMode) {
  const fs::path dir = TempDir("unstable_step");
  std::string wheels;
  for (const char* w : {"{name: fl, x: 0.5021, y: 0.5", "{name: fr, x: 0.5021, y: -0.5",
                        "{name: rl, x: -0.4979, y: 0.5", "{name: rr, x: -0.4979, y: -0.5"}) {
    wheels += std::string("    - ") + w + ", spin_inertia: 0.001, steer_inertia: 0.001}\n";
  }
  const fs::path scenario = dir / "light_wheels.yaml";
  std::ofstream(scenario) << "duration: 5\nplant_step: 0.01\ntrajectory: {generator: straight}\n"
                             "controller: {period_s: 0.01}\nvehicle:\n  wheels:\n"
                          << wheels;
  for (const std::string& command :
       {std::string("validate "), "run -q -o " + (dir / "out").string() + " "}) {
    const Result r = RunCli(command + scenario.string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(scenario.string() + ":2:13: plant_step: found 0.01 s, expected at "
                                                "most 0.00098368 s"),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("wheel spin on the longitudinal tyre patch"), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// `--set KEY=VALUE` on run and validate: the run is the file's with the key changed, recorded in
// run.json; a bad value is exit 2 naming the --set
TEST(RunCliTest, SetChangesAKeyAndIsRecorded) {
  const fs::path dir = TempDir("set");
  // one --set takes one KEY=VALUE: the scenario after it is not taken for a second one
  Result r = RunCli("run -q --set duration=2 scenarios/design/full_acceleration.yaml "
                    "--set vehicle.mass=350 -o " + (dir / "heavy").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = RunCli("run -q scenarios/design/full_acceleration.yaml --set duration=2 -o " +
             (dir / "plain").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto json = [](const fs::path& p) {
    std::ifstream in(p);
    return nlohmann::json::parse(in);
  };
  const nlohmann::json heavy = json(dir / "heavy" / "summary.json");
  const nlohmann::json plain = json(dir / "plain" / "summary.json");
  EXPECT_DOUBLE_EQ(heavy["simulated_time_s"].get<double>(), 2.0);
  // the same motors on 350 instead of 296 kg: a lower peak acceleration
  EXPECT_LT(heavy["max_longitudinal_acceleration_g"].get<double>(),
            plain["max_longitudinal_acceleration_g"].get<double>());
  EXPECT_EQ(json(dir / "heavy" / "run.json")["overrides"],
            nlohmann::json({"duration=2", "vehicle.mass=350"}));
  EXPECT_EQ(json(dir / "plain" / "run.json")["overrides"], nlohmann::json({"duration=2"}));
  r = RunCli("validate scenarios/thesis/iso3888_2_robot.yaml --set vehicle.mass=-5");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--set vehicle.mass=-5: vehicle.mass: must be > 0, found -5"),
            std::string::npos)
      << r.output;
}

// docs/scenario_keys.md is what `omnisteer keys --markdown` writes, so the reference of the keys
// cannot drift from the schemas the readers use. After a change of a schema:
//   omnisteer keys --markdown > docs/scenario_keys.md
TEST(CliTest, TheScenarioKeyReferenceIsWhatTheProgramWrites) {
  const Result r = RunCli("keys --markdown");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in("docs/scenario_keys.md", std::ios::binary);
  ASSERT_TRUE(in) << "docs/scenario_keys.md is missing";
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_TRUE(file == r.output)
      << "docs/scenario_keys.md is not what `omnisteer keys --markdown` writes; rewrite it with "
         "`omnisteer keys --markdown > docs/scenario_keys.md`";
  // the plain list names every key with its unit and default
  const Result list = RunCli("keys");
  ASSERT_EQ(list.exit_code, 0) << list.output;
  EXPECT_NE(list.output.find("controller.t_pt1_v_s  number  [s]  > 0  default 0.1  (older name "
                             "t_pt1_v)"),
            std::string::npos)
      << list.output;
}

}  // namespace
