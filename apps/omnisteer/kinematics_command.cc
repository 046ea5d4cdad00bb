#include "apps/omnisteer/command.h"

namespace omnisteer::cli {

// placeholder until the kinematics module lands
CommandRunner RegisterKinematicsCommand(CLI::App& app) {
  app.add_subcommand("kinematics", "(not built yet)");
  return [] { return kExitFailure; };
}

}  // namespace omnisteer::cli
