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
// bound of the shape factors: sine and cosine arguments stay below 1e4·π/2 < 1e5, the range
// of LaneSinUnchecked / LaneCosUnchecked
constexpr double kMaxShape = 1e4;

// by value: std::clamp, std::min and std::max return references, and a select between
// two addresses followed by a load does not vectorise
inline double Min(double a, double b) { return b < a ? b : a; }
inline double Max(double a, double b) { return a < b ? b : a; }
inline double Clamp(double v, double lo, double hi) { return v < lo ? lo : (hi < v ? hi : v); }

inline double Sign(double x) { return x < 0.0 ? -1.0 : 1.0; }

inline double AwayFromZero(double x, double sign_of) {
  return Sign(sign_of) * Max(std::abs(x), kEpsilon);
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

/// `ComputeMagicFormulaLoad` for the tyres first .. first + kLanes − 1 (a function of its
/// own: one loop per function vectorises reliably).
[[gnu::noinline]] void ComputeLoadBlock(const MagicFormulaParams& params,
                                        const MagicFormulaConstants& c,
                                        const MagicFormulaBatchInput& input, std::size_t first,
                                        LoadBlock* __restrict out) noexcept {
  LoadBlock& m = *out;
  const TyreScalingParams& ls = params.scaling;
  const TyreLongitudinalParams& lon = params.longitudinal;
  const TyreLateralParams& lat = params.lateral;
  const TyreAligningParams& al = params.aligning;
  const TyreRangeParams& rg = params.ranges;
  // sin(PKY4·atan(x)), x = Fz/(PKY2·Fz0'); the PAC2002 case PKY4 = 2 is 2x/(1 + x²)
  double sin_pky[kLanes];
  if (c.pky4_is_two) {
    for (int i = 0; i < kLanes; ++i) {
      const double x = Min(input.fz[first + i], rg.fzmax) * c.kya_load_scale;
      sin_pky[i] = 2.0 * x / (1.0 + x * x);
    }
  } else {
    for (int i = 0; i < kLanes; ++i) {
      const double x = Min(input.fz[first + i], rg.fzmax) * c.kya_load_scale;
      sin_pky[i] = LaneSinUnchecked(lat.pky4 * LaneAtan(x));
    }
  }
  for (int i = 0; i < kLanes; ++i) {
    const double fz_in = input.fz[first + i];
    const double fz = Min(fz_in, rg.fzmax);
    const double gamma = Clamp(input.gamma[first + i], rg.cammin, rg.cammax);
    const double mu_scale = Max(input.mu[first + i], 0.0);
    // a chain of double selects (bool operations do not vectorise)
    double ok = fz_in > kMinLoad ? 1.0 : 0.0;
    ok = Finite(gamma) ? ok : 0.0;
    ok = Finite(fz) ? ok : 0.0;
    ok = Finite(mu_scale) ? ok : 0.0;
    m.ok[i] = ok;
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
        Max((lon.pdx1 + lon.pdx2 * dfz) * (1.0 - lon.pdx3 * gamma_x * gamma_x) * lmux, 0.0);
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
        Max((lat.pdy1 + lat.pdy2 * dfz) * (1.0 - lat.pdy3 * gamma_y * gamma_y) * lmuy, 0.0);
    m.mu_y[i] = mu_y;
    const double dy = mu_y * fz;
    m.dy[i] = dy;
    m.ey_base[i] = lat.pey1 + lat.pey2 * dfz;
    m.ey_gamma[i] = lat.pey3 + lat.pey4 * gamma_y;
    const double kya = c.kya_peak * sin_pky[i] * (1.0 - lat.pky3 * std::abs(gamma_y)) * ls.lky;
    const double kya_safe = AwayFromZero(kya, kya);
    m.kya_safe[i] = kya_safe;
    const double by = kya / AwayFromZero(c.cy * dy, 1.0);
    m.by[i] = by;
    const double svy =
        fz * ((lat.pvy1 + lat.pvy2 * dfz) * ls.lvy + (lat.pvy3 + lat.pvy4 * dfz) * gamma_y) * lmuy;
    m.svy[i] = svy;

    // combined-slip weighting
    m.exa[i] = Min(lon.rex1 + lon.rex2 * dfz, 1.0);
    m.shyk[i] = lat.rhy1 + lat.rhy2 * dfz;
    m.eyk[i] = Min(lat.rey1 + lat.rey2 * dfz, 1.0);
    m.dvyk[i] = mu_y * fz * (lat.rvy1 + lat.rvy2 * dfz + lat.rvy3 * gamma);

    // aligning moment
    const double gamma_z = gamma * ls.lgaz;
    const double inv_lmuy_safe = 1.0 / Max(lmuy, kEpsilon);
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

}

/// Slips of one block inside the file's ranges, α from its tangent; `ok` as in LoadBlock.
struct SlipBlock {
  double kappa[kLanes], alpha[kLanes], alpha_raw[kLanes], tan_alpha[kLanes], vx[kLanes];
  double ok[kLanes];
};

[[gnu::noinline]] void ComputeSlipBlock(const MagicFormulaParams& params,
                                        const MagicFormulaBatchInput& input, std::size_t first,
                                        const LoadBlock& load, SlipBlock* __restrict out) noexcept {
  const TyreRangeParams& rg = params.ranges;
  SlipBlock& sl = *out;
  for (int i = 0; i < kLanes; ++i) {
    const double k = Clamp(input.kappa[first + i], rg.kpumin, rg.kpumax);
    const double t = input.tan_alpha[first + i];
    const double a_raw = LaneAtan(t);
    const double a = Clamp(a_raw, rg.alpmin, rg.alpmax);
    sl.kappa[i] = k;
    sl.alpha[i] = a;
    sl.alpha_raw[i] = a_raw;
    sl.tan_alpha[i] = t;
    sl.vx[i] = input.vx[first + i];
    // loads stay unconditional (a conditional load does not vectorise)
    const double ok = load.ok[i] * (Finite(k) ? 1.0 : 0.0);
    sl.ok[i] = Finite(a) ? ok : 0.0;
  }
}

/// The combined-slip forces of one block from its load terms and slips.
[[gnu::noinline]] void ForceBlock(const MagicFormulaParams& params,
                                  const MagicFormulaConstants& c,
                                  const MagicFormulaBatchInput& input, std::size_t first,
                                  double (*__restrict forces)[kLanes]) noexcept {
  // locals filled by calls: loads from them may be made unconditional, so the selects
  // vectorise
  LoadBlock m;
  ComputeLoadBlock(params, c, input, first, &m);
  SlipBlock sl;
  ComputeSlipBlock(params, input, first, m, &sl);
  // rare: α clamped to the file's range needs the tangent of the bound
  for (int i = 0; i < kLanes; ++i) {
    if (sl.alpha[i] != sl.alpha_raw[i]) sl.tan_alpha[i] = FastTan(sl.alpha[i]);
  }

  const TyreScalingParams& ls = params.scaling;
  const TyreLongitudinalParams& lon = params.longitudinal;
  const TyreLateralParams& lat = params.lateral;
  const TyreAligningParams& al = params.aligning;
  const TyreRollingParams& rr = params.rolling;
  const double shxa = lon.rhx1;
  const double cxa = lon.rcx1;
  const double cyk = lat.rcy1;
  const double ct = al.qcz1;
  const double two_over_pi = 2.0 / kPi;
  const double rolling_present = rr.present ? 1.0 : 0.0;
  // κ-induced side force: zero for every tyre when RVY6 = 0 (as in most files)
  double svyk_lanes[kLanes] = {};
  if (lat.rvy6 != 0.0) {
    for (int i = 0; i < kLanes; ++i) {
      const double rvy6_kappa = lat.rvy6 * sl.kappa[i];
      const double svyk_value = m.dvyk[i] * CosAtan(lat.rvy4 * sl.alpha[i]) *
                                LaneSinUnchecked(lat.rvy5 * LaneAtan(rvy6_kappa)) * ls.lvyka;
      svyk_lanes[i] = rvy6_kappa != 0.0 ? svyk_value : 0.0;
    }
  }
  // cos α = cos(atan(tan α)) for |α| < π/2; a file range past π/2 needs the cosine
  double cos_alpha_lanes[kLanes];
  if (std::max(std::abs(params.ranges.alpmin), std::abs(params.ranges.alpmax)) < 0.5 * kPi) {
    for (int i = 0; i < kLanes; ++i) cos_alpha_lanes[i] = CosAtan(sl.tan_alpha[i]);
  } else {
    for (int i = 0; i < kLanes; ++i) {
      const double a = sl.alpha[i];
      const double from_tan = CosAtan(sl.tan_alpha[i]);
      const double from_cos = LaneCosUnchecked(a);
      cos_alpha_lanes[i] = std::abs(a) < 0.5 * kPi ? from_tan : from_cos;
    }
  }
  double f[4][kLanes];
  for (int i = 0; i < kLanes; ++i) {
    const double k = sl.kappa[i];
    const double a = sl.alpha[i];
    const double ta = sl.tan_alpha[i];

    // pure longitudinal slip
    const double kappa_x = k + m.shx[i];
    const double ex = Min(m.ex_base[i] * (1.0 - lon.pex4 * Sign(kappa_x)) * ls.lex, 1.0);
    const double fx0 = m.dx[i] * LaneSinUnchecked(CurveAngle(m.bx[i], c.cx, ex, kappa_x)) + m.svx[i];

    // pure lateral slip
    const double alpha_y = a + m.shy[i];
    const double ey =
        Min(m.ey_base[i] * (1.0 - m.ey_gamma[i] * Sign(alpha_y)) * ls.ley, 1.0);
    const double fy0 = m.dy[i] * LaneSinUnchecked(CurveAngle(m.by[i], c.cy, ey, alpha_y)) + m.svy[i];

    // combined slip weighting; the curves at zero shift are cos(0) = 1 exactly
    const double bxa = lon.rbx1 * CosAtan(lon.rbx2 * k) * ls.lxal;
    const double gxa0 = LaneCosUnchecked(CurveAngle(bxa, cxa, m.exa[i], shxa));
    const double gxa = LaneCosUnchecked(CurveAngle(bxa, cxa, m.exa[i], a + shxa)) / gxa0;
    const double fxc = gxa * fx0;
    const double byk = lat.rby1 * CosAtan(lat.rby2 * (a - lat.rby3)) * ls.lyka;
    const double gyk0 = LaneCosUnchecked(CurveAngle(byk, cyk, m.eyk[i], m.shyk[i]));
    const double gyk = LaneCosUnchecked(CurveAngle(byk, cyk, m.eyk[i], k + m.shyk[i])) / gyk0;
    const double svyk = svyk_lanes[i];
    const double fyc = gyk * fy0 + svyk;

    // aligning moment
    const double alpha_t = a + m.sht[i];
    const double cos_alpha = cos_alpha_lanes[i];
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
    const double et = Min(m.et_base[i] * et_direction, 1.0);
    const double trail = m.dt[i] * LaneCosUnchecked(CurveAngle(m.bt[i], ct, et, alpha_t_eq)) * cos_alpha;
    const double mzr = m.dr[i] * CosAtan(m.br[i] * alpha_r_eq) * cos_alpha;
    const double mzc = -trail * (fyc - svyk) + mzr + s * fxc;

    // rolling resistance, faded in below VXLOW and opposing the rolling direction
    const double vx = sl.vx[i];
    const double vx_ratio = vx * c.inv_longvl;
    const double fade = Clamp(vx * c.inv_vxlow, -1.0, 1.0);
    const double v2 = vx_ratio * vx_ratio;
    const double my_value = fade * m.my_base[i] *
                            (rr.qsy1 + rr.qsy2 * fxc * c.inv_fz0 + rr.qsy3 * std::abs(vx_ratio) +
                             rr.qsy4 * v2 * v2);
    const double my_finite = Finite(my_value) ? my_value : 0.0;
    const double myc = rolling_present != 0.0 ? my_finite : 0.0;

    const bool on = sl.ok[i] != 0.0;
    f[0][i] = on ? fxc : 0.0;
    f[1][i] = on ? fyc : 0.0;
    f[2][i] = on ? mzc : 0.0;
    f[3][i] = on ? myc : 0.0;
  }
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < kLanes; ++i) forces[j][i] = f[j][i];
  }
}

/// The combined-slip evaluation of one block into out[first ..].
void EvaluateBlock(const MagicFormulaParams& params, const MagicFormulaConstants& c,
                   const MagicFormulaBatchInput& input, std::size_t first, std::size_t count,
                   MagicFormulaBatchOutput* out) noexcept {
  double forces[4][kLanes];
  ForceBlock(params, c, input, first, forces);
  const std::size_t last = std::min(first + kLanes, count);
  for (std::size_t j = first; j < last; ++j) {
    out->fx[j] = forces[0][j - first];
    out->fy[j] = forces[1][j - first];
    out->mz[j] = forces[2][j - first];
    out->my[j] = forces[3][j - first];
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
