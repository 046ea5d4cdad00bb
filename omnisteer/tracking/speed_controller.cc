#include "omnisteer/tracking/speed_controller.h"

#include <cmath>

namespace omnisteer {

SpeedControllerOutput Step(const SpeedControllerParams& params, const SpeedControllerInput& input,
                           double dt, SpeedControllerState* state) noexcept {
  SpeedControllerOutput out;
  // both speeds through their PT1 filters
  const double v_ref = Step(MakePt1Model(Pt1Params{params.t_pt1_v}, dt), input.reference_speed,
                            &state->reference_filter);
  const double v_cur = Step(MakePt1Model(Pt1Params{params.t_pt2_v}, dt), input.measured_speed,
                            &state->measured_filter);
  out.reference_filtered = v_ref;
  out.measured_filtered = v_cur;
  out.deviation_error = std::abs(v_ref - v_cur) > params.max_velocity_deviation_error;

  // eq. 4.21
  double v = v_ref - params.p_v * (v_ref - v_cur);
  // stop controller near the goal, capped at v(t) (eq. 4.22)
  if (params.stop_controller && input.distance_to_goal < params.stop_distance) {
    out.stopping = true;
    v = std::fmin(params.k_v * std::fmax(input.distance_to_goal, 0.0), v_ref);
    // continuous hand-over: the target falls at most at stop_deceleration
    // (but it may follow v_f down as fast as the reference brakes)
    v = std::fmax(v, std::fmin(state->previous_target - params.stop_deceleration * dt, v_ref));
  }
  // the braking curve: stoppable at the goal with the deceleration the vehicle can give, begun
  // a response time early
  if (std::isfinite(params.braking_deceleration)) {
    const double room = input.distance_to_goal - v_cur * params.braking_lag;
    v = std::fmin(v, std::sqrt(2.0 * params.braking_deceleration * std::fmax(room, 0.0)));
  }
  out.target_speed = std::fmax(v, 0.0);
  state->previous_target = out.target_speed;
  state->stopping = out.stopping;
  return out;
}

}  // namespace omnisteer
