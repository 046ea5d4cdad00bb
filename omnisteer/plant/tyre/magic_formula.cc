#include "omnisteer/plant/tyre/magic_formula.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "omnisteer/core/units.h"
#include "omnisteer/core/internal/lanes.h"
#include "omnisteer/plant/tyre/internal/magic_formula_lanes.h"

namespace omnisteer::plant {

namespace {

using lanes::Abs;
using lanes::Select;
using lanes::SignOf;
using lanes::Splat;

// guards against 0/0 at zero friction or stiffness; small against every real force
constexpr double kEpsilon = 1e-9;
// below this load [N] the tyre is out of contact
constexpr double kMinLoad = 1e-6;

/// The angle of the Magic Formula's curves, C·atan(B·x − E·(B·x − atan(B·x))), from B·x and
/// its atan (for a caller that evaluates that atan together with another).
template <typename V>
[[gnu::always_inline]] inline V CurveAngleOf(V bx, V atan_bx, V c, V e) {
  return c * lanes::Atan(bx - e * (bx - atan_bx));
}

/// The same from B·x alone.
template <typename V>
[[gnu::always_inline]] inline V CurveAngle(V bx, V c, V e) {
  return CurveAngleOf(bx, lanes::Atan(bx), c, e);
}

/// The combined-slip weighting cos(C·atan(B·x − E·(B·x − atan(B·x)))).
[[gnu::always_inline]] inline Lanes CosineCurve(Lanes b, double c, Lanes e, Lanes x) {
  return lanes::Cos(CurveAngle(b * x, Splat(c), e));
}

/// The sine (Fx0, Fy0, before the factor D) or the cosine (the combined-slip weightings) of
/// two curves' angles: at once in eight lanes (Lanes8) where one register holds eight
/// (AVX-512), with half the evaluations of the elementary functions, else one after the other;
/// the same numbers either way.
enum class Wave { kSine, kCosine };
template <Wave kWave>
[[gnu::always_inline]] inline void TwoCurves(Lanes b1, double c1, Lanes e1, Lanes x1, Lanes b2,
                                             double c2, Lanes e2, Lanes x2, Lanes* y1, Lanes* y2) {
  const auto wave = [](auto angle) {
    if constexpr (kWave == Wave::kSine) {
      return lanes::Sin(angle);
    } else {
      return lanes::Cos(angle);
    }
  };
  if constexpr (kEightLanesInOneRegister) {
    using lanes::Join;
    const Lanes8 y =
        wave(CurveAngle(Join(b1 * x1, b2 * x2), Join(Splat(c1), Splat(c2)), Join(e1, e2)));
    *y1 = lanes::Low(y);
    *y2 = lanes::High(y);
  } else {
    *y1 = wave(CurveAngle(b1 * x1, Splat(c1), e1));
    *y2 = wave(CurveAngle(b2 * x2, Splat(c2), e2));
  }
}

/// cos(atan(x)) without the two transcendental calls.
Lanes CosAtan(Lanes x) { return 1.0 / lanes::Sqrt(1.0 + x * x); }

/// max(|x|, kEpsilon), for a denominator that must not be 0.
Lanes AtLeastEpsilon(Lanes x) { return lanes::Max(Abs(x), kEpsilon); }

/// The constants of `params`.
MagicFormulaConstants MakeMagicFormulaConstants(const MagicFormulaParams& params) noexcept {
  const TyreScalingParams& ls = params.scaling;
  MagicFormulaConstants c;
  c.fz0 = params.vertical.fnomin * ls.lfzo;
  c.inv_fz0 = 1.0 / c.fz0;
  c.r0 = params.dimension.unloaded_radius;
  c.cx = params.longitudinal.pcx1 * ls.lcx;
  c.cy = params.lateral.pcy1 * ls.lcy;
  c.kya_load_scale = 1.0 / (params.lateral.pky2 * c.fz0);
  c.kya_peak = params.lateral.pky1 * c.fz0;
  c.pky4_is_two = params.lateral.pky4 == 2.0;
  c.dt_scale = (c.r0 / c.fz0) * ls.ltr;
  c.dr_scale = c.r0;
  c.inv_longvl = 1.0 / params.model.longvl;
  c.inv_vxlow = 1.0 / params.model.vxlow;
  c.mf61 = IsMf61(params);
  if (c.mf61) {
    const double dpi = PressureIncrement(params.operating);
    const TyreLongitudinalParams& lon = params.longitudinal;
    const TyreLateralParams& lat = params.lateral;
    c.kx_pressure = 1.0 + lon.ppx1 * dpi + lon.ppx2 * dpi * dpi;
    c.mux_pressure = 1.0 + lon.ppx3 * dpi + lon.ppx4 * dpi * dpi;
    c.muy_pressure = 1.0 + lat.ppy3 * dpi + lat.ppy4 * dpi * dpi;
    c.kya_pressure = 1.0 + lat.ppy1 * dpi;
    c.kya_load_scale_61 = c.kya_load_scale / (1.0 + lat.ppy2 * dpi);
    c.pky5_over_pky2 = lat.pky5 / lat.pky2;
    c.kyg_pressure = 1.0 + lat.ppy5 * dpi;
    c.dt_scale *= 1.0 - params.aligning.ppz1 * dpi;
    c.dr_pressure = 1.0 + params.aligning.ppz2 * dpi;
  }
  return c;
}

}  // namespace

TyreModel::TyreModel(MagicFormulaParams params)
    : params_(std::move(params)), constants_(MakeMagicFormulaConstants(params_)) {}

MagicFormulaLanesOutput EvaluateMagicFormula(const TyreModel& tyre,
                                             const MagicFormulaLanesInput& in,
                                             SlipCombination combination) noexcept {
  const MagicFormulaParams& params = tyre.params();
  const MagicFormulaConstants& c = tyre.constants();
  const TyreScalingParams& ls = params.scaling;
  const TyreLongitudinalParams& lon = params.longitudinal;
  const TyreLateralParams& lat = params.lateral;
  const TyreAligningParams& al = params.aligning;
  const TyreRangeParams& rg = params.ranges;
  const bool combined = combination == SlipCombination::kCombined;

  // --- inputs: out of contact (or NaN) lanes give no force; they are evaluated at a
  // harmless operating point so that no lane computes with NaN
  const Lanes fz_clamped = lanes::Min(in.fz, rg.fzmax);
  const Lanes gamma_clamped = lanes::Clamp(in.gamma, rg.cammin, rg.cammax);
  const Lanes mu_clamped = lanes::Max(in.friction_scale, 0.0);
  const Lanes kappa_clamped = lanes::Clamp(in.kappa, rg.kpumin, rg.kpumax);
  const Lanes alpha_clamped = lanes::Clamp(in.alpha, rg.alpmin, rg.alpmax);
  const LaneMask valid = (in.fz > kMinLoad) & lanes::IsFinite(fz_clamped) &
                         lanes::IsFinite(gamma_clamped) & lanes::IsFinite(mu_clamped) &
                         lanes::IsFinite(kappa_clamped) & lanes::IsFinite(alpha_clamped);
  const Lanes zero = Splat(0.0);
  const Lanes fz = Select(valid, fz_clamped, Splat(c.fz0));
  const Lanes gamma = Select(valid, gamma_clamped, zero);
  const Lanes mu_scale = Select(valid, mu_clamped, Splat(1.0));
  const Lanes kappa = Select(valid, kappa_clamped, zero);
  const Lanes alpha = Select(valid, alpha_clamped, zero);
  const LaneMask alpha_kept = alpha == in.alpha;
  Lanes tan_alpha = Select(alpha_kept, in.tan_alpha, zero);
  if (lanes::Any(valid & ~alpha_kept)) tan_alpha = Select(alpha_kept, tan_alpha, lanes::Tan(alpha));

  const Lanes lmux = ls.lmux * mu_scale;
  const Lanes lmuy = ls.lmuy * mu_scale;
  const Lanes dfz = (fz - c.fz0) * c.inv_fz0;

  // --- load terms, pure longitudinal slip
  const Lanes gamma_x = gamma * ls.lgax;
  const Lanes shx = (lon.phx1 + lon.phx2 * dfz) * ls.lhx;
  const Lanes mu_x = lanes::Max(
      (lon.pdx1 + lon.pdx2 * dfz) * (1.0 - lon.pdx3 * gamma_x * gamma_x) * lmux * c.mux_pressure,
      0.0);
  const Lanes dx = mu_x * fz;
  const Lanes ex_base = lon.pex1 + lon.pex2 * dfz + lon.pex3 * dfz * dfz;
  const Lanes kx =
      fz * (lon.pkx1 + lon.pkx2 * dfz) * lanes::Exp(lon.pkx3 * dfz) * ls.lkx * c.kx_pressure;
  const Lanes bx = kx / AtLeastEpsilon(c.cx * dx);
  const Lanes svx = fz * (lon.pvx1 + lon.pvx2 * dfz) * ls.lvx * lmux;

  // --- load terms, pure lateral slip
  const Lanes gamma_y = gamma * ls.lgay;
  const Lanes mu_y = lanes::Max(
      (lat.pdy1 + lat.pdy2 * dfz) * (1.0 - lat.pdy3 * gamma_y * gamma_y) * lmuy * c.muy_pressure,
      0.0);
  const Lanes dy = mu_y * fz;
  const Lanes ey_base = lat.pey1 + lat.pey2 * dfz;
  const Lanes ey_gamma = lat.pey3 + lat.pey4 * gamma_y;
  // sin(PKY4·atan(x)); the PAC2002 case PKY4 = 2 is 2x/(1 + x²); MF 6.1 moves the load of the
  // peak with camber² and pressure: x = Fz/((PKY2 + PKY5·γ²)·(1 + PPY2·dpi)·Fz0')
  const Lanes x = c.mf61 ? fz * c.kya_load_scale_61 / (1.0 + c.pky5_over_pky2 * gamma_y * gamma_y)
                         : fz * c.kya_load_scale;
  const Lanes sin_pky =
      c.pky4_is_two ? 2.0 * x / (1.0 + x * x) : lanes::Sin(lat.pky4 * lanes::Atan(x));
  const Lanes kya =
      c.kya_peak * sin_pky * (1.0 - lat.pky3 * Abs(gamma_y)) * ls.lky * c.kya_pressure;
  // kya keeps its (negative) sign away from zero
  const Lanes kya_safe = lanes::WithSignOf(AtLeastEpsilon(kya), kya);
  const Lanes by = kya / AtLeastEpsilon(c.cy * dy);
  Lanes shy;
  Lanes svy;
  if (c.mf61) {
    // the camber force SVyγ and the camber stiffness Kyγ0 = Fz·(PKY6 + PKY7·dfz)·(1 + PPY5·dpi)
    // shift the curve: SHy = (PHY1 + PHY2·dfz)·λHy + (Kyγ0·γ − SVyγ)/Kyα, so that the camber
    // stiffness at α = 0 is Kyγ0
    // (the products are grouped apart from the PAC2002 forms below: shared with them, the
    // compiler would round those differently, and PAC2002 results would change in their last
    // bits)
    const Lanes svy_gamma = fz * (lat.pvy3 + lat.pvy4 * dfz) * gamma_y * ls.lkyc * lmuy;
    const Lanes kyg0 = fz * (lat.pky6 + lat.pky7 * dfz) * ls.lkyc * c.kyg_pressure;
    svy = fz * lmuy * (ls.lvy * lat.pvy1 + ls.lvy * lat.pvy2 * dfz) + svy_gamma;
    shy = ls.lhy * lat.phy1 + ls.lhy * lat.phy2 * dfz + (kyg0 * gamma_y - svy_gamma) / kya_safe;
  } else {
    shy = (lat.phy1 + lat.phy2 * dfz) * ls.lhy + lat.phy3 * gamma_y;
    svy =
        fz * ((lat.pvy1 + lat.pvy2 * dfz) * ls.lvy + (lat.pvy3 + lat.pvy4 * dfz) * gamma_y) * lmuy;
  }

  // --- pure slip forces
  const Lanes kappa_x = kappa + shx;
  const Lanes ex = lanes::Min(ex_base * (1.0 - lon.pex4 * SignOf(kappa_x)) * ls.lex, 1.0);
  const Lanes alpha_y = alpha + shy;
  const Lanes ey_direction = c.mf61
                                 ? (1.0 + lat.pey5 * gamma_y * gamma_y) - ey_gamma * SignOf(alpha_y)
                                 : 1.0 - ey_gamma * SignOf(alpha_y);
  const Lanes ey = lanes::Min(ey_base * ey_direction * ls.ley, 1.0);
  // D·sin(C·atan(B·x − E·(B·x − atan(B·x)))) of both
  Lanes sin_x;
  Lanes sin_y;
  TwoCurves<Wave::kSine>(bx, c.cx, ex, kappa_x, by, c.cy, ey, alpha_y, &sin_x, &sin_y);
  const Lanes fx0 = dx * sin_x + svx;
  const Lanes fy0 = dy * sin_y + svy;

  // --- combined slip weighting
  Lanes fx = fx0;
  Lanes fy = fy0;
  Lanes svyk = zero;
  if (combined) {
    // Gxa: reduction of Fx by slip angle (= 1 at alpha = 0)
    const Lanes exa = lanes::Min(lon.rex1 + lon.rex2 * dfz, 1.0);
    const double shxa = lon.rhx1;
    const Lanes bxa =
        c.mf61 ? (lon.rbx1 + lon.rbx3 * gamma * gamma) * CosAtan(lon.rbx2 * kappa) * ls.lxal
               : lon.rbx1 * CosAtan(lon.rbx2 * kappa) * ls.lxal;
    const double cxa = lon.rcx1;

    // Gyk: reduction of Fy by slip ratio (= 1 at kappa = 0), plus kappa-induced side force
    const Lanes shyk = lat.rhy1 + lat.rhy2 * dfz;
    const Lanes eyk = lanes::Min(lat.rey1 + lat.rey2 * dfz, 1.0);
    const Lanes byk = c.mf61 ? (lat.rby1 + lat.rby4 * gamma * gamma) *
                                   CosAtan(lat.rby2 * (alpha - lat.rby3)) * ls.lyka
                             : lat.rby1 * CosAtan(lat.rby2 * (alpha - lat.rby3)) * ls.lyka;
    const double cyk = lat.rcy1;
    const LaneMask no_shyk = shyk == 0.0;

    // the weightings at zero cross-slip (Gxa at alpha = 0, Gyk at kappa = 0: 1 without shift),
    // both at once where both are needed
    const bool with_shxa = shxa != 0.0;
    const bool with_shyk = lanes::Any(~no_shyk);
    Lanes gxa0 = Splat(1.0);
    Lanes gyk0 = Splat(1.0);
    if (with_shxa && with_shyk) {
      Lanes gyk0_curve;
      TwoCurves<Wave::kCosine>(bxa, cxa, exa, Splat(shxa), byk, cyk, eyk, shyk, &gxa0, &gyk0_curve);
      gyk0 = Select(no_shyk, gyk0, gyk0_curve);
    } else if (with_shxa) {
      gxa0 = CosineCurve(bxa, cxa, exa, Splat(shxa));
    } else if (with_shyk) {
      gyk0 = Select(no_shyk, gyk0, CosineCurve(byk, cyk, eyk, shyk));
    }
    Lanes gxa_curve;
    Lanes gyk_curve;
    TwoCurves<Wave::kCosine>(bxa, cxa, exa, alpha + shxa, byk, cyk, eyk, kappa + shyk, &gxa_curve,
                             &gyk_curve);
    const Lanes gxa = gxa_curve / gxa0;
    fx = gxa * fx0;
    const Lanes gyk = gyk_curve / gyk0;
    // kappa-induced side force (zero whenever RVY6·kappa = 0)
    if (lat.rvy6 != 0.0) {
      const Lanes dvyk = mu_y * fz * (lat.rvy1 + lat.rvy2 * dfz + lat.rvy3 * gamma);
      const Lanes rvy6_kappa = lat.rvy6 * kappa;
      svyk = lanes::SelectOrZero(rvy6_kappa != 0.0,
                                 dvyk * CosAtan(lat.rvy4 * alpha) *
                                     lanes::Sin(lat.rvy5 * lanes::Atan(rvy6_kappa)) * ls.lvyka);
    }
    fy = gyk * fy0 + svyk;
  }

  // --- aligning moment: load terms
  const Lanes gamma_z = gamma * ls.lgaz;
  const Lanes inv_lmuy_safe = 1.0 / lanes::Max(lmuy, kEpsilon);
  const Lanes sht = al.qhz1 + al.qhz2 * dfz + (al.qhz3 + al.qhz4 * dfz) * gamma_z;
  // PAC2002: Bt ∝ 1 + QBZ4·γ + QBZ5·|γ|, Dt ∝ 1 + QDZ3·γ + QDZ4·γ²; MF 6.1: Bt ∝ 1 + QBZ6·γ² +
  // QBZ5·|γ| (no QBZ4), Dt ∝ 1 + QDZ3·|γ| + QDZ4·γ² (PPZ1 is in dt_scale). One form for both,
  // with the factors that differ chosen before it (the compiler keeps the PAC2002 numbers as
  // they were only so)
  Lanes bt_camber = Splat(al.qbz4);
  Lanes dt_camber = gamma_z;
  if (c.mf61) {
    bt_camber = al.qbz6 * gamma_z;
    dt_camber = Abs(gamma_z);
  }
  const Lanes bt = (al.qbz1 + al.qbz2 * dfz + al.qbz3 * dfz * dfz) *
                   (1.0 + bt_camber * gamma_z + al.qbz5 * Abs(gamma_z)) * ls.lky * inv_lmuy_safe;
  const Lanes dt = fz * (al.qdz1 + al.qdz2 * dfz) *
                   (1.0 + al.qdz3 * dt_camber + al.qdz4 * gamma_z * gamma_z) * c.dt_scale;
  const Lanes et_base = al.qez1 + al.qez2 * dfz + al.qez3 * dfz * dfz;
  const Lanes et_sign = al.qez4 + al.qez5 * gamma_z;
  // residual torque: shifted to where the lateral force crosses zero
  const Lanes shf = shy + svy / kya_safe;
  const Lanes br = al.qbz9 * ls.lky * inv_lmuy_safe + al.qbz10 * by * c.cy;
  // the camber part (QDZ8 + QDZ9·dfz)·γ; MF 6.1 adds pressure and γ·|γ| (QDZ10, QDZ11) and
  // scales it by LKZC
  Lanes dr_camber = al.qdz8 + al.qdz9 * dfz;
  Lanes dr_gamma = gamma_z;
  if (c.mf61) {
    dr_camber =
        (al.qdz8 + al.qdz9 * dfz) * c.dr_pressure + (al.qdz10 + al.qdz11 * dfz) * Abs(gamma);
    dr_gamma = gamma * ls.lkzc;
  }
  const Lanes dr =
      fz * c.dr_scale * ((al.qdz6 + al.qdz7 * dfz) * ls.lres + dr_camber * dr_gamma) * lmuy;

  // --- aligning moment
  const Lanes alpha_t = alpha + sht;
  const double ct = al.qcz1;
  // cos(atan(tan α)) for |α| < π/2; beyond (a file range past π/2) the sign of cos α
  const LaneMask alpha_within = Abs(alpha) < 0.5 * kPi;
  Lanes cos_alpha = CosAtan(tan_alpha);
  if (lanes::Any(~alpha_within)) cos_alpha = Select(alpha_within, cos_alpha, lanes::Cos(alpha));
  const Lanes alpha_r = alpha + shf;

  // combined slip: equivalent slip angles that carry kappa into the trail (pure: kappa = 0)
  Lanes alpha_t_eq = alpha_t;
  Lanes alpha_r_eq = alpha_r;
  Lanes fx_arm = zero;
  Lanes s = zero;
  if (combined) {
    const Lanes k_ratio = kx / kya_safe;
    const Lanes k_term = k_ratio * k_ratio * kappa * kappa;
    // without longitudinal slip the equivalent angles are the angles themselves
    const LaneMask with_kappa = k_term > 0.0;
    if (lanes::Any(with_kappa)) {
      const Lanes tan_sht = lanes::Tan(sht);
      const Lanes tan_shf = lanes::Tan(shf);
      // tan(α + sh) = (tan α + tan sh)/(1 − tan α·tan sh)
      const Lanes tan_t = (tan_alpha + tan_sht) / (1.0 - tan_alpha * tan_sht);
      const Lanes tan_r = (tan_alpha + tan_shf) / (1.0 - tan_alpha * tan_shf);
      Lanes eq_t;
      Lanes eq_r;
      lanes::AtanOfBoth(lanes::Sqrt(tan_t * tan_t + k_term), lanes::Sqrt(tan_r * tan_r + k_term),
                        &eq_t, &eq_r);
      alpha_t_eq = Select(with_kappa, eq_t * SignOf(alpha_t), alpha_t);
      alpha_r_eq = Select(with_kappa, eq_r * SignOf(alpha_r), alpha_r);
    }
    const Lanes s_base = al.ssz1 + (al.ssz3 + al.ssz4 * dfz) * gamma_z;
    s = c.r0 * (s_base + al.ssz2 * (fy * c.inv_fz0)) * ls.ls;
    fx_arm = fx;
  }
  // trail curvature, with its slip-direction term only where the file has one; the trail
  // curve cos(Ct·atan(Bt·x − Et·(Bt·x − atan(Bt·x)))) at x = αt,eq
  const LaneMask no_et_sign = et_sign == 0.0;
  const Lanes bt_x = bt * alpha_t_eq;
  Lanes et_direction = Splat(1.0);
  Lanes atan_bt_x;
  if (!lanes::Any(~no_et_sign)) {
    atan_bt_x = lanes::Atan(bt_x);
  } else {
    // the direction term's atan together with the curve's inner one
    Lanes atan_direction;
    lanes::AtanOfBoth(bt * ct * alpha_t, bt_x, &atan_direction, &atan_bt_x);
    et_direction = Select(no_et_sign, et_direction, 1.0 + et_sign * (2.0 / kPi) * atan_direction);
  }
  const Lanes et = lanes::Min(et_base * et_direction, 1.0);
  const Lanes trail = dt * lanes::Cos(CurveAngleOf(bt_x, atan_bt_x, Splat(ct), et)) * cos_alpha;
  const Lanes mzr = dr * CosAtan(br * alpha_r_eq) * cos_alpha;
  const Lanes fy_trail = combined ? fy - svyk : fy0;
  const Lanes mz = -trail * fy_trail + mzr + s * fx_arm;

  // --- rolling resistance, faded in below VXLOW and opposing the rolling direction
  Lanes my = zero;
  if (params.rolling.present) {
    const Lanes my_base = -c.r0 * fz * ls.lmy;
    const Lanes vx_ratio = in.vx * c.inv_longvl;
    const Lanes fade = lanes::Clamp(in.vx * c.inv_vxlow, -1.0, 1.0);
    const Lanes v2 = vx_ratio * vx_ratio;
    my = fade * my_base *
         (params.rolling.qsy1 + params.rolling.qsy2 * fx * c.inv_fz0 +
          params.rolling.qsy3 * Abs(vx_ratio) + params.rolling.qsy4 * v2 * v2);
    my = lanes::SelectOrZero(lanes::IsFinite(my), my);
  }

  MagicFormulaLanesOutput out;
  out.fx = lanes::SelectOrZero(valid, fx);
  out.fy = lanes::SelectOrZero(valid, fy);
  out.mz = lanes::SelectOrZero(valid, mz);
  out.my = lanes::SelectOrZero(valid, my);
  return out;
}

MagicFormulaOutput EvaluateMagicFormula(const TyreModel& tyre, const MagicFormulaInput& input,
                                        SlipCombination combination) noexcept {
  const MagicFormulaParams& params = tyre.params();
  MagicFormulaLanesInput in;
  in.fz = Splat(input.fz);
  in.kappa = Splat(input.kappa);
  in.alpha = Splat(std::clamp(input.alpha, params.ranges.alpmin, params.ranges.alpmax));
  in.tan_alpha = lanes::Tan(in.alpha);
  in.gamma = Splat(input.gamma);
  in.vx = Splat(input.vx);
  in.friction_scale = Splat(input.friction_scale);
  const MagicFormulaLanesOutput lanes_out = EvaluateMagicFormula(tyre, in, combination);
  MagicFormulaOutput out;
  out.fx = lanes_out.fx[0];
  out.fy = lanes_out.fy[0];
  out.mz = lanes_out.mz[0];
  out.my = lanes_out.my[0];
  return out;
}

}  // namespace omnisteer::plant
