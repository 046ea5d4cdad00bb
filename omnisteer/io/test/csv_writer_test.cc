#include "omnisteer/io/csv_writer.h"
#include "omnisteer/core/test/temp_dir.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "omnisteer/sim/closed_loop_run.h"
#include "omnisteer/sim/scenario_file.h"

namespace omnisteer::io {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  return test_support::FreshTempDir("io_test_" + name);
}

std::vector<std::string> Lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::vector<std::string> Cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) out.push_back(c);
  return out;
}

TEST(CsvWriterTest, HeaderHasUnitsAndEveryRowEveryChannel) {
  const fs::path dir = TempDir("header");
  const sim::ScenarioSpec spec = sim::ReadScenarioYaml(
      "duration: 0.5\ninitial: {speed_kmh: 10}\ninputs: {drive: {type: speed_servo, speed_kmh: 10}}\n",
      "s.yaml", ".");
  {
    CsvWriter csv(dir / "timeseries.csv");
    const sim::RunSummary s = sim::RunScenario(spec, {}, &csv);
    EXPECT_EQ(s.termination, sim::Termination::kCompleted);
    EXPECT_EQ(csv.rows(), 101);  // t = 0, then every 5 ms
  }
  EXPECT_FALSE(fs::exists(dir / "timeseries.csv.tmp"));
  const std::vector<std::string> lines = Lines(dir / "timeseries.csv");
  ASSERT_EQ(lines.size(), 102u);
  const std::vector<std::string> header = Cells(lines[0]);
  EXPECT_EQ(header[0], "t[s]");
  EXPECT_EQ(header[1], "x[m]");
  EXPECT_EQ(header.size(), 15u + 4u * 18u);
  EXPECT_NE(std::find(header.begin(), header.end(), "fz_fl[N]"), header.end());
  EXPECT_NE(std::find(header.begin(), header.end(), "steer_torque_rr[Nm]"), header.end());
  for (std::size_t i = 1; i < lines.size(); ++i) ASSERT_EQ(Cells(lines[i]).size(), header.size());
  // time column: the initial state at t = 0 (x = 0, 10 km/h), 5 ms decimation, last row at the
  // duration
  EXPECT_EQ(Cells(lines[1])[0], "0");
  EXPECT_EQ(Cells(lines[1])[1], "0");
  EXPECT_NEAR(std::stod(Cells(lines[1])[13]), 10.0 / 3.6, 1e-6);  // speed[m/s]
  EXPECT_EQ(header[13], "speed[m/s]");
  EXPECT_DOUBLE_EQ(std::stod(Cells(lines[2])[0]), 0.005);
  EXPECT_DOUBLE_EQ(std::stod(Cells(lines.back())[0]), 0.5);
  // x grows at ≈ 10 km/h
  EXPECT_NEAR(std::stod(Cells(lines.back())[1]), 0.5 * 10.0 / 3.6, 0.01);
}

// The same writer writes a closed-loop run's columns (RunKind at Begin)
TEST(CsvWriterTest, OneWriterForTheClosedLoopToo) {
  const fs::path dir = TempDir("closed");
  const sim::ScenarioSpec spec = sim::ReadScenarioYaml(
      "duration: 0.5\noutput_step: 0.01\n"
      "trajectory: {generator: straight, length: 20, speed_kmh: 5}\n",
      "c.yaml", ".");
  {
    CsvWriter csv(dir / "timeseries.csv");
    const sim::ClosedLoopSummary s = sim::RunClosedLoop(sim::MakeClosedLoopScenario(spec), &csv);
    EXPECT_EQ(s.termination, sim::Termination::kDuration) << s.termination_detail;
    EXPECT_EQ(csv.rows(), 51);  // t = 0, then every 10 ms
  }
  const std::vector<std::string> lines = Lines(dir / "timeseries.csv");
  ASSERT_EQ(lines.size(), 52u);
  const std::vector<std::string> header = Cells(lines[0]);
  EXPECT_EQ(header, TimeSeriesChannels(sim::MakeClosedLoopScenario(spec).vehicle.params(),
                                       sim::RunKind::kClosedLoop));
  EXPECT_EQ(header[1], "x_ref[m]");
  EXPECT_EQ(header.size(), 30u + 4u * 11u);
  for (std::size_t i = 1; i < lines.size(); ++i) ASSERT_EQ(Cells(lines[i]).size(), header.size());
  EXPECT_DOUBLE_EQ(std::stod(Cells(lines.back())[0]), 0.5);
}

TEST(CsvWriterTest, ARunThatGoesNonFiniteKeepsItsTimeSeries) {
  // an absurd motor on a wheel with almost no inertia: the validator allows neither in a file,
  // so the spec is built in code
  sim::ScenarioSpec spec = sim::ReadScenarioYaml(
      "duration: 5\ninputs: {drive: {type: torque, motor_torque_nm: 1.0e9, wheels: [fl]}}\n",
      "s.yaml", ".");
  spec.inputs.drive[0].motor_torque.value = 1e300;
  spec.vehicle.motor.peak_torque = 1e300;
  spec.vehicle.motor.base_wheel_speed = 1e300;
  spec.vehicle.motor.max_wheel_speed = 1e300;
  spec.vehicle.wheels[0].spin_inertia = 1e-12;
  const fs::path dir = TempDir("non_finite");
  sim::RunSummary s;
  long long rows = 0;
  {
    CsvWriter csv(dir / "timeseries.csv");
    s = sim::RunScenario(spec, {}, &csv);
    rows = csv.rows();
  }
  EXPECT_EQ(s.termination, sim::Termination::kNonFinite);
  EXPECT_NE(s.termination_detail.find("non-finite"), std::string::npos);
  EXPECT_LT(s.simulated_time_s, 5.0);
  ASSERT_TRUE(fs::exists(dir / "timeseries.csv"));
  EXPECT_FALSE(fs::exists(dir / "timeseries.csv.tmp"));
  const std::vector<std::string> lines = Lines(dir / "timeseries.csv");
  EXPECT_EQ(static_cast<long long>(lines.size()), rows + 1);
  ASSERT_GE(lines.size(), 2u);
  // the last row is the failing step, at the time the summary reports
  EXPECT_NEAR(std::stod(Cells(lines.back())[0]), s.simulated_time_s, 1e-9);
  EXPECT_TRUE(std::isfinite(s.final_speed_mps) || s.step_count <= 1);
}

TEST(CsvWriterTest, AnUnwritableDirectoryThrows) {
  CsvWriter csv("/nonexistent_dir_for_omnisteer/timeseries.csv");
  const sim::ScenarioSpec spec = sim::ReadScenarioYaml("duration: 0.01\n", "s.yaml", ".");
  EXPECT_THROW((void)sim::RunScenario(spec, {}, &csv), std::runtime_error);
}

}  // namespace
}  // namespace omnisteer::io
