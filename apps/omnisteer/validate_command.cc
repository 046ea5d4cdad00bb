// `omnisteer validate SCENARIO.yaml`: reads a scenario file with every check of `run` and, for a
// closed-loop scenario, builds its reference and prints the feasibility report — without running.
// Exit 0: valid (and feasible), 3: the reference is infeasible, 2: bad input.

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "apps/omnisteer/command.h"
#include "omnisteer/sim/closed_loop_run.h"
#include "omnisteer/sim/scenario_file.h"
#include "omnisteer/sim/scenario_run.h"
#include "omnisteer/sweep/overrides.h"

namespace omnisteer::cli {

namespace {

int Validate(const std::string& file, const std::vector<std::string>& overrides) {
  const sim::ScenarioSpec spec =
      sweep::ReadScenarioWithOverrides(file, sweep::ParseOverrides(overrides));
  for (const Problem& w : spec.warnings) std::fprintf(stderr, "warning: %s\n", w.ToString().c_str());
  if (!spec.closed_loop) {
    (void)sim::MakeScenarioSetup(spec);  // the checks of an open-loop run
    std::printf("%s: valid open-loop scenario '%s' (%g s)\n", file.c_str(), spec.name.c_str(),
                spec.duration);
    return kExitOk;
  }
  // the setup compiles the controller and checks the periods and the sensors
  const sim::ClosedLoopSetup setup = sim::MakeClosedLoopScenario(spec);
  if (setup.spec.command) {
    std::printf("%s: valid closed-loop scenario '%s' (%g s) with a commanded twist (no "
                "reference, no feasibility report)\n",
                file.c_str(), spec.name.c_str(), spec.duration);
    return kExitOk;
  }
  const FeasibilityReport report = sim::CheckScenarioFeasibility(spec, setup);
  std::printf("%s: closed-loop scenario '%s' (%g s), reference of %zu rows, %.2f m, %.2f s\n",
              file.c_str(), spec.name.c_str(), spec.duration, setup.spec.table.size(),
              setup.spec.table.length(), setup.spec.table.duration());
  if (setup.spec.track) {
    std::printf("ISO 3888-2 track: %zu cones, lane widths %.3f / %.3f / %.3f m\n",
                setup.spec.track->cones.size(), setup.spec.track->lane_width[0],
                setup.spec.track->lane_width[1], setup.spec.track->lane_width[2]);
  }
  std::fputs(report.ToString().c_str(), stdout);
  return report.feasible() ? kExitOk : kExitLimitExceeded;
}

}  // namespace

CommandRunner RegisterValidateCommand(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  auto overrides = std::make_shared<std::vector<std::string>>();
  CLI::App* sub = app.add_subcommand(
      "validate",
      "Check a scenario file and print the feasibility report of its trajectory without "
      "running. Exit 0: valid and feasible, 3: infeasible, 2: bad input.");
  sub->add_option("scenario", *file, "scenario file (YAML)")->required();
  sub->add_option("--set", *overrides,
                  "KEY=VALUE: change one scenario key, as for run (repeatable)")
      ->allow_extra_args(false);
  return [file, overrides] { return Validate(*file, *overrides); };
}

}  // namespace omnisteer::cli
