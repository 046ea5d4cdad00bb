#include "omnisteer/tracking/body_angle_controller.h"

#include <cmath>

#include "omnisteer/geometry/pose.h"
#include "omnisteer/tracking/direction_controller.h"

namespace omnisteer {

BodyAngleControllerOutput Step(const BodyAngleControllerParams& params, const ReferenceTable& table,
                               const BodyAngleControllerInput& input, double dt,
                               BodyAngleControllerState* state) noexcept {
  BodyAngleControllerOutput out;
  if (!input.location.valid || table.size() < 4) return out;
  const std::vector<ReferenceRow>& rows = table.rows();
  const std::size_t i = input.location.index;
  const ReferenceRow& n0 = rows[i];
  const ReferenceRow& n1 = rows[i + 1];
  const double lambda = input.location.fraction;

  // ψ of the segment P_n → P_{n+1} (eq. 4.28), the row tangent where the two rows coincide
  const double dx = n1.x - n0.x, dy = n1.y - n0.y;
  out.psi = (dx * dx + dy * dy > 1e-24) ? std::atan2(dy, dx) : std::atan2(n0.ty, n0.tx);
  out.beta = n0.beta + lambda * (n1.beta - n0.beta);
  out.omega_trajectory = n0.v * n0.curvature;  // eq. 4.31
  out.omega_c = BetaRateAt(table, i);          // eq. 4.30

  // measured yaw, unwrapped
  const double phi_current =
      state->initialised ? state->phi_current + AngleDifference(input.yaw, state->phi_current)
                         : input.yaw;

  // target φ, unwrapped
  double phi_target = 0.0;
  if (params.target == BodyAngleTarget::kGeometric) {
    const double raw = out.psi - out.beta;  // eq. 4.29
    const double previous = state->initialised ? state->phi_target : phi_current;
    phi_target = previous + AngleDifference(raw, previous);
  } else {
    // integrate ω_b = ω_traj − ω_c from the measured start yaw (eq. 2.19, 4.32)
    phi_target = state->initialised ? state->phi_target + dt * (out.omega_trajectory - out.omega_c)
                                    : phi_current;
  }
  state->phi_target = phi_target;
  state->phi_current = phi_current;
  state->initialised = true;
  out.phi_target = phi_target;

  // both angles through PT1 filters, then the sliding mode (eq. 4.33–4.35)
  const Pt1Model filter = MakePt1Model(Pt1Params{params.t_csim}, dt);
  out.phi_target_filtered = Step(filter, phi_target, &state->target_filter);
  out.phi_current_filtered = Step(filter, phi_current, &state->current_filter);
  out.error = out.phi_target_filtered - out.phi_current_filtered;
  out.omega_b = SlidingModeRate(params.u, params.epsilon, out.error);
  if (params.feed_forward) out.omega_b += out.omega_trajectory - out.omega_c;
  out.error_flag = std::abs(out.error) > params.max_phi_error;
  return out;
}

}  // namespace omnisteer
