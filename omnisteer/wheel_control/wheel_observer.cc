#include "omnisteer/wheel_control/wheel_observer.h"

#include <cmath>

#include "omnisteer/core/param_check.h"

namespace omnisteer {

std::array<double, 2> WheelObserverContinuousGain(double inertia,
                                                  const std::array<double, 2>& poles) noexcept {
  // eq. B.44–B.45
  return {-(poles[0] + poles[1]), -inertia * poles[0] * poles[1]};
}

std::array<double, 2> WheelObserverPredictorGain(double inertia, const std::array<double, 2>& poles,
                                                 double period) noexcept {
  const double g1 = -std::expm1(poles[0] * period);  // 1 − z₁
  const double g2 = -std::expm1(poles[1] * period);  // 1 − z₂
  // Ackermann's formula for Φ = I + N (N² = 0), closed form
  return {g1 + g2, -inertia * g1 * g2 / period};
}

namespace {

// L_c = Φ⁻¹·L_p with Φ⁻¹ = I − N = [1 h/J; 0 1]
std::array<double, 2> CorrectionGain(double inertia, const std::array<double, 2>& predictor,
                                     double period) noexcept {
  return {predictor[0] + period / inertia * predictor[1], predictor[1]};
}

}  // namespace

WheelObserverModel MakeWheelObserverModel(const WheelObserverParams& params) {
  ThrowIfAnyText(Validate(params));
  WheelObserverModel model;
  model.params = params;
  model.continuous_gain = WheelObserverContinuousGain(params.inertia, params.poles);
  model.predictor_gain = WheelObserverPredictorGain(params.inertia, params.poles, params.period);
  model.correction_gain = CorrectionGain(params.inertia, model.predictor_gain, params.period);
  return model;
}

WheelObserverOutput Step(const WheelObserverModel& model, const WheelObserverInput& input,
                         double dt, WheelObserverState* state) noexcept {
  WheelObserverOutput out;
  if (!state->initialised) {
    // start at the measured speed with no restoring torque
    *state = WheelObserverState{input.speed, 0.0, true};
  } else if (dt > 0.0) {
    const double h = dt;
    const bool nominal = std::fabs(h - model.params.period) <= 1e-12 * model.params.period;
    const std::array<double, 2> gain =
        nominal ? model.correction_gain
                : CorrectionGain(
                      model.params.inertia,
                      WheelObserverPredictorGain(model.params.inertia, model.params.poles, h), h);
    // prediction with the exact sampled model, M held over the period
    const double speed =
        state->speed + h / model.params.inertia * (input.torque - state->restoring_torque);
    // correction with this sample
    out.innovation = input.speed - speed;
    state->speed = speed + gain[0] * out.innovation;
    state->restoring_torque += gain[1] * out.innovation;
  }
  out.speed = state->speed;
  out.restoring_torque = state->restoring_torque;
  return out;
}

std::vector<std::string> Validate(const WheelObserverParams& params, std::string_view prefix) {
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
