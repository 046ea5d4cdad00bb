#include "omnisteer/plant/tyre/magic_formula.h"

#include <algorithm>
#include <cmath>

#include "omnisteer/core/fast_math.h"
#include "omnisteer/core/units.h"

namespace omnisteer::plant {

namespace {

// guards against 0/0 at zero friction or stiffness; small against every real force
constexpr double kEpsilon = 1e-9;
// below this load [N] the tyre is out of contact
constexpr double kMinLoad = 1e-6;

double Sign(double x) { return x < 0.0 ? -1.0 : 1.0; }

/// The Magic Formula sine curve D·sin(C·atan(B·x − E·(B·x − atan(B·x)))).
double SineCurve(double b, double c, double d, double e, double x) {
  const double bx = b * x;
  return d * std::sin(c * std::atan(bx - e * (bx - std::atan(bx))));
}

/// The combined-slip weighting cos(C·atan(B·x − E·(B·x − atan(B·x)))).
double CosineCurve(double b, double c, double e, double x) {
  const double bx = b * x;
  return std::cos(c * std::atan(bx - e * (bx - std::atan(bx))));
}

/// cos(atan(x)) without the two transcendental calls.
double CosAtan(double x) { return 1.0 / std::sqrt(1.0 + x * x); }

/// The value `x` with the sign of `sign_of` and at least `kEpsilon` in magnitude.
double AwayFromZero(double x, double sign_of) {
  return Sign(sign_of) * std::max(std::abs(x), kEpsilon);
}

}  // namespace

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
  return c;
}

MagicFormulaLoad ComputeMagicFormulaLoad(const MagicFormulaParams& params,
                                         const MagicFormulaConstants& c, double fz_in,
                                         double gamma_in, double friction_scale) noexcept {
  const TyreScalingParams& ls = params.scaling;
  const TyreLongitudinalParams& lon = params.longitudinal;
  const TyreLateralParams& lat = params.lateral;
  const TyreAligningParams& al = params.aligning;
  const TyreRangeParams& rg = params.ranges;

  MagicFormulaLoad m;
  // out of contact (or NaN load): no force
  if (!(fz_in > kMinLoad)) return m;
  const double fz = std::min(fz_in, rg.fzmax);
  const double gamma = std::clamp(gamma_in, rg.cammin, rg.cammax);
  const double mu_scale = std::max(friction_scale, 0.0);
  if (!std::isfinite(gamma) || !std::isfinite(fz) || !std::isfinite(mu_scale)) return m;
  m.in_contact = true;
  m.fz = fz;
  m.gamma = gamma;
  const double lmux = ls.lmux * mu_scale;
  const double lmuy = ls.lmuy * mu_scale;
  const double fz0 = c.fz0;
  const double dfz = (fz - fz0) * c.inv_fz0;
  m.dfz = dfz;

  // pure longitudinal slip
  const double gamma_x = gamma * ls.lgax;
  m.shx = (lon.phx1 + lon.phx2 * dfz) * ls.lhx;
  const double mu_x =
      std::max((lon.pdx1 + lon.pdx2 * dfz) * (1.0 - lon.pdx3 * gamma_x * gamma_x) * lmux, 0.0);
  m.dx = mu_x * fz;
  m.ex_base = lon.pex1 + lon.pex2 * dfz + lon.pex3 * dfz * dfz;
  m.kx = fz * (lon.pkx1 + lon.pkx2 * dfz) * std::exp(lon.pkx3 * dfz) * ls.lkx;
  m.bx = m.kx / AwayFromZero(c.cx * m.dx, 1.0);
  m.svx = fz * (lon.pvx1 + lon.pvx2 * dfz) * ls.lvx * lmux;

  // pure lateral slip
  const double gamma_y = gamma * ls.lgay;
  m.shy = (lat.phy1 + lat.phy2 * dfz) * ls.lhy + lat.phy3 * gamma_y;
  m.mu_y = std::max((lat.pdy1 + lat.pdy2 * dfz) * (1.0 - lat.pdy3 * gamma_y * gamma_y) * lmuy, 0.0);
  m.dy = m.mu_y * fz;
  m.ey_base = lat.pey1 + lat.pey2 * dfz;
  m.ey_gamma = lat.pey3 + lat.pey4 * gamma_y;
  // sin(PKY4·atan(x)); the PAC2002 case PKY4 = 2 is 2x/(1 + x²)
  const double x = fz * c.kya_load_scale;
  const double sin_pky =
      c.pky4_is_two ? 2.0 * x / (1.0 + x * x) : std::sin(lat.pky4 * std::atan(x));
  m.kya = c.kya_peak * sin_pky * (1.0 - lat.pky3 * std::abs(gamma_y)) * ls.lky;
  // kya keeps its (negative) sign away from zero
  m.kya_safe = AwayFromZero(m.kya, m.kya);
  m.by = m.kya / AwayFromZero(c.cy * m.dy, 1.0);
  m.svy =
      fz * ((lat.pvy1 + lat.pvy2 * dfz) * ls.lvy + (lat.pvy3 + lat.pvy4 * dfz) * gamma_y) * lmuy;

  // combined-slip weighting
  m.exa = std::min(lon.rex1 + lon.rex2 * dfz, 1.0);
  m.shyk = lat.rhy1 + lat.rhy2 * dfz;
  m.eyk = std::min(lat.rey1 + lat.rey2 * dfz, 1.0);
  m.dvyk = m.mu_y * fz * (lat.rvy1 + lat.rvy2 * dfz + lat.rvy3 * gamma);

  // aligning moment
  const double gamma_z = gamma * ls.lgaz;
  m.gamma_z = gamma_z;
  const double inv_lmuy_safe = 1.0 / std::max(lmuy, kEpsilon);
  m.sht = al.qhz1 + al.qhz2 * dfz + (al.qhz3 + al.qhz4 * dfz) * gamma_z;
  m.tan_sht = FastTan(m.sht);
  m.bt = (al.qbz1 + al.qbz2 * dfz + al.qbz3 * dfz * dfz) *
         (1.0 + al.qbz4 * gamma_z + al.qbz5 * std::abs(gamma_z)) * ls.lky * inv_lmuy_safe;
  m.dt = fz * (al.qdz1 + al.qdz2 * dfz) * (1.0 + al.qdz3 * gamma_z + al.qdz4 * gamma_z * gamma_z) *
         c.dt_scale;
  m.et_base = al.qez1 + al.qez2 * dfz + al.qez3 * dfz * dfz;
  m.et_sign = al.qez4 + al.qez5 * gamma_z;
  // residual torque: shifted to where the lateral force crosses zero
  m.shf = m.shy + m.svy / m.kya_safe;
  m.tan_shf = FastTan(m.shf);
  m.br = al.qbz9 * ls.lky * inv_lmuy_safe + al.qbz10 * m.by * c.cy;
  m.dr = fz * c.dr_scale *
         ((al.qdz6 + al.qdz7 * dfz) * ls.lres + (al.qdz8 + al.qdz9 * dfz) * gamma_z) * lmuy;
  m.s_base = al.ssz1 + (al.ssz3 + al.ssz4 * dfz) * gamma_z;
  m.my_base = -c.r0 * fz * ls.lmy;
  return m;
}

MagicFormulaOutput EvaluateMagicFormula(const MagicFormulaParams& params,
                                        const MagicFormulaConstants& c, const MagicFormulaLoad& m,
                                        const MagicFormulaSlip& slip,
                                        SlipCombination combination) noexcept {
  const TyreScalingParams& ls = params.scaling;
  const TyreLongitudinalParams& lon = params.longitudinal;
  const TyreLateralParams& lat = params.lateral;
  const TyreRangeParams& rg = params.ranges;

  MagicFormulaOutput out;
  if (!m.in_contact) return out;
  // slips inside the file's valid ranges
  const double kappa = std::clamp(slip.kappa, rg.kpumin, rg.kpumax);
  const double alpha = std::clamp(slip.alpha, rg.alpmin, rg.alpmax);
  if (!std::isfinite(kappa) || !std::isfinite(alpha)) return out;
  const double tan_alpha = alpha == slip.alpha ? slip.tan_alpha : FastTan(alpha);

  // --- pure longitudinal slip
  const double kappa_x = kappa + m.shx;
  const double ex = std::min(m.ex_base * (1.0 - lon.pex4 * Sign(kappa_x)) * ls.lex, 1.0);
  const double fx0 = SineCurve(m.bx, c.cx, m.dx, ex, kappa_x) + m.svx;

  // --- pure lateral slip
  const double alpha_y = alpha + m.shy;
  const double ey = std::min(m.ey_base * (1.0 - m.ey_gamma * Sign(alpha_y)) * ls.ley, 1.0);
  const double fy0 = SineCurve(m.by, c.cy, m.dy, ey, alpha_y) + m.svy;

  // --- combined slip weighting
  double fx = fx0;
  double fy = fy0;
  double svyk = 0.0;
  if (combination == SlipCombination::kCombined) {
    // Gxa: reduction of Fx by slip angle (= 1 at alpha = 0)
    const double shxa = lon.rhx1;
    const double bxa = lon.rbx1 * CosAtan(lon.rbx2 * kappa) * ls.lxal;
    const double cxa = lon.rcx1;
    const double gxa0 = shxa == 0.0 ? 1.0 : CosineCurve(bxa, cxa, m.exa, shxa);
    const double gxa = CosineCurve(bxa, cxa, m.exa, alpha + shxa) / gxa0;
    fx = gxa * fx0;

    // Gyk: reduction of Fy by slip ratio (= 1 at kappa = 0), plus kappa-induced side force
    const double byk = lat.rby1 * CosAtan(lat.rby2 * (alpha - lat.rby3)) * ls.lyka;
    const double cyk = lat.rcy1;
    const double gyk0 = m.shyk == 0.0 ? 1.0 : CosineCurve(byk, cyk, m.eyk, m.shyk);
    const double gyk = CosineCurve(byk, cyk, m.eyk, kappa + m.shyk) / gyk0;
    // kappa-induced side force (zero whenever RVY6·kappa = 0)
    const double rvy6_kappa = lat.rvy6 * kappa;
    if (rvy6_kappa != 0.0) {
      svyk = m.dvyk * CosAtan(lat.rvy4 * alpha) * std::sin(lat.rvy5 * std::atan(rvy6_kappa)) *
             ls.lvyka;
    }
    fy = gyk * fy0 + svyk;
  }

  // --- aligning moment
  const double alpha_t = alpha + m.sht;
  const double ct = params.aligning.qcz1;
  // cos(atan(tan α)) for |α| < π/2; beyond (a file range past π/2) the sign of cos α
  const double cos_alpha = std::abs(alpha) < 0.5 * kPi ? CosAtan(tan_alpha) : std::cos(alpha);
  const double alpha_r = alpha + m.shf;

  // combined slip: equivalent slip angles that carry kappa into the trail (pure: kappa = 0)
  double alpha_t_eq = alpha_t;
  double alpha_r_eq = alpha_r;
  double fx_arm = 0.0;
  double s = 0.0;
  if (combination == SlipCombination::kCombined) {
    const double k_ratio = m.kx / m.kya_safe;
    const double k_term = k_ratio * k_ratio * kappa * kappa;
    // without longitudinal slip the equivalent angles are the angles themselves
    if (k_term > 0.0) {
      // tan(α + sh) = (tan α + tan sh)/(1 − tan α·tan sh)
      const double tan_t = (tan_alpha + m.tan_sht) / (1.0 - tan_alpha * m.tan_sht);
      const double tan_r = (tan_alpha + m.tan_shf) / (1.0 - tan_alpha * m.tan_shf);
      alpha_t_eq = std::atan(std::sqrt(tan_t * tan_t + k_term)) * Sign(alpha_t);
      alpha_r_eq = std::atan(std::sqrt(tan_r * tan_r + k_term)) * Sign(alpha_r);
    }
    s = c.r0 * (m.s_base + params.aligning.ssz2 * (fy * c.inv_fz0)) * ls.ls;
    fx_arm = fx;
  }
  // trail curvature, with its slip-direction term only when the file has one
  const double et_direction =
      m.et_sign == 0.0 ? 1.0 : 1.0 + m.et_sign * (2.0 / kPi) * std::atan(m.bt * ct * alpha_t);
  const double et = std::min(m.et_base * et_direction, 1.0);
  const double trail = m.dt * CosineCurve(m.bt, ct, et, alpha_t_eq) * cos_alpha;
  const double mzr = m.dr * CosAtan(m.br * alpha_r_eq) * cos_alpha;
  const double fy_trail = (combination == SlipCombination::kCombined) ? fy - svyk : fy0;
  const double mz = -trail * fy_trail + mzr + s * fx_arm;

  // --- rolling resistance, faded in below VXLOW and opposing the rolling direction
  double my = 0.0;
  if (params.rolling.present) {
    const double vx_ratio = slip.vx * c.inv_longvl;
    const double fade = std::clamp(slip.vx * c.inv_vxlow, -1.0, 1.0);
    const double v2 = vx_ratio * vx_ratio;
    my = fade * m.my_base *
         (params.rolling.qsy1 + params.rolling.qsy2 * fx * c.inv_fz0 +
          params.rolling.qsy3 * std::abs(vx_ratio) + params.rolling.qsy4 * v2 * v2);
    if (!std::isfinite(my)) my = 0.0;
  }

  out.fx = fx;
  out.fy = fy;
  out.mz = mz;
  out.my = my;
  return out;
}

MagicFormulaOutput EvaluateMagicFormula(const MagicFormulaParams& params,
                                        const MagicFormulaInput& input,
                                        SlipCombination combination) noexcept {
  const MagicFormulaConstants constants = MakeMagicFormulaConstants(params);
  const MagicFormulaLoad load =
      ComputeMagicFormulaLoad(params, constants, input.fz, input.gamma, input.friction_scale);
  MagicFormulaSlip slip;
  slip.kappa = input.kappa;
  slip.alpha = std::clamp(input.alpha, params.ranges.alpmin, params.ranges.alpmax);
  slip.tan_alpha = FastTan(slip.alpha);
  slip.vx = input.vx;
  return EvaluateMagicFormula(params, constants, load, slip, combination);
}

}  // namespace omnisteer::plant
