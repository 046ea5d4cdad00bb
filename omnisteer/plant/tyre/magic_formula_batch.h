#pragma once
/// @file
/// The combined-slip Magic Formula (magic_formula.h) for up to `kMaxTyreBatch` tyres of one
/// file in one call, on structure-of-arrays inputs: the per-load terms and Fx, Fy, Mz, My
/// are computed in loops over the tyre index that the compiler vectorises (two tyres per
/// SSE2 vector), with the branch-free `LaneAtan`, `LaneSin`, `LaneCos`, `LaneExp` of
/// omnisteer/core/fast_math.h instead of <cmath> calls.
///
/// Same equations, clamps and special cases as `ComputeMagicFormulaLoad` followed by the
/// fast-path `EvaluateMagicFormula(params, constants, load, slip)` with
/// `SlipCombination::kCombined`; the results agree with that path to 1e-12 relative to the
/// force scale (tested, see test/magic_formula_batch_test.cc; they differ only by the
/// rounding of the elementary functions) and are bit-identical from run to run. The slip
/// angle is taken from its tangent (α = atan(tan α), within the file's range).
/// `noexcept`, allocates nothing.

#include <array>
#include <cstddef>

#include "omnisteer/plant/tyre/magic_formula.h"
#include "omnisteer/plant/tyre/magic_formula_params.h"

namespace omnisteer::plant {

/// Largest number of tyres of one batch (the most wheels of a vehicle).
inline constexpr std::size_t kMaxTyreBatch = 8;

/// Inputs of a batch, one entry per tyre (entries from `count` on are ignored).
struct MagicFormulaBatchInput {
  std::array<double, kMaxTyreBatch> fz{};         ///< vertical load [N] (≤ 0: no force)
  std::array<double, kMaxTyreBatch> kappa{};      ///< κ: slip ratio [-]
  std::array<double, kMaxTyreBatch> tan_alpha{};  ///< tan α: tangent of the slip angle [-]
  std::array<double, kMaxTyreBatch> gamma{};      ///< γ: camber [rad]
  std::array<double, kMaxTyreBatch> vx{};         ///< wheel-centre speed [m/s] (My only)
  std::array<double, kMaxTyreBatch> mu{};         ///< road friction scale (≥ 0)
};

/// Forces and moments of a batch (axes as in magic_formula.h); zero for tyres out of
/// contact, with non-finite inputs and from `count` on.
struct MagicFormulaBatchOutput {
  std::array<double, kMaxTyreBatch> fx{};  ///< longitudinal force [N]
  std::array<double, kMaxTyreBatch> fy{};  ///< lateral force [N]
  std::array<double, kMaxTyreBatch> mz{};  ///< aligning moment [N m]
  std::array<double, kMaxTyreBatch> my{};  ///< rolling resistance moment [N m]
};

/// Whether `params` suits the batch: the shape factors Cx, Cy, RCX1, RCY1, QCZ1 and RVY5
/// are below 1e4 in magnitude (so every sine and cosine argument stays inside the range of
/// `LaneSin`/`LaneCos`). Otherwise use the scalar path.
[[nodiscard]] bool MagicFormulaBatchSupported(const MagicFormulaParams& params,
                                              const MagicFormulaConstants& constants) noexcept;

/// Evaluates `count` (≤ kMaxTyreBatch, larger is cut) combined-slip tyres of `params`
/// (`constants` made from it) into `out`; requires `MagicFormulaBatchSupported`.
void EvaluateMagicFormulaBatch(const MagicFormulaParams& params,
                               const MagicFormulaConstants& constants, std::size_t count,
                               const MagicFormulaBatchInput& input,
                               MagicFormulaBatchOutput* out) noexcept;

}  // namespace omnisteer::plant
