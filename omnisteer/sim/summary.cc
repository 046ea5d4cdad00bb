#include "omnisteer/sim/summary.h"

#include <fmt/format.h>

#include "omnisteer/core/units.h"

namespace omnisteer::sim {

const char* TerminationName(Termination termination) noexcept {
  switch (termination) {
    case Termination::kCompleted:
      return "completed";
    case Termination::kGoalReached:
      return "goal_reached";
    case Termination::kMonitorFault:
      return "monitor_fault";
    case Termination::kDuration:
      return "duration";
    case Termination::kNonFinite:
      return "non_finite_state";
    case Termination::kWallTimeLimit:
      return "wall_time_limit";
    case Termination::kFaultUndetected:
      return "fault_undetected";
  }
  return "unknown";
}

std::string FormatPlantWarnings(const plant::VehicleWarnings& w) {
  std::string out;
  auto add = [&](const char* what, long long n) {
    if (n == 0) return;
    out += (out.empty() ? "" : ", ") + fmt::format("{} {}", what, n);
  };
  add("tyre input at the .tir range end", w.tyre_input_clamped);
  add("non-finite torque applied as 0", w.non_finite_input_zeroed);
  add("wheel lifted", w.wheel_lifted);
  return out.empty() ? "none" : out;
}

std::string FormatSummaryTable(const RunSummary& s) {
  std::string t;
  auto row = [&](const char* what, const std::string& value) {
    t += fmt::format("  {:<34} {}\n", what, value);
  };
  row("scenario", s.scenario);
  row("termination", std::string(TerminationName(s.termination)) +
                         (s.termination_detail.empty() ? "" : " (" + s.termination_detail + ")"));
  row("simulated time [s]", fmt::format("{:.3f} ({} steps)", s.simulated_time_s, s.step_count));
  row("wall-clock time [ms]",
      fmt::format("{:.1f} (real-time factor {:.0f})", s.wall_time_s * 1e3, s.real_time_factor));
  row("plant warnings [wheel-steps]", FormatPlantWarnings(s.plant_warnings));
  row("max / final speed [km/h]",
      fmt::format("{:.2f} / {:.2f}", MpsToKmh(s.max_speed_mps), MpsToKmh(s.final_speed_mps)));
  row("distance [m]", fmt::format("{:.2f}", s.distance_m));
  row("longitudinal accel max/min [g]",
      fmt::format("{:.3f} / {:.3f} (filtered max {:.3f})", s.max_longitudinal_acceleration_g,
                  s.min_longitudinal_acceleration_g, s.max_longitudinal_acceleration_filtered_g));
  row("lateral accel max |a_y| [g]",
      fmt::format("{:.3f} (filtered {:.3f})", s.max_lateral_acceleration_g,
                  s.max_lateral_acceleration_filtered_g));
  row("wheel load min / max [N]",
      fmt::format("{:.1f} ({} at {:.3f} s) / {:.1f}", s.min_wheel_load_n, s.min_wheel_load_wheel,
                  s.min_wheel_load_time_s, s.max_wheel_load_n));
  row("wheel lift [s]",
      fmt::format("{:.4f} ({} events)", s.wheel_lift_time_s, s.wheel_lift_events));
  row("max |slip ratio| front / rear [-]",
      fmt::format("{:.4f} / {:.4f}", s.max_abs_slip_ratio_front, s.max_abs_slip_ratio_rear));
  row("max |slip angle| [deg]", fmt::format("{:.3f}", s.max_abs_slip_angle_deg));
  row("max |steering torque| [N m]",
      fmt::format("{:.2f} (demand {:.2f}, tyre moment {:.2f})", s.max_abs_steering_torque_nm,
                  s.max_abs_steering_torque_demand_nm, s.max_abs_tyre_steering_moment_nm));
  row("steering saturated [s]", fmt::format("{:.3f}", s.steering_saturation_time_s));
  row("max |steering error| [deg]", fmt::format("{:.3f}", s.max_abs_steering_error_deg));
  return t;
}

}  // namespace omnisteer::sim
