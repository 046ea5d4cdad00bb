#include "omnisteer/plant/tyre/relaxation.h"

#include <algorithm>
#include <cmath>

namespace omnisteer::plant {

namespace {

/// x(dt) of σ·dx/dt + v·x = u with x(0) = x0 and v ≥ 0, σ > 0 (exact for constant u, v).
double FirstOrderStep(double x0, double u, double v, double sigma, double dt) {
  const double z = v * dt / sigma;
  // decay = exp(−z) − 1 without cancellation; phi = (1 − exp(−z))/z → 1 as z → 0
  const double decay = std::expm1(-z);
  const double phi = z > 1e-12 ? -decay / z : 1.0 - 0.5 * z;
  return x0 * (1.0 + decay) + u * dt / sigma * phi;
}

double Finite(double x) { return std::isfinite(x) ? x : 0.0; }

}  // namespace

RelaxationLengths ComputeRelaxationLengths(const MagicFormulaParams& params, double fz,
                                           double gamma) noexcept {
  RelaxationLengths out;
  if (!(fz > 0.0)) return out;
  const TyreScalingParams& ls = params.scaling;
  const double r0 = params.dimension.unloaded_radius;
  const double fz0 = params.vertical.fnomin * ls.lfzo;
  const double dfz = (fz - fz0) / fz0;
  const TyreLongitudinalParams& lon = params.longitudinal;
  out.sigma_kappa = std::max(
      fz * (lon.ptx1 + lon.ptx2 * dfz) * std::exp(-lon.ptx3 * dfz) * (r0 / fz0) * ls.lsgkp, 0.0);
  const TyreLateralParams& lat = params.lateral;
  if (lat.pty2 > 0.0) {
    // sin(2·atan(x)) = 2x/(1 + x²)
    const double x = fz / (lat.pty2 * fz0);
    out.sigma_alpha =
        std::max(lat.pty1 * (2.0 * x / (1.0 + x * x)) *
                     (1.0 - lat.pky3 * std::abs(gamma * ls.lgay)) * r0 * ls.lfzo * ls.lsgal,
                 0.0);
  }
  out.sigma_kappa = Finite(out.sigma_kappa);
  out.sigma_alpha = Finite(out.sigma_alpha);
  return out;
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

namespace {

RelaxationOutput StepWithBound(const RelaxationParams& params, double max_tan,
                               const RelaxationInput& input, double dt,
                               RelaxationState* state) noexcept {
  const double speed = Finite(std::abs(input.vx));
  const double step = std::isfinite(dt) ? std::max(dt, 0.0) : 0.0;
  const double sigma_kappa = std::max(Finite(input.lengths.sigma_kappa), params.min_length);
  const double sigma_alpha = std::max(Finite(input.lengths.sigma_alpha), params.min_length);

  // exact first-order lag of each slip
  const double kappa =
      FirstOrderStep(state->kappa, -Finite(input.slip_velocity_x), speed, sigma_kappa, step);
  const double tan_alpha =
      FirstOrderStep(state->tan_alpha, Finite(input.slip_velocity_y), speed, sigma_alpha, step);

  // a deflection beyond the slip range means the patch slides
  state->kappa = std::clamp(Finite(kappa), -params.max_abs_kappa, params.max_abs_kappa);
  state->tan_alpha = std::clamp(Finite(tan_alpha), -max_tan, max_tan);

  RelaxationOutput out;
  out.kappa = state->kappa;
  out.alpha = std::atan(state->tan_alpha);
  out.tan_alpha = state->tan_alpha;
  return out;
}

}  // namespace

RelaxationOutput Step(const RelaxationParams& params, const RelaxationInput& input, double dt,
                      RelaxationState* state) noexcept {
  return StepWithBound(params, std::tan(params.max_abs_alpha), input, dt, state);
}

RelaxationOutput Step(const RelaxationConstants& constants, const RelaxationInput& input, double dt,
                      RelaxationState* state) noexcept {
  return StepWithBound(constants.params, constants.max_tan_alpha, input, dt, state);
}

}  // namespace omnisteer::plant
