#include "omnisteer/plant/tyre/relaxation.h"

#include <algorithm>
#include <cmath>

namespace omnisteer::plant {

namespace {

using lanes::Splat;

/// x(dt) of σ·dx/dt + v·x = u with x(0) = x0 and v ≥ 0, σ > 0 (exact for constant u, v).
[[gnu::always_inline]] inline Lanes FirstOrderStep(Lanes x0, Lanes u, Lanes v, Lanes sigma,
                                                   double dt) {
  const Lanes dt_over_sigma = dt / sigma;
  const Lanes z = v * dt_over_sigma;
  // decay = exp(−z) − 1 without cancellation; phi = (1 − exp(−z))/z → 1 as z → 0
  Lanes decay;
  Lanes phi;
  lanes::ExpDecay(z, &decay, &phi);
  return x0 * (1.0 + decay) + u * dt_over_sigma * phi;
}

Lanes Finite(Lanes x) { return lanes::SelectOrZero(lanes::IsFinite(x), x); }

}  // namespace

void ComputeRelaxationLengths(const MagicFormulaParams& params, Lanes fz, Lanes gamma,
                              Lanes* sigma_kappa, Lanes* sigma_alpha) noexcept {
  const LaneMask loaded = fz > 0.0;
  const TyreScalingParams& ls = params.scaling;
  const double r0 = params.dimension.unloaded_radius;
  const double fz0 = params.vertical.fnomin * ls.lfzo;
  // the lanes multiply by reciprocals of the parameters: no division on the load's path
  const double inv_fz0 = 1.0 / fz0;
  const Lanes dfz = (fz - fz0) * inv_fz0;
  const TyreLongitudinalParams& lon = params.longitudinal;
  const Lanes sk = lanes::Max(
      fz * (lon.ptx1 + lon.ptx2 * dfz) * lanes::Exp(-lon.ptx3 * dfz) * (r0 * inv_fz0) * ls.lsgkp, 0.0);
  Lanes sa = Splat(0.0);
  const TyreLateralParams& lat = params.lateral;
  if (lat.pty2 > 0.0) {
    // sin(2·atan(x)) = 2x/(1 + x²)
    const Lanes x = fz * (1.0 / (lat.pty2 * fz0));
    sa = lanes::Max(lat.pty1 * (2.0 * x / (1.0 + x * x)) *
                        (1.0 - lat.pky3 * lanes::Abs(gamma * ls.lgay)) * r0 * ls.lfzo * ls.lsgal,
                    0.0);
  }
  *sigma_kappa = lanes::SelectOrZero(loaded, Finite(sk));
  *sigma_alpha = lanes::SelectOrZero(loaded, Finite(sa));
}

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

Lanes Step(const RelaxationConstants& constants, const RelaxationLanesInput& input, double dt,
           Lanes* kappa, Lanes* tan_alpha) noexcept {
  const RelaxationParams& params = constants.params;
  const double max_tan = constants.max_tan_alpha;
  const Lanes speed = Finite(lanes::Abs(input.vx));
  const double step = std::isfinite(dt) ? std::max(dt, 0.0) : 0.0;
  const Lanes sigma_kappa = lanes::Max(Finite(input.sigma_kappa), params.min_length);
  const Lanes sigma_alpha = lanes::Max(Finite(input.sigma_alpha), params.min_length);

  // exact first-order lag of each slip
  const Lanes kappa_new =
      FirstOrderStep(*kappa, -Finite(input.slip_velocity_x), speed, sigma_kappa, step);
  const Lanes tan_alpha_new =
      FirstOrderStep(*tan_alpha, Finite(input.slip_velocity_y), speed, sigma_alpha, step);

  // a deflection beyond the slip range means the patch slides
  *kappa = lanes::Clamp(Finite(kappa_new), -params.max_abs_kappa, params.max_abs_kappa);
  *tan_alpha = lanes::Clamp(Finite(tan_alpha_new), -max_tan, max_tan);
  return lanes::Atan(*tan_alpha);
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
