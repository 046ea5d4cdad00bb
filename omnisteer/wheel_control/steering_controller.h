#pragma once
/// @file
/// Steering-angle control of one wheel by super-twisting sliding mode with restoring-torque
/// feed-forward (§4.3.5.2, eq. 4.38–4.41, eq. B.12–B.13, Fig. 4.24–4.25, Tab. B.3).
///
/// Ports: input  — target angle δ_t and its rate δ̇_t (the PT1-filtered IK target and its
///                 derivative), angle δ (measured), angle rate δ̇ and restoring torque M̂_r
///                 (both from the steering observer, steering_observer.h);
///        output — steering torque M [N m] (saturated), the resultant torque M_res, σ, the
///                 error e and the error flags;
///        state  — the super-twisting integral z [rad/s²];
///        params — SteeringControllerParams; period — the controller period dt (T_csim).
///
/// Maths. The wheel about its steering axis is J·δ̈ = M − M_r (eq. 4.38). With
///   e = δ_t − δ                                   (eq. 4.39)
///   σ = p·e + ė,  ė = δ̇_t − δ̇                     (eq. 4.40)
///   M_res = J·(λ·s(σ)·√|σ| + z),  ż = W·s(σ)        (eq. 4.41)
///   λ = √U_s,  W = 1.1·U_s                        (eq. B.12–B.13)
/// where the sign is smoothed as s(σ) = σ/(|σ| + ε) (the approximation of eq. 4.35 with the same
/// ε, §4.4.1). M_res is the torque the wheel inertia needs; the restoring torque the observer
/// sees is added on top, because the plant subtracts it (eq. 4.38: M = J·δ̈ + M_r):
///   M = sat(M_res + M̂_r),  sat to [min_torque, max_torque] (±60 N m, Tab. B.3).
/// Inside the boundary layer |σ| ≪ ε the law is linear to first order: ż = (W/ε)·σ, an integral
/// action, while the root term λ·σ·√|σ|/ε is of order |σ|^{3/2}.
///
/// Discretisation: the torque is held over the period (zero-order hold); z is integrated by
/// forward Euler, z ← z + dt·W·s(σ), after the torque of this step is formed from the old z.
/// Anti-windup (clamping): while the torque saturates, z is frozen whenever its increment would
/// drive the command further into the limit; it keeps integrating when it unwinds. The thesis
/// (Fig. 4.25) has no anti-windup for this loop; without it z grows by W·dt per step as long as the
/// limit holds (a blocked motor) and the wheel overshoots when it is freed.
///
/// Flags (§4.3.5.2): |e| > max_angle_error (30°, Tab. B.3) and torque saturation. Both mean a
/// blocked or overloaded steering motor; the loop's monitors decide what to do.
///
/// Scenario keys (prefix `controller.steering`, SI unless the name says otherwise):
///   inertia_kgm2, U_s, p, epsilon, max_torque_nm, min_torque_nm, max_angle_error_deg.

#include <string>
#include <string_view>
#include <vector>

namespace omnisteer {

/// Parameters of the steering-angle controller; defaults from Tab. B.3, B.1 and B.4.
struct SteeringControllerParams {
  double inertia = 3.2674;  ///< J_δ, wheel inertia about the steering axis [kg m²] (Tab. B.4)
  double U_s = 0.409;       ///< U_s, super-twisting gain: λ = √U_s, W = 1.1·U_s (Tab. B.3)
  double p = 1.0;           ///< p, slope of the sliding surface σ = p·e + ė [1/s] (Tab. B.3)
  double epsilon = 0.01;    ///< ε, boundary layer of the smoothed sign [rad/s] (Tab. B.1, §4.4.1)
  double max_torque = 60.0;   ///< max_steering_torque [N m] (Tab. B.3)
  double min_torque = -60.0;  ///< min_steering_torque [N m] (Tab. B.3 prints it without its sign)
  double max_angle_error = 0.5235987755982988;  ///< max_steering_angle_error, 30° [rad] (Tab. B.3)
};

/// Inputs of one controller step.
struct SteeringControllerInput {
  double target_angle = 0.0;      ///< δ_t, steering angle target [rad], CCW positive
  double target_rate = 0.0;       ///< δ̇_t, its rate [rad/s] (0 for a held target)
  double angle = 0.0;             ///< δ, measured steering angle [rad]
  double rate = 0.0;              ///< δ̇, steering rate (observer estimate) [rad/s]
  double restoring_torque = 0.0;  ///< M̂_r, restoring torque (observer estimate) [N m]
};

/// State of the controller: only the super-twisting integral.
struct SteeringControllerState {
  double integral = 0.0;  ///< z = ∫ W·s(σ) dτ [rad/s²]
};

/// Outputs of one controller step.
struct SteeringControllerOutput {
  double torque = 0.0;              ///< M, steering torque to apply, within the limits [N m]
  double unsaturated_torque = 0.0;  ///< M_res + M̂_r before the limit [N m]
  double resultant_torque = 0.0;  ///< M_res = J·δ̈ demanded by the sliding mode (eq. 4.41) [N m]
  double sigma = 0.0;             ///< σ = p·e + ė [rad/s] (eq. 4.40)
  double angle_error = 0.0;       ///< e = δ_t − δ [rad] (eq. 4.39)
  bool saturated = false;         ///< the torque was limited (flag of §4.3.5.2)
  bool angle_error_exceeded = false;  ///< |e| > max_angle_error (flag of §4.3.5.2)
  bool integral_frozen = false;       ///< anti-windup held z this step
};

/// The smoothed sign s(σ) = σ/(|σ| + ε) (eq. 4.35), ε > 0.
[[nodiscard]] inline double SmoothSign(double sigma, double epsilon) noexcept {
  return sigma / ((sigma < 0.0 ? -sigma : sigma) + epsilon);
}

/// One step of the super-twisting steering controller over the period dt [s] (> 0; dt ≤ 0
/// forms the torque and leaves z unchanged). noexcept, allocation-free; non-finite inputs give
/// a non-finite torque, which the loop counts (no exception).
[[nodiscard]] SteeringControllerOutput Step(const SteeringControllerParams& params,
                                            const SteeringControllerInput& input, double dt,
                                            SteeringControllerState* state) noexcept;

/// Problems of `params`, each "key: found …, expected …" with the keys listed above under
/// `prefix` (default `controller.steering`). Rejects non-finite values, inertia, U_s, p, ε,
/// max_torque or max_angle_error ≤ 0 and min_torque ≥ 0.
[[nodiscard]] std::vector<std::string> Validate(const SteeringControllerParams& params,
                                                std::string_view prefix = "controller.steering");

}  // namespace omnisteer
