#pragma once
/// @file
/// From a closed-loop scenario (scenario_file.h with `trajectory:`) to a ready ClosedLoopSetup:
/// the vehicle with its derived constants, the road, the reference table (BuildReference with
/// the intermediate-point step Δt_step = the controller period, eq. 4.8), the initial state (the
/// scenario's `initial:` or the first point of the trajectory) and the compiled controller.

#include "omnisteer/sim/closed_loop.h"
#include "omnisteer/sim/scenario_file.h"
#include "omnisteer/trajectory/feasibility.h"

namespace omnisteer::sim {

/// Builds the setup of a closed-loop scenario; throws InputError on bad input (also when
/// `spec.closed_loop` is empty).
[[nodiscard]] ClosedLoopSetup MakeClosedLoopScenario(const ScenarioSpec& spec);

/// The feasibility report of a closed-loop scenario's reference for its vehicle (wheel positions,
/// stops, the trajectory's lateral-acceleration limit; mass, motors, brakes, tyre and the road's
/// friction through VehicleLimitsOf), from the vehicle, road and reference `setup` was made with
/// (MakeClosedLoopScenario of `spec`), so nothing is built twice.
[[nodiscard]] FeasibilityReport CheckScenarioFeasibility(const ScenarioSpec& spec,
                                                         const ClosedLoopSetup& setup);

/// The limits of a closed-loop scenario's vehicle for the feasibility report and the fastest
/// speed profile: its wheel positions and stops, the trajectory's lateral-acceleration limit,
/// its mass, motors, brakes, tyre and the road's friction (VehicleLimitsOf).
[[nodiscard]] FeasibilityOptions ScenarioLimits(const ScenarioSpec& spec,
                                                const plant::VehicleModel& vehicle,
                                                std::shared_ptr<const plant::Road> road);

/// The reference table of a closed-loop scenario (throws InputError): with the given speeds, or
/// with `trajectory.speed_profile: fastest` the fastest profile of the scenario's vehicle on its
/// road (FastestSpeedProfile), returned in `profile` when not null.
[[nodiscard]] ReferenceTable BuildScenarioReference(const ScenarioSpec& spec,
                                                    const plant::VehicleModel& vehicle,
                                                    std::shared_ptr<const plant::Road> road,
                                                    SpeedProfile* profile = nullptr);

}  // namespace omnisteer::sim
