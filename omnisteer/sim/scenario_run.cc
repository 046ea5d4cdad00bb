#include "omnisteer/sim/scenario_run.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <span>

#include "omnisteer/core/diagnostics.h"

namespace omnisteer::sim {

namespace {

// which value of the state went non-finite first (for the summary)
std::string NonFiniteDetail(const plant::VehicleState& s, int wheel_count, double t) {
  auto bad = [](double v) { return !std::isfinite(v); };
  std::string what = "state";
  if (bad(s.position_W.x()) || bad(s.position_W.y()) || bad(s.position_W.z())) {
    what = "chassis position";
  } else if (bad(s.velocity_B.norm())) {
    what = "chassis velocity";
  } else if (bad(s.angular_velocity_B.norm()) || bad(s.orientation_WB.norm())) {
    what = "chassis rotation";
  } else {
    for (int i = 0; i < wheel_count; ++i) {
      const plant::WheelState& w = s.wheels[i];
      if (bad(w.steer_angle) || bad(w.steer_rate)) {
        what = fmt::format("steering of wheel {}", i);
        break;
      }
      if (bad(w.spin_rate)) {
        what = fmt::format("spin rate of wheel {}", i);
        break;
      }
      if (bad(w.slip.kappa) || bad(w.slip.tan_alpha) || bad(w.bore_angle)) {
        what = fmt::format("tyre state of wheel {}", i);
        break;
      }
    }
  }
  return fmt::format("{} non-finite at t = {:.4f} s", what, t);
}

}  // namespace

ScenarioSetup MakeScenarioSetup(const ScenarioSpec& spec) {
  ScenarioSetup setup;
  setup.spec = spec;
  setup.vehicle = spec.vehicle;
  ApplySteerLayout(spec.inputs, &setup.vehicle);
  {
    std::vector<Problem> problems;
    for (const std::string& m : plant::ValidateVehicleParams(setup.vehicle)) {
      problems.push_back(Problem{spec.file, 0, 0, "", m});
    }
    for (const std::string& m : ValidateOpenLoopSpec(spec.inputs, setup.vehicle)) {
      problems.push_back(Problem{spec.file, 0, 0, "", m});
    }
    const double ratio = spec.output_step / spec.plant_step;
    if (!(spec.plant_step > 0.0) || !(spec.duration > 0.0) || !(ratio >= 1.0 - 1e-9)) {
      problems.push_back(Problem{spec.file, 0, 0, "",
                                 "duration and plant_step must be > 0 and output_step >= "
                                 "plant_step"});
    }
    if (!problems.empty()) throw InputError(std::move(problems));
  }
  // the derived constants for the final parameters
  setup.vehicle = plant::MakeVehicleParams(std::move(setup.vehicle));
  setup.road = std::make_unique<plant::Road>(spec.road);
  setup.rig = MakeOpenLoopParams(spec.inputs, setup.vehicle);
  std::array<double, kMaxVehicleWheels> angles{};
  SteerTargets(setup.rig, 0.0, angles.data(), nullptr, nullptr);
  const std::span<const double> steer(angles.data(), setup.vehicle.wheels.size());
  setup.initial_state = plant::InitialState(setup.vehicle, *setup.road,
                                            Pose2{spec.initial.x, spec.initial.y, spec.initial.yaw},
                                            spec.initial.speed, steer);
  // the steered wheels start on their profiles: at the target rate too (a sine starts moving)
  std::array<double, kMaxVehicleWheels> rates{};
  SteerTargets(setup.rig, 0.0, nullptr, rates.data(), nullptr);
  for (std::size_t i = 0; i < setup.vehicle.wheels.size() && i < kMaxVehicleWheels; ++i) {
    if (setup.rig.wheels[i].steered) setup.initial_state.wheels[i].steer_rate = rates[i];
  }
  setup.tick_count = std::llround(spec.duration / spec.plant_step);
  setup.output_every = std::max(1LL, std::llround(spec.output_step / spec.plant_step));
  return setup;
}

RunSummary RunScenario(const ScenarioSetup& setup, const RunOptions& options, Recorder* recorder) {
  using Clock = std::chrono::steady_clock;
  const plant::VehicleParams& vehicle = setup.vehicle;
  const plant::Road& road = *setup.road;
  const double dt = setup.spec.plant_step;
  MetricsParams mp = options.metrics;
  mp.plant_step = dt;

  plant::VehicleState state = setup.initial_state;
  OpenLoopState rig_state;
  RunMetrics metrics(mp, vehicle);
  // what the rig asks of each wheel's steering, for the metrics
  const std::size_t wheel_count =
      std::min(vehicle.wheels.size(), static_cast<std::size_t>(setup.rig.wheel_count));
  std::array<WheelDemand, kMaxVehicleWheels> demands{};
  for (std::size_t i = 0; i < wheel_count; ++i) demands[i].steered = setup.rig.wheels[i].steered;
  Termination termination = Termination::kCompleted;
  std::string detail;

  if (recorder != nullptr) recorder->Begin(vehicle);
  const Clock::time_point start = Clock::now();
  long long tick = 0;
  plant::VehicleOutput output;  // one output, overwritten by every step
  for (; tick < setup.tick_count; ++tick) {
    const double t = static_cast<double>(tick) * dt;
    const OpenLoopOutput rig = StepOpenLoop(setup.rig, t, state, dt, &rig_state);
    if (tick == 0 && recorder != nullptr) {
      // the first row: the initial state at t = 0, with the targets held over the first step
      recorder->Record(0.0, plant::OutputAtState(vehicle, road, rig.input, dt, state), rig);
    }
    plant::Step(vehicle, road, rig.input, dt, &state, &output, plant::Energies::kSkipped);
    const double t_end = static_cast<double>(tick + 1) * dt;
    if (!output.finite) {
      // keep the failing step in the time series, then stop
      if (recorder != nullptr) recorder->Record(t_end, output, rig);
      termination = Termination::kNonFinite;
      detail = NonFiniteDetail(state, static_cast<int>(vehicle.wheels.size()), t_end);
      ++tick;
      break;
    }
    for (std::size_t i = 0; i < wheel_count; ++i) {
      demands[i].steer_target = rig.wheels[i].steer_target;
      demands[i].steer_torque_demand = rig.wheels[i].steer_torque_demand;
      demands[i].steer_saturated = rig.wheels[i].steer_saturated;
    }
    metrics.Accumulate(output, std::span<const WheelDemand>(demands.data(), wheel_count), t_end);
    if (recorder != nullptr &&
        ((tick + 1) % setup.output_every == 0 || tick + 1 == setup.tick_count)) {
      recorder->Record(t_end, output, rig);
    }
    if (options.wall_time_limit > 0.0 && (tick + 1) % 1000 == 0 &&
        std::chrono::duration<double>(Clock::now() - start).count() > options.wall_time_limit) {
      termination = Termination::kWallTimeLimit;
      detail = fmt::format("wall-clock limit of {} s reached at t = {:.3f} s",
                           options.wall_time_limit, t_end);
      ++tick;
      break;
    }
  }
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  if (recorder != nullptr) recorder->End();

  RunSummary summary = metrics.Report();
  summary.scenario = setup.spec.name;
  summary.termination = termination;
  summary.termination_detail = detail;
  summary.step_count = tick;
  summary.simulated_time_s = static_cast<double>(tick) * dt;
  summary.wall_time_s = wall;
  summary.real_time_factor = wall > 0.0 ? summary.simulated_time_s / wall : 0.0;
  // the end values (final speed, pose) are those of the last finite step
  return summary;
}

RunSummary RunScenario(const ScenarioSpec& spec, const RunOptions& options, Recorder* recorder) {
  const ScenarioSetup setup = MakeScenarioSetup(spec);
  return RunScenario(setup, options, recorder);
}

}  // namespace omnisteer::sim
