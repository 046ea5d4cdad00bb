#include "omnisteer/wheel_control/steering_controller.h"

#include <cmath>

#include "omnisteer/core/param_check.h"
#include "omnisteer/core/units.h"

namespace omnisteer {

SteeringControllerOutput Step(const SteeringControllerParams& params,
                              const SteeringControllerInput& input, double dt,
                              SteeringControllerState* state) noexcept {
  SteeringControllerOutput out;
  // gains from U_s (eq. B.12–B.13)
  const double lambda = std::sqrt(params.U_s);
  const double w = 1.1 * params.U_s;

  // error and sliding variable (eq. 4.39–4.40)
  out.angle_error = input.target_angle - input.angle;
  const double error_rate = input.target_rate - input.rate;
  out.sigma = params.p * out.angle_error + error_rate;
  const double s = SmoothSign(out.sigma, params.epsilon);

  // super-twisting resultant torque (eq. 4.41) plus the observed restoring torque (eq. 4.38)
  out.resultant_torque =
      params.inertia * (lambda * s * std::sqrt(std::fabs(out.sigma)) + state->integral);
  out.unsaturated_torque = out.resultant_torque + input.restoring_torque;
  out.torque = out.unsaturated_torque;
  int side = 0;  // +1 at the upper limit, −1 at the lower
  if (out.torque > params.max_torque) {
    out.torque = params.max_torque;
    side = 1;
  } else if (out.torque < params.min_torque) {
    out.torque = params.min_torque;
    side = -1;
  }
  out.saturated = side != 0;
  out.angle_error_exceeded = std::fabs(out.angle_error) > params.max_angle_error;

  // integral of W·s(σ), frozen while it would push further into the limit (anti-windup)
  const double increment = dt > 0.0 ? dt * w * s : 0.0;
  out.integral_frozen = (side > 0 && increment > 0.0) || (side < 0 && increment < 0.0);
  if (!out.integral_frozen) state->integral += increment;
  return out;
}

std::vector<std::string> Validate(const SteeringControllerParams& params, std::string_view prefix) {
  using namespace param_check;
  std::vector<std::string> problems;
  RequirePositive(&problems, prefix, "inertia_kgm2", params.inertia, "kg m^2");
  RequirePositive(&problems, prefix, "U_s", params.U_s, "");
  RequirePositive(&problems, prefix, "p", params.p, "1/s");
  RequirePositive(&problems, prefix, "epsilon", params.epsilon, "rad/s");
  RequirePositive(&problems, prefix, "max_torque_nm", params.max_torque, "N m");
  RequireNegative(&problems, prefix, "min_torque_nm", params.min_torque, "N m");
  RequirePositive(&problems, prefix, "max_angle_error_deg", params.max_angle_error, "deg",
                  RadToDeg(1.0));
  return problems;
}

}  // namespace omnisteer
