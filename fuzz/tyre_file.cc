// Fuzz target: a tyre property file (.tir) through TirFile::FromString and
// ReadMagicFormulaParams, as `omnisteer tire` and a scenario's vehicle read it, then the
// Magic Formula evaluated at a few operating points, as `tire` evaluates it (and at an
// inflation pressure when the file has pressure terms).

#include <string>

#include "fuzz/fuzz_input.h"
#include "omnisteer/plant/tyre/magic_formula.h"
#include "omnisteer/plant/tyre/magic_formula_params.h"
#include "omnisteer/plant/tyre/tir_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace omnisteer;
  fuzz::AcceptInputErrors([&] {
    const plant::TirFile tir = plant::TirFile::FromString(fuzz::Text(data, size), "fuzz.tir");
    Diagnostics warnings;
    plant::MagicFormulaParams params = plant::ReadMagicFormulaParams(tir, &warnings);
    for (const Problem& w : warnings.problems()) (void)w.ToString();
    if (plant::HasPressureTerms(params)) {
      params = plant::WithInflationPressure(std::move(params), 2.0e5);
    }
    const plant::TyreModel tyre(params);
    for (const plant::SlipCombination combination :
         {plant::SlipCombination::kPure, plant::SlipCombination::kCombined}) {
      for (const double kappa : {-1.0, -0.1, 0.0, 0.05, 1.0}) {
        for (const double alpha : {-0.5, 0.0, 0.1}) {
          plant::MagicFormulaInput in;
          in.fz = params.vertical.fnomin;
          in.kappa = kappa;
          in.alpha = alpha;
          in.gamma = 0.02;
          in.vx = params.model.longvl;
          (void)plant::EvaluateMagicFormula(tyre, in, combination);
        }
      }
    }
  });
  return 0;
}
