#include "omnisteer/sim/closed_loop_run.h"

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/trajectory/reference_builder.h"

namespace omnisteer::sim {

FeasibilityOptions ScenarioLimits(const ScenarioSpec& spec, const plant::VehicleModel& vehicle,
                                  std::shared_ptr<const plant::Road> road) {
  FeasibilityOptions options;
  if (spec.closed_loop) {
    options.lateral_acceleration_limit =
        spec.closed_loop->trajectory.lateral_acceleration_limit_g * kGravity;
  }
  options.layout = VehicleLayout(spec.vehicle, options.layout);
  options.vehicle = VehicleLimitsOf(vehicle, std::move(road));
  return options;
}

ReferenceTable BuildScenarioReference(const ScenarioSpec& spec,
                                      const plant::VehicleModel& vehicle,
                                      std::shared_ptr<const plant::Road> road,
                                      SpeedProfile* profile) {
  if (!spec.closed_loop) throw InputError("trajectory", "the scenario has no trajectory section");
  TrajectorySpec trajectory = spec.closed_loop->trajectory;
  trajectory.time_step = spec.closed_loop->controller.period;
  if (trajectory.file.empty()) trajectory.file = spec.file;
  if (trajectory.speed_profile == SpeedProfileKind::kGiven) return BuildReference(trajectory);
  SpeedProfileOptions options;
  options.limits = ScenarioLimits(spec, vehicle, std::move(road));
  // the motion controller brakes with the drive motors; the friction brakes only hold the
  // vehicle at a stop (motion_controller.h)
  options.limits.vehicle.brake_torque = 0.0;
  options.reserve = trajectory.speed_profile_reserve;
  SpeedProfile fastest = FastestSpeedProfile(trajectory, options);
  ReferenceTable table = BuildReference(trajectory, fastest);
  if (profile != nullptr) *profile = std::move(fastest);
  return table;
}

FeasibilityReport CheckScenarioFeasibility(const ScenarioSpec& spec, const ClosedLoopSetup& setup) {
  return CheckFeasibility(setup.spec.table, ScenarioLimits(spec, setup.vehicle, setup.road));
}

ClosedLoopSetup MakeClosedLoopScenario(const ScenarioSpec& spec) {
  if (!spec.closed_loop) throw InputError("trajectory", "the scenario has no trajectory section");
  const ClosedLoopScenarioSpec& cl = *spec.closed_loop;
  const plant::VehicleModel vehicle(spec.vehicle);
  auto road = std::make_shared<const plant::Road>(spec.road);
  ClosedLoopSpec loop;
  loop.command = cl.command;
  if (!cl.command) loop.table = BuildScenarioReference(spec, vehicle, road, &loop.speed_profile);
  loop.controller = cl.controller;
  loop.sensors = cl.sensors;
  loop.goal_tolerance = cl.goal_tolerance;
  loop.track = cl.track;
  loop.faults = cl.faults;
  const plant::VehicleState initial =
      spec.has_initial
          ? plant::InitialState(vehicle, *road,
                                Pose2{spec.initial.x, spec.initial.y, spec.initial.yaw},
                                spec.initial.speed)
      : cl.command ? plant::InitialState(vehicle, *road, Pose2{0.0, 0.0, 0.0}, 0.0)
                   : InitialStateOnTable(vehicle, *road, loop.table);
  const double period = cl.controller.period;
  return MakeClosedLoopSetup(spec.name, vehicle, road, initial, std::move(loop), spec.duration,
                             spec.plant_step, period, spec.output_step);
}

}  // namespace omnisteer::sim
