#pragma once
/// @file
/// An open-loop scenario: its setup (vehicle with the steering layout, road, rig, initial state)
/// and its run, the run loop of run_loop.h with the rig of open_loop.h as the driver.
///
/// The driver, per tick k (t = k·plant_step, end of the step at (k + 1)·plant_step):
///   rig = StepOpenLoop(rig_params, t, state)   // torques held over the step
/// and the metrics see, per steered wheel (OpenLoopWheelParams::steered), the rig's steering
/// target, torque demand and saturation. The rig never ends a run: it ends `kCompleted` at the
/// duration, `kNonFinite` or `kWallTimeLimit` (the loop's). The recorder receives samples with
/// `RunSample::rig` set (RunKind::kOpenLoop).

#include <memory>

#include "omnisteer/plant/road/road.h"
#include "omnisteer/plant/vehicle_model.h"
#include "omnisteer/sim/metrics.h"
#include "omnisteer/sim/open_loop.h"
#include "omnisteer/sim/run_loop.h"
#include "omnisteer/sim/scenario_file.h"
#include "omnisteer/sim/summary.h"

namespace omnisteer::sim {

/// Options of a run that are not part of the scenario.
struct RunOptions {
  double wall_time_limit = 0.0;  ///< [s]; 0: none
  MetricsParams metrics;         ///< plant_step is taken from the scenario
};

/// Everything a run needs, built once from the spec (allocates; the loop does not).
struct ScenarioSetup {
  ScenarioSpec spec;
  plant::VehicleModel vehicle;  ///< with the steering layout applied (rear locked, …)
  std::shared_ptr<const plant::Road> road;
  OpenLoopParams rig;
  plant::VehicleState initial_state;
  long long tick_count = 0;      ///< round(duration/plant_step)
  long long output_every = 1;    ///< ticks between recorded samples
};

/// Builds the vehicle, road, rig and initial state; throws InputError on invalid input.
[[nodiscard]] ScenarioSetup MakeScenarioSetup(const ScenarioSpec& spec);

/// Runs the scenario to its end; `recorder` may be null.
[[nodiscard]] RunSummary RunScenario(const ScenarioSetup& setup, const RunOptions& options,
                                     Recorder* recorder);

/// `MakeScenarioSetup` then `RunScenario`.
[[nodiscard]] RunSummary RunScenario(const ScenarioSpec& spec, const RunOptions& options = {},
                                     Recorder* recorder = nullptr);

}  // namespace omnisteer::sim
