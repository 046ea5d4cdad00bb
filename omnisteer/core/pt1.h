#pragma once
/// @file
/// First-order lag (PT1), the filter of the thesis's speed, body-angle and steering targets
/// (§4.3.4, §4.3.5.1, Tab. B.1, Tab. B.3: T_pt1_v, T_current_angle, T_steering_angle, ...).
///
/// Ports: input  — u, the signal to filter, held constant over the step (zero-order hold);
///        output — y, the filtered signal at the end of the step;
///        state  — y and whether it has been set;
///        params — the time constant T [s].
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

/// State of a PT1 filter.
struct Pt1State {
  double y = 0.0;            ///< filtered value, unit of the input
  bool initialised = false;  ///< false: the next Step sets y to its input
  double gain_dt = -1.0;     ///< dt and T of `gain` (the last step's; −1: none yet)
  double gain_time_constant = -1.0;
  double gain = 0.0;  ///< 1 − exp(−dt/T), kept while dt and T stay the same
};

/// Advances the filter by dt [s] (≥ 0) with u held; returns y at the end of the step.
/// dt ≤ 0 leaves y unchanged (an uninitialised state still takes u).
[[nodiscard]] inline double Step(const Pt1Params& params, double u, double dt,
                                 Pt1State* state) noexcept {
  if (!state->initialised || params.time_constant <= 0.0) {
    state->y = u;
    state->initialised = true;
    return state->y;
  }
  if (dt > 0.0) {
    // exact zero-order-hold discretisation of T·ẏ = u − y
    if (dt != state->gain_dt || params.time_constant != state->gain_time_constant) {
      state->gain = -std::expm1(-dt / params.time_constant);
      state->gain_dt = dt;
      state->gain_time_constant = params.time_constant;
    }
    state->y += (u - state->y) * state->gain;
  }
  return state->y;
}

/// Rate of the filtered signal for input u, ẏ = (u − y)/T [unit/s]; 0 for T = 0 or an
/// unset state. Feeds a target rate to a controller that needs one (e.g. the steering target).
[[nodiscard]] inline double Derivative(const Pt1Params& params, double u,
                                       const Pt1State& state) noexcept {
  if (!state.initialised || params.time_constant <= 0.0) return 0.0;
  return (u - state.y) / params.time_constant;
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
