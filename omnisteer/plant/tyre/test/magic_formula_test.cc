#include "omnisteer/plant/tyre/magic_formula.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <new>

#include "omnisteer/plant/tyre/relaxation.h"
#include "omnisteer/core/internal/lanes.h"
#include "omnisteer/plant/tyre/internal/magic_formula_lanes.h"
#include "omnisteer/plant/tyre/internal/relaxation_lanes.h"
#include "omnisteer/core/test/allocation_counter.h"

// count every heap allocation of the test program (the evaluation must not make any)

namespace omnisteer::plant {
namespace {

constexpr char kChronoFile[] = "tests/data/tir/mf_185_80R14.tir";
constexpr char kDefaultFile[] = "data/tyres/robot_10in.tir";

const MagicFormulaParams& Shared() {
  static const MagicFormulaParams params = LoadMagicFormulaParams(kChronoFile);
  return params;
}

/// The x in [lo, hi] where f is largest (f unimodal there), by golden-section search.
double ArgMax(const std::function<double(double)>& f, double lo, double hi) {
  const double r = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = lo;
  double b = hi;
  double c = b - r * (b - a);
  double d = a + r * (b - a);
  double fc = f(c);
  double fd = f(d);
  for (int i = 0; i < 200 && b - a > 1e-13; ++i) {
    if (fc > fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - r * (b - a);
      fc = f(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + r * (b - a);
      fd = f(d);
    }
  }
  return 0.5 * (a + b);
}

MagicFormulaOutput Pure(const MagicFormulaParams& p, double fz, double kappa, double alpha,
                        double gamma = 0.0) {
  MagicFormulaInput in;
  in.fz = fz;
  in.kappa = kappa;
  in.alpha = alpha;
  in.gamma = gamma;
  in.vx = 10.0;
  return EvaluateMagicFormula(TyreModel(p), in, SlipCombination::kPure);
}

MagicFormulaOutput Combined(const MagicFormulaParams& p, double fz, double kappa, double alpha) {
  MagicFormulaInput in;
  in.fz = fz;
  in.kappa = kappa;
  in.alpha = alpha;
  in.vx = 10.0;
  return EvaluateMagicFormula(TyreModel(p), in, SlipCombination::kCombined);
}

/// The shared file with every shift and sign-dependent term switched off.
MagicFormulaParams SymmetricShared() {
  MagicFormulaParams p = Shared();
  p.longitudinal.phx1 = p.longitudinal.phx2 = 0.0;
  p.longitudinal.pvx1 = p.longitudinal.pvx2 = 0.0;
  p.longitudinal.pex4 = 0.0;
  p.longitudinal.rhx1 = 0.0;
  p.lateral.phy1 = p.lateral.phy2 = p.lateral.phy3 = 0.0;
  p.lateral.pvy1 = p.lateral.pvy2 = p.lateral.pvy3 = p.lateral.pvy4 = 0.0;
  p.lateral.pey3 = p.lateral.pey4 = 0.0;
  p.lateral.rhy1 = p.lateral.rhy2 = 0.0;
  p.lateral.rby3 = 0.0;
  p.lateral.rvy1 = p.lateral.rvy2 = p.lateral.rvy3 = 0.0;
  p.aligning.qhz1 = p.aligning.qhz2 = p.aligning.qhz3 = p.aligning.qhz4 = 0.0;
  p.aligning.qez4 = p.aligning.qez5 = 0.0;
  p.aligning.qdz6 = p.aligning.qdz7 = p.aligning.qdz8 = p.aligning.qdz9 = 0.0;
  p.aligning.ssz1 = p.aligning.ssz2 = p.aligning.ssz3 = p.aligning.ssz4 = 0.0;
  return p;
}

// loads either side of FNOMIN = 3800 N, so that the load dependence is exercised
class MagicFormulaPeakTest : public ::testing::TestWithParam<double> {};

TEST_P(MagicFormulaPeakTest, PeakFxEqualsD) {
  const MagicFormulaParams& p = Shared();
  const double fz = GetParam();
  const double fz0 = 3800.0;
  const double dfz = (fz - fz0) / fz0;
  // Dx = mux·Fz with mux = (PDX1 + PDX2·dfz)·LMUX; SVx = Fz·(PVX1 + PVX2·dfz)
  const double dx = (1.09 + -0.079328 * dfz) * 1.0 * fz;
  const double svx = fz * (-9.9052e-6 + -2.8568e-5 * dfz);
  const auto fx = [&](double k) { return Pure(p, fz, k, 0.0).fx; };
  const double k_drive = ArgMax(fx, 0.0, 1.0);
  EXPECT_NEAR(fx(k_drive), dx + svx, 1e-6 * dx);
  const double k_brake = ArgMax([&](double k) { return -fx(k); }, -1.0, 0.0);
  EXPECT_NEAR(fx(k_brake), -dx + svx, 1e-6 * dx);
  // the peak lies at a realistic slip
  EXPECT_GT(k_drive, 0.03);
  EXPECT_LT(k_drive, 0.3);
}

TEST_P(MagicFormulaPeakTest, SlopeAtZeroSlipEqualsKx) {
  const MagicFormulaParams& p = Shared();
  const double fz = GetParam();
  const double dfz = (fz - 3800.0) / 3800.0;
  // Kx = Fz·(PKX1 + PKX2·dfz)·exp(PKX3·dfz)·LKX, at the shifted origin kappa = −SHx
  const double kx = fz * (19.733 + 0.093405 * dfz) * std::exp(0.12433 * dfz);
  const double shx = -0.001779 + 0.00021808 * dfz;
  const double h = 1e-6;
  const double slope = (Pure(p, fz, -shx + h, 0.0).fx - Pure(p, fz, -shx - h, 0.0).fx) / (2 * h);
  EXPECT_NEAR(slope, kx, 1e-6 * kx);
}

TEST_P(MagicFormulaPeakTest, PeakFyEqualsD) {
  const MagicFormulaParams& p = Shared();
  const double fz = GetParam();
  const double dfz = (fz - 3800.0) / 3800.0;
  // Dy = muy·Fz with muy = (PDY1 + PDY2·dfz)·LMUY; SVy = Fz·(PVY1 + PVY2·dfz) at gamma = 0
  const double dy = (0.94002 + -0.17669 * dfz) * fz;
  const double svy = fz * (0.031255 + -0.0017359 * dfz);
  const auto fy = [&](double a) { return Pure(p, fz, 0.0, a).fy; };
  // ISO: positive slip angle gives a negative side force
  const double a_neg_peak = ArgMax([&](double a) { return -fy(a); }, 0.0, 0.8);
  EXPECT_NEAR(fy(a_neg_peak), -dy + svy, 1e-6 * dy);
  const double a_pos_peak = ArgMax(fy, -0.8, 0.0);
  EXPECT_NEAR(fy(a_pos_peak), dy + svy, 1e-6 * dy);
  EXPECT_GT(a_neg_peak, 0.02);
  EXPECT_LT(a_neg_peak, 0.4);
}

TEST_P(MagicFormulaPeakTest, SlopeAtZeroSlipAngleEqualsCorneringStiffness) {
  const MagicFormulaParams& p = Shared();
  const double fz = GetParam();
  const double fz0 = 3800.0;
  const double dfz = (fz - fz0) / fz0;
  // Kya = PKY1·FNOMIN·sin(2·atan(Fz/(PKY2·FNOMIN)))·LKY, at alpha = −SHy
  const double kya = -12.536 * fz0 * std::sin(2.0 * std::atan(fz / (1.3856 * fz0)));
  const double shy = 0.0024749 + 0.0037538 * dfz;
  const double h = 1e-6;
  const double slope = (Pure(p, fz, 0.0, -shy + h).fy - Pure(p, fz, 0.0, -shy - h).fy) / (2 * h);
  EXPECT_LT(kya, 0.0);
  EXPECT_NEAR(slope, kya, 1e-6 * std::abs(kya));
}

INSTANTIATE_TEST_SUITE_P(Loads, MagicFormulaPeakTest, ::testing::Values(1500.0, 3800.0, 6000.0));

TEST(MagicFormulaTest, FrictionScaleScalesThePeak) {
  MagicFormulaParams p = Shared();
  const double fz = 3800.0;
  MagicFormulaInput in;
  in.fz = fz;
  in.friction_scale = 0.5;
  const TyreModel tyre(p);
  const auto fx = [&](double k) {
    in.kappa = k;
    return EvaluateMagicFormula(tyre, in, SlipCombination::kPure).fx;
  };
  // at Fz = FNOMIN: Dx = PDX1·Fz, SVx = PVX1·Fz, both scaled by road mu
  const double peak = fx(ArgMax(fx, 0.0, 1.0));
  EXPECT_NEAR(peak, 0.5 * (1.09 - 9.9052e-6) * fz, 1e-6 * fz);
}

TEST(MagicFormulaTest, CombinedWeightingIsOneWithoutCrossSlip) {
  const MagicFormulaParams& p = Shared();
  for (const double fz : {1000.0, 3800.0, 7000.0}) {
    for (const double kappa : {-0.5, -0.1, -0.01, 0.0, 0.02, 0.1, 0.8}) {
      // Gxa = 1 at alpha = 0
      EXPECT_DOUBLE_EQ(Combined(p, fz, kappa, 0.0).fx, Pure(p, fz, kappa, 0.0).fx);
    }
    for (const double alpha : {-0.4, -0.05, 0.0, 0.01, 0.1, 1.0}) {
      // Gyk = 1 and SVyk = 0 at kappa = 0
      EXPECT_DOUBLE_EQ(Combined(p, fz, 0.0, alpha).fy, Pure(p, fz, 0.0, alpha).fy);
    }
  }
}

TEST(MagicFormulaTest, CrossSlipReducesForces) {
  const MagicFormulaParams& p = Shared();
  const double fz = 3800.0;
  EXPECT_LT(std::abs(Combined(p, fz, 0.1, 0.1).fx), std::abs(Pure(p, fz, 0.1, 0.0).fx));
  EXPECT_LT(std::abs(Combined(p, fz, 0.1, 0.1).fy), std::abs(Pure(p, fz, 0.0, 0.1).fy));
  // the resultant never exceeds the larger of the two peaks
  for (double k = -1.0; k <= 1.0; k += 0.05) {
    for (double a = -0.8; a <= 0.8; a += 0.05) {
      const MagicFormulaOutput out = Combined(p, fz, k, a);
      EXPECT_LE(std::hypot(out.fx, out.fy), 1.09 * fz * 1.01) << k << " " << a;
    }
  }
}

TEST(MagicFormulaTest, OddSymmetryWithShiftsZeroed) {
  const MagicFormulaParams p = SymmetricShared();
  for (const double fz : {800.0, 3800.0, 6000.0}) {
    for (const double s : {1e-4, 0.01, 0.05, 0.12, 0.3, 1.0}) {
      const double fx = Pure(p, fz, s, 0.0).fx;
      EXPECT_NEAR(Pure(p, fz, -s, 0.0).fx, -fx, 1e-9 * fz);
      const MagicFormulaOutput lat = Pure(p, fz, 0.0, s);
      const MagicFormulaOutput mirrored = Pure(p, fz, 0.0, -s);
      EXPECT_NEAR(mirrored.fy, -lat.fy, 1e-9 * fz);
      EXPECT_NEAR(mirrored.mz, -lat.mz, 1e-9 * fz);
      // combined slip keeps the symmetry in each slip separately
      const MagicFormulaOutput c = Combined(p, fz, s, 0.5 * s);
      EXPECT_NEAR(Combined(p, fz, -s, 0.5 * s).fx, -c.fx, 1e-9 * fz);
      EXPECT_NEAR(Combined(p, fz, s, -0.5 * s).fy, -c.fy, 1e-9 * fz);
    }
    EXPECT_EQ(Pure(p, fz, 0.0, 0.0).fx, 0.0);
    EXPECT_EQ(Pure(p, fz, 0.0, 0.0).fy, 0.0);
  }
}

TEST(MagicFormulaTest, AligningMomentSlopeIsTrailTimesCorneringStiffness) {
  const MagicFormulaParams p = SymmetricShared();
  const double fz = 3000.0;
  const double fz0 = 3800.0;
  const double dfz = (fz - fz0) / fz0;
  // no shifts, no residual torque: dMz/dalpha = −Dt·Kya, Dt = Fz·(QDZ1 + QDZ2·dfz)·R0/Fz0·LTR
  const double dt = fz * (0.14332 + -0.0062385 * dfz) * 0.376 / fz0;
  const double kya = -12.536 * fz0 * std::sin(2.0 * std::atan(fz / (1.3856 * fz0)));
  const double h = 1e-6;
  const double slope = (Pure(p, fz, 0.0, h).mz - Pure(p, fz, 0.0, -h).mz) / (2 * h);
  EXPECT_NEAR(slope, -dt * kya, 1e-6 * std::abs(dt * kya));
  // a positive slip angle gives a positive (aligning) moment
  EXPECT_GT(Pure(Shared(), fz, 0.0, 0.03).mz, 0.0);
  EXPECT_LT(Pure(Shared(), fz, 0.0, -0.03).mz, 0.0);
}

TEST(MagicFormulaTest, ResidualTorqueAtZeroSlip) {
  // no shifts: Fy(0) = 0, so Mz(0) is the residual torque Dr = Fz·R0·(QDZ6 + QDZ7·dfz)·LRES·LMUY
  MagicFormulaParams p = SymmetricShared();
  p.aligning.qdz6 = -0.0073867;
  p.aligning.qdz7 = 0.0016767;
  for (const double fz : {1000.0, 3800.0, 6000.0}) {
    const double dfz = (fz - 3800.0) / 3800.0;
    const double dr = fz * 0.376 * (-0.0073867 + 0.0016767 * dfz);
    EXPECT_NEAR(Pure(p, fz, 0.0, 0.0).mz, dr, 1e-12 * fz);
    EXPECT_NEAR(Combined(p, fz, 0.0, 0.0).mz, dr, 1e-12 * fz);
  }
}

TEST(MagicFormulaTest, RollingResistanceAtMeasurementSpeed) {
  const MagicFormulaParams& p = Shared();
  const TyreModel tyre(p);
  MagicFormulaInput in;
  in.fz = 3800.0;
  in.vx = 16.7;  // LONGVL
  // My = −R0·Fz·(QSY1 + QSY3 + QSY4)·LMY with QSY2..4 = 0
  EXPECT_NEAR(EvaluateMagicFormula(tyre, in).my, -0.376 * 3800.0 * 0.01, 1e-9);
  in.vx = -16.7;
  EXPECT_NEAR(EvaluateMagicFormula(tyre, in).my, 0.376 * 3800.0 * 0.01, 1e-9);
  in.vx = 0.0;
  EXPECT_EQ(EvaluateMagicFormula(tyre, in).my, 0.0);
}

TEST(MagicFormulaTest, ZeroLoadGivesZeroForces) {
  const MagicFormulaParams& p = Shared();
  for (const double fz : {0.0, -100.0, 1e-300}) {
    const MagicFormulaOutput out = Combined(p, fz, 0.1, 0.1);
    EXPECT_EQ(out.fx, 0.0);
    EXPECT_EQ(out.fy, 0.0);
    EXPECT_EQ(out.mz, 0.0);
    EXPECT_EQ(out.my, 0.0);
  }
  // just above zero: tiny and finite
  const MagicFormulaOutput out = Combined(p, 1e-3, 0.1, 0.1);
  EXPECT_TRUE(std::isfinite(out.fx) && std::isfinite(out.fy) && std::isfinite(out.mz));
  EXPECT_LT(std::abs(out.fx), 1e-2);
}

TEST(MagicFormulaTest, ExtremeInputsGiveFiniteResults) {
  const MagicFormulaParams& p = Shared();
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double values[] = {-1e12, -50.0, -1.0, 0.0, 1.0, 50.0, 1e12, inf, -inf, nan};
  const TyreModel tyre(p);
  for (const double kappa : values) {
    for (const double alpha : values) {
      for (const double vx : {0.0, 1e-9, -3.0, 1e6, nan}) {
        for (const double mu : {0.0, 0.3, 1.0}) {
          MagicFormulaInput in{3800.0, kappa, alpha, 0.05, vx, mu};
          const MagicFormulaOutput out = EvaluateMagicFormula(tyre, in);
          ASSERT_TRUE(std::isfinite(out.fx) && std::isfinite(out.fy) && std::isfinite(out.mz) &&
                      std::isfinite(out.my))
              << kappa << " " << alpha << " " << vx << " " << mu;
        }
      }
    }
  }
  // huge loads are clamped to FZMAX
  EXPECT_TRUE(std::isfinite(Combined(p, 1e12, 0.1, 0.1).fx));
  EXPECT_EQ(Combined(p, 1e12, 0.1, 0.1).fx, Combined(p, 8550.0, 0.1, 0.1).fx);
  // no friction, no force
  MagicFormulaInput ice{3800.0, 0.1, 0.1, 0.0, 10.0, 0.0};
  EXPECT_EQ(EvaluateMagicFormula(tyre, ice).fx, 0.0);
  EXPECT_EQ(EvaluateMagicFormula(tyre, ice).fy, 0.0);
}

TEST(MagicFormulaTest, EvaluationAndRelaxationStepAllocateNothing) {
  const MagicFormulaParams& p = Shared();
  const RelaxationParams relaxation = MakeRelaxationParams(p);
  const TyreModel tyre(p);
  RelaxationState state;
  double sum = 0.0;
  const long before = omnisteer::test_support::g_allocation_calls.load();
  for (int i = 0; i < 1000; ++i) {
    const double fz = 3000.0 + i;
    RelaxationInput slip{5.0, -0.1, 0.2, ComputeRelaxationLengths(p, fz, 0.01)};
    const RelaxationOutput relaxed = Step(relaxation, slip, 1e-3, &state);
    MagicFormulaInput in{fz, relaxed.kappa + 0.001 * i - 0.5, relaxed.alpha, 0.01, 5.0, 0.9};
    const MagicFormulaOutput out = EvaluateMagicFormula(tyre, in);
    sum += out.fx + out.fy + out.mz + out.my;
  }
  const long after = omnisteer::test_support::g_allocation_calls.load();
  EXPECT_EQ(after - before, 0);
  EXPECT_TRUE(std::isfinite(sum));
}

// Each lane of the four-wheel evaluation is the single-tyre evaluation of its own inputs, bit
// for bit, whatever the other lanes hold (lifted, sliding, NaN, cambered, on ice).
TEST(MagicFormulaTest, EachLaneIsTheSingleTyreEvaluationOfItsInputs) {
  const MagicFormulaParams& p = Shared();
  const TyreModel tyre(p);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    double fz, kappa, alpha, gamma, vx, mu;
  };
  const Case cases[] = {{3800.0, 0.05, 0.04, 0.0, 10.0, 1.0},  {0.0, 0.3, 0.2, 0.0, 5.0, 1.0},
                        {6000.0, -0.9, -0.6, 0.08, -3.0, 0.3}, {nan, 0.1, 0.1, 0.0, 1.0, 1.0},
                        {2500.0, 0.0, 1.4, -0.1, 0.2, 0.05},  {4200.0, 0.02, 0.0, 0.0, 30.0, 0.8},
                        {1e5, 2.0, 0.0, 0.0, 0.0, 1.0},       {3000.0, 0.1, -0.01, 0.2, 8.0, 1.0}};
  for (int rotation = 0; rotation < 8; ++rotation) {
    MagicFormulaLanesInput in;
    for (int k = 0; k < kLaneWidth; ++k) {
      const Case& x = cases[(rotation + k) % 8];
      in.fz[k] = x.fz;
      in.kappa[k] = x.kappa;
      in.alpha[k] = std::clamp(x.alpha, p.ranges.alpmin, p.ranges.alpmax);
      in.tan_alpha[k] = lanes::Tan(lanes::Splat(in.alpha[k]))[0];
      in.gamma[k] = x.gamma;
      in.vx[k] = x.vx;
      in.friction_scale[k] = x.mu;
    }
    const MagicFormulaLanesOutput out = EvaluateMagicFormula(tyre, in);
    for (int k = 0; k < kLaneWidth; ++k) {
      const Case& x = cases[(rotation + k) % 8];
      const MagicFormulaOutput one =
          EvaluateMagicFormula(tyre, MagicFormulaInput{x.fz, x.kappa, x.alpha, x.gamma, x.vx, x.mu});
      EXPECT_EQ(out.fx[k], one.fx) << rotation << " " << k;
      EXPECT_EQ(out.fy[k], one.fy) << rotation << " " << k;
      EXPECT_EQ(out.mz[k], one.mz) << rotation << " " << k;
      EXPECT_EQ(out.my[k], one.my) << rotation << " " << k;
    }
  }
}

TEST(MagicFormulaTest, DefaultRobotTyrePeakFrictionIsNearOne) {
  const MagicFormulaParams p = LoadMagicFormulaParams(kDefaultFile);
  const double fz = p.vertical.fnomin;
  const auto fx = [&](double k) { return Pure(p, fz, k, 0.0).fx; };
  const auto fy = [&](double a) { return -Pure(p, fz, 0.0, a).fy; };
  const double mu_x = fx(ArgMax(fx, 0.0, 1.0)) / fz;
  const double mu_y = fy(ArgMax(fy, 0.0, 0.8)) / fz;
  EXPECT_GT(mu_x, 0.9);
  EXPECT_LT(mu_x, 1.2);
  EXPECT_GT(mu_y, 0.85);
  EXPECT_LT(mu_y, 1.2);
  // positive slip angle: negative side force, positive aligning moment (ISO)
  EXPECT_LT(Pure(p, fz, 0.0, 0.05).fy, 0.0);
  EXPECT_GT(Pure(p, fz, 0.0, 0.02).mz, 0.0);
}

}  // namespace
}  // namespace omnisteer::plant
