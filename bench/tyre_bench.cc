// Speed of the tyre blocks: one combined-slip Magic Formula evaluation and one relaxation step.

#include <benchmark/benchmark.h>

#include <cmath>

#include "omnisteer/plant/tyre/magic_formula.h"
#include "omnisteer/plant/tyre/internal/magic_formula_lanes.h"
#include "omnisteer/plant/tyre/relaxation.h"

namespace {

using omnisteer::plant::LoadMagicFormulaParams;
using omnisteer::plant::MagicFormulaParams;

const MagicFormulaParams& Params() {
  static const MagicFormulaParams params = LoadMagicFormulaParams("data/tyres/robot_10in.tir");
  return params;
}

const omnisteer::plant::TyreModel& Tyre() {
  static const omnisteer::plant::TyreModel tyre(Params());
  return tyre;
}

void BM_MagicFormulaCombined(benchmark::State& state) {
  const omnisteer::plant::TyreModel& p = Tyre();
  omnisteer::plant::MagicFormulaInput in{700.0, 0.05, 0.04, 0.0, 5.0, 1.0};
  for (auto _ : state) {
    // vary the input a little so the call cannot be hoisted
    in.kappa += 1e-9;
    const auto out = omnisteer::plant::EvaluateMagicFormula(p, in);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_MagicFormulaCombined);

void BM_MagicFormulaPure(benchmark::State& state) {
  const omnisteer::plant::TyreModel& p = Tyre();
  omnisteer::plant::MagicFormulaInput in{700.0, 0.05, 0.04, 0.0, 5.0, 1.0};
  for (auto _ : state) {
    in.kappa += 1e-9;
    const auto out =
        omnisteer::plant::EvaluateMagicFormula(p, in, omnisteer::plant::SlipCombination::kPure);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_MagicFormulaPure);

// four wheels of a vehicle step: load terms and combined-slip forces, one wheel per lane
void BM_MagicFormulaFourLanes(benchmark::State& state) {
  const omnisteer::plant::TyreModel& p = Tyre();
  omnisteer::plant::MagicFormulaLanesInput in;
  for (int k = 0; k < omnisteer::kLaneWidth; ++k) in.fz[k] = 600.0 + 50.0 * k;
  in.kappa = omnisteer::lanes::Splat(0.05);
  in.alpha = omnisteer::lanes::Splat(0.04);
  in.tan_alpha = omnisteer::lanes::Splat(std::tan(0.04));
  in.gamma = omnisteer::lanes::Splat(0.01);
  in.vx = omnisteer::lanes::Splat(5.0);
  for (auto _ : state) {
    in.kappa += 1e-9;
    const auto out = omnisteer::plant::EvaluateMagicFormula(p, in);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_MagicFormulaFourLanes);


void BM_RelaxationStep(benchmark::State& state) {
  const omnisteer::plant::RelaxationParams params =
      omnisteer::plant::MakeRelaxationParams(Params());
  omnisteer::plant::RelaxationInput in{5.0, -0.2, 0.1, {0.4, 0.35}};
  omnisteer::plant::RelaxationState s;
  for (auto _ : state) {
    const auto out = omnisteer::plant::Step(params, in, 1e-3, &s);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_RelaxationStep);

void BM_RelaxationLengths(benchmark::State& state) {
  const MagicFormulaParams& p = Params();
  double fz = 700.0;
  for (auto _ : state) {
    fz += 1e-9;
    const auto out = omnisteer::plant::ComputeRelaxationLengths(p, fz, 0.0);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_RelaxationLengths);

}  // namespace
