// Contract: the tick of the closed loop allocates nothing, with faults injected or without. The
// global operator new of this test program is counted (allocation_counter.h): a run's
// allocations (the setup's copies, the summary) must not grow with its number of ticks.

#include <gtest/gtest.h>

#include <string>

#include "omnisteer/core/test/allocation_counter.h"
#include "omnisteer/sim/closed_loop_run.h"
#include "omnisteer/sim/scenario_file.h"

namespace omnisteer::sim {
namespace {

// the allocations of a run of `ticks` plant steps
long AllocationsOfARun(const std::string& faults, long long ticks) {
  const ScenarioSpec spec = ReadScenarioYaml(
      "duration: 10\n"
      "trajectory: {generator: iso3888_2, speed_kmh: 30, start_speed_kmh: 30, mode: robot}\n"
      "sensors: {steer_angle: {noise_deg: 0.01}, delay_periods: 2}\n" +
          faults,
      "allocation.yaml", ".");
  ClosedLoopSetup setup = MakeClosedLoopScenario(spec);
  setup.tick_count = ticks;
  const omnisteer::test_support::AllocationCounter counter;
  const ClosedLoopSummary summary = RunClosedLoop(setup, nullptr);
  EXPECT_EQ(summary.run.step_count, ticks);
  return counter.count();
}

TEST(ClosedLoopAllocationTest, TheTickAllocatesNothingWithOrWithoutFaults) {
  // every fault type, on from 0.5 s to the end (the pose dropout for 3 s); the controller goes
  // on tracking after its faults (stop_on_fault: false), so that both runs end at their ticks
  const std::string faults =
      "controller: {monitors: {stop_on_fault: false}}\n"
      "faults:\n"
      "  - {type: steering_motor_blocked, wheel: 0, at_s: 0.5}\n"
      "  - {type: steering_motor_lost, wheel: 1, at_s: 0.5}\n"
      "  - {type: drive_motor_lost, wheel: 2, at_s: 0.5}\n"
      "  - {type: wheel_speed_sensor_frozen, wheel: 3, at_s: 0.5}\n"
      "  - {type: steering_angle_sensor_frozen, wheel: 3, at_s: 0.5}\n"
      "  - {type: pose_dropout, at_s: 0.5, duration_s: 3}\n"
      "  - {type: mu_drop, at_s: 0.5, value: 0.5}\n";
  for (const std::string& f : {std::string(), faults}) {
    SCOPED_TRACE(f.empty() ? "without faults" : "with faults");
    const long short_run = AllocationsOfARun(f, 1000);
    const long long_run = AllocationsOfARun(f, 4000);
    EXPECT_EQ(long_run, short_run);
  }
}

}  // namespace
}  // namespace omnisteer::sim
