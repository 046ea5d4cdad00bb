#pragma once
/// @file
/// Luenberger observer of the drive restoring torque, two states (App. B.4.1, B.4.3,
/// eq. B.34–B.45, Tab. B.3).
///
/// Ports: input  — measured wheel speed y = ω [rad/s] at the sample, and the drive torque M
///                 [N m] at the wheel that was applied (held) over the period that just ended;
///        output — estimates ω̂ and M̂_r (fed forward by the wheel-speed controller) and the
///                 innovation y − ω̂⁻;
///        state  — x̂ = [ω̂, M̂_r] (eq. B.40);
///        params — WheelObserverParams, compiled into a WheelObserverModel (the gains);
///        period — the controller period (T_csim = 5 ms, Tab. B.3).
///
/// Model (eq. 4.42, B.35–B.39): ẋ = A·x + B·M, y = C·x with x = [ω, M_r], Ṁ_r = 0,
///   A = [0 −1/J; 0 0],  B = [1/J; 0],  C = [1 0].
/// Continuous gain (eq. B.43–B.45): det(sI − A + L·C) = s² + l₁s − l₂/J = (s − λ₁)(s − λ₂):
///   l₁ = −(λ₁ + λ₂),  l₂ = −J·λ₁λ₂.
///
/// Discretisation (exact, as for the steering observer): A² = 0, so for M held over h the sampled
/// plant is x⁺ = Φ·x + Γ·M with Φ = I + A·h, Γ = [h/J; 0]. Poles mapped to z_i = exp(λ_i·h);
/// Ackermann's formula L_p = P(Φ)·O⁻¹·e₂, O = [C; CΦ], in closed form
///   L_p = [α₁,  −J·α₀/h],  α₀ = (1 − z₁)(1 − z₂),  α₁ = (1 − z₁) + (1 − z₂),
/// and the current-estimator step x̂⁻ = Φ·x̂ + Γ·M, x̂ = x̂⁻ + L_c·(y − C·x̂⁻), L_c = Φ⁻¹·L_p,
/// whose error decays with the eigenvalues exp(λ_i·h) of Φ − L_p·C.
///
/// Scenario keys (prefix `controller.wheel`): inertia_kgm2, observer_poles[0..1]; the period is
/// `controller.period_s`.

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace omnisteer {

/// Parameters of the wheel observer; defaults from Tab. B.3 and B.4.
struct WheelObserverParams {
  double inertia = 1.3154;                    ///< J_ω about the spin axis [kg m²] (Tab. B.4)
  std::array<double, 2> poles{-25.0, -25.0};  ///< λ_Bω1,2, real, < 0 [1/s] (Tab. B.3)
  double period = 0.005;                      ///< h, sampling period = T_csim [s] (Tab. B.3)
};

/// The compiled observer: parameters and gains computed once (MakeWheelObserverModel).
struct WheelObserverModel {
  WheelObserverParams params;
  std::array<double, 2> continuous_gain{};  ///< L_ω = [l₁, l₂] (eq. B.44–B.45)
  std::array<double, 2> predictor_gain{};   ///< L_p for params.period (poles exp(λ_i·h))
  std::array<double, 2> correction_gain{};  ///< L_c = Φ⁻¹·L_p, used by Step
};

/// Inputs of one observer step.
struct WheelObserverInput {
  double speed = 0.0;   ///< y = ω, measured wheel speed at this sample [rad/s]
  double torque = 0.0;  ///< M, drive torque at the wheel applied over the last period [N m]
};

/// State of the observer.
struct WheelObserverState {
  double speed = 0.0;             ///< ω̂ [rad/s]
  double restoring_torque = 0.0;  ///< M̂_r [N m], positive resists forward rolling
  bool initialised = false;       ///< false: the next Step starts at [y, 0] without update
};

/// Outputs of one observer step.
struct WheelObserverOutput {
  double speed = 0.0;             ///< ω̂ [rad/s]
  double restoring_torque = 0.0;  ///< M̂_r [N m]
  double innovation = 0.0;        ///< y − ω̂⁻ [rad/s]
};

/// Continuous gain L_ω (eq. B.44–B.45) for real poles.
[[nodiscard]] std::array<double, 2> WheelObserverContinuousGain(
    double inertia, const std::array<double, 2>& poles) noexcept;

/// Discrete predictor gain L_p placing the eigenvalues of Φ − L_p·C at exp(λ_i·h), h > 0.
[[nodiscard]] std::array<double, 2> WheelObserverPredictorGain(double inertia,
                                                               const std::array<double, 2>& poles,
                                                               double period) noexcept;

/// Validates `params` (throws InputError with every problem of Validate) and computes the gains.
[[nodiscard]] WheelObserverModel MakeWheelObserverModel(const WheelObserverParams& params);

/// One observer step over dt [s]; as the steering observer's Step. noexcept, allocation-free.
[[nodiscard]] WheelObserverOutput Step(const WheelObserverModel& model,
                                       const WheelObserverInput& input, double dt,
                                       WheelObserverState* state) noexcept;

/// Problems of `params`, each "key: found …, expected …": inertia ≤ 0, a pole ≥ 0 or
/// non-finite, period ≤ 0.
[[nodiscard]] std::vector<std::string> Validate(const WheelObserverParams& params,
                                                std::string_view prefix = "controller.wheel");

}  // namespace omnisteer
