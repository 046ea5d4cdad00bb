#include "omnisteer/io/closed_loop_output.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "omnisteer/io/json_summary.h"

namespace omnisteer::io {

nlohmann::json ClosedLoopSummaryToJson(const sim::ClosedLoopSummary& s,
                                       const sim::ScenarioSpec& spec,
                                       const plant::VehicleParams& vehicle) {
  nlohmann::json j = SummaryToJson(s.run, spec);
  j["mode"] = "closed_loop";
  j["termination"] = sim::TerminationName(s.termination);
  j["termination_detail"] = s.termination_detail;
  // a commanded twist has no reference: the tracking metrics do not apply (null)
  auto tracking = [&](double v) { return s.tracking ? JsonNumber(v) : nlohmann::json(); };
  j["control"] = s.tracking ? "trajectory" : "commanded_twist";
  j["max_abs_cross_track_error_m"] = tracking(s.max_abs_cross_track_error_m);
  j["rms_cross_track_error_m"] = tracking(s.rms_cross_track_error_m);
  j["final_position_error_m"] = tracking(s.final_position_error_m);
  j["max_abs_body_angle_error_rad"] = tracking(s.max_abs_body_angle_error_rad);
  j["max_abs_drive_torque_command_nm"] = JsonNumber(s.max_abs_drive_torque_command_nm);
  j["time_to_goal_s"] = tracking(s.time_to_goal_s);
  j["cones_hit"] = s.cones_hit >= 0 ? nlohmann::json(s.cones_hit) : nlohmann::json();
  nlohmann::json events = nlohmann::json::array();
  for (const motion_control::MonitorEvent& e : s.monitor_events) {
    nlohmann::json ev;
    ev["time_s"] = JsonNumber(e.time);
    ev["monitor"] = motion_control::MonitorName(e.monitor);
    ev["wheel"] = e.wheel >= 0 && static_cast<std::size_t>(e.wheel) < vehicle.wheels.size()
                      ? nlohmann::json(vehicle.wheels[e.wheel].name)
                      : nlohmann::json();
    ev["value"] = JsonNumber(e.value);
    ev["severity"] = e.fault ? "fault" : "warning";
    events.push_back(ev);
  }
  j["monitor_events"] = events;
  j["monitor_events_dropped"] = s.monitor_events_dropped;
  // the faults the simulation injected (sim/faults.h) and which monitor caught each, when
  nlohmann::json faults = nlohmann::json::array();
  int undetected = 0;
  double max_latency = -1.0;
  nlohmann::json first_monitor;
  for (const sim::InjectedFault& f : s.injected_faults) {
    nlohmann::json fj;
    fj["type"] = sim::FaultTypeName(f.fault.type);
    fj["wheel"] = f.fault.wheel >= 0 && static_cast<std::size_t>(f.fault.wheel) < vehicle.wheels.size()
                      ? nlohmann::json(vehicle.wheels[static_cast<std::size_t>(f.fault.wheel)].name)
                      : nlohmann::json();
    fj["at_s"] = JsonNumber(f.fault.at_s);
    fj["duration_s"] =
        std::isfinite(f.fault.duration_s) ? JsonNumber(f.fault.duration_s) : nlohmann::json();
    if (f.fault.type == sim::FaultType::kMuDrop) fj["value"] = JsonNumber(f.fault.value);
    fj["applied"] = f.applied;
    const bool detected = f.detected_at_s >= 0.0;
    fj["detected_at_s"] = detected ? JsonNumber(f.detected_at_s) : nlohmann::json();
    fj["monitor"] = detected ? nlohmann::json(motion_control::MonitorName(
                                   static_cast<motion_control::Monitor>(f.monitor)))
                             : nlohmann::json();
    fj["monitor_wheel"] =
        detected && f.monitor_wheel >= 0 &&
                static_cast<std::size_t>(f.monitor_wheel) < vehicle.wheels.size()
            ? nlohmann::json(vehicle.wheels[static_cast<std::size_t>(f.monitor_wheel)].name)
            : nlohmann::json();
    fj["latency_s"] = detected ? JsonNumber(f.detected_at_s - f.fault.at_s) : nlohmann::json();
    if (f.applied && !detected) ++undetected;
    if (detected) max_latency = std::max(max_latency, f.detected_at_s - f.fault.at_s);
    if (detected && first_monitor.is_null()) first_monitor = fj["monitor"];
    faults.push_back(fj);
  }
  j["injected_faults"] = faults;
  // one row of a sweep's table per run: how many applied faults went unseen, the slowest
  // detection, the monitor that caught the first fault
  j["fault_detection"] = {
      {"undetected", undetected},
      {"max_latency_s", max_latency >= 0.0 ? JsonNumber(max_latency) : nlohmann::json()},
      {"first_monitor", first_monitor}};
  return j;
}

std::string MonitorEventPlace(const motion_control::MonitorEvent& event,
                              const plant::VehicleParams& vehicle) {
  if (event.wheel < 0) return "vehicle";
  const auto i = static_cast<std::size_t>(event.wheel);
  return "wheel " + (i < vehicle.wheels.size() && !vehicle.wheels[i].name.empty()
                         ? vehicle.wheels[i].name
                         : std::to_string(event.wheel));
}

std::string FormatClosedLoopSummary(const sim::ClosedLoopSummary& s,
                                    const plant::VehicleParams& vehicle) {
  std::string out;
  auto row = [&](const char* name, const std::string& value) {
    out += fmt::format("  {:<34} {}\n", name, value);
  };
  row("scenario", s.run.scenario);
  row("termination",
      fmt::format("{} ({})", sim::TerminationName(s.termination), s.termination_detail));
  row("simulated time [s]",
      fmt::format("{:.3f} ({} steps)", s.run.simulated_time_s, s.run.step_count));
  row("wall-clock time [ms]", fmt::format("{:.1f} (real-time factor {:.0f})",
                                          s.run.wall_time_s * 1e3, s.run.real_time_factor));
  row("plant warnings [wheel-steps]", sim::FormatPlantWarnings(s.run.plant_warnings));
  if (s.tracking) {
    row("max |cross-track error| [m]", fmt::format("{:.4f}", s.max_abs_cross_track_error_m));
    row("rms cross-track error [m]", fmt::format("{:.4f}", s.rms_cross_track_error_m));
    row("final position error [m]", fmt::format("{:.4f}", s.final_position_error_m));
    row("max |body angle error| [deg]",
        fmt::format("{:.3f}", s.max_abs_body_angle_error_rad * 180.0 / 3.141592653589793));
  } else {
    row("control", "commanded twist (no reference)");
    row("final speed [m/s]", fmt::format("{:.3f}", s.run.final_speed_mps));
  }
  if (s.cones_hit >= 0) row("cones hit", fmt::format("{}", s.cones_hit));
  row("max lateral acceleration [g]", fmt::format("{:.3f}", s.run.max_lateral_acceleration_g));
  row("max longitudinal acceleration [g]",
      fmt::format("{:.3f} / min {:.3f}", s.run.max_longitudinal_acceleration_g,
                  s.run.min_longitudinal_acceleration_g));
  row("max |steering torque| [N m]", fmt::format("{:.2f}", s.run.max_abs_steering_torque_nm));
  row("max |drive torque| [N m]", fmt::format("{:.2f}", s.run.max_abs_drive_torque_nm));
  row("min wheel load [N]", fmt::format("{:.1f}", s.run.min_wheel_load_n));
  row("wheel lift time [s]", fmt::format("{:.3f}", s.run.wheel_lift_time_s));
  row("motor energy in / back [Wh]",
      fmt::format("{:.3f} / {:.3f}", s.run.drive_energy_wh, s.run.regenerated_energy_wh));
  row("circulating between wheels [Wh]",
      std::isfinite(s.run.circulating_energy_share)
          ? fmt::format("{:.3f} ({:.1f} % of the energy in)", s.run.circulating_energy_wh,
                        100.0 * s.run.circulating_energy_share)
          : fmt::format("{:.3f}", s.run.circulating_energy_wh));
  for (const sim::InjectedFault& f : s.injected_faults) {
    const std::string where =
        f.fault.wheel >= 0 && static_cast<std::size_t>(f.fault.wheel) < vehicle.wheels.size()
            ? " wheel " + vehicle.wheels[static_cast<std::size_t>(f.fault.wheel)].name
            : std::string();
    std::string seen = "not detected";
    if (!f.applied) {
      seen = "not reached (the run ended before)";
    } else if (f.detected_at_s >= 0.0) {
      seen = fmt::format("detected at {:.3f} s by {} ({:.3f} s)", f.detected_at_s,
                         motion_control::MonitorName(static_cast<motion_control::Monitor>(f.monitor)),
                         f.detected_at_s - f.fault.at_s);
    }
    row("injected fault", fmt::format("{}{} at {:.3f} s: {}", sim::FaultTypeName(f.fault.type),
                                      where, f.fault.at_s, seen));
  }
  row("monitor events", fmt::format("{}", s.monitor_events.size()));
  for (const motion_control::MonitorEvent& e : s.monitor_events) {
    out += fmt::format("    t = {:.3f} s  {:<28} {:<9} value {:.4g}  {}\n", e.time,
                       motion_control::MonitorName(e.monitor), MonitorEventPlace(e, vehicle), e.value,
                       e.fault ? "fault" : "warning");
  }
  return out;
}

}  // namespace omnisteer::io
