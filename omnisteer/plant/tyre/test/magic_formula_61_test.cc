// The MF 6.1 forms (FITTYP 61/62; docs/tyre_model.md, "MF 6.1 files") against their closed
// forms: the pressure factors on the friction and the slip stiffnesses, the camber stiffness
// Kyγ0 at α = 0, the pressure and camber terms of the aligning moment, the pressure on the
// vertical stiffness. The tyre is the shared PAC2002 file turned into an MF 6.1 file, with the
// MF 6.1 keys each test needs added to its sections.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "omnisteer/plant/tyre/magic_formula.h"
#include "omnisteer/plant/tyre/magic_formula_params.h"
#include "omnisteer/plant/tyre/test/mf61_text.h"

namespace omnisteer::plant {
namespace {

constexpr char kChronoFile[] = "tests/data/tir/mf_185_80R14.tir";
constexpr double kNominalPressure = 200000.0;  // [Pa]
constexpr double kPressure = 260000.0;         // [Pa]: dpi = 0.3
constexpr double kDpi = (kPressure - kNominalPressure) / kNominalPressure;

/// The shared tyre as an MF 6.1 file at `pressure` (NOMPRES 2 bar), with `keys` added
/// ({section, "KEY = value\n…"}).
MagicFormulaParams Mf61(std::initializer_list<std::pair<std::string, std::string>> keys,
                        double pressure = kPressure) {
  const std::string text = test_support::Mf61Text(pressure, kNominalPressure, keys);
  EXPECT_FALSE(text.empty());
  return ReadMagicFormulaParams(TirFile::FromString(text, "mf61.tir"));
}

MagicFormulaOutput Evaluate(const MagicFormulaParams& p, double fz, double kappa, double alpha,
                            double gamma = 0.0,
                            SlipCombination combination = SlipCombination::kPure) {
  MagicFormulaInput in;
  in.fz = fz;
  in.kappa = kappa;
  in.alpha = alpha;
  in.gamma = gamma;
  in.vx = 10.0;
  return EvaluateMagicFormula(TyreModel(p), in, combination);
}

/// The x in [lo, hi] where f is largest (f unimodal there), by golden-section search.
template <typename F>
double ArgMax(F f, double lo, double hi) {
  const double r = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = lo, b = hi;
  for (int i = 0; i < 200 && b - a > 1e-13; ++i) {
    const double c = b - r * (b - a), d = a + r * (b - a);
    if (f(c) > f(d)) {
      b = d;
    } else {
      a = c;
    }
  }
  return 0.5 * (a + b);
}

double Dfz(const MagicFormulaParams& p, double fz) {
  const double fz0 = p.vertical.fnomin * p.scaling.lfzo;
  return (fz - fz0) / fz0;
}

TEST(MagicFormula61Test, TheReaderTakesTheMf61KeysAndThePressure) {
  const MagicFormulaParams p = Mf61({{"LONGITUDINAL_COEFFICIENTS", "PPX1 = -0.3\nRBX3 = 0.5\n"},
                                     {"LATERAL_COEFFICIENTS", "PKY6 = -0.9\nPPY5 = 0.2\n"},
                                     {"ALIGNING_COEFFICIENTS", "QDZ10 = 0.01\nPPZ1 = 0.4\n"},
                                     {"VERTICAL", "PFZ1 = 0.7\n"}});
  EXPECT_TRUE(IsMf61(p));
  EXPECT_EQ(p.model.fittyp, 61);
  EXPECT_EQ(p.operating.inflation_pressure, kPressure);
  EXPECT_EQ(p.operating.nominal_pressure, kNominalPressure);
  EXPECT_DOUBLE_EQ(PressureIncrement(p.operating), kDpi);
  EXPECT_EQ(p.longitudinal.ppx1, -0.3);
  EXPECT_EQ(p.longitudinal.rbx3, 0.5);
  EXPECT_EQ(p.lateral.pky6, -0.9);
  EXPECT_EQ(p.lateral.ppy5, 0.2);
  EXPECT_EQ(p.aligning.qdz10, 0.01);
  EXPECT_EQ(p.aligning.ppz1, 0.4);
  // the vertical stiffness at INFLPRES: Cz·(1 + PFZ1·dpi); at NOMPRES the file's
  EXPECT_DOUBLE_EQ(p.vertical.vertical_stiffness,
                   p.vertical.file_vertical_stiffness * (1.0 + 0.7 * kDpi));
  EXPECT_EQ(WithInflationPressure(p, kNominalPressure).vertical.vertical_stiffness,
            p.vertical.file_vertical_stiffness);
  // a PAC2002 file has no pressure terms: the same stiffness at any pressure
  const MagicFormulaParams pac = LoadMagicFormulaParams(kChronoFile);
  EXPECT_FALSE(IsMf61(pac));
  EXPECT_EQ(WithInflationPressure(pac, 3e5).vertical.vertical_stiffness,
            pac.vertical.vertical_stiffness);
}

TEST(MagicFormula61Test, WithoutItsExtensionsAtNominalPressureAndNoCamberItIsThePac2002Tyre) {
  const MagicFormulaParams pac = LoadMagicFormulaParams(kChronoFile);
  const MagicFormulaParams mf61 = Mf61({}, kNominalPressure);
  for (const double fz : {1500.0, 3800.0, 6000.0}) {
    for (const double kappa : {-0.2, 0.0, 0.05, 0.3}) {
      for (const double alpha : {-0.2, 0.0, 0.03, 0.15}) {
        const MagicFormulaOutput a =
            Evaluate(pac, fz, kappa, alpha, 0.0, SlipCombination::kCombined);
        const MagicFormulaOutput b =
            Evaluate(mf61, fz, kappa, alpha, 0.0, SlipCombination::kCombined);
        EXPECT_NEAR(b.fx, a.fx, 1e-9 * fz);
        EXPECT_NEAR(b.fy, a.fy, 1e-9 * fz);
        EXPECT_NEAR(b.mz, a.mz, 1e-9 * fz);
      }
    }
  }
}

// μx·(1 + PPX3·dpi + PPX4·dpi²) and Kxκ·(1 + PPX1·dpi + PPX2·dpi²): the peak of Fx and its
// slope at the shifted origin.
TEST(MagicFormula61Test, PressureScalesTheLongitudinalPeakAndSlipStiffness) {
  const MagicFormulaParams p = Mf61(
      {{"LONGITUDINAL_COEFFICIENTS", "PPX1 = -0.35\nPPX2 = 0.4\nPPX3 = -0.1\nPPX4 = 0.2\n"}});
  const TyreLongitudinalParams& lon = p.longitudinal;
  for (const double fz : {1500.0, 3800.0, 6000.0}) {
    const double dfz = Dfz(p, fz);
    const double dx = (lon.pdx1 + lon.pdx2 * dfz) * (1.0 - 0.1 * kDpi + 0.2 * kDpi * kDpi) * fz;
    const double svx = fz * (lon.pvx1 + lon.pvx2 * dfz);
    const auto fx = [&](double k) { return Evaluate(p, fz, k, 0.0).fx; };
    EXPECT_NEAR(fx(ArgMax(fx, 0.0, 1.0)), dx + svx, 1e-6 * dx) << fz;
    const double kx = fz * (lon.pkx1 + lon.pkx2 * dfz) * std::exp(lon.pkx3 * dfz) *
                      (1.0 - 0.35 * kDpi + 0.4 * kDpi * kDpi);
    const double shx = lon.phx1 + lon.phx2 * dfz;
    const double h = 1e-6;
    EXPECT_NEAR((fx(-shx + h) - fx(-shx - h)) / (2.0 * h), kx, 1e-6 * kx) << fz;
  }
}

// μy·(1 + PPY3·dpi + PPY4·dpi²) and Kyα = PKY1·Fz0·(1 + PPY1·dpi)·
// sin(PKY4·atan(Fz/(PKY2·(1 + PPY2·dpi)·Fz0))): the peak of Fy and its slope at −SHy.
TEST(MagicFormula61Test, PressureScalesTheLateralPeakAndCorneringStiffness) {
  const MagicFormulaParams p = Mf61({{"LATERAL_COEFFICIENTS",
                                      "PPY1 = -0.6\nPPY2 = 0.5\nPPY3 = -0.2\nPPY4 = 0.1\n"}});
  const TyreLateralParams& lat = p.lateral;
  const double fz0 = p.vertical.fnomin;
  for (const double fz : {1500.0, 3800.0, 6000.0}) {
    const double dfz = Dfz(p, fz);
    const double dy = (lat.pdy1 + lat.pdy2 * dfz) * (1.0 - 0.2 * kDpi + 0.1 * kDpi * kDpi) * fz;
    const double svy = fz * (lat.pvy1 + lat.pvy2 * dfz);
    const auto fy = [&](double a) { return Evaluate(p, fz, 0.0, a).fy; };
    EXPECT_NEAR(fy(ArgMax(fy, -0.8, 0.0)), dy + svy, 1e-6 * dy) << fz;
    const double kya = lat.pky1 * fz0 * (1.0 - 0.6 * kDpi) *
                       std::sin(2.0 * std::atan(fz / (lat.pky2 * (1.0 + 0.5 * kDpi) * fz0)));
    const double shy = lat.phy1 + lat.phy2 * dfz;
    const double h = 1e-6;
    EXPECT_NEAR((fy(-shy + h) - fy(-shy - h)) / (2.0 * h), kya, 1e-6 * std::abs(kya)) << fz;
  }
}

// MF 6.1 shifts the lateral curve by SHy = (Kyγ0·γ − SVyγ)/Kyα (shifts at zero camber off), so
// that dFy/dγ at α = 0, γ = 0 is the camber stiffness Kyγ0 = Fz·(PKY6 + PKY7·dfz)·(1 + PPY5·dpi)
// whatever the camber force SVyγ is.
TEST(MagicFormula61Test, CamberStiffnessAtZeroSlipIsKyGamma0) {
  for (const double pvy3 : {0.0, -0.4}) {
    MagicFormulaParams p =
        Mf61({{"LATERAL_COEFFICIENTS", "PKY6 = -0.85\nPKY7 = 0.2\nPPY5 = 0.3\n"}});
    TyreLateralParams& lat = p.lateral;
    lat.phy1 = lat.phy2 = lat.pvy1 = lat.pvy2 = lat.pky3 = 0.0;
    lat.pvy3 = pvy3;
    lat.pvy4 = pvy3 == 0.0 ? 0.0 : 0.1;
    for (const double fz : {1500.0, 3800.0, 6000.0}) {
      const double dfz = Dfz(p, fz);
      const double kyg0 = fz * (-0.85 + 0.2 * dfz) * (1.0 + 0.3 * kDpi);
      const double h = 1e-6;
      const double slope =
          (Evaluate(p, fz, 0.0, 0.0, h).fy - Evaluate(p, fz, 0.0, 0.0, -h).fy) / (2.0 * h);
      EXPECT_NEAR(slope, kyg0, 1e-6 * std::abs(kyg0)) << fz << " " << pvy3;
    }
  }
}

// Without shifts and residual torque dMz/dα at 0 is −Dt·Kyα with the pneumatic trail
// Dt = Fz·(QDZ1 + QDZ2·dfz)·(1 − PPZ1·dpi)·R0/Fz0.
TEST(MagicFormula61Test, PressureScalesThePneumaticTrail) {
  MagicFormulaParams p = Mf61({{"ALIGNING_COEFFICIENTS", "PPZ1 = 0.45\n"}});
  p.lateral.phy1 = p.lateral.phy2 = p.lateral.pvy1 = p.lateral.pvy2 = 0.0;
  TyreAligningParams& a = p.aligning;
  a.qhz1 = a.qhz2 = a.qdz6 = a.qdz7 = a.qdz8 = a.qdz9 = 0.0;
  const double fz = 3000.0;
  const double fz0 = p.vertical.fnomin;
  const double dfz = Dfz(p, fz);
  const TyreAligningParams& al = p.aligning;
  const double dt = fz * (al.qdz1 + al.qdz2 * dfz) * (1.0 - 0.45 * kDpi) *
                    p.dimension.unloaded_radius / fz0;
  const double kya = p.lateral.pky1 * fz0 * std::sin(2.0 * std::atan(fz / (p.lateral.pky2 * fz0)));
  const double h = 1e-6;
  const double slope = (Evaluate(p, fz, 0.0, h).mz - Evaluate(p, fz, 0.0, -h).mz) / (2.0 * h);
  EXPECT_NEAR(slope, -dt * kya, 1e-6 * std::abs(dt * kya));
}

// With no side force at α = 0 (no shifts, no camber force or stiffness) Mz(α = 0) is the
// residual torque Dr = Fz·R0·((QDZ8 + QDZ9·dfz)·(1 + PPZ2·dpi) + (QDZ10 + QDZ11·dfz)·|γ|)·γ·LKZC
// (QDZ6 = QDZ7 = 0), odd in γ.
TEST(MagicFormula61Test, ResidualTorqueHasTheMf61CamberTerms) {
  MagicFormulaParams p =
      Mf61({{"ALIGNING_COEFFICIENTS", "QDZ10 = 0.2\nQDZ11 = -0.05\nPPZ2 = 0.5\n"},
            {"SCALING_COEFFICIENTS", "LKZC = 1.3\n"}});
  TyreLateralParams& lat = p.lateral;
  lat.phy1 = lat.phy2 = lat.pvy1 = lat.pvy2 = lat.pvy3 = lat.pvy4 = 0.0;
  TyreAligningParams& a = p.aligning;
  a.qhz1 = a.qhz2 = a.qhz3 = a.qhz4 = a.qdz6 = a.qdz7 = 0.0;
  a.qdz8 = -0.1;
  a.qdz9 = 0.03;
  for (const double fz : {1500.0, 3800.0}) {
    const double dfz = Dfz(p, fz);
    for (const double gamma : {0.05, -0.05, 0.02}) {
      const double dr = fz * p.dimension.unloaded_radius *
                        ((-0.1 + 0.03 * dfz) * (1.0 + 0.5 * kDpi) +
                         (0.2 - 0.05 * dfz) * std::abs(gamma)) *
                        gamma * 1.3;
      const MagicFormulaOutput o = Evaluate(p, fz, 0.0, 0.0, gamma);
      EXPECT_NEAR(o.fy, 0.0, 1e-9 * fz);
      EXPECT_NEAR(o.mz, dr, 1e-9 * std::abs(dr)) << fz << " " << gamma;
    }
  }
}

// Bxα = (RBX1 + RBX3·γ²)·cos(atan(RBX2·κ)): at camber γ, RBX3 acts as RBX1 + RBX3·γ² would.
TEST(MagicFormula61Test, CamberSteepensTheCombinedSlipReductionsByRbx3AndRby4) {
  const double gamma = 0.1;
  const MagicFormulaParams base = Mf61({});
  const double rbx1 = base.longitudinal.rbx1;
  const double rby1 = base.lateral.rby1;
  const MagicFormulaParams with_camber = Mf61({{"LONGITUDINAL_COEFFICIENTS", "RBX3 = 40\n"},
                                               {"LATERAL_COEFFICIENTS", "RBY4 = 25\n"}});
  MagicFormulaParams shifted = base;
  shifted.longitudinal.rbx1 = rbx1 + 40.0 * gamma * gamma;
  shifted.lateral.rby1 = rby1 + 25.0 * gamma * gamma;
  for (const double kappa : {0.05, -0.1}) {
    for (const double alpha : {0.04, -0.08}) {
      const MagicFormulaOutput a =
          Evaluate(with_camber, 3800.0, kappa, alpha, gamma, SlipCombination::kCombined);
      const MagicFormulaOutput b =
          Evaluate(shifted, 3800.0, kappa, alpha, gamma, SlipCombination::kCombined);
      EXPECT_NEAR(a.fx, b.fx, 1e-9 * std::abs(b.fx));
      EXPECT_NEAR(a.fy, b.fy, 1e-9 * std::abs(b.fy));
      // and it reduces the forces further than without it
      const MagicFormulaOutput c =
          Evaluate(base, 3800.0, kappa, alpha, gamma, SlipCombination::kCombined);
      EXPECT_LT(std::abs(a.fx), std::abs(c.fx));
    }
  }
}

}  // namespace
}  // namespace omnisteer::plant
