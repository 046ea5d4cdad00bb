#include "omnisteer/io/json_summary.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <system_error>

#include "omnisteer/files/atomic_file.h"

namespace omnisteer::io {

nlohmann::json JsonNumber(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

nlohmann::json SummaryToJson(const sim::RunSummary& s, const sim::ScenarioSpec& spec) {
  nlohmann::json j;
  j["omnisteer"] = "0.1.0";
  j["scenario"] = s.scenario;
  j["description"] = spec.description;
  j["duration_s"] = JsonNumber(spec.duration);
  j["plant_step_s"] = JsonNumber(spec.plant_step);
  j["termination"] = sim::TerminationName(s.termination);
  j["termination_detail"] = s.termination_detail;
  j["simulated_time_s"] = JsonNumber(s.simulated_time_s);
  j["step_count"] = s.step_count;
  j["wall_time_s"] = JsonNumber(s.wall_time_s);
  j["real_time_factor"] = JsonNumber(s.real_time_factor);
  // wheel-steps whose input the plant corrected (plant::VehicleWarnings)
  j["plant_warnings"] = {{"tyre_input_clamped", s.plant_warnings.tyre_input_clamped},
                         {"non_finite_input_zeroed", s.plant_warnings.non_finite_input_zeroed},
                         {"wheel_lifted", s.plant_warnings.wheel_lifted}};
#define OMNISTEER_FIELD(name) j[#name] = JsonNumber(s.name)
  OMNISTEER_FIELD(max_longitudinal_acceleration_g);
  OMNISTEER_FIELD(min_longitudinal_acceleration_g);
  OMNISTEER_FIELD(max_longitudinal_acceleration_filtered_g);
  OMNISTEER_FIELD(max_lateral_acceleration_g);
  OMNISTEER_FIELD(max_lateral_acceleration_filtered_g);
  OMNISTEER_FIELD(max_vertical_acceleration_g);
  OMNISTEER_FIELD(min_wheel_load_n);
  OMNISTEER_FIELD(min_wheel_load_time_s);
  OMNISTEER_FIELD(max_wheel_load_n);
  OMNISTEER_FIELD(wheel_lift_time_s);
  OMNISTEER_FIELD(first_lift_time_s);
  OMNISTEER_FIELD(max_abs_slip_ratio);
  OMNISTEER_FIELD(max_abs_slip_ratio_front);
  OMNISTEER_FIELD(max_abs_slip_ratio_rear);
  OMNISTEER_FIELD(max_abs_slip_angle_deg);
  OMNISTEER_FIELD(max_abs_steering_torque_nm);
  OMNISTEER_FIELD(max_abs_steering_torque_demand_nm);
  OMNISTEER_FIELD(max_abs_tyre_steering_moment_nm);
  OMNISTEER_FIELD(steering_saturation_time_s);
  OMNISTEER_FIELD(max_abs_steering_error_deg);
  OMNISTEER_FIELD(max_abs_drive_torque_nm);
  OMNISTEER_FIELD(motor_saturation_time_s);
  OMNISTEER_FIELD(max_speed_mps);
  OMNISTEER_FIELD(final_speed_mps);
  OMNISTEER_FIELD(distance_m);
  OMNISTEER_FIELD(final_x_m);
  OMNISTEER_FIELD(final_y_m);
  OMNISTEER_FIELD(final_yaw_deg);
  OMNISTEER_FIELD(max_abs_yaw_rate_deg_s);
  OMNISTEER_FIELD(max_abs_roll_deg);
  OMNISTEER_FIELD(max_abs_pitch_deg);
  OMNISTEER_FIELD(drive_energy_wh);
  OMNISTEER_FIELD(regenerated_energy_wh);
  OMNISTEER_FIELD(circulating_energy_wh);
  OMNISTEER_FIELD(circulating_energy_share);
#undef OMNISTEER_FIELD
  j["min_wheel_load_wheel"] = s.min_wheel_load_wheel;
  j["wheel_lift_events"] = s.wheel_lift_events;
  // no wheel lifted: null, as first_lift_time_s
  j["first_lift_wheel"] =
      s.first_lift_wheel.empty() ? nlohmann::json() : nlohmann::json(s.first_lift_wheel);
  return j;
}

void WriteJsonAtomically(const nlohmann::json& json, const std::filesystem::path& path) {
  WriteTextAtomically(json.dump(2) + "\n", path);
}

}  // namespace omnisteer::io
