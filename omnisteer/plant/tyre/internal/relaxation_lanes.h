#pragma once
/// @file
/// The relaxation step of omnisteer/plant/tyre/relaxation.h for several tyres at once, one per
/// lane (the vehicle step's form of it). Internal to the library: it is built with the library's
/// instruction set (omnisteer/core/internal/lanes.h) and not installed.

#include <algorithm>
#include <cmath>

#include "omnisteer/core/internal/lanes.h"
#include "omnisteer/plant/tyre/relaxation.h"

namespace omnisteer::plant {

namespace internal {

/// x(dt) of σ·dx/dt + v·x = u with x(0) = x0 and v ≥ 0, σ > 0 (exact for constant u, v);
/// of Lanes or Lanes8.
template <typename V>
[[gnu::always_inline]] inline V FirstOrderStep(V x0, V u, V v, V sigma, double dt) {
  const V dt_over_sigma = dt / sigma;
  const V z = v * dt_over_sigma;
  // decay = exp(−z) − 1 without cancellation; phi = (1 − exp(−z))/z → 1 as z → 0
  V decay;
  V phi;
  lanes::ExpDecay(z, &decay, &phi);
  return x0 * (1.0 + decay) + u * dt_over_sigma * phi;
}

/// x where finite, else 0.
[[gnu::always_inline]] inline Lanes Finite(Lanes x) { return lanes::SelectOrZero(lanes::IsFinite(x), x); }

}  // namespace internal

/// Relaxation lengths of several tyres at once (lane k: load fz[k], camber gamma[k]); each
/// lane equals `ComputeRelaxationLengths(params, fz[k], gamma[k])`.
[[gnu::always_inline]] inline void ComputeRelaxationLengths(const MagicFormulaParams& params,
                                                             Lanes fz, Lanes gamma,
                                                             Lanes* sigma_kappa,
                                                             Lanes* sigma_alpha) noexcept {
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
  Lanes sa = lanes::Splat(0.0);
  const TyreLateralParams& lat = params.lateral;
  if (lat.pty2 > 0.0) {
    // sin(2·atan(x)) = 2x/(1 + x²)
    const Lanes x = fz * (1.0 / (lat.pty2 * fz0));
    sa = lanes::Max(lat.pty1 * (2.0 * x / (1.0 + x * x)) *
                        (1.0 - lat.pky3 * lanes::Abs(gamma * ls.lgay)) * r0 * ls.lfzo * ls.lsgal,
                    0.0);
  }
  *sigma_kappa = lanes::SelectOrZero(loaded, internal::Finite(sk));
  *sigma_alpha = lanes::SelectOrZero(loaded, internal::Finite(sa));
}

/// Inputs of several tyres held over one step (fields as in `RelaxationInput`, one per lane).
struct RelaxationLanesInput {
  Lanes vx{};               ///< [m/s]
  Lanes slip_velocity_x{};  ///< Vsx [m/s]
  Lanes slip_velocity_y{};  ///< Vsy [m/s]
  Lanes sigma_kappa{};      ///< σκ [m]
  Lanes sigma_alpha{};      ///< σα [m]
};

/// Advances the transient slips of several tyres by `dt` [s]: lane k of `kappa` and
/// `tan_alpha` is the state of tyre k. Returns α' = atan(tan α') per lane. Each lane equals the
/// single-tyre `Step` (which is lane 0 of this one).
[[gnu::always_inline]] inline Lanes Step(const RelaxationConstants& constants,
                                         const RelaxationLanesInput& input, double dt,
                                         Lanes* kappa, Lanes* tan_alpha) noexcept {
  using internal::Finite;
  using internal::FirstOrderStep;
  const RelaxationParams& params = constants.params;
  const double max_tan = constants.max_tan_alpha;
  const Lanes speed = Finite(lanes::Abs(input.vx));
  const double step = std::isfinite(dt) ? std::max(dt, 0.0) : 0.0;
  const Lanes sigma_kappa = lanes::Max(Finite(input.sigma_kappa), params.min_length);
  const Lanes sigma_alpha = lanes::Max(Finite(input.sigma_alpha), params.min_length);

  // exact first-order lag of each slip; both in one register where it holds eight lanes
  const Lanes kappa_input = -Finite(input.slip_velocity_x);
  const Lanes alpha_input = Finite(input.slip_velocity_y);
  Lanes kappa_new;
  Lanes tan_alpha_new;
  if constexpr (kEightLanesInOneRegister) {
    using lanes::Join;
    const Lanes8 both = FirstOrderStep(Join(*kappa, *tan_alpha), Join(kappa_input, alpha_input),
                                       Join(speed, speed), Join(sigma_kappa, sigma_alpha), step);
    kappa_new = lanes::Low(both);
    tan_alpha_new = lanes::High(both);
  } else {
    kappa_new = FirstOrderStep(*kappa, kappa_input, speed, sigma_kappa, step);
    tan_alpha_new = FirstOrderStep(*tan_alpha, alpha_input, speed, sigma_alpha, step);
  }

  // a deflection beyond the slip range means the patch slides
  *kappa = lanes::Clamp(Finite(kappa_new), -params.max_abs_kappa, params.max_abs_kappa);
  *tan_alpha = lanes::Clamp(Finite(tan_alpha_new), -max_tan, max_tan);
  return lanes::Atan(*tan_alpha);
}

}  // namespace omnisteer::plant
