#pragma once
/// @file
/// First-order slip relaxation: the "transient properties" of the Magic Formula tyre
/// (Pacejka, "Tyre and Vehicle Dynamics", §7.2; PAC2002 USE_MODE +10).
///
/// Block: input `RelaxationInput` (wheel-centre speed, slip velocities, relaxation
/// lengths), parameters `RelaxationParams`, state `RelaxationState` (the transient slips),
/// output `RelaxationOutput` (the slips to feed into `EvaluateMagicFormula`).
///
/// The contact patch lags the rim like a string of length σ:
///   σκ·dκ'/dt + |Vx|·κ' = −Vsx,        σα·d(tan α')/dt + |Vx|·tan α' = Vsy,
/// with Vsx = Vx − Ω·Re and Vsy the slip velocities of the contact point (ISO axes, see
/// magic_formula.h). In steady state κ' = −Vsx/|Vx| and tan α' = Vsy/|Vx|, the usual slips.
/// Written this way nothing is divided by Vx: at standstill the state is the patch
/// deflection over σ (a spring), so the equations stay well-posed at Vx → 0.
///
/// `Step` integrates the equation exactly over `dt` for inputs held constant
/// (x(t+dt) = x_ss + (x − x_ss)·exp(−|Vx|·dt/σ), written with expm1 so that |Vx| = 0 is
/// the limit x += u·dt/σ), so it is stable for every dt and speed. Relaxation lengths
/// below `min_length` are raised to it (σ → 0 at Fz → 0), and the state is limited to
/// the slip range of the tyre file so that a standing tyre pushed sideways saturates
/// (the patch slides) instead of winding up.

#include <algorithm>
#include <cmath>

#include "omnisteer/plant/tyre/magic_formula_params.h"

namespace omnisteer::plant {

/// Constant parameters of the relaxation block.
struct RelaxationParams {
  double min_length = 0.01;    ///< lower bound of σκ and σα [m] (> 0)
  double max_abs_kappa = 1.5;  ///< bound of |κ'| [-] (KPUMAX of the file)
  double max_abs_alpha = 1.5;  ///< bound of |α'| [rad] (< π/2; ALPMAX of the file)
};

/// Relaxation lengths at one operating point.
struct RelaxationLengths {
  double sigma_kappa = 0.0;  ///< σκ: longitudinal relaxation length [m]
  double sigma_alpha = 0.0;  ///< σα: lateral relaxation length [m]
};

/// Inputs held over one step.
struct RelaxationInput {
  double vx = 0.0;               ///< longitudinal speed of the wheel centre [m/s]
  double slip_velocity_x = 0.0;  ///< Vsx = Vx − Ω·Re [m/s] (negative when driving)
  double slip_velocity_y = 0.0;  ///< Vsy: lateral slip velocity of the contact point [m/s]
  RelaxationLengths lengths;  ///< σκ, σα at the current load (see `ComputeRelaxationLengths`)
};

/// The transient slips.
struct RelaxationState {
  double kappa = 0.0;      ///< κ': transient slip ratio [-]
  double tan_alpha = 0.0;  ///< tan α': tangent of the transient slip angle [-]
};

/// What the Magic Formula is evaluated with.
struct RelaxationOutput {
  double kappa = 0.0;      ///< κ' [-]
  double alpha = 0.0;      ///< α' = atan(tan α') [rad]
  double tan_alpha = 0.0;  ///< tan α' [-] (the state after the step)
};

/// `RelaxationParams` with the per-step constant tan(max_abs_alpha) derived once
/// (`MakeRelaxationConstants`); rebuild after changing the params.
struct RelaxationConstants {
  RelaxationParams params;     ///< the parameters they were made from
  double max_tan_alpha = 0.0;  ///< tan(max_abs_alpha) [-]: bound of |tan α'|
};

/// The constants of `params`.
[[nodiscard]] RelaxationConstants MakeRelaxationConstants(const RelaxationParams& params) noexcept;

/// Relaxation lengths of PAC2002 at load `fz` [N] and camber `gamma` [rad]:
/// σκ = Fz·(PTX1 + PTX2·dfz)·exp(−PTX3·dfz)·(R0/Fz0')·LSGKP,
/// σα = PTY1·sin(2·atan(Fz/(PTY2·Fz0')))·(1 − PKY3·|γ|)·R0·LFZO·LSGAL (both ≥ 0;
/// 0 when the file has no PTX / PTY keys, then `min_length` applies).
[[nodiscard]] RelaxationLengths ComputeRelaxationLengths(const MagicFormulaParams& params,
                                                         double fz, double gamma) noexcept;

/// `RelaxationParams` with the slip bounds of the tyre file.
[[nodiscard]] RelaxationParams MakeRelaxationParams(const MagicFormulaParams& params);

/// Advances the transient slips by `dt` [s] (≥ 0) and returns them.
RelaxationOutput Step(const RelaxationParams& params, const RelaxationInput& input, double dt,
                      RelaxationState* state) noexcept;

/// The same step with the bound precomputed (bit-identical to the overload above).
RelaxationOutput Step(const RelaxationConstants& constants, const RelaxationInput& input, double dt,
                      RelaxationState* state) noexcept;

}  // namespace omnisteer::plant
