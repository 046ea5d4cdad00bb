#include "omnisteer/plant/tyre/magic_formula.h"

#include <algorithm>
#include <cmath>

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

/// sin(c·atan(x)); the PAC2002 case c = 2 is 2x/(1 + x²).
double SinPkyAtan(double c, double x) {
  if (c == 2.0) return 2.0 * x / (1.0 + x * x);
  return std::sin(c * std::atan(x));
}

/// cos(atan(x)) without the two transcendental calls.
double CosAtan(double x) { return 1.0 / std::sqrt(1.0 + x * x); }

/// The value `x` with the sign of `sign_of` and at least `kEpsilon` in magnitude.
double AwayFromZero(double x, double sign_of) {
  return Sign(sign_of) * std::max(std::abs(x), kEpsilon);
}

}  // namespace

MagicFormulaOutput EvaluateMagicFormula(const MagicFormulaParams& params,
                                        const MagicFormulaInput& input,
                                        SlipCombination combination) noexcept {
  const TyreScalingParams& ls = params.scaling;
  const TyreLongitudinalParams& lon = params.longitudinal;
  const TyreLateralParams& lat = params.lateral;
  const TyreAligningParams& al = params.aligning;
  const TyreRangeParams& rg = params.ranges;

  MagicFormulaOutput out;
  // out of contact (or NaN load): no force
  if (!(input.fz > kMinLoad)) return out;

  // inputs inside the file's valid ranges
  const double fz = std::min(input.fz, rg.fzmax);
  const double kappa = std::clamp(input.kappa, rg.kpumin, rg.kpumax);
  const double alpha = std::clamp(input.alpha, rg.alpmin, rg.alpmax);
  const double gamma = std::clamp(input.gamma, rg.cammin, rg.cammax);
  const double mu_scale = std::max(input.friction_scale, 0.0);
  if (!std::isfinite(kappa) || !std::isfinite(alpha) || !std::isfinite(gamma) ||
      !std::isfinite(fz) || !std::isfinite(mu_scale)) {
    return out;
  }
  const double lmux = ls.lmux * mu_scale;
  const double lmuy = ls.lmuy * mu_scale;

  // nominal load and its normalised change
  const double r0 = params.dimension.unloaded_radius;
  const double fz0 = params.vertical.fnomin * ls.lfzo;
  const double dfz = (fz - fz0) / fz0;

  // --- pure longitudinal slip
  const double gamma_x = gamma * ls.lgax;
  const double shx = (lon.phx1 + lon.phx2 * dfz) * ls.lhx;
  const double kappa_x = kappa + shx;
  const double cx = lon.pcx1 * ls.lcx;
  const double mu_x =
      std::max((lon.pdx1 + lon.pdx2 * dfz) * (1.0 - lon.pdx3 * gamma_x * gamma_x) * lmux, 0.0);
  const double dx = mu_x * fz;
  const double ex = std::min((lon.pex1 + lon.pex2 * dfz + lon.pex3 * dfz * dfz) *
                                 (1.0 - lon.pex4 * Sign(kappa_x)) * ls.lex,
                             1.0);
  const double kx = fz * (lon.pkx1 + lon.pkx2 * dfz) * std::exp(lon.pkx3 * dfz) * ls.lkx;
  const double bx = kx / AwayFromZero(cx * dx, 1.0);
  const double svx = fz * (lon.pvx1 + lon.pvx2 * dfz) * ls.lvx * lmux;
  const double fx0 = SineCurve(bx, cx, dx, ex, kappa_x) + svx;

  // --- pure lateral slip
  const double gamma_y = gamma * ls.lgay;
  const double shy = (lat.phy1 + lat.phy2 * dfz) * ls.lhy + lat.phy3 * gamma_y;
  const double alpha_y = alpha + shy;
  const double cy = lat.pcy1 * ls.lcy;
  const double mu_y =
      std::max((lat.pdy1 + lat.pdy2 * dfz) * (1.0 - lat.pdy3 * gamma_y * gamma_y) * lmuy, 0.0);
  const double dy = mu_y * fz;
  const double ey = std::min((lat.pey1 + lat.pey2 * dfz) *
                                 (1.0 - (lat.pey3 + lat.pey4 * gamma_y) * Sign(alpha_y)) * ls.ley,
                             1.0);
  const double kya = lat.pky1 * fz0 * SinPkyAtan(lat.pky4, fz / (lat.pky2 * fz0)) *
                     (1.0 - lat.pky3 * std::abs(gamma_y)) * ls.lky;
  // kya keeps its (negative) sign away from zero
  const double kya_safe = AwayFromZero(kya, kya);
  const double by = kya / AwayFromZero(cy * dy, 1.0);
  const double svy =
      fz * ((lat.pvy1 + lat.pvy2 * dfz) * ls.lvy + (lat.pvy3 + lat.pvy4 * dfz) * gamma_y) * lmuy;
  const double fy0 = SineCurve(by, cy, dy, ey, alpha_y) + svy;

  // --- combined slip weighting
  double fx = fx0;
  double fy = fy0;
  double svyk = 0.0;
  if (combination == SlipCombination::kCombined) {
    // Gxa: reduction of Fx by slip angle (= 1 at alpha = 0)
    const double shxa = lon.rhx1;
    const double bxa = lon.rbx1 * CosAtan(lon.rbx2 * kappa) * ls.lxal;
    const double cxa = lon.rcx1;
    const double exa = std::min(lon.rex1 + lon.rex2 * dfz, 1.0);
    const double gxa0 = shxa == 0.0 ? 1.0 : CosineCurve(bxa, cxa, exa, shxa);
    const double gxa = CosineCurve(bxa, cxa, exa, alpha + shxa) / gxa0;
    fx = gxa * fx0;

    // Gyk: reduction of Fy by slip ratio (= 1 at kappa = 0), plus kappa-induced side force
    const double shyk = lat.rhy1 + lat.rhy2 * dfz;
    const double byk = lat.rby1 * CosAtan(lat.rby2 * (alpha - lat.rby3)) * ls.lyka;
    const double cyk = lat.rcy1;
    const double eyk = std::min(lat.rey1 + lat.rey2 * dfz, 1.0);
    const double gyk0 = shyk == 0.0 ? 1.0 : CosineCurve(byk, cyk, eyk, shyk);
    const double gyk = CosineCurve(byk, cyk, eyk, kappa + shyk) / gyk0;
    // kappa-induced side force (zero whenever RVY6·kappa = 0)
    const double rvy6_kappa = lat.rvy6 * kappa;
    if (rvy6_kappa != 0.0) {
      const double dvyk =
          mu_y * fz * (lat.rvy1 + lat.rvy2 * dfz + lat.rvy3 * gamma) * CosAtan(lat.rvy4 * alpha);
      svyk = dvyk * std::sin(lat.rvy5 * std::atan(rvy6_kappa)) * ls.lvyka;
    }
    fy = gyk * fy0 + svyk;
  }

  // --- aligning moment
  const double gamma_z = gamma * ls.lgaz;
  const double lmuy_safe = std::max(lmuy, kEpsilon);
  const double sht = al.qhz1 + al.qhz2 * dfz + (al.qhz3 + al.qhz4 * dfz) * gamma_z;
  const double alpha_t = alpha + sht;
  const double bt = (al.qbz1 + al.qbz2 * dfz + al.qbz3 * dfz * dfz) *
                    (1.0 + al.qbz4 * gamma_z + al.qbz5 * std::abs(gamma_z)) * ls.lky / lmuy_safe;
  const double ct = al.qcz1;
  const double dt = fz * (al.qdz1 + al.qdz2 * dfz) *
                    (1.0 + al.qdz3 * gamma_z + al.qdz4 * gamma_z * gamma_z) * (r0 / fz0) * ls.ltr;
  const double cos_alpha = std::cos(alpha);
  // residual torque: shifted to where the lateral force crosses zero
  const double shf = shy + svy / kya_safe;
  const double alpha_r = alpha + shf;
  const double br = al.qbz9 * ls.lky / lmuy_safe + al.qbz10 * by * cy;
  const double dr =
      fz * r0 * ((al.qdz6 + al.qdz7 * dfz) * ls.lres + (al.qdz8 + al.qdz9 * dfz) * gamma_z) * lmuy;

  // combined slip: equivalent slip angles that carry kappa into the trail (pure: kappa = 0)
  double alpha_t_eq = alpha_t;
  double alpha_r_eq = alpha_r;
  double fx_arm = 0.0;
  double s = 0.0;
  if (combination == SlipCombination::kCombined) {
    const double k_ratio = kx / kya_safe;
    const double k_term = k_ratio * k_ratio * kappa * kappa;
    // without longitudinal slip the equivalent angles are the angles themselves
    if (k_term > 0.0) {
      const double tan_t = std::tan(alpha_t);
      const double tan_r = std::tan(alpha_r);
      alpha_t_eq = std::atan(std::sqrt(tan_t * tan_t + k_term)) * Sign(alpha_t);
      alpha_r_eq = std::atan(std::sqrt(tan_r * tan_r + k_term)) * Sign(alpha_r);
    }
    s = r0 * (al.ssz1 + al.ssz2 * (fy / fz0) + (al.ssz3 + al.ssz4 * dfz) * gamma_z) * ls.ls;
    fx_arm = fx;
  }
  // trail curvature, with its slip-direction term only when the file has one
  const double et_sign = al.qez4 + al.qez5 * gamma_z;
  const double et_direction =
      et_sign == 0.0 ? 1.0 : 1.0 + et_sign * (2.0 / kPi) * std::atan(bt * ct * alpha_t);
  const double et = std::min((al.qez1 + al.qez2 * dfz + al.qez3 * dfz * dfz) * et_direction, 1.0);
  const double trail = dt * CosineCurve(bt, ct, et, alpha_t_eq) * cos_alpha;
  const double mzr = dr * CosAtan(br * alpha_r_eq) * cos_alpha;
  const double fy_trail = (combination == SlipCombination::kCombined) ? fy - svyk : fy0;
  const double mz = -trail * fy_trail + mzr + s * fx_arm;

  // --- rolling resistance, faded in below VXLOW and opposing the rolling direction
  double my = 0.0;
  if (params.rolling.present) {
    const double vx_ratio = input.vx / params.model.longvl;
    const double fade = std::clamp(input.vx / params.model.vxlow, -1.0, 1.0);
    const double v2 = vx_ratio * vx_ratio;
    my = -fade * r0 * fz *
         (params.rolling.qsy1 + params.rolling.qsy2 * fx / fz0 +
          params.rolling.qsy3 * std::abs(vx_ratio) + params.rolling.qsy4 * v2 * v2) *
         ls.lmy;
    if (!std::isfinite(my)) my = 0.0;
  }

  out.fx = fx;
  out.fy = fy;
  out.mz = mz;
  out.my = my;
  return out;
}

}  // namespace omnisteer::plant
