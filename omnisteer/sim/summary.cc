#include "omnisteer/sim/summary.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "omnisteer/core/units.h"

namespace omnisteer::sim {

const char* TerminationName(Termination termination) noexcept {
  switch (termination) {
    case Termination::kCompleted:
      return "completed";
    case Termination::kNonFinite:
      return "non_finite_state";
    case Termination::kWallTimeLimit:
      return "wall_time_limit";
  }
  return "unknown";
}

SummaryState StartSummary(const std::string& scenario) {
  SummaryState s;
  s.summary.scenario = scenario;
  s.summary.min_wheel_load_n = 0.0;
  return s;
}

void AccumulateSummary(const SummaryParams& params, const plant::VehicleParams& vehicle,
                       const OpenLoopParams& rig, const plant::VehicleOutput& out,
                       const OpenLoopOutput& rig_out, double t, SummaryState* state) noexcept {
  RunSummary& s = state->summary;
  const double dt = params.plant_step;
  const double ax = out.acceleration_B.x(), ay = out.acceleration_B.y(),
               az = out.acceleration_B.z();

  // accelerations: raw and through a PT1
  if (state->first) {
    state->acceleration_gain = -std::expm1(-dt / params.acceleration_filter_time);
  }
  const double k = state->acceleration_gain;
  if (state->first) {
    state->ax_filtered = ax;
    state->ay_filtered = ay;
  } else {
    state->ax_filtered += k * (ax - state->ax_filtered);
    state->ay_filtered += k * (ay - state->ay_filtered);
  }
  // in m/s² and rad until FinishSummary converts to g and degrees
  s.max_longitudinal_acceleration_g = std::max(s.max_longitudinal_acceleration_g, ax);
  s.min_longitudinal_acceleration_g = std::min(s.min_longitudinal_acceleration_g, ax);
  s.max_longitudinal_acceleration_filtered_g =
      std::max(s.max_longitudinal_acceleration_filtered_g, state->ax_filtered);
  s.max_lateral_acceleration_g = std::max(s.max_lateral_acceleration_g, std::abs(ay));
  s.max_lateral_acceleration_filtered_g =
      std::max(s.max_lateral_acceleration_filtered_g, std::abs(state->ay_filtered));
  s.max_vertical_acceleration_g = std::max(s.max_vertical_acceleration_g, std::abs(az));

  // wheels
  const bool moving = out.speed >= params.slip_min_speed;
  unsigned lifted = 0;
  bool steer_saturated = false, motor_saturated = false;
  const int n = std::min(out.wheel_count, rig.wheel_count);
  for (int i = 0; i < n; ++i) {
    const plant::WheelOutput& w = out.wheels[i];
    if (state->first || w.fz < s.min_wheel_load_n) {
      s.min_wheel_load_n = w.fz;
      s.min_wheel_load_time_s = t;
      state->min_load_wheel = i;
    }
    s.max_wheel_load_n = std::max(s.max_wheel_load_n, w.fz);
    if (!w.in_contact || w.fz <= 0.0) {
      lifted |= 1u << i;
      if ((state->lifted_previous & (1u << i)) == 0) {
        ++s.wheel_lift_events;
        if (state->first_lift_wheel < 0) {
          state->first_lift_wheel = i;
          s.first_lift_time_s = t;
        }
      }
    }
    if (moving) {
      const double kappa = std::abs(w.slip_ratio);
      s.max_abs_slip_ratio = std::max(s.max_abs_slip_ratio, kappa);
      if (vehicle.wheels[i].position_B.x() > 0.0) {
        s.max_abs_slip_ratio_front = std::max(s.max_abs_slip_ratio_front, kappa);
      } else {
        s.max_abs_slip_ratio_rear = std::max(s.max_abs_slip_ratio_rear, kappa);
      }
      s.max_abs_slip_angle_deg = std::max(s.max_abs_slip_angle_deg, std::abs(w.slip_angle));
    }
    s.max_abs_steering_torque_nm = std::max(s.max_abs_steering_torque_nm, std::abs(w.steer_torque));
    s.max_abs_drive_torque_nm = std::max(s.max_abs_drive_torque_nm, std::abs(w.drive_torque));
    motor_saturated = motor_saturated || w.motor_saturated;
    if (rig.wheels[i].steered) {
      const OpenLoopWheelOutput& r = rig_out.wheels[i];
      s.max_abs_steering_torque_demand_nm =
          std::max(s.max_abs_steering_torque_demand_nm, std::abs(r.steer_torque_demand));
      s.max_abs_tyre_steering_moment_nm =
          std::max(s.max_abs_tyre_steering_moment_nm, std::abs(w.mz + w.bore_torque));
      s.max_abs_steering_error_deg =
          std::max(s.max_abs_steering_error_deg, std::abs(r.steer_target - w.steer_angle));
      steer_saturated = steer_saturated || r.steer_saturated;
    }
  }
  // motor energy at the wheels: in, back, and what flows from wheel to wheel
  double power_in = 0.0;
  double power_back = 0.0;
  for (int i = 0; i < n; ++i) {
    const double p = out.wheels[i].drive_torque * out.wheels[i].spin_rate;
    if (p > 0.0) {
      power_in += p;
    } else {
      power_back -= p;
    }
  }
  constexpr double kJoulePerWh = 3600.0;
  s.drive_energy_wh += power_in * dt / kJoulePerWh;
  s.regenerated_energy_wh += power_back * dt / kJoulePerWh;
  s.circulating_energy_wh += std::min(power_in, power_back) * dt / kJoulePerWh;
  if (lifted != 0) s.wheel_lift_time_s += dt;
  if (steer_saturated) s.steering_saturation_time_s += dt;
  if (motor_saturated) s.motor_saturation_time_s += dt;
  state->lifted_previous = lifted;

  // motion
  s.max_speed_mps = std::max(s.max_speed_mps, out.speed);
  s.distance_m += out.speed * dt;
  s.max_abs_yaw_rate_deg_s = std::max(s.max_abs_yaw_rate_deg_s, std::abs(out.twist_B.omega));
  s.max_abs_roll_deg = std::max(s.max_abs_roll_deg, std::abs(out.roll));
  s.max_abs_pitch_deg = std::max(s.max_abs_pitch_deg, std::abs(out.pitch));
  s.final_speed_mps = out.speed;
  s.final_x_m = out.pose.x;
  s.final_y_m = out.pose.y;
  s.final_yaw_deg = out.pose.theta;
  s.simulated_time_s = t;
  ++s.step_count;
  state->first = false;
}

RunSummary FinishSummary(const plant::VehicleParams& vehicle, const SummaryState& state) {
  RunSummary s = state.summary;
  if (s.drive_energy_wh > 0.0) s.circulating_energy_share = s.circulating_energy_wh / s.drive_energy_wh;
  // the extremes were taken in m/s² and rad: dividing by g and multiplying by 180/π are
  // monotonic in their rounding too, so the extreme of the converted values is the converted
  // extreme, to the bit
  const double g = kGravity;
  for (double* a : {&s.max_longitudinal_acceleration_g, &s.min_longitudinal_acceleration_g,
                    &s.max_longitudinal_acceleration_filtered_g, &s.max_lateral_acceleration_g,
                    &s.max_lateral_acceleration_filtered_g, &s.max_vertical_acceleration_g}) {
    *a = *a / g;
  }
  for (double* a :
       {&s.max_abs_slip_angle_deg, &s.max_abs_steering_error_deg, &s.max_abs_yaw_rate_deg_s,
        &s.max_abs_roll_deg, &s.max_abs_pitch_deg, &s.final_yaw_deg}) {
    *a = RadToDeg(*a);
  }
  auto name = [&](int i) {
    return i >= 0 && i < static_cast<int>(vehicle.wheels.size()) ? vehicle.wheels[i].name
                                                                 : std::string();
  };
  s.min_wheel_load_wheel = name(state.min_load_wheel);
  s.first_lift_wheel = name(state.first_lift_wheel);
  return s;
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
