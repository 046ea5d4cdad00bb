#include "omnisteer/wheel_control/steering_observer.h"

#include <cmath>

#include "omnisteer/core/param_check.h"

namespace omnisteer {

std::array<double, 3> SteeringObserverContinuousGain(double inertia,
                                                     const std::array<double, 3>& poles) noexcept {
  const auto& [l1, l2, l3] = poles;
  // eq. B.31–B.33
  return {-(l1 + l2 + l3), l1 * l2 + l2 * l3 + l1 * l3, inertia * l1 * l2 * l3};
}

std::array<double, 3> SteeringObserverPredictorGain(double inertia,
                                                    const std::array<double, 3>& poles,
                                                    double period) noexcept {
  // 1 − z_i with z_i = exp(λ_i·h), without cancellation for small λ·h
  const double g1 = -std::expm1(poles[0] * period);
  const double g2 = -std::expm1(poles[1] * period);
  const double g3 = -std::expm1(poles[2] * period);
  const double alpha0 = g1 * g2 * g3;                 // P(1)
  const double alpha1 = g1 * g2 + g2 * g3 + g1 * g3;  // P'(1)
  const double alpha2 = g1 + g2 + g3;                 // P''(1)/2
  // Ackermann's formula for Φ = I + N (N³ = 0), closed form
  return {alpha2, (alpha1 - 0.5 * alpha0) / period, -inertia * alpha0 / (period * period)};
}

namespace {

// L_c = Φ⁻¹·L_p with Φ⁻¹ = I − N + N² = [1 −h −h²/2J; 0 1 h/J; 0 0 1]
std::array<double, 3> CorrectionGain(double inertia, const std::array<double, 3>& predictor,
                                     double period) noexcept {
  const double a = 1.0 / inertia;
  const double h = period;
  return {predictor[0] - h * predictor[1] - 0.5 * a * h * h * predictor[2],
          predictor[1] + a * h * predictor[2], predictor[2]};
}

}  // namespace

SteeringObserverModel MakeSteeringObserverModel(const SteeringObserverParams& params) {
  ThrowIfAnyText(Validate(params));
  SteeringObserverModel model;
  model.params = params;
  model.continuous_gain = SteeringObserverContinuousGain(params.inertia, params.poles);
  model.predictor_gain = SteeringObserverPredictorGain(params.inertia, params.poles, params.period);
  model.correction_gain = CorrectionGain(params.inertia, model.predictor_gain, params.period);
  return model;
}

SteeringObserverOutput Step(const SteeringObserverModel& model, const SteeringObserverInput& input,
                            double dt, SteeringObserverState* state) noexcept {
  SteeringObserverOutput out;
  if (!state->initialised) {
    // start at the measured angle, at rest, with no restoring torque
    *state = SteeringObserverState{input.angle, 0.0, 0.0, true};
  } else if (dt > 0.0) {
    const double h = dt;
    const double a = 1.0 / model.params.inertia;
    const bool nominal = std::fabs(h - model.params.period) <= 1e-12 * model.params.period;
    const std::array<double, 3> gain =
        nominal
            ? model.correction_gain
            : CorrectionGain(
                  model.params.inertia,
                  SteeringObserverPredictorGain(model.params.inertia, model.params.poles, h), h);
    // prediction with the exact sampled model, M held over the period
    const double acceleration = a * (input.torque - state->restoring_torque);
    const double angle = state->angle + h * state->rate + 0.5 * h * h * acceleration;
    const double rate = state->rate + h * acceleration;
    // correction with this sample
    out.innovation = input.angle - angle;
    state->angle = angle + gain[0] * out.innovation;
    state->rate = rate + gain[1] * out.innovation;
    state->restoring_torque += gain[2] * out.innovation;
  }
  out.angle = state->angle;
  out.rate = state->rate;
  out.restoring_torque = state->restoring_torque;
  return out;
}

std::vector<std::string> Validate(const SteeringObserverParams& params, std::string_view prefix) {
  using namespace param_check;
  std::vector<std::string> problems;
  RequirePositive(&problems, prefix, "inertia_kgm2", params.inertia, "kg m^2");
  for (std::size_t i = 0; i < params.poles.size(); ++i) {
    RequireStablePole(&problems, prefix, "observer_poles", i, params.poles[i]);
  }
  RequirePositive(&problems, "controller", "period_s", params.period, "s");
  return problems;
}

}  // namespace omnisteer
