// Fuzz target: a sweep file through ReadSweepYaml and what `omnisteer sweep` sets up before
// its first run: the varied keys checked against the base scenario, the variant builder, the
// run count and the first and the last run's scenario and cells. `base:` resolves against the
// shipped scenarios/sweeps directory (../thesis/iso3888_2_robot.yaml is a shipped scenario).

#include <filesystem>

#include "fuzz/fuzz_input.h"
#include "omnisteer/sweep/sweep_file.h"
#include "omnisteer/sweep/variant_run.h"
#include "omnisteer/sweep/variants.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace omnisteer;
  static const std::filesystem::path base_dir =
      std::filesystem::path(OMNISTEER_FUZZ_SOURCE_DIR) / "scenarios" / "sweeps";
  fuzz::AcceptInputErrors([&] {
    const sweep::SweepSpec spec =
        sweep::ReadSweepYaml(fuzz::Text(data, size), "fuzz.yaml", base_dir);
    if (!spec.variations.empty()) {
      std::vector<Problem> problems = sweep::CheckVariationKeys(spec);
      if (!problems.empty()) throw InputError(std::move(problems));
    }
    sweep::VariantBuilder builder(spec);
    (void)sweep::SummaryColumns(builder.closed_loop());
    const long long total = sweep::RunCount(spec);
    for (const long long run_id : {0LL, total - 1}) {
      (void)builder.Cells(run_id);
      // a bad variant is a row of the table (status bad_variant), not the end of the sweep
      fuzz::AcceptInputErrors([&] { (void)builder.Scenario(run_id); });
    }
  });
  return 0;
}
