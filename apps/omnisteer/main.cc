// The omnisteer command-line tool: one subcommand per job (see command.h).

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <map>

#include "apps/omnisteer/command.h"
#include "omnisteer/core/diagnostics.h"

int main(int argc, char** argv) {
  using namespace omnisteer::cli;
  CLI::App app{
      "omnisteer: reference trajectories, wheel kinematics and vehicle studies for vehicles\n"
      "with four independently steered and driven wheels."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "omnisteer 0.1.0");

  std::map<const CLI::App*, CommandRunner> runners;
  auto add = [&](CommandRunner (*reg)(CLI::App&)) {
    const std::size_t before = app.get_subcommands({}).size();
    CommandRunner runner = reg(app);
    runners[app.get_subcommands({}).at(before)] = std::move(runner);
  };
  add(&RegisterTrajectoryCommand);
  add(&RegisterKinematicsCommand);
  add(&RegisterTireCommand);
  add(&RegisterRunCommand);
  add(&RegisterValidateCommand);
  add(&RegisterSweepCommand);
  add(&RegisterLimitCommand);
  add(&RegisterReportCommand);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }

  try {
    for (const auto& [sub, runner] : runners) {
      if (sub->parsed()) return runner();
    }
  } catch (const omnisteer::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitFailure;
  }
  return kExitFailure;
}
