// Fuzz target: a scenario file through ReadScenarioYaml and the set-up of `omnisteer validate`
// (MakeScenarioSetup for an open-loop scenario; MakeClosedLoopScenario and, with a reference,
// CheckScenarioFeasibility for a closed-loop one), without running it. Relative file names
// (tyre_file) resolve against the shipped scenarios/thesis directory, as for a file there.

#include <filesystem>

#include "fuzz/fuzz_input.h"
#include "omnisteer/sim/closed_loop_run.h"
#include "omnisteer/sim/scenario_file.h"
#include "omnisteer/sim/scenario_run.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace omnisteer;
  static const std::filesystem::path base_dir =
      std::filesystem::path(OMNISTEER_FUZZ_SOURCE_DIR) / "scenarios" / "thesis";
  fuzz::AcceptInputErrors([&] {
    const sim::ScenarioSpec spec = sim::ReadScenarioYaml(fuzz::Text(data, size), "fuzz.yaml",
                                                         base_dir);
    for (const Problem& w : spec.warnings) (void)w.ToString();
    if (!spec.closed_loop) {
      (void)sim::MakeScenarioSetup(spec);
      return;
    }
    const sim::ClosedLoopSetup setup = sim::MakeClosedLoopScenario(spec);
    if (setup.spec.command) return;
    (void)sim::CheckScenarioFeasibility(spec, setup).ToString();
  });
  return 0;
}
