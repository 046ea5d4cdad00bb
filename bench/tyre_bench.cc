// Speed of the tyre blocks: one combined-slip Magic Formula evaluation and one relaxation step.

#include <benchmark/benchmark.h>

#include <cmath>

#include "omnisteer/plant/tyre/magic_formula.h"
#include "omnisteer/plant/tyre/relaxation.h"

namespace {

using omnisteer::plant::LoadMagicFormulaParams;
using omnisteer::plant::MagicFormulaParams;

const MagicFormulaParams& Params() {
  static const MagicFormulaParams params = LoadMagicFormulaParams("data/tyres/robot_10in.tir");
  return params;
}

void BM_MagicFormulaCombined(benchmark::State& state) {
  const MagicFormulaParams& p = Params();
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
  const MagicFormulaParams& p = Params();
  omnisteer::plant::MagicFormulaInput in{700.0, 0.05, 0.04, 0.0, 5.0, 1.0};
  for (auto _ : state) {
    in.kappa += 1e-9;
    const auto out =
        omnisteer::plant::EvaluateMagicFormula(p, in, omnisteer::plant::SlipCombination::kPure);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_MagicFormulaPure);

// four wheels of a vehicle step: load terms and combined-slip forces, scalar fast path
void BM_MagicFormulaFourScalar(benchmark::State& state) {
  const MagicFormulaParams& p = Params();
  const auto c = omnisteer::plant::MakeMagicFormulaConstants(p);
  double kappa = 0.05;
  for (auto _ : state) {
    kappa += 1e-9;
    for (int i = 0; i < 4; ++i) {
      const auto load =
          omnisteer::plant::ComputeMagicFormulaLoad(p, c, 600.0 + 50.0 * i, 0.01, 1.0);
      omnisteer::plant::MagicFormulaSlip slip{kappa, 0.04, std::tan(0.04), 5.0};
      const auto out = omnisteer::plant::EvaluateMagicFormula(p, c, load, slip);
      benchmark::DoNotOptimize(out);
    }
  }
}
BENCHMARK(BM_MagicFormulaFourScalar);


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
