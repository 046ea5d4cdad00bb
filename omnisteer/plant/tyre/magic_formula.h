#pragma once
/// @file
/// Steady-state Magic Formula tyre forces (PAC2002 / MF-Tyre 5.2): pure and combined
/// slip Fx, Fy, aligning moment Mz and rolling resistance My. A FITTYP 61/62 file takes the
/// MF 6.1 forms where they differ (inflation pressure, the camber stiffness Kyγ0 and its
/// shift of the curve, PKY5, PEY5, QBZ6, |γ| in Dt, QDZ10/11 in Dr, RBX3, RBY4; the table is in
/// docs/tyre_model.md, "MF 6.1 files").
///
/// Block: inputs `MagicFormulaInput` (Fz, slip ratio, slip angle, camber, speed,
/// road friction scale), parameters `MagicFormulaParams`, output `MagicFormulaOutput`;
/// no state (transient slip lives in relaxation.h).
///
/// Sign convention (ISO 8855 / TYDEX W-axis, the convention of PAC2002 ADAMS files):
///  - axes at the contact point: x forward along the wheel heading in the ground plane,
///    y to the left, z up;
///  - slip ratio κ = −Vsx/|Vx| = (Ω·Re − Vx)/|Vx|: positive when driving, giving Fx > 0;
///  - slip angle α with tan α = Vsy/|Vx|: positive when the contact point slides to the
///    left; with the (negative) PKY1 of such files a positive α gives a negative Fy
///    (the tyre pushes back against the slide), i.e. Fy ≈ Kyα·α with Kyα < 0;
///  - Mz positive about +z (counter-clockwise seen from above): for small positive α the
///    aligning moment is positive, turning the wheel towards its velocity;
///  - inclination (camber) γ: rotation of the wheel plane about +x, positive when the top
///    of the wheel leans to the right (−y);
///  - My about +y; rolling forward (Vx > 0) gives My < 0 (it opposes the spin).
/// The file's TYRESIDE names the side it was measured on; mirroring a tyre for the other
/// side (Fy, Mz and the camber terms change sign) is the caller's choice.
///
/// Equations (Besselink, Schmeitz & Pacejka 2010 / Pacejka "Tyre and Vehicle Dynamics"
/// 2nd ed. §4.3.2, MF 5.2 as in the ADAMS PAC2002 documentation), with all ζ turn-slip
/// factors = 1, Fz0' = FNOMIN·LFZO, dfz = (Fz − Fz0')/Fz0':
///  - pure longitudinal: Fx0 = Dx·sin(Cx·atan(Bx·κx − Ex·(Bx·κx − atan(Bx·κx)))) + SVx,
///    κx = κ + SHx, Cx = PCX1·LCX, Dx = μx·Fz, μx = (PDX1 + PDX2·dfz)(1 − PDX3·γ²)·LMUX,
///    Kx = Fz·(PKX1 + PKX2·dfz)·exp(PKX3·dfz)·LKX, Bx = Kx/(Cx·Dx),
///    Ex = (PEX1 + PEX2·dfz + PEX3·dfz²)(1 − PEX4·sgn κx)·LEX ≤ 1,
///    SHx = (PHX1 + PHX2·dfz)·LHX, SVx = Fz·(PVX1 + PVX2·dfz)·LVX·LMUX;
///  - pure lateral: Fy0 = Dy·sin(Cy·atan(By·αy − Ey·(By·αy − atan(By·αy)))) + SVy,
///    αy = α + SHy, Cy = PCY1·LCY, Dy = μy·Fz, μy = (PDY1 + PDY2·dfz)(1 − PDY3·γy²)·LMUY,
///    Kyα = PKY1·Fz0'·sin(PKY4·atan(Fz/(PKY2·Fz0')))·(1 − PKY3·|γy|)·LKY (PKY4 = 2 in
///    PAC2002), By = Kyα/(Cy·Dy), Ey = (PEY1 + PEY2·dfz)(1 − (PEY3 + PEY4·γy)·sgn αy)·LEY ≤ 1,
///    SHy = (PHY1 + PHY2·dfz)·LHY + PHY3·γy,
///    SVy = Fz·((PVY1 + PVY2·dfz)·LVY + (PVY3 + PVY4·dfz)·γy)·LMUY;
///  - combined: Fx = Gxα·Fx0 with Gxα = cos(Cxα·atan(Bxα·αs − Exα(...)))/Gxα0, αs = α + RHX1,
///    Bxα = RBX1·cos(atan(RBX2·κ))·LXAL; Fy = Gyκ·Fy0 + SVyκ with Gyκ likewise in κs = κ +
///    SHyκ, Byκ = RBY1·cos(atan(RBY2·(α − RBY3)))·LYKA,
///    SVyκ = μy·Fz·(RVY1 + RVY2·dfz + RVY3·γ)·cos(atan(RVY4·α))·sin(RVY5·atan(RVY6·κ))·LVYKA;
///  - aligning: Mz0 = −t·Fy0 + Mzr, t = Dt·cos(Ct·atan(Bt·αt − Et·(Bt·αt − atan(Bt·αt))))·cos α,
///    Mzr = Dr·cos(atan(Br·αr))·cos α, αt = α + SHt, αr = α + SHy + SVy/Kyα; combined:
///    Mz = −t(αt,eq)·(Fy − SVyκ) + Mzr(αr,eq) + s·Fx, αeq = atan(√(tan²α + (Kx/Kyα)²κ²))·sgn α,
///    s = R0·(SSZ1 + SSZ2·Fy/Fz0' + (SSZ3 + SSZ4·dfz)·γz)·LS;
///  - rolling resistance: My = −R0·Fz·(QSY1 + QSY2·Fx/Fz0' + QSY3·|Vx/LONGVL| +
///    QSY4·(Vx/LONGVL)⁴)·LMY, faded in linearly below VXLOW and reversed for Vx < 0.
///
/// Inputs are clamped to the file's ranges (KPUMIN..KPUMAX, ALPMIN..ALPMAX, CAMMIN..CAMMAX,
/// Fz ≤ FZMAX); Fz ≤ 0 gives zero forces. The evaluation is `noexcept`, allocates nothing
/// and returns finite values for every finite input.

#include "omnisteer/plant/tyre/magic_formula_params.h"

namespace omnisteer::plant {

/// Inputs of one steady-state evaluation.
struct MagicFormulaInput {
  double fz = 0.0;     ///< vertical load [N], ≥ 0 in contact (negative is treated as 0)
  double kappa = 0.0;  ///< κ: longitudinal slip ratio [-], positive when driving
  double alpha = 0.0;  ///< α: slip angle [rad], tan α = Vsy/|Vx| (positive: sliding left)
  double gamma = 0.0;  ///< γ: inclination (camber) angle [rad], about +x
  double vx = 0.0;     ///< longitudinal speed of the wheel centre [m/s] (for My only)
  double friction_scale = 1.0;  ///< road μ / nominal μ: multiplies LMUX and LMUY (≥ 0)
};

/// Forces and moments at the contact point, in the axes of the file header above.
struct MagicFormulaOutput {
  double fx = 0.0;  ///< longitudinal force [N], positive forward (driving)
  double fy = 0.0;  ///< lateral force [N], positive to the left
  double mz = 0.0;  ///< aligning moment [N m], positive about +z
  double my = 0.0;  ///< rolling resistance moment [N m], about +y
};

/// Whether the combined-slip weighting functions are applied (USE_MODE 4) or not (3).
enum class SlipCombination { kPure, kCombined };

/// Per-file constants of the evaluation (products of coefficients and scaling factors), derived
/// once when a `TyreModel` is made.
struct MagicFormulaConstants {
  double fz0 = 0.0;             ///< Fz0' = FNOMIN·LFZO [N]
  double inv_fz0 = 0.0;         ///< 1/Fz0' [1/N]
  double r0 = 0.0;              ///< R0 [m]
  double cx = 0.0;              ///< Cx = PCX1·LCX
  double cy = 0.0;              ///< Cy = PCY1·LCY
  double kya_load_scale = 0.0;  ///< 1/(PKY2·Fz0'): Fz scale of the Kyα–load curve [1/N]
  double kya_peak = 0.0;        ///< PKY1·Fz0' [N/rad]
  bool pky4_is_two = true;      ///< PKY4 = 2: sin(2·atan(x)) = 2x/(1 + x²)
  double dt_scale = 0.0;        ///< (R0/Fz0')·LTR [m/N]
  double dr_scale = 0.0;        ///< R0 [m] (residual torque Fz·R0·(…)·LMUY)
  double inv_longvl = 0.0;      ///< 1/LONGVL [s/m]
  double inv_vxlow = 0.0;       ///< 1/VXLOW [s/m]
  // MF 6.1 (FITTYP 61, 62; docs/tyre_model.md): its camber forms, and the pressure factors at
  // dpi = (INFLPRES − NOMPRES)/NOMPRES, all exactly 1 for a PAC2002 file
  bool mf61 = false;               ///< evaluate with the MF 6.1 forms
  double kx_pressure = 1.0;        ///< 1 + PPX1·dpi + PPX2·dpi² on Kxκ
  double mux_pressure = 1.0;       ///< 1 + PPX3·dpi + PPX4·dpi² on μx
  double muy_pressure = 1.0;       ///< 1 + PPY3·dpi + PPY4·dpi² on μy
  double kya_pressure = 1.0;       ///< 1 + PPY1·dpi on the peak of Kyα
  double kya_load_scale_61 = 0.0;  ///< 1/(PKY2·(1 + PPY2·dpi)·Fz0') [1/N]
  double pky5_over_pky2 = 0.0;     ///< PKY5/PKY2: camber² moves the load of the Kyα peak
  double kyg_pressure = 1.0;       ///< 1 + PPY5·dpi on Kyγ0
  double dr_pressure = 1.0;        ///< 1 + PPZ2·dpi on the camber part of Dr
};

/// A tyre compiled from its parameters (a .tir file's `MagicFormulaParams`): the parameters and
/// the per-file constants of the evaluation, made once at construction. Immutable: a changed
/// parameter is a new model, so its constants cannot go stale.
class TyreModel {
 public:
  /// The tyre of default-constructed parameters.
  TyreModel() : TyreModel(MagicFormulaParams{}) {}
  /// The tyre of `params` (read and checked by the .tir reader, omnisteer/plant/tyre/tir_file.h).
  explicit TyreModel(MagicFormulaParams params);

  [[nodiscard]] const MagicFormulaParams& params() const noexcept { return params_; }
  [[nodiscard]] const MagicFormulaConstants& constants() const noexcept { return constants_; }

 private:
  MagicFormulaParams params_;
  MagicFormulaConstants constants_;
};

/// Evaluates the steady-state Magic Formula (equations in the file header) for one tyre: lane 0
/// of the lane-parallel evaluation (internal/magic_formula_lanes.h), so the same inputs give the
/// same bits either way.
[[nodiscard]] MagicFormulaOutput EvaluateMagicFormula(
    const TyreModel& tyre, const MagicFormulaInput& input,
    SlipCombination combination = SlipCombination::kCombined) noexcept;

}  // namespace omnisteer::plant
