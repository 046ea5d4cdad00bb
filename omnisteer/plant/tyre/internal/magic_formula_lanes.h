#pragma once
/// @file
/// The Magic Formula of omnisteer/plant/tyre/magic_formula.h for several tyres at once, one per
/// lane (the vehicle step's form of it). Internal to the library: its arguments are lane
/// vectors, which an instruction set passes in its own registers, so it is not installed.

#include "omnisteer/core/internal/lanes.h"
#include "omnisteer/plant/tyre/magic_formula.h"

namespace omnisteer::plant {

/// One evaluation per lane: the tyres of several wheels at once (lane k is wheel k). Every lane
/// computes exactly what `EvaluateMagicFormula(tyre, input)` computes for its own inputs (that
/// function is lane 0 of this one), whatever the other lanes hold.
struct MagicFormulaLanesInput {
  Lanes fz{};                  ///< vertical load [N] (≤ 0 or NaN: the lane has no force)
  Lanes kappa{};               ///< κ [-]
  Lanes alpha{};               ///< α [rad]
  Lanes tan_alpha{};           ///< tan α (must match alpha; the relaxation state carries it)
  Lanes gamma{};               ///< γ [rad]
  Lanes vx{};                  ///< wheel-centre speed [m/s] (rolling resistance only)
  Lanes friction_scale = lanes::Splat(1.0);  ///< road μ / nominal μ
};

/// Forces and moments per lane, axes as in `MagicFormulaOutput`.
struct MagicFormulaLanesOutput {
  Lanes fx{};  ///< [N]
  Lanes fy{};  ///< [N]
  Lanes mz{};  ///< [N m]
  Lanes my{};  ///< [N m]
};

/// The lane-parallel Magic Formula (equations in the file header).
[[nodiscard]] MagicFormulaLanesOutput EvaluateMagicFormula(
    const TyreModel& tyre, const MagicFormulaLanesInput& input,
    SlipCombination combination = SlipCombination::kCombined) noexcept;

}  // namespace omnisteer::plant
