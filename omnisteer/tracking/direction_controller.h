#pragma once
/// @file
/// Direction of the body velocity (§4.3.4.2–4.3.4.3, eq. 4.23–4.27, App. B.2, B.3.1,
/// Tab. B.1–B.2).
///
/// Blocks "Berechnung des Vorschauwertes" and "P-Control for Position".
///   input   measured pose (x, y, yaw φ) in W; the locator's output (index, S_e)
///   params  DirectionControllerParams; the reference table by const reference
///   state   DirectionControllerState: omega_ratio held on straights (App. B.3.1)
///   output  DirectionControllerOutput: the look-ahead row, point and distance, the direction
///           angle of the velocity in the body frame before and after the correction
///
/// Look-ahead (§4.3.4.2): the row `look_ahead_points` rows after the located row i, but never
/// more than `number_of_user_points_ahead` (N) user points ahead. With k the user point at
/// which the segment of row i starts, the cap is the user point k+N (row u_{k+N}); once the
/// goal is within N user points the cap is the end of the table (the padding after the goal).
/// This cap jumps by a whole segment each time a user point is passed (§4.3.4.2; in §4.4.5 it
/// makes the steering uneven in the half circle). The thesis's remedy is to add the distance
/// along the path to the next user point to the look-ahead; read literally that anchors the
/// look-ahead point at the next user point and still jumps, so it is taken as meant: the part
/// of the current segment the allowance loses is given back. With `smooth_user_point_cap`
/// (default on) the cap sits at the fractional user-point position
/// k + N + f, f = (i − u_k)/(u_{k+1} − u_k) the fraction of the current segment already
/// travelled:  cap = u_{k+N} + ⌊f·(u_{k+N+1} − u_{k+N})⌋.
/// It moves continuously with the robot and equals the thesis's cap at each user point.
///
/// Direction (eq. 4.23–4.25): v_res = P_look − P_CoG, turned into the body frame by the
/// measured yaw, α = atan2(v_res,B,y, v_res,B,x), positive to the left of the body x-axis
/// (ISO 8855). The thesis measures the same angle from its robot y-axis (its longitudinal axis)
/// with arccos and the sign of the cross product; atan2 gives both at once.
///
/// Correction (eq. 4.26–4.27): the thesis adds or subtracts ratio·p(|S_e|)·|S_e| depending on
/// the side (flag_in_out, d_positiv_or_negativ); with the signed S_e (positive left) that is
///   direction = α − sgn(S_e)·min(ratio·p(|S_e|)·|S_e|, max_direction_correction),
/// which turns the velocity towards the path on either side. p comes from Tab. B.2 over |S_e|
/// (linear beyond 2 m, as the thesis says), ratio from Tab. B.2 over omega_ratio (clamped).
/// The cap max_direction_correction (default π/2: never away from the path's direction of
/// travel) is not in the thesis; p grows with |S_e|, so without it (ratio 1) an offset of 0.89 m
/// would already turn the velocity past the normal of the path (2·S_e² > π/2).
///
/// omega_ratio (eq. B.11, App. B.3.1) = ω_b/ω_trajectory at the located row, with the targets
/// of eq. 2.19 and 4.30–4.31: ω_trajectory = v·κ and ω_b = ω_trajectory − ω_c, ω_c = Δβ/Δt at the
/// row; car mode gives 1, robot mode 0. On straight rows (κ = 0) the value of
/// the last curve is held; before the first curve the value of the first curved row ahead is
/// taken (1 when the path has none). Taking the targets rather than differentiating ψ and φ
/// every step gives the same ratio without the noise of a row-by-row derivative.

#include <cstddef>

#include "omnisteer/core/interpolation_table.h"
#include "omnisteer/core/units.h"
#include "omnisteer/geometry/pose.h"
#include "omnisteer/tracking/locator.h"
#include "omnisteer/trajectory/reference_table.h"

namespace omnisteer {

/// Parameters of the direction controller (Tab. B.1–B.2 names in snake_case).
struct DirectionControllerParams {
  int look_ahead_points = 250;          ///< rows of matrix M to look ahead, ≥ 1
  int number_of_user_points_ahead = 4;  ///< at most this many user points ahead, ≥ 1
  bool smooth_user_point_cap = true;    ///< the remedy of §4.3.4.2 for the cap's jumps
  /// p over |S_e| [m] → [-] (Tab. B.2): 0 at 0 m, 4 at 2 m, extrapolated linearly.
  InterpolationTable p_table{{0.0, 2.0}, {0.0, 4.0}, Extrapolation::kLinear};
  /// ratio over omega_ratio [-] → [-] (Tab. B.2): 0.3 at 0, 1 at 1, clamped.
  InterpolationTable ratio_table{{0.0, 1.0}, {0.3, 1.0}, Extrapolation::kClamp};
  double max_direction_correction = kPi / 2.0;  ///< bound on the correction [rad], in (0, π]
};

/// State of the direction controller.
struct DirectionControllerState {
  double omega_ratio = 1.0;  ///< held on straights (App. B.3.1)
  bool initialised = false;  ///< false until the first step
};

/// Inputs of one step.
struct DirectionControllerInput {
  Pose2 pose_W;            ///< measured CoG position and yaw φ in W
  LocatorOutput location;  ///< this step's locator output
};

/// Outputs of one step.
struct DirectionControllerOutput {
  std::size_t look_ahead_row = 0;                ///< row of the look-ahead point
  std::size_t user_point_cap_row = 0;            ///< the farthest row the user-point cap allows
  bool cap_active = false;                       ///< the cap shortened the look-ahead
  Vector2 look_ahead_point_W = Vector2::Zero();  ///< [m], W
  double look_ahead_distance = 0.0;  ///< |P_look − P_CoG| [m] (the thesis's Vorschaudistanz)
  double target_direction = 0.0;     ///< α, eq. 4.23–4.25 [rad], B, positive left
  double omega_ratio = 1.0;          ///< eq. B.11 [-]
  double ratio = 1.0;                ///< from Tab. B.2 [-]
  double gain_p = 0.0;               ///< p(|S_e|) from Tab. B.2 [-]
  double correction = 0.0;           ///< signed correction added to α [rad]
  double direction = 0.0;            ///< α + correction, eq. 4.26 [rad], B, positive left
};

/// One step (eq. 4.23–4.27, B.11). `noexcept`, allocation-free.
[[nodiscard]] DirectionControllerOutput Step(const DirectionControllerParams& params,
                                             const ReferenceTable& table,
                                             const DirectionControllerInput& input,
                                             DirectionControllerState* state) noexcept;

/// The row the look-ahead point may reach at most from located row `index` (the user-point cap
/// of §4.3.4.2, smooth or not; see the file comment).
[[nodiscard]] std::size_t UserPointCapRow(const ReferenceTable& table, std::size_t index,
                                          int number_of_user_points_ahead, bool smooth) noexcept;

/// omega_ratio = ω_b/ω_trajectory at row `index` (eq. B.11 with eq. 2.19, 4.30–4.31); false when
/// the row is straight (κ = 0) or the speed is zero, so the caller holds the last value.
[[nodiscard]] bool OmegaRatioAt(const ReferenceTable& table, std::size_t index,
                                double* omega_ratio) noexcept;

/// ω_c = Δβ/Δt (eq. 4.30) over the rows `index` → `index`+1. Between user points with β linear
/// in time (β per waypoint) this is the thesis's Δβ/Δt between the user points; in robot mode,
/// where the table holds β = ψ − φ0 row by row, it is the exact local rate. 0 on the padding.
[[nodiscard]] double BetaRateAt(const ReferenceTable& table, std::size_t index) noexcept;

}  // namespace omnisteer
