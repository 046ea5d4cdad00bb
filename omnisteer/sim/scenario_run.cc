#include "omnisteer/sim/scenario_run.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <span>

#include "omnisteer/core/diagnostics.h"

namespace omnisteer::sim {

namespace {

// The rig of open_loop.h as the driver of the run loop (run_loop.h)
class OpenLoopDriver {
 public:
  static constexpr RunKind kKind = RunKind::kOpenLoop;
  static constexpr EndTime kEndTime = EndTime::kTicksTimesStep;

  explicit OpenLoopDriver(const ScenarioSetup& setup) noexcept
      : setup_(setup),
        wheel_count_(std::min(setup.vehicle.wheel_count(),
                              static_cast<std::size_t>(std::max(setup.rig.wheel_count, 0)))) {
    for (std::size_t i = 0; i < wheel_count_; ++i) demands_[i].steered = setup.rig.wheels[i].steered;
  }

  const plant::VehicleInput& Command(long long /*tick*/, double t, const plant::VehicleState& state,
                                     const plant::VehicleOutput& /*output*/) noexcept {
    StepOpenLoop(setup_.rig, t, state, setup_.spec.plant_step, &rig_state_, &rig_);
    for (std::size_t i = 0; i < wheel_count_; ++i) {
      demands_[i].steer_target = rig_.wheels[i].steer_target;
      demands_[i].steer_torque_demand = rig_.wheels[i].steer_torque_demand;
      demands_[i].steer_saturated = rig_.wheels[i].steer_saturated;
    }
    return rig_.input;
  }
  const plant::VehicleInput& Plant(double /*t*/, const plant::VehicleInput& input) const noexcept {
    return input;
  }
  std::span<const WheelDemand> Demands() const noexcept {
    return {demands_.data(), wheel_count_};
  }
  bool AfterStep(const plant::VehicleOutput& /*output*/, double /*t_end*/,
                 Termination* /*termination*/, std::string* /*detail*/) const noexcept {
    return false;
  }
  void Describe(double /*t*/, RunSample* sample) const noexcept { sample->rig = &rig_; }
  Termination AtDuration(std::string* /*detail*/) const noexcept { return Termination::kCompleted; }

 private:
  const ScenarioSetup& setup_;
  std::size_t wheel_count_;
  OpenLoopState rig_state_;
  OpenLoopOutput rig_;
  std::array<WheelDemand, kMaxVehicleWheels> demands_{};
};

}  // namespace

ScenarioSetup MakeScenarioSetup(const ScenarioSpec& spec) {
  ScenarioSetup setup;
  setup.spec = spec;
  plant::VehicleParams vehicle = spec.vehicle;
  ApplySteerLayout(spec.inputs, &vehicle);
  {
    std::vector<Problem> problems;
    for (const std::string& m : plant::ValidateVehicleParams(vehicle)) {
      problems.push_back(Problem{spec.file, 0, 0, "", m});
    }
    for (const std::string& m : ValidateOpenLoopSpec(spec.inputs, vehicle)) {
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
  // the model of the final parameters
  setup.vehicle = plant::VehicleModel(std::move(vehicle));
  setup.road = std::make_shared<const plant::Road>(spec.road);
  setup.rig = MakeOpenLoopParams(spec.inputs, setup.vehicle);
  std::array<double, kMaxVehicleWheels> angles{};
  SteerTargets(setup.rig, 0.0, angles.data(), nullptr, nullptr);
  const std::span<const double> steer(angles.data(), setup.vehicle.wheel_count());
  setup.initial_state = plant::InitialState(setup.vehicle, *setup.road,
                                            Pose2{spec.initial.x, spec.initial.y, spec.initial.yaw},
                                            spec.initial.speed, steer);
  // the steered wheels start on their profiles: at the target rate too (a sine starts moving)
  std::array<double, kMaxVehicleWheels> rates{};
  SteerTargets(setup.rig, 0.0, nullptr, rates.data(), nullptr);
  for (std::size_t i = 0; i < setup.vehicle.wheel_count() && i < kMaxVehicleWheels; ++i) {
    if (setup.rig.wheels[i].steered) setup.initial_state.wheels[i].steer_rate = rates[i];
  }
  setup.tick_count = std::llround(spec.duration / spec.plant_step);
  setup.output_every = std::max(1LL, std::llround(spec.output_step / spec.plant_step));
  return setup;
}

RunSummary RunScenario(const ScenarioSetup& setup, const RunOptions& options, Recorder* recorder) {
  const double dt = setup.spec.plant_step;
  MetricsParams mp = options.metrics;
  mp.plant_step = dt;
  RunMetrics metrics(mp, setup.vehicle.params());
  OpenLoopDriver driver(setup);
  LoopSetup loop;
  loop.vehicle = &setup.vehicle;
  loop.road = setup.road.get();
  loop.initial_state = &setup.initial_state;
  loop.plant_step = dt;
  loop.tick_count = setup.tick_count;
  loop.output_every = setup.output_every;
  loop.wall_time_limit = options.wall_time_limit;
  const LoopEnd end = RunLoop(loop, driver, metrics, recorder);

  // the end values (final speed, pose) are those of the last finite step
  RunSummary summary = metrics.Report();
  summary.scenario = setup.spec.name;
  summary.termination = end.termination;
  summary.termination_detail = end.detail;
  summary.step_count = end.ticks;
  summary.plant_warnings = end.state.warnings;
  summary.simulated_time_s = static_cast<double>(end.ticks) * dt;
  summary.wall_time_s = end.wall_time_s;
  summary.real_time_factor = end.wall_time_s > 0.0 ? summary.simulated_time_s / end.wall_time_s : 0.0;
  return summary;
}

RunSummary RunScenario(const ScenarioSpec& spec, const RunOptions& options, Recorder* recorder) {
  const ScenarioSetup setup = MakeScenarioSetup(spec);
  return RunScenario(setup, options, recorder);
}

}  // namespace omnisteer::sim
