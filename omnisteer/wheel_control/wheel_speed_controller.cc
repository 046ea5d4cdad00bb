#include "omnisteer/wheel_control/wheel_speed_controller.h"

#include <cmath>

#include "omnisteer/core/param_check.h"

namespace omnisteer {

WheelSpeedControllerOutput Step(const WheelSpeedControllerParams& params,
                                const WheelSpeedControllerInput& input, double dt,
                                WheelSpeedControllerState* state) noexcept {
  WheelSpeedControllerOutput out;
  // PI on the speed error (eq. 4.43–4.44) plus the observed restoring torque (eq. 4.42)
  out.speed_error = input.target_speed - input.speed;
  out.resultant_torque = params.inertia * (params.P_motion * out.speed_error + state->integral);
  out.unsaturated_torque = out.resultant_torque + input.restoring_torque;

  // motor limit at the wheel
  const double max_torque = params.gear_ratio * params.motor_max_torque;
  const double min_torque = params.gear_ratio * params.motor_min_torque;
  out.torque = out.unsaturated_torque;
  if (out.torque > max_torque) out.torque = max_torque;
  if (out.torque < min_torque) out.torque = min_torque;
  out.saturated = out.torque != out.unsaturated_torque;
  out.speed_error_exceeded = std::fabs(out.speed_error) > params.max_speed_error;

  if (dt > 0.0) {
    // integral with back-calculation of the clipped torque (eq. 4.45)
    const double clipped = out.torque - out.unsaturated_torque;
    state->integral += dt * (params.I_motion * out.speed_error + params.a_w_motion * clipped);
    // persistence of the flags
    state->saturation_time = out.saturated ? state->saturation_time + dt : 0.0;
    state->speed_error_time = out.speed_error_exceeded ? state->speed_error_time + dt : 0.0;
  }
  out.saturation_warning = out.saturated && state->saturation_time >= params.warning_delay;
  out.speed_error_warning =
      out.speed_error_exceeded && state->speed_error_time >= params.warning_delay;
  return out;
}

std::vector<std::string> Validate(const WheelSpeedControllerParams& params,
                                  std::string_view prefix) {
  using namespace param_check;
  std::vector<std::string> problems;
  RequirePositive(&problems, prefix, "inertia_kgm2", params.inertia, "kg m^2");
  RequirePositive(&problems, prefix, "P_motion", params.P_motion, "1/s");
  RequirePositive(&problems, prefix, "I_motion", params.I_motion, "1/s^2");
  RequireNonNegative(&problems, prefix, "a_w_motion", params.a_w_motion, "");
  RequirePositive(&problems, prefix, "motor_max_torque_nm", params.motor_max_torque, "N m");
  RequireNegative(&problems, prefix, "motor_min_torque_nm", params.motor_min_torque, "N m");
  RequirePositive(&problems, prefix, "gear_ratio", params.gear_ratio, "");
  RequirePositive(&problems, prefix, "max_speed_error_rad_s", params.max_speed_error, "rad/s");
  RequireNonNegative(&problems, prefix, "warning_delay_s", params.warning_delay, "s");
  return problems;
}

}  // namespace omnisteer
