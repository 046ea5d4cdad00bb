#include "apps/omnisteer/command.h"

namespace omnisteer::cli {

// placeholder until the trajectory module lands
CommandRunner RegisterTrajectoryCommand(CLI::App& app) {
  app.add_subcommand("trajectory", "(not built yet)");
  return [] { return kExitFailure; };
}

}  // namespace omnisteer::cli
