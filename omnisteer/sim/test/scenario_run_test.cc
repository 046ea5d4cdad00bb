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
  void Begin(const plant::VehicleParams& vehicle, RunKind run_kind) override {
    wheels = vehicle.wheels.size();
    kind = run_kind;
  }
  void Record(const RunSample& s) override {
    if (rows == 0) {
      first_t = s.t;
      first = *s.plant;
    }
    rigged = rigged && s.rig != nullptr && s.controller == nullptr;
    last_t = s.t;
    ++rows;
  }
  void End() override { ended = true; }
  std::size_t wheels = 0;
  RunKind kind = RunKind::kClosedLoop;
  bool rigged = true;  // every sample with the rig's output, none with a controller's
  int rows = 0;
  double first_t = -1.0;
  double last_t = -1.0;
  plant::VehicleOutput first;
  bool ended = false;
};

TEST(ScenarioRunTest, StandingStillCompletesWithStaticLoadsAndDecimatedOutput) {
  const ScenarioSpec spec = Spec("duration: 1\noutput_step: 0.01\n");
  CountingRecorder rec;
  const RunSummary s = RunScenario(spec, {}, &rec);
  EXPECT_EQ(s.termination, Termination::kCompleted);
  EXPECT_EQ(s.step_count, 1000);
  EXPECT_DOUBLE_EQ(s.simulated_time_s, 1.0);
  // t = 0 (the initial state), then every 10 ms up to 1 s
  EXPECT_EQ(rec.rows, 101);
  EXPECT_EQ(rec.first_t, 0.0);
  EXPECT_DOUBLE_EQ(rec.last_t, 1.0);
  EXPECT_TRUE(rec.ended);
  EXPECT_EQ(rec.wheels, 4u);
  EXPECT_EQ(rec.kind, RunKind::kOpenLoop);
  EXPECT_TRUE(rec.rigged);
  // at rest the loads stay near m·g/4 and nothing moves
  EXPECT_NEAR(s.min_wheel_load_n, 296.09 * kGravity / 4.0, 25.0);
  EXPECT_EQ(s.wheel_lift_time_s, 0.0);
  EXPECT_LT(s.max_speed_mps, 1e-3);
  EXPECT_GT(s.real_time_factor, 0.0);
}

TEST(ScenarioRunTest, TheFirstRowIsTheInitialStateAtTimeZero) {
  const ScenarioSpec spec = Spec(
      "duration: 0.5\noutput_step: 0.1\ninitial: {x: 3, y: -2, yaw_deg: 30, speed_kmh: 36}\n"
      "inputs: {drive: {type: speed_servo, speed_kmh: 36}}\n");
  const ScenarioSetup setup = MakeScenarioSetup(spec);
  CountingRecorder rec;
  const RunSummary s = RunScenario(setup, {}, &rec);
  EXPECT_EQ(rec.rows, 6);  // 0, 0.1, …, 0.5: duration/output_step + 1
  EXPECT_EQ(rec.first_t, 0.0);
  // the scenario's initial conditions, exactly
  EXPECT_EQ(rec.first.pose.x, 3.0);
  EXPECT_EQ(rec.first.pose.y, -2.0);
  EXPECT_NEAR(rec.first.pose.theta, DegToRad(30.0), 1e-15);
  // the velocity of the initial state (10 m/s along the body x-axis of the settled body)
  EXPECT_EQ(rec.first.twist_B.vx, setup.initial_state.velocity_B.x());
  EXPECT_NEAR(rec.first.speed, 10.0, 1e-6);
  EXPECT_NEAR(rec.first.twist_B.vx, 10.0, 1e-6);
  EXPECT_EQ(rec.first.twist_B.omega, 0.0);
  EXPECT_EQ(rec.first.z, setup.initial_state.position_W.z());
  // settled: the loads carry the weight (m·g within the vertical damping of the first step)
  double load = 0.0;
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(rec.first.wheels[i].spin_rate, setup.initial_state.wheels[i].spin_rate);
    load += rec.first.wheels[i].fz;
  }
  EXPECT_NEAR(load, setup.vehicle.params().mass * kGravity,
              1e-3 * setup.vehicle.params().mass * kGravity);
  EXPECT_EQ(rec.first.wheels_lifted, 0);
  // the row is not a step: the summary still counts 500 steps from t = 1 ms
  EXPECT_EQ(s.step_count, 500);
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
