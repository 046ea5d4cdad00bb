#include "omnisteer/plant/tyre/magic_formula_batch.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>
#include <string>
#include <tuple>
#include <vector>

// count every heap allocation of the test program (the evaluation must not make any)
namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// new and delete forward to malloc and free; gcc flags that pairing once they are inlined
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return ::operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace omnisteer::plant {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
// agreement with the scalar fast path, relative to max(|scalar value|, force scale)
constexpr double kTol = 1e-12;

struct Case {
  double fz, kappa, tan_alpha, gamma, vx, mu;
};

/// The scalar fast path for one case (as the vehicle calls it).
MagicFormulaOutput Scalar(const MagicFormulaParams& p, const MagicFormulaConstants& c,
                          const Case& k) {
  const MagicFormulaLoad load = ComputeMagicFormulaLoad(p, c, k.fz, k.gamma, k.mu);
  MagicFormulaSlip slip;
  slip.kappa = k.kappa;
  slip.alpha = std::atan(k.tan_alpha);
  slip.tan_alpha = k.tan_alpha;
  slip.vx = k.vx;
  return EvaluateMagicFormula(p, c, load, slip);
}

std::vector<Case> Grid(const MagicFormulaParams& p) {
  const double fz0 = p.vertical.fnomin * p.scaling.lfzo;
  const double fzmax = p.ranges.fzmax;
  std::vector<Case> cases;
  const double loads[] = {0.0,       1e-7,      1e-3,       1.0,   0.05 * fz0,
                          0.5 * fz0, fz0,       1.7 * fz0,  fzmax, 2.0 * fzmax};
  const double kappas[] = {-5.0, -1.5, -0.4, -0.08, -1e-3, -1e-9, 0.0,
                           1e-7, 0.01, 0.05, 0.12,  0.35,  1.0,   3.0};
  const double alphas[] = {-1.55, -1.2, -0.45, -0.12, -0.02, -1e-6, 0.0,
                           1e-9,  0.004, 0.05, 0.15,  0.6,   1.4,   1.56};
  const double gammas[] = {-0.2, 0.0, 0.04};
  const double speeds[] = {-6.0, 0.0, 0.2, 12.0};
  const double mus[] = {0.0, 0.35, 1.0, 1.3};
  int j = 0;
  for (const double fz : loads) {
    for (const double kappa : kappas) {
      for (const double alpha : alphas) {
        for (const double gamma : gammas) {
          // speeds and frictions cycle through the grid instead of multiplying it
          cases.push_back({fz, kappa, std::tan(alpha), gamma, speeds[j % 4], mus[(j / 4) % 4]});
          ++j;
        }
      }
    }
  }
  return cases;
}

double Gap(double got, double want, double scale) {
  if (got == want) return 0.0;
  return std::abs(got - want) / std::max(std::abs(want), scale);
}

/// Worst gap of the batch against the scalar path over `cases`, in batches of `count`.
void ExpectAgreement(const MagicFormulaParams& p, const std::vector<Case>& cases,
                     std::size_t count, double* worst_relative) {
  const MagicFormulaConstants c = MakeMagicFormulaConstants(p);
  ASSERT_TRUE(MagicFormulaBatchSupported(p, c));
  const double r0 = p.dimension.unloaded_radius;
  for (std::size_t first = 0; first < cases.size(); first += count) {
    MagicFormulaBatchInput in;
    const std::size_t n = std::min(count, cases.size() - first);
    for (std::size_t i = 0; i < n; ++i) {
      const Case& k = cases[first + i];
      in.fz[i] = k.fz;
      in.kappa[i] = k.kappa;
      in.tan_alpha[i] = k.tan_alpha;
      in.gamma[i] = k.gamma;
      in.vx[i] = k.vx;
      in.mu[i] = k.mu;
    }
    MagicFormulaBatchOutput out;
    EvaluateMagicFormulaBatch(p, c, n, in, &out);
    for (std::size_t i = 0; i < n; ++i) {
      const Case& k = cases[first + i];
      const MagicFormulaOutput s = Scalar(p, c, k);
      // force scale: the load (1 N at least); moments: load times radius
      const double f = std::max(std::min(k.fz, p.ranges.fzmax), 1.0);
      const double m = f * r0;
      EXPECT_LE(Gap(out.fx[i], s.fx, f), kTol) << k.fz << " " << k.kappa << " " << k.tan_alpha;
      EXPECT_LE(Gap(out.fy[i], s.fy, f), kTol) << k.fz << " " << k.kappa << " " << k.tan_alpha;
      EXPECT_LE(Gap(out.mz[i], s.mz, m), kTol) << k.fz << " " << k.kappa << " " << k.tan_alpha;
      EXPECT_LE(Gap(out.my[i], s.my, m), kTol) << k.fz << " " << k.kappa << " " << k.tan_alpha;
      // plain relative error where the value is not tiny against its scale
      for (const auto& [got, want, scale] : {std::tuple{out.fx[i], s.fx, f},
                                             std::tuple{out.fy[i], s.fy, f},
                                             std::tuple{out.mz[i], s.mz, m}}) {
        if (std::abs(want) > 1e-3 * scale) {
          *worst_relative = std::max(*worst_relative, std::abs(got - want) / std::abs(want));
        }
      }
      if (!(k.fz > 1e-6)) {
        EXPECT_EQ(out.fx[i], 0.0);
        EXPECT_EQ(out.fy[i], 0.0);
        EXPECT_EQ(out.mz[i], 0.0);
        EXPECT_EQ(out.my[i], 0.0);
      }
    }
    for (std::size_t i = n; i < kMaxTyreBatch; ++i) {
      EXPECT_EQ(out.fx[i], 0.0);
      EXPECT_EQ(out.fy[i], 0.0);
    }
  }
}

TEST(MagicFormulaBatchTest, AgreesWithScalarFastPathRobotTyre) {
  const MagicFormulaParams p = LoadMagicFormulaParams("data/tyres/robot_10in.tir");
  const std::vector<Case> cases = Grid(p);
  double worst = 0.0;
  for (const std::size_t count : {std::size_t{1}, std::size_t{3}, std::size_t{4},
                                  std::size_t{5}, kMaxTyreBatch}) {
    ExpectAgreement(p, cases, count, &worst);
  }
  EXPECT_LE(worst, kTol);
  RecordProperty("worst_relative", std::to_string(worst));
  std::printf("worst relative difference: %.3g\n", worst);
}

TEST(MagicFormulaBatchTest, AgreesWithScalarFastPathPassengerCarTyre) {
  const MagicFormulaParams p = LoadMagicFormulaParams("../shared/data/tir/mf_185_80R14.tir");
  const std::vector<Case> cases = Grid(p);
  double worst = 0.0;
  ExpectAgreement(p, cases, 4, &worst);
  ExpectAgreement(p, cases, kMaxTyreBatch, &worst);
  EXPECT_LE(worst, kTol);
}

TEST(MagicFormulaBatchTest, GeneralShapeExponentsAndNoRollingSection) {
  // PKY4 ≠ 2, RVY6 ≠ 0 (κ-induced side force), shifts of the weighting functions zero
  MagicFormulaParams p = LoadMagicFormulaParams("data/tyres/robot_10in.tir");
  p.lateral.pky4 = 1.7;
  p.lateral.rvy6 = 12.0;
  p.longitudinal.rhx1 = 0.0;
  p.lateral.rhy1 = 0.0;
  p.lateral.rhy2 = 0.0;
  p.aligning.qez4 = 0.0;
  p.aligning.qez5 = 0.0;
  p.rolling.present = false;
  double worst = 0.0;
  ExpectAgreement(p, Grid(p), 4, &worst);
  EXPECT_LE(worst, kTol);
}

TEST(MagicFormulaBatchTest, NonFiniteInputsAsScalarPath) {
  const MagicFormulaParams p = LoadMagicFormulaParams("data/tyres/robot_10in.tir");
  const MagicFormulaConstants c = MakeMagicFormulaConstants(p);
  const Case bad[] = {{kNan, 0.1, 0.1, 0.0, 5.0, 1.0}, {kInf, 0.1, 0.1, 0.0, 5.0, 1.0},
                      {700.0, kNan, 0.1, 0.0, 5.0, 1.0}, {700.0, 0.1, kNan, 0.0, 5.0, 1.0},
                      {700.0, 0.1, 0.1, kNan, 5.0, 1.0}, {700.0, 0.1, 0.1, 0.0, 5.0, kNan},
                      {-50.0, 0.1, 0.1, 0.0, 5.0, 1.0},  {700.0, 0.1, 0.1, 0.0, 5.0, kInf}};
  MagicFormulaBatchInput in;
  for (std::size_t i = 0; i < kMaxTyreBatch; ++i) {
    in.fz[i] = bad[i].fz;
    in.kappa[i] = bad[i].kappa;
    in.tan_alpha[i] = bad[i].tan_alpha;
    in.gamma[i] = bad[i].gamma;
    in.vx[i] = bad[i].vx;
    in.mu[i] = bad[i].mu;
  }
  MagicFormulaBatchOutput out;
  EvaluateMagicFormulaBatch(p, c, kMaxTyreBatch, in, &out);
  for (std::size_t i = 0; i < kMaxTyreBatch; ++i) {
    // as the scalar path: zero, or (Fz = ∞ is clamped to FZMAX) the forces at FZMAX
    const MagicFormulaOutput s = Scalar(p, c, bad[i]);
    const double f = p.ranges.fzmax;
    EXPECT_LE(Gap(out.fx[i], s.fx, f), kTol) << i;
    EXPECT_LE(Gap(out.fy[i], s.fy, f), kTol) << i;
    EXPECT_LE(Gap(out.mz[i], s.mz, f * p.dimension.unloaded_radius), kTol) << i;
    EXPECT_LE(Gap(out.my[i], s.my, f * p.dimension.unloaded_radius), kTol) << i;
    if (s.fx == 0.0) {
      EXPECT_EQ(out.fx[i], 0.0) << i;
    }
    EXPECT_TRUE(std::isfinite(out.fx[i]) && std::isfinite(out.fy[i]) &&
                std::isfinite(out.mz[i]) && std::isfinite(out.my[i]));
  }
  // an infinite slip ratio and a huge slip angle are clamped to the file's range, like the
  // scalar path
  in = MagicFormulaBatchInput{};
  in.fz[0] = 700.0;
  in.kappa[0] = kInf;
  in.tan_alpha[0] = -1e12;
  in.mu[0] = 1.0;
  EvaluateMagicFormulaBatch(p, c, 1, in, &out);
  const MagicFormulaOutput s = Scalar(p, c, {700.0, kInf, -1e12, 0.0, 0.0, 1.0});
  EXPECT_NEAR(out.fx[0], s.fx, 1e-9);
  EXPECT_NEAR(out.fy[0], s.fy, 1e-9);
  EXPECT_NEAR(out.mz[0], s.mz, 1e-9);
}

bool SameBits(double a, double b) {
  std::uint64_t ia = 0;
  std::uint64_t ib = 0;
  std::memcpy(&ia, &a, sizeof a);
  std::memcpy(&ib, &b, sizeof b);
  return ia == ib;
}

TEST(MagicFormulaBatchTest, DeterministicAndAllocationFree) {
  const MagicFormulaParams p = LoadMagicFormulaParams("data/tyres/robot_10in.tir");
  const MagicFormulaConstants c = MakeMagicFormulaConstants(p);
  MagicFormulaBatchInput in;
  for (std::size_t i = 0; i < kMaxTyreBatch; ++i) {
    in.fz[i] = 300.0 + 90.0 * static_cast<double>(i);
    in.kappa[i] = -0.2 + 0.05 * static_cast<double>(i);
    in.tan_alpha[i] = 0.1 - 0.03 * static_cast<double>(i);
    in.gamma[i] = 0.01;
    in.vx[i] = 4.0;
    in.mu[i] = 0.9;
  }
  MagicFormulaBatchOutput a;
  MagicFormulaBatchOutput b;
  const long before = g_allocations.load();
  EvaluateMagicFormulaBatch(p, c, kMaxTyreBatch, in, &a);
  for (int k = 0; k < 100; ++k) EvaluateMagicFormulaBatch(p, c, kMaxTyreBatch, in, &b);
  EXPECT_EQ(g_allocations.load(), before);
  for (std::size_t i = 0; i < kMaxTyreBatch; ++i) {
    EXPECT_TRUE(SameBits(a.fx[i], b.fx[i]));
    EXPECT_TRUE(SameBits(a.fy[i], b.fy[i]));
    EXPECT_TRUE(SameBits(a.mz[i], b.mz[i]));
    EXPECT_TRUE(SameBits(a.my[i], b.my[i]));
  }
  // a tyre's result does not depend on its neighbours in the batch
  MagicFormulaBatchInput single;
  single.fz[0] = in.fz[5];
  single.kappa[0] = in.kappa[5];
  single.tan_alpha[0] = in.tan_alpha[5];
  single.gamma[0] = in.gamma[5];
  single.vx[0] = in.vx[5];
  single.mu[0] = in.mu[5];
  MagicFormulaBatchOutput one;
  EvaluateMagicFormulaBatch(p, c, 1, single, &one);
  EXPECT_TRUE(SameBits(one.fx[0], a.fx[5]));
  EXPECT_TRUE(SameBits(one.mz[0], a.mz[5]));
}

TEST(MagicFormulaBatchTest, UnsupportedShapeFactorIsReported) {
  MagicFormulaParams p = LoadMagicFormulaParams("data/tyres/robot_10in.tir");
  EXPECT_TRUE(MagicFormulaBatchSupported(p, MakeMagicFormulaConstants(p)));
  p.aligning.qcz1 = 2e4;
  EXPECT_FALSE(MagicFormulaBatchSupported(p, MakeMagicFormulaConstants(p)));
}

}  // namespace
}  // namespace omnisteer::plant
