// The batched combined-slip Magic Formula: the equations of magic_formula.cc, written as
// loops over blocks of four tyres with selects instead of branches so that they vectorise.
//
// Built with -fno-math-errno -fno-trapping-math (omnisteer/plant/CMakeLists.txt): without
// them a sqrt call (errno) or a select between two computed values (a possible trap) keeps
// the loops scalar. Neither changes a result: sqrt is correctly rounded either way and no
// operation is reordered or contracted.

#include "omnisteer/plant/tyre/magic_formula_batch.h"

#include <algorithm>
#include <cmath>

#include "omnisteer/core/fast_math.h"
#include "omnisteer/core/units.h"

namespace omnisteer::plant {

namespace {

// as in magic_formula.cc
constexpr double kEpsilon = 1e-9;
constexpr double kMinLoad = 1e-6;
// tyres per block: two SSE2 vectors
constexpr int kLanes = 4;
// bound of the shape factors (sine and cosine arguments stay below 1e4·π/2 < 1e5)
constexpr double kMaxShape = 1e4;

inline double Sign(double x) { return x < 0.0 ? -1.0 : 1.0; }

inline double AwayFromZero(double x, double sign_of) {
  return Sign(sign_of) * std::max(std::abs(x), kEpsilon);
}

inline double CosAtan(double x) { return 1.0 / std::sqrt(1.0 + x * x); }

inline bool Finite(double x) { return std::abs(x) <= 1.7976931348623157e308; }

/// C·atan(B·x − E·(B·x − atan(B·x))): the argument of the sine and cosine curves.
inline double CurveAngle(double b, double c, double e, double x) {
  const double bx = b * x;
  return c * LaneAtan(bx - e * (bx - LaneAtan(bx)));
}

/// The load terms of one block (the fields of `MagicFormulaLoad`).
struct LoadBlock {
  double ok[kLanes];  // 1 in contact with finite inputs, else 0
  double fz[kLanes], dfz[kLanes], gamma[kLanes], mu_y[kLanes];
  double shx[kLanes], dx[kLanes], ex_base[kLanes], kx[kLanes], bx[kLanes], svx[kLanes];
  double shy[kLanes], dy[kLanes], ey_base[kLanes], ey_gamma[kLanes];
  double kya_safe[kLanes], by[kLanes], svy[kLanes];
  double exa[kLanes], shyk[kLanes], eyk[kLanes], dvyk[kLanes];
  double sht[kLanes], tan_sht[kLanes], bt[kLanes], dt[kLanes], et_base[kLanes], et_sign[kLanes];
  double shf[kLanes], tan_shf[kLanes], br[kLanes], dr[kLanes], s_base[kLanes], my_base[kLanes];
};

/// The combined-slip evaluation of one block into out[first ..].
void EvaluateBlock(const MagicFormulaParams& params, const MagicFormulaConstants& c,
                   const MagicFormulaBatchInput& input, std::size_t first, std::size_t count,
                   MagicFormulaBatchOutput* out) noexcept {
  // the load terms (`ComputeMagicFormulaLoad`)
  LoadBlock m;
  const TyreScalingParams& ls = params.scaling;
  const TyreLongitudinalParams& lon = params.longitudinal;
  const TyreLateralParams& lat = params.lateral;
  const TyreAligningParams& al = params.aligning;
  const TyreRangeParams& rg = params.ranges;
  const bool pky4_is_two = c.pky4_is_two;
  const double pky4 = lat.pky4;
  for (int i = 0; i < kLanes; ++i) {
    const double fz_in = input.fz[first + i];
    const double fz = std::min(fz_in, rg.fzmax);
    const double gamma = std::clamp(input.gamma[first + i], rg.cammin, rg.cammax);
    const double mu_scale = std::max(input.mu[first + i], 0.0);
    const bool ok = (fz_in > kMinLoad) & Finite(gamma) & Finite(fz) & Finite(mu_scale);
    m.ok[i] = ok ? 1.0 : 0.0;
    m.fz[i] = fz;
    m.gamma[i] = gamma;
    const double lmux = ls.lmux * mu_scale;
    const double lmuy = ls.lmuy * mu_scale;
    const double dfz = (fz - c.fz0) * c.inv_fz0;
    m.dfz[i] = dfz;

    // pure longitudinal slip
    const double gamma_x = gamma * ls.lgax;
    m.shx[i] = (lon.phx1 + lon.phx2 * dfz) * ls.lhx;
    const double mu_x =
        std::max((lon.pdx1 + lon.pdx2 * dfz) * (1.0 - lon.pdx3 * gamma_x * gamma_x) * lmux, 0.0);
    const double dx = mu_x * fz;
    m.dx[i] = dx;
    m.ex_base[i] = lon.pex1 + lon.pex2 * dfz + lon.pex3 * dfz * dfz;
    const double kx = fz * (lon.pkx1 + lon.pkx2 * dfz) * LaneExp(lon.pkx3 * dfz) * ls.lkx;
    m.kx[i] = kx;
    m.bx[i] = kx / AwayFromZero(c.cx * dx, 1.0);
    m.svx[i] = fz * (lon.pvx1 + lon.pvx2 * dfz) * ls.lvx * lmux;

    // pure lateral slip
    const double gamma_y = gamma * ls.lgay;
    const double shy = (lat.phy1 + lat.phy2 * dfz) * ls.lhy + lat.phy3 * gamma_y;
    m.shy[i] = shy;
    const double mu_y =
        std::max((lat.pdy1 + lat.pdy2 * dfz) * (1.0 - lat.pdy3 * gamma_y * gamma_y) * lmuy, 0.0);
    m.mu_y[i] = mu_y;
    const double dy = mu_y * fz;
    m.dy[i] = dy;
    m.ey_base[i] = lat.pey1 + lat.pey2 * dfz;
    m.ey_gamma[i] = lat.pey3 + lat.pey4 * gamma_y;
    const double x = fz * c.kya_load_scale;
    const double sin_two = 2.0 * x / (1.0 + x * x);
    const double sin_general = LaneSin(pky4 * LaneAtan(x));
    const double sin_pky = pky4_is_two ? sin_two : sin_general;
    const double kya = c.kya_peak * sin_pky * (1.0 - lat.pky3 * std::abs(gamma_y)) * ls.lky;
    const double kya_safe = AwayFromZero(kya, kya);
    m.kya_safe[i] = kya_safe;
    const double by = kya / AwayFromZero(c.cy * dy, 1.0);
    m.by[i] = by;
    const double svy =
        fz * ((lat.pvy1 + lat.pvy2 * dfz) * ls.lvy + (lat.pvy3 + lat.pvy4 * dfz) * gamma_y) * lmuy;
    m.svy[i] = svy;

    // combined-slip weighting
    m.exa[i] = std::min(lon.rex1 + lon.rex2 * dfz, 1.0);
    m.shyk[i] = lat.rhy1 + lat.rhy2 * dfz;
    m.eyk[i] = std::min(lat.rey1 + lat.rey2 * dfz, 1.0);
    m.dvyk[i] = mu_y * fz * (lat.rvy1 + lat.rvy2 * dfz + lat.rvy3 * gamma);

    // aligning moment
    const double gamma_z = gamma * ls.lgaz;
    const double inv_lmuy_safe = 1.0 / std::max(lmuy, kEpsilon);
    const double sht = al.qhz1 + al.qhz2 * dfz + (al.qhz3 + al.qhz4 * dfz) * gamma_z;
    m.sht[i] = sht;
    double sin_sht = 0.0;
    double cos_sht = 0.0;
    LaneSinCosUnchecked(sht, &sin_sht, &cos_sht);
    m.tan_sht[i] = sin_sht / cos_sht;
    m.bt[i] = (al.qbz1 + al.qbz2 * dfz + al.qbz3 * dfz * dfz) *
               (1.0 + al.qbz4 * gamma_z + al.qbz5 * std::abs(gamma_z)) * ls.lky * inv_lmuy_safe;
    m.dt[i] = fz * (al.qdz1 + al.qdz2 * dfz) *
               (1.0 + al.qdz3 * gamma_z + al.qdz4 * gamma_z * gamma_z) * c.dt_scale;
    m.et_base[i] = al.qez1 + al.qez2 * dfz + al.qez3 * dfz * dfz;
    m.et_sign[i] = al.qez4 + al.qez5 * gamma_z;
    const double shf = shy + svy / kya_safe;
    m.shf[i] = shf;
    double sin_shf = 0.0;
    double cos_shf = 0.0;
    LaneSinCosUnchecked(shf, &sin_shf, &cos_shf);
    m.tan_shf[i] = sin_shf / cos_shf;
    m.br[i] = al.qbz9 * ls.lky * inv_lmuy_safe + al.qbz10 * by * c.cy;
    m.dr[i] = fz * c.dr_scale *
               ((al.qdz6 + al.qdz7 * dfz) * ls.lres + (al.qdz8 + al.qdz9 * dfz) * gamma_z) * lmuy;
    m.s_base[i] = al.ssz1 + (al.ssz3 + al.ssz4 * dfz) * gamma_z;
    m.my_base[i] = -c.r0 * fz * ls.lmy;
  }

  const TyreRollingParams& rr = params.rolling;

  // slips inside the file's ranges; α from its tangent
  double kappa[kLanes];
  double alpha[kLanes];
  double alpha_raw[kLanes];
  double tan_alpha[kLanes];
  double ok[kLanes];
  for (int i = 0; i < kLanes; ++i) {
    const double k = std::clamp(input.kappa[first + i], rg.kpumin, rg.kpumax);
    const double t = input.tan_alpha[first + i];
    const double a_raw = LaneAtan(t);
    const double a = std::clamp(a_raw, rg.alpmin, rg.alpmax);
    kappa[i] = k;
    alpha[i] = a;
    alpha_raw[i] = a_raw;
    tan_alpha[i] = t;
    ok[i] = (m.ok[i] != 0.0) & Finite(k) & Finite(a) ? 1.0 : 0.0;
  }
  // rare: α clamped to the file's range needs the tangent of the bound
  for (int i = 0; i < kLanes; ++i) {
    if (alpha[i] != alpha_raw[i]) tan_alpha[i] = FastTan(alpha[i]);
  }

  const double shxa = lon.rhx1;
  const double cxa = lon.rcx1;
  const double cyk = lat.rcy1;
  const double ct = al.qcz1;
  const double two_over_pi = 2.0 / kPi;
  double fx[kLanes];
  double fy[kLanes];
  double mz[kLanes];
  double my[kLanes];
  for (int i = 0; i < kLanes; ++i) {
    const double k = kappa[i];
    const double a = alpha[i];
    const double ta = tan_alpha[i];

    // pure longitudinal slip
    const double kappa_x = k + m.shx[i];
    const double ex = std::min(m.ex_base[i] * (1.0 - lon.pex4 * Sign(kappa_x)) * ls.lex, 1.0);
    const double fx0 = m.dx[i] * LaneSin(CurveAngle(m.bx[i], c.cx, ex, kappa_x)) + m.svx[i];

    // pure lateral slip
    const double alpha_y = a + m.shy[i];
    const double ey =
        std::min(m.ey_base[i] * (1.0 - m.ey_gamma[i] * Sign(alpha_y)) * ls.ley, 1.0);
    const double fy0 = m.dy[i] * LaneSin(CurveAngle(m.by[i], c.cy, ey, alpha_y)) + m.svy[i];

    // combined slip weighting; the curves at zero shift are cos(0) = 1 exactly
    const double bxa = lon.rbx1 * CosAtan(lon.rbx2 * k) * ls.lxal;
    const double gxa0 = LaneCos(CurveAngle(bxa, cxa, m.exa[i], shxa));
    const double gxa = LaneCos(CurveAngle(bxa, cxa, m.exa[i], a + shxa)) / gxa0;
    const double fxc = gxa * fx0;
    const double byk = lat.rby1 * CosAtan(lat.rby2 * (a - lat.rby3)) * ls.lyka;
    const double gyk0 = LaneCos(CurveAngle(byk, cyk, m.eyk[i], m.shyk[i]));
    const double gyk = LaneCos(CurveAngle(byk, cyk, m.eyk[i], k + m.shyk[i])) / gyk0;
    const double rvy6_kappa = lat.rvy6 * k;
    const double svyk_value = m.dvyk[i] * CosAtan(lat.rvy4 * a) *
                              LaneSin(lat.rvy5 * LaneAtan(rvy6_kappa)) * ls.lvyka;
    const double svyk = rvy6_kappa != 0.0 ? svyk_value : 0.0;
    const double fyc = gyk * fy0 + svyk;

    // aligning moment
    const double alpha_t = a + m.sht[i];
    const double cos_alpha = std::abs(a) < 0.5 * kPi ? CosAtan(ta) : LaneCos(a);
    const double alpha_r = a + m.shf[i];
    const double k_ratio = m.kx[i] / m.kya_safe[i];
    const double k_term = k_ratio * k_ratio * k * k;
    const double tan_t = (ta + m.tan_sht[i]) / (1.0 - ta * m.tan_sht[i]);
    const double tan_r = (ta + m.tan_shf[i]) / (1.0 - ta * m.tan_shf[i]);
    const double eq_t = LaneAtan(std::sqrt(tan_t * tan_t + k_term)) * Sign(alpha_t);
    const double eq_r = LaneAtan(std::sqrt(tan_r * tan_r + k_term)) * Sign(alpha_r);
    const double alpha_t_eq = k_term > 0.0 ? eq_t : alpha_t;
    const double alpha_r_eq = k_term > 0.0 ? eq_r : alpha_r;
    const double s = c.r0 * (m.s_base[i] + al.ssz2 * (fyc * c.inv_fz0)) * ls.ls;
    const double et_slope = 1.0 + m.et_sign[i] * two_over_pi * LaneAtan(m.bt[i] * ct * alpha_t);
    const double et_direction = m.et_sign[i] == 0.0 ? 1.0 : et_slope;
    const double et = std::min(m.et_base[i] * et_direction, 1.0);
    const double trail = m.dt[i] * LaneCos(CurveAngle(m.bt[i], ct, et, alpha_t_eq)) * cos_alpha;
    const double mzr = m.dr[i] * CosAtan(m.br[i] * alpha_r_eq) * cos_alpha;
    const double mzc = -trail * (fyc - svyk) + mzr + s * fxc;

    // rolling resistance, faded in below VXLOW and opposing the rolling direction
    const double vx = input.vx[first + i];
    const double vx_ratio = vx * c.inv_longvl;
    const double fade = std::clamp(vx * c.inv_vxlow, -1.0, 1.0);
    const double v2 = vx_ratio * vx_ratio;
    const double my_value = fade * m.my_base[i] *
                            (rr.qsy1 + rr.qsy2 * fxc * c.inv_fz0 + rr.qsy3 * std::abs(vx_ratio) +
                             rr.qsy4 * v2 * v2);
    const double myc = rr.present & Finite(my_value) ? my_value : 0.0;

    const bool on = ok[i] != 0.0;
    fx[i] = on ? fxc : 0.0;
    fy[i] = on ? fyc : 0.0;
    mz[i] = on ? mzc : 0.0;
    my[i] = on ? myc : 0.0;
  }
  const std::size_t last = std::min(first + kLanes, count);
  for (std::size_t j = first; j < last; ++j) {
    out->fx[j] = fx[j - first];
    out->fy[j] = fy[j - first];
    out->mz[j] = mz[j - first];
    out->my[j] = my[j - first];
  }
}

}  // namespace

bool MagicFormulaBatchSupported(const MagicFormulaParams& params,
                                const MagicFormulaConstants& constants) noexcept {
  const double shapes[] = {constants.cx,      constants.cy,         params.longitudinal.rcx1,
                           params.lateral.rcy1, params.aligning.qcz1, params.lateral.rvy5,
                           params.lateral.pky4};
  for (const double v : shapes) {
    if (!(std::abs(v) < kMaxShape)) return false;
  }
  return true;
}

void EvaluateMagicFormulaBatch(const MagicFormulaParams& params,
                               const MagicFormulaConstants& constants, std::size_t count,
                               const MagicFormulaBatchInput& input,
                               MagicFormulaBatchOutput* out) noexcept {
  const std::size_t n = std::min(count, kMaxTyreBatch);
  *out = MagicFormulaBatchOutput{};
  for (std::size_t first = 0; first < n; first += kLanes) {
    EvaluateBlock(params, constants, input, first, n, out);
  }
}

}  // namespace omnisteer::plant
