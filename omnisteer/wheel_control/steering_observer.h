#pragma once
/// @file
/// Luenberger observer of the steering restoring torque, three states (App. B.4.1–B.4.2,
/// eq. B.21–B.33, Tab. B.3).
///
/// Ports: input  — measured steering angle y = δ [rad] at the sample, and the steering torque M
///                 [N m] that was applied (held) over the period that just ended;
///        output — estimates δ̂, δ̂̇ and M̂_r (the restoring torque fed forward by the steering
///                 controller), and the innovation y − δ̂⁻;
///        state  — x̂ = [δ̂, δ̂̇, M̂_r] (eq. B.27);
///        params — SteeringObserverParams, compiled into a SteeringObserverModel (the gains);
///        period — the controller period (T_csim = 5 ms, Tab. B.3).
///
/// Model (eq. 4.38, B.22–B.26): ẋ = A·x + B·M, y = C·x with x = [δ, δ̇, M_r], Ṁ_r = 0,
///   A = [0 1 0; 0 0 −1/J; 0 0 0],  B = [0; 1/J; 0],  C = [1 0 0].
/// Continuous gain (eq. B.30–B.33), the closed form of Ackermann's formula for this chain:
///   det(sI − A + L·C) = s³ + l₁s² + l₂s − l₃/J = (s − λ₁)(s − λ₂)(s − λ₃) gives
///   l₁ = −(λ₁ + λ₂ + λ₃),  l₂ = λ₁λ₂ + λ₂λ₃ + λ₁λ₃,  l₃ = J·λ₁λ₂λ₃.
///
/// Discretisation (exact): A is nilpotent (A³ = 0), so for M held over a period h the sampled
/// plant is exactly x⁺ = Φ·x + Γ·M with Φ = I + A·h + A²h²/2 and Γ = [h²/2J; h/J; 0]. The
/// discrete observer is designed on that model with each pole mapped to z_i = exp(λ_i·h), so its
/// error decays with exactly the continuous poles at the samples, for any h (no stability limit
/// on h, no bias at constant acceleration, unlike forward Euler). Ackermann's formula
/// L_p = P(Φ)·O⁻¹·e₃ with P(z) = ∏(z − z_i), O = [C; CΦ; CΦ²], Φ = I + N, has the closed form
///   L_p = [α₂,  (α₁ − α₀/2)/h,  −J·α₀/h²],
///   α₀ = ∏(1 − z_i),  α₁ = Σ_i ∏_{j≠i}(1 − z_j),  α₂ = Σ(1 − z_i)
/// (α₀ = P(1), α₁ = P′(1), α₂ = P″(1)/2). As h → 0, L_p/h → the continuous gain above.
/// The step is the current-estimator form (the sample y[k] enters the estimate of the same step):
///   x̂⁻ = Φ·x̂ + Γ·M,   x̂ = x̂⁻ + L_c·(y − C·x̂⁻),   L_c = Φ⁻¹·L_p,
/// whose error e⁺ = (I − L_c·C)·Φ·e has the eigenvalues of Φ − L_p·C, i.e. exp(λ_i·h).
///
/// Scenario keys (prefix `controller.steering`): inertia_kgm2, observer_poles[0..2]; the period is
/// `controller.period_s`.

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace omnisteer {

/// Parameters of the steering observer; defaults from Tab. B.3 and B.4.
struct SteeringObserverParams {
  double inertia = 3.2674;  ///< J_δ about the steering axis [kg m²] (Tab. B.4)
  std::array<double, 3> poles{-5.0, -5.0, -5.0};  ///< λ_Bδ1,2,3, real, < 0 [1/s] (Tab. B.3)
  double period = 0.005;                          ///< h, sampling period = T_csim [s] (Tab. B.3)
};

/// The compiled observer: parameters and gains computed once (MakeSteeringObserverModel).
struct SteeringObserverModel {
  SteeringObserverParams params;
  std::array<double, 3> continuous_gain{};  ///< L_δ = [l₁, l₂, l₃] (eq. B.31–B.33)
  std::array<double, 3> predictor_gain{};   ///< L_p for params.period (poles exp(λ_i·h))
  std::array<double, 3> correction_gain{};  ///< L_c = Φ⁻¹·L_p, used by Step
};

/// Inputs of one observer step.
struct SteeringObserverInput {
  double angle = 0.0;   ///< y = δ, measured steering angle at this sample [rad]
  double torque = 0.0;  ///< M, steering torque applied over the period that just ended [N m]
};

/// State of the observer.
struct SteeringObserverState {
  double angle = 0.0;             ///< δ̂ [rad]
  double rate = 0.0;              ///< δ̂̇ [rad/s]
  double restoring_torque = 0.0;  ///< M̂_r [N m]
  bool initialised = false;       ///< false: the next Step starts at [y, 0, 0] without update
};

/// Outputs of one observer step.
struct SteeringObserverOutput {
  double angle = 0.0;             ///< δ̂ [rad]
  double rate = 0.0;              ///< δ̂̇ [rad/s]
  double restoring_torque = 0.0;  ///< M̂_r [N m]
  double innovation = 0.0;        ///< y − δ̂⁻, the prediction error of the angle [rad]
};

/// Continuous gain L_δ (eq. B.31–B.33) for real poles.
[[nodiscard]] std::array<double, 3> SteeringObserverContinuousGain(
    double inertia, const std::array<double, 3>& poles) noexcept;

/// Discrete predictor gain L_p placing the eigenvalues of Φ − L_p·C at exp(λ_i·h), h > 0.
[[nodiscard]] std::array<double, 3> SteeringObserverPredictorGain(
    double inertia, const std::array<double, 3>& poles, double period) noexcept;

/// Validates `params` (throws InputError with every problem of Validate) and computes the gains.
[[nodiscard]] SteeringObserverModel MakeSteeringObserverModel(const SteeringObserverParams& params);

/// One observer step over dt [s]. dt equal to the model's period uses the precomputed gain;
/// another dt > 0 computes the gain for that dt on the fly (same exactness, a few exp more);
/// dt ≤ 0 returns the current estimate. noexcept, allocation-free.
[[nodiscard]] SteeringObserverOutput Step(const SteeringObserverModel& model,
                                          const SteeringObserverInput& input, double dt,
                                          SteeringObserverState* state) noexcept;

/// Problems of `params`, each "key: found …, expected …": inertia ≤ 0, a pole ≥ 0 (right
/// half-plane or at 0) or non-finite, period ≤ 0.
[[nodiscard]] std::vector<std::string> Validate(const SteeringObserverParams& params,
                                                std::string_view prefix = "controller.steering");

}  // namespace omnisteer
