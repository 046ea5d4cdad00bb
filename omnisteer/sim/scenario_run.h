#pragma once
/// @file
/// The run loop of an open-loop scenario: a plain fixed-step loop in integer ticks of the plant
/// period.
///
/// Per tick k (t = k·plant_step):
///   rig    = StepOpenLoop(rig_params, t, state)          // torques held over the step
///   k = 0: recorder->Record(0, OutputAtState(…, state), rig)  // the initial state at t = 0
///   output = plant::Step(vehicle, road, rig.input, dt, &state)
///   metrics.Accumulate(output, rig demands, t + dt)      // every step, never decimated (metrics.h)
///   every output_step/plant_step ticks (and at the last tick): recorder->Record(t + dt, …)
/// So the time series starts at t = 0 with the initial state and a run of duration T at output
/// step h has T/h + 1 rows. The summary is accumulated over the steps' outputs (t = dt … T),
/// not over the rows: the first row counts in none of its figures.
/// The run ends when the duration is reached (`kCompleted`), when the plant reports a
/// non-finite state (`kNonFinite`: that step is recorded too, so the time series ends with it),
/// or when the wall-clock limit is exceeded (`kWallTimeLimit`, checked every 1000 ticks).
/// Nothing is allocated inside the loop (the recorder may buffer).

#include <memory>

#include "omnisteer/plant/road/road.h"
#include "omnisteer/plant/vehicle_model.h"
#include "omnisteer/sim/open_loop.h"
#include "omnisteer/sim/scenario_file.h"
#include "omnisteer/sim/metrics.h"
#include "omnisteer/sim/summary.h"

namespace omnisteer::sim {

/// Receives the decimated samples of a run (the CSV writer in omnisteer/io implements it).
class Recorder {
 public:
  virtual ~Recorder() = default;
  /// Called before the first sample with the vehicle of the run.
  virtual void Begin(const plant::VehicleParams& vehicle) = 0;
  /// One sample at time `t` [s]: the initial state at t = 0 (plant::OutputAtState), then the
  /// end of a plant step.
  virtual void Record(double t, const plant::VehicleOutput& output,
                      const OpenLoopOutput& rig_output) = 0;
  /// Called once after the last sample (also after a non-finite step).
  virtual void End() = 0;
};

/// Options of a run that are not part of the scenario.
struct RunOptions {
  double wall_time_limit = 0.0;  ///< [s]; 0: none
  MetricsParams metrics;         ///< plant_step is taken from the scenario
};

/// Everything a run needs, built once from the spec (allocates; the loop does not).
struct ScenarioSetup {
  ScenarioSpec spec;
  plant::VehicleParams vehicle;  ///< with the steering layout applied (rear locked, …)
  std::unique_ptr<plant::Road> road;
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
