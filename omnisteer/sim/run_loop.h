#pragma once
/// @file
/// The run loop: one fixed-step loop in integer ticks of the plant period for every run, open
/// loop (the design studies' rig, scenario_run.h) or closed loop (the motion controller,
/// closed_loop.h). What differs between them is the driver, a template parameter: the loop calls
/// it directly (no virtual call per plant step), and nothing in a tick allocates.
///
/// recorder->Begin(vehicle, Driver::kKind), then per tick k (t = k·plant_step, t_end the time at the end of the step, Driver::kEndTime):
///   input  = driver.Command(k, t, state, output)   // held over the step; `output` is the
///                                                   // plant at t (before the first step:
///                                                   // OutputOfState of the initial state)
///   k = 0: recorder->Record(t = 0, OutputAtState(…, input, state), driver's part)
///   plant  = driver.Plant(t, input)                // the input the plant steps (faults applied)
///                                                   // (fault injection changes them)
///   output = plant::Step(vehicle, road, plant, dt, &state)
///   non-finite output: record the step, end kNonFinite (the step is not in the metrics)
///   metrics.Accumulate(output, driver.Demands(), t_end)   // every step, never decimated
///   driver.AfterStep(output, t_end, &termination, &detail) // true: the driver ends the run
///   wall-clock limit (checked every 1000 ticks): end kWallTimeLimit
///   every output_every ticks, at the last tick and at the step that ends the run:
///     recorder->Record(t_end, output, driver's part)
/// After the last tick without an end: driver.AtDuration(&detail) says how the run ended.
/// So the time series starts at t = 0 with the initial state and a run of duration T at output
/// step h has T/h + 1 rows; the metrics cover the steps' outputs (t = dt … T), not the rows.
///
/// A driver (see docs/architecture.md, "The run loop") provides, allocation-free (and noexcept
/// where marked) except for the detail text AfterStep and AtDuration write when they end a run:
///   static constexpr RunKind kKind;     // the time series it records
///   static constexpr EndTime kEndTime;
///   const plant::VehicleInput& Command(long long tick, double t, const plant::VehicleState&,
///                                      const plant::VehicleOutput&) noexcept;
///   const plant::VehicleInput& Plant(double t, const plant::VehicleInput& input) noexcept;
///   std::span<const WheelDemand> Demands() const noexcept;
///   bool AfterStep(const plant::VehicleOutput&, double t_end, Termination*, std::string* detail);
///   void Describe(double t, RunSample* sample) const;  // the driver's part of a sample
///   Termination AtDuration(std::string* detail) const;

#include <chrono>
#include <span>
#include <string>

#include "omnisteer/motion_control/motion_controller.h"
#include "omnisteer/plant/road/road.h"
#include "omnisteer/plant/vehicle_model.h"
#include "omnisteer/sim/metrics.h"
#include "omnisteer/sim/open_loop.h"
#include "omnisteer/sim/summary.h"
#include "omnisteer/trajectory/reference_table.h"

namespace omnisteer::sim {

/// Which driver a run has (and so which time series it records).
enum class RunKind {
  kOpenLoop,    ///< the rig of open_loop.h (design studies)
  kClosedLoop,  ///< the motion controller (closed_loop.h)
};

/// One recorded sample of a run: the plant and the driver's part of it. With a commanded twist,
/// `reference` is the pose the command leads to when followed exactly from the initial pose
/// (integrated at the controller period), with v the commanded speed and β its direction in B.
struct RunSample {
  double t = 0.0;                               ///< [s]
  const plant::VehicleOutput* plant = nullptr;  ///< the plant at t
  /// open loop: the rig's output held over the step that ends at t (the first: starts); null in
  /// the closed loop
  const OpenLoopOutput* rig = nullptr;
  /// closed loop: the controller's command held over that step; null in the open loop
  const motion_control::MotionControllerOutput* controller = nullptr;
  ReferenceSample reference;       ///< closed loop: the reference at time t (W, SI)
  double cross_track_error = 0.0;  ///< closed loop: S_e of the true position [m]
};

/// Receives the decimated samples of a run (io/csv_writer.h writes them; the Python module
/// keeps them in memory). One virtual call per recorded sample, none per plant step.
class Recorder {
 public:
  virtual ~Recorder() = default;
  /// Called before the first sample with the vehicle and the kind of the run.
  virtual void Begin(const plant::VehicleParams& vehicle, RunKind kind) = 0;
  /// One sample: the initial state at t = 0 (plant::OutputAtState), then the end of a step.
  virtual void Record(const RunSample& sample) = 0;
  /// Called once after the last sample (also after a non-finite step).
  virtual void End() = 0;
};

/// How a driver's clock gives the time at the end of tick k (t = k·dt): the open loop's is
/// (k + 1)·dt, the closed loop's t + dt; the two differ in the last bit for some k, so each
/// keeps its own (its results stay those it always had).
enum class EndTime { kTicksTimesStep, kStartPlusStep };

/// The plant side of a run (what the loop needs besides the driver; referenced, not owned).
struct LoopSetup {
  const plant::VehicleModel* vehicle = nullptr;        ///< the vehicle
  const plant::Road* road = nullptr;                   ///< height and friction over W
  const plant::VehicleState* initial_state = nullptr;  ///< at t = 0
  double plant_step = 0.001;                           ///< dt [s] (> 0)
  long long tick_count = 0;                            ///< plant steps of the full duration
  long long output_every = 1;                          ///< ticks between recorded samples (≥ 1)
  double wall_time_limit = 0.0;                        ///< [s], 0: none
};

/// How the loop ended.
struct LoopEnd {
  Termination termination = Termination::kCompleted;  ///< the loop's or the driver's
  std::string detail;          ///< what ended the run, and when ("goal reached at t = …")
  long long ticks = 0;         ///< plant steps taken (the non-finite one included)
  double wall_time_s = 0.0;    ///< wall-clock time of the loop, the recorder's End() excluded [s]
  plant::VehicleState state;   ///< the plant state after the last step
  plant::VehicleOutput output;  ///< the last step's output (non-finite when the run ended so)
};

/// The plant output a sensor reads from `state` before the first step (the closed loop's first
/// measurement): pose, body twist, speed and the wheels' angles, rates and spin rates.
[[nodiscard]] plant::VehicleOutput OutputOfState(const plant::VehicleModel& vehicle,
                                                 const plant::VehicleState& state);

/// Which value of `state` is non-finite first, at time t [s] ("chassis velocity non-finite at
/// t = 1.2340 s").
[[nodiscard]] std::string NonFiniteDetail(const plant::VehicleState& state, int wheel_count,
                                          double t);

/// "wall-clock limit of L s reached at t = T s".
[[nodiscard]] std::string WallTimeDetail(double limit, double t);

/// Runs `driver` on the plant of `setup` to its end (see the file comment); `recorder` may be
/// null. Throws what the recorder throws.
template <class Driver>
[[nodiscard]] LoopEnd RunLoop(const LoopSetup& setup, Driver& driver, RunMetrics& metrics,
                              Recorder* recorder) {
  using Clock = std::chrono::steady_clock;
  const plant::VehicleModel& vehicle = *setup.vehicle;
  const plant::Road& road = *setup.road;
  const double dt = setup.plant_step;
  LoopEnd end;
  plant::VehicleState& state = end.state;
  plant::VehicleOutput& output = end.output;  // one output, overwritten by every step
  state = *setup.initial_state;
  output = OutputOfState(vehicle, state);
  bool ended = false;

  if (recorder != nullptr) recorder->Begin(vehicle.params(), Driver::kKind);
  const Clock::time_point start = Clock::now();
  long long tick = 0;
  for (; tick < setup.tick_count && !ended; ++tick) {
    const double t = static_cast<double>(tick) * dt;
    const plant::VehicleInput& input = driver.Command(tick, t, state, output);
    if (tick == 0 && recorder != nullptr) {
      // the first row: the initial state at t = 0, with the input held over the first step
      const plant::VehicleOutput initial = plant::OutputAtState(vehicle, road, input, dt, state);
      RunSample sample;
      sample.t = 0.0;
      sample.plant = &initial;
      driver.Describe(0.0, &sample);
      recorder->Record(sample);
    }
    const plant::VehicleInput& plant_input = driver.Plant(t, input);
    plant::Step(vehicle, road, plant_input, dt, &state, &output,
                plant::Energies::kSkipped);
    const double t_end = Driver::kEndTime == EndTime::kTicksTimesStep
                             ? static_cast<double>(tick + 1) * dt
                             : t + dt;
    if (!output.finite) {
      // keep the failing step in the time series, then stop
      end.termination = Termination::kNonFinite;
      end.detail = NonFiniteDetail(state, static_cast<int>(vehicle.wheel_count()), t_end);
      ended = true;
    } else {
      metrics.Accumulate(output, driver.Demands(), t_end);
      if (driver.AfterStep(output, t_end, &end.termination, &end.detail)) {
        ended = true;
      } else if (setup.wall_time_limit > 0.0 && (tick + 1) % 1000 == 0 &&
                 std::chrono::duration<double>(Clock::now() - start).count() >
                     setup.wall_time_limit) {
        end.termination = Termination::kWallTimeLimit;
        end.detail = WallTimeDetail(setup.wall_time_limit, t_end);
        ended = true;
      }
    }
    if (recorder != nullptr &&
        ((tick + 1) % setup.output_every == 0 || ended || tick + 1 == setup.tick_count)) {
      RunSample sample;
      sample.t = t_end;
      sample.plant = &output;
      driver.Describe(t_end, &sample);
      recorder->Record(sample);
    }
  }
  if (!ended) end.termination = driver.AtDuration(&end.detail);
  end.ticks = tick;
  end.wall_time_s = std::chrono::duration<double>(Clock::now() - start).count();
  if (recorder != nullptr) recorder->End();
  return end;
}

}  // namespace omnisteer::sim
