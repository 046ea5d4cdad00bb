#pragma once
/// @file
/// The summary of a closed-loop run: as JSON (`DIR/summary.json`, the fields of json_summary.h
/// and those of the closed loop) and as a table for the terminal. Its time series is written by
/// the one time-series writer of every run, csv_writer.h (RunKind::kClosedLoop).

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "omnisteer/sim/closed_loop.h"
#include "omnisteer/sim/scenario_file.h"

namespace omnisteer::io {

/// The summary as JSON: the open-loop fields of json_summary.h plus `termination` (closed-loop
/// names), the tracking metrics, `cones_hit` (null without a cone track) and `monitor_events`
/// (a list of {time_s, monitor, wheel, value, severity}).
[[nodiscard]] nlohmann::json ClosedLoopSummaryToJson(const sim::ClosedLoopSummary& summary,
                                                     const sim::ScenarioSpec& spec,
                                                     const plant::VehicleParams& vehicle);

/// Where a monitor event happened, for a message: "wheel fl" (its index when the wheel has no
/// name or is not one of `vehicle`'s), "vehicle" for a vehicle-level monitor (wheel −1).
[[nodiscard]] std::string MonitorEventPlace(const motion_control::MonitorEvent& event,
                                            const plant::VehicleParams& vehicle);

/// A short table for the terminal; each monitor event with its place (MonitorEventPlace).
[[nodiscard]] std::string FormatClosedLoopSummary(const sim::ClosedLoopSummary& summary,
                                                  const plant::VehicleParams& vehicle);

}  // namespace omnisteer::io
