#include "omnisteer/sim/scenario_run.h"

#include <gtest/gtest.h>

#include <cmath>

#include "omnisteer/core/units.h"

namespace omnisteer::sim {
namespace {

ScenarioSpec Spec(const std::string& text) { return ReadScenarioYaml(text, "s.yaml", "."); }

// counts what the loop hands a recorder
class CountingRecorder final : public Recorder {
 public:
  void Begin(const plant::VehicleParams& vehicle) override { wheels = vehicle.wheels.size(); }
  void Record(double t, const plant::VehicleOutput&, const OpenLoopOutput&) override {
    last_t = t;
    ++rows;
  }
  void End() override { ended = true; }
  std::size_t wheels = 0;
  int rows = 0;
  double last_t = -1.0;
  bool ended = false;
};

TEST(ScenarioRunTest, StandingStillCompletesWithStaticLoadsAndDecimatedOutput) {
  const ScenarioSpec spec = Spec("duration: 1\noutput_step: 0.01\n");
  CountingRecorder rec;
  const RunSummary s = RunScenario(spec, {}, &rec);
  EXPECT_EQ(s.termination, Termination::kCompleted);
  EXPECT_EQ(s.step_count, 1000);
  EXPECT_DOUBLE_EQ(s.simulated_time_s, 1.0);
  EXPECT_EQ(rec.rows, 100);
  EXPECT_DOUBLE_EQ(rec.last_t, 1.0);
  EXPECT_TRUE(rec.ended);
  EXPECT_EQ(rec.wheels, 4u);
  // at rest the loads stay near m·g/4 and nothing moves
  EXPECT_NEAR(s.min_wheel_load_n, 296.09 * kGravity / 4.0, 25.0);
  EXPECT_EQ(s.wheel_lift_time_s, 0.0);
  EXPECT_LT(s.max_speed_mps, 1e-3);
  EXPECT_GT(s.real_time_factor, 0.0);
}

TEST(ScenarioRunTest, SameSpecGivesTheSameSummary) {
  const ScenarioSpec spec = Spec(
      "duration: 2\nroad: {type: iso8608, class: C}\ninitial: {speed_kmh: 30}\n"
      "inputs: {drive: {type: speed_servo, speed_kmh: 30}}\n");
  const RunSummary a = RunScenario(spec);
  const RunSummary b = RunScenario(spec);
  EXPECT_EQ(a.min_wheel_load_n, b.min_wheel_load_n);
  EXPECT_EQ(a.max_lateral_acceleration_g, b.max_lateral_acceleration_g);
  EXPECT_EQ(a.distance_m, b.distance_m);
}

TEST(ScenarioRunTest, TheSpeedServoHoldsTheSpeedAndTheDistanceIsItsIntegral) {
  const ScenarioSpec spec = Spec(
      "duration: 4\ninitial: {speed_kmh: 36}\ninputs: {drive: {type: speed_servo, speed_kmh: 36}}\n");
  const RunSummary s = RunScenario(spec);
  EXPECT_NEAR(s.final_speed_mps, 10.0, 0.05);
  EXPECT_NEAR(s.distance_m, 40.0, 0.2);
  EXPECT_NEAR(s.final_x_m, 40.0, 0.2);
  EXPECT_NEAR(s.final_y_m, 0.0, 1e-6);
}

TEST(ScenarioRunTest, AWallClockLimitEndsTheRun) {
  const ScenarioSpec spec = Spec("duration: 1000\n");
  RunOptions options;
  options.wall_time_limit = 1e-9;
  const RunSummary s = RunScenario(spec, options);
  EXPECT_EQ(s.termination, Termination::kWallTimeLimit);
  EXPECT_EQ(s.step_count, 1000);
  EXPECT_NE(s.termination_detail.find("wall-clock"), std::string::npos);
}

}  // namespace
}  // namespace omnisteer::sim
