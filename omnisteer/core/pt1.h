#pragma once
/// @file
/// First-order lag (PT1), the filter of the thesis's speed, body-angle and steering targets
/// (§4.3.4, §4.3.5.1, Tab. B.1, Tab. B.3: T_pt1_v, T_current_angle, T_steering_angle, ...).
///
/// Ports: input  — u, the signal to filter, held constant over the step (zero-order hold);
///        output — y, the filtered signal at the end of the step;
///        state  — y and whether it has been set;
///        params — the time constant T [s], compiled with the step length into a `Pt1Model`.
///
/// Maths: T·ẏ = u − y. For u held over a step of length dt the exact solution is
///   y(t + dt) = y(t) + (u − y(t))·(1 − exp(−dt/T)),
/// so the step response 1 − exp(−t/T) is reproduced at every sample for any dt (no
/// discretisation error, no stability limit on dt). T = 0 is a pass-through (y = u).
/// A state that has not been set yet takes the first input (y = u, no start-up transient).

#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "omnisteer/core/diagnostics.h"

namespace omnisteer {

/// Parameters of a PT1 filter.
struct Pt1Params {
  double time_constant = 0.0;  ///< T [s], ≥ 0; 0 passes the input through
};

/// A PT1 filter compiled for one step length dt (MakePt1Model): what its step needs, computed
/// once. Immutable; one model serves any number of states.
struct Pt1Model {
  double time_constant = 0.0;  ///< T [s]; 0 passes the input through
  double gain = 0.0;           ///< 1 − exp(−dt/T) [-]; 0 for dt ≤ 0 (the output holds)
};

/// The model of `params` at step length `dt` [s].
[[nodiscard]] inline Pt1Model MakePt1Model(const Pt1Params& params, double dt) noexcept {
  Pt1Model model;
  model.time_constant = params.time_constant;
  // exact zero-order-hold discretisation of T·ẏ = u − y
  if (params.time_constant > 0.0 && dt > 0.0) model.gain = -std::expm1(-dt / params.time_constant);
  return model;
}

/// State of a PT1 filter.
struct Pt1State {
  double y = 0.0;            ///< filtered value, unit of the input
  bool initialised = false;  ///< false: the next Step sets y to its input
};

/// Advances the filter by the model's dt with u held; returns y at the end of the step. A model
/// made for dt ≤ 0 leaves y unchanged (an uninitialised state still takes u).
[[nodiscard]] inline double Step(const Pt1Model& model, double u, Pt1State* state) noexcept {
  if (!state->initialised || model.time_constant <= 0.0) {
    state->y = u;
    state->initialised = true;
    return state->y;
  }
  state->y += (u - state->y) * model.gain;
  return state->y;
}

/// Rate of the filtered signal for input u, ẏ = (u − y)/T [unit/s]; 0 for T = 0 or an
/// unset state. Feeds a target rate to a controller that needs one (e.g. the steering target).
[[nodiscard]] inline double Derivative(const Pt1Model& model, double u,
                                       const Pt1State& state) noexcept {
  if (!state.initialised || model.time_constant <= 0.0) return 0.0;
  return (u - state.y) / model.time_constant;
}

/// Problems of `params`, each as "key: found …, expected …"; `key` names the time constant
/// in the scenario file (e.g. `controller.steering.target_filter_time_constant_s`).
[[nodiscard]] inline std::vector<std::string> Validate(const Pt1Params& params,
                                                       std::string_view key) {
  std::vector<std::string> problems;
  if (!(params.time_constant >= 0.0) || !std::isfinite(params.time_constant)) {
    problems.push_back(std::string(key) + ": found " + FormatSixDigits(params.time_constant) +
                       " s, expected a finite time constant >= 0 (0 passes the input through)");
  }
  return problems;
}

}  // namespace omnisteer
