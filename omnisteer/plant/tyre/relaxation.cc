#include "omnisteer/plant/tyre/relaxation.h"

#include <algorithm>
#include <cmath>

#include "omnisteer/core/internal/lanes.h"
#include "omnisteer/plant/tyre/internal/relaxation_lanes.h"

namespace omnisteer::plant {

using lanes::Splat;

RelaxationLengths ComputeRelaxationLengths(const MagicFormulaParams& params, double fz,
                                           double gamma) noexcept {
  Lanes sk;
  Lanes sa;
  ComputeRelaxationLengths(params, Splat(fz), Splat(gamma), &sk, &sa);
  return {sk[0], sa[0]};
}

RelaxationParams MakeRelaxationParams(const MagicFormulaParams& params) {
  RelaxationParams p;
  p.max_abs_kappa = std::max(std::abs(params.ranges.kpumin), std::abs(params.ranges.kpumax));
  p.max_abs_alpha =
      std::min(std::max(std::abs(params.ranges.alpmin), std::abs(params.ranges.alpmax)), 1.5);
  return p;
}

RelaxationConstants MakeRelaxationConstants(const RelaxationParams& params) noexcept {
  RelaxationConstants c;
  c.params = params;
  c.max_tan_alpha = std::tan(params.max_abs_alpha);
  return c;
}

RelaxationOutput Step(const RelaxationConstants& constants, const RelaxationInput& input, double dt,
                      RelaxationState* state) noexcept {
  RelaxationLanesInput in;
  in.vx = Splat(input.vx);
  in.slip_velocity_x = Splat(input.slip_velocity_x);
  in.slip_velocity_y = Splat(input.slip_velocity_y);
  in.sigma_kappa = Splat(input.lengths.sigma_kappa);
  in.sigma_alpha = Splat(input.lengths.sigma_alpha);
  Lanes kappa = Splat(state->kappa);
  Lanes tan_alpha = Splat(state->tan_alpha);
  const Lanes alpha = Step(constants, in, dt, &kappa, &tan_alpha);
  state->kappa = kappa[0];
  state->tan_alpha = tan_alpha[0];
  RelaxationOutput out;
  out.kappa = kappa[0];
  out.alpha = alpha[0];
  out.tan_alpha = tan_alpha[0];
  return out;
}

RelaxationOutput Step(const RelaxationParams& params, const RelaxationInput& input, double dt,
                      RelaxationState* state) noexcept {
  return Step(MakeRelaxationConstants(params), input, dt, state);
}

}  // namespace omnisteer::plant
