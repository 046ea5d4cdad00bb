#include "omnisteer/tracking/direction_controller.h"

#include <algorithm>
#include <cmath>

namespace omnisteer {

double BetaRateAt(const ReferenceTable& table, std::size_t index) noexcept {
  const std::vector<ReferenceRow>& rows = table.rows();
  if (index + 1 >= rows.size()) return 0.0;
  const double dt = rows[index + 1].t - rows[index].t;
  return dt > 0.0 ? (rows[index + 1].beta - rows[index].beta) / dt : 0.0;
}

bool OmegaRatioAt(const ReferenceTable& table, std::size_t index, double* omega_ratio) noexcept {
  const ReferenceRow& row = table.rows()[index];
  const double omega_trajectory = row.v * row.curvature;  // eq. 4.31
  if (row.curvature == 0.0 || omega_trajectory == 0.0) return false;
  const double omega_b = omega_trajectory - BetaRateAt(table, index);  // eq. 2.19
  *omega_ratio = omega_b / omega_trajectory;                           // eq. B.11
  return true;
}

std::size_t UserPointCapRow(const ReferenceTable& table, std::size_t index,
                            int number_of_user_points_ahead, bool smooth) noexcept {
  const std::size_t last = table.size() - 1;
  const std::vector<std::size_t>& user = table.user_rows();
  const long n_user = static_cast<long>(user.size());
  const long k = table.rows()[index].segment;  // −1 on the leading padding
  const long j = k + number_of_user_points_ahead;
  if (n_user == 0 || j >= n_user - 1) return last;
  std::size_t cap = user[static_cast<std::size_t>(j)];
  if (smooth && k >= 0 && k + 1 < n_user) {
    // fraction f of the current segment already travelled, carried into segment j:
    // ⌊f·(u_{j+1} − u_j)⌋ in integers, so a row on a breakpoint is not lost to rounding
    const std::size_t start = user[static_cast<std::size_t>(k)];
    const std::size_t span = user[static_cast<std::size_t>(k + 1)] - start;
    const std::size_t done = std::min(index > start ? index - start : 0, span);
    const std::size_t next_span = user[static_cast<std::size_t>(j + 1)] - cap;
    if (span > 0) cap += done * next_span / span;
  }
  return std::min(cap, last);
}

DirectionControllerOutput Step(const DirectionControllerParams& params, const ReferenceTable& table,
                               const DirectionControllerInput& input,
                               DirectionControllerState* state) noexcept {
  DirectionControllerOutput out;
  if (!input.location.valid || table.size() < 4) return out;
  const std::vector<ReferenceRow>& rows = table.rows();
  const std::size_t i = input.location.index;
  const std::size_t last = rows.size() - 1;

  // omega_ratio, held on straights; at the start taken from the first curve ahead (B.3.1)
  double ratio_now = 0.0;
  if (OmegaRatioAt(table, i, &ratio_now)) {
    state->omega_ratio = ratio_now;
  } else if (!state->initialised) {
    for (std::size_t r = i; r <= last; ++r) {
      if (OmegaRatioAt(table, r, &ratio_now)) {
        state->omega_ratio = ratio_now;
        break;
      }
    }
  }
  state->initialised = true;
  out.omega_ratio = state->omega_ratio;
  out.ratio = params.ratio_table.At(state->omega_ratio);

  // look-ahead row, limited by the user-point cap (§4.3.4.2)
  out.user_point_cap_row =
      UserPointCapRow(table, i, params.number_of_user_points_ahead, params.smooth_user_point_cap);
  const std::size_t wanted = std::min(i + static_cast<std::size_t>(params.look_ahead_points), last);
  out.cap_active = wanted > out.user_point_cap_row;
  out.look_ahead_row = std::max(std::min(wanted, out.user_point_cap_row), std::min(i + 1, last));
  const ReferenceRow& look = rows[out.look_ahead_row];
  out.look_ahead_point_W = {look.x, look.y};

  // direction of CoG → look-ahead point in the body frame (eq. 4.23–4.25)
  const Vector2 p_W{input.pose_W.x, input.pose_W.y};
  Vector2 v_res_W = out.look_ahead_point_W - p_W;
  out.look_ahead_distance = v_res_W.norm();
  // on the point, or past it (only at the goal, where the look-ahead row stops): its tangent —
  // the robot never aims backwards along the path, which would reverse the wheels at the goal
  if (out.look_ahead_distance < 1e-9 || v_res_W.dot(Vector2(look.tx, look.ty)) <= 0.0) {
    v_res_W = {look.tx, look.ty};
  }
  const Vector2 v_res_B = Rotate(v_res_W, -input.pose_W.theta);
  out.target_direction = std::atan2(v_res_B.y(), v_res_B.x());

  // P correction towards the path (eq. 4.26–4.27)
  const double se = input.location.cross_track_error;
  out.gain_p = params.p_table.At(std::abs(se));
  const double size =
      std::fmin(out.ratio * out.gain_p * std::abs(se), params.max_direction_correction);
  out.correction = se > 0.0 ? -size : (se < 0.0 ? size : 0.0);
  out.direction = WrapToPi(out.target_direction + out.correction);
  return out;
}

}  // namespace omnisteer
