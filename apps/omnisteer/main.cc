// The omnisteer command-line tool: one subcommand per job (see command.h).

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <map>

#include "apps/omnisteer/command.h"
#include "omnisteer/core/diagnostics.h"

#ifdef OMNISTEER_MPI_PROGRAM
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>

#include "omnisteer/sweep/sweep_runner.h"

namespace {

// `sweep` started by mpirun: the sweep over MPI ranks is the sibling program with the MPI
// libraries (this one starts without them). Returns only when that program cannot start.
int ExecMpiSweep(char** argv) {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::filesystem::path program =
      (ec ? std::filesystem::path(argv[0]) : self).parent_path() / OMNISTEER_MPI_PROGRAM;
  execv(program.c_str(), argv);
  std::fprintf(stderr, "error: the sweep over MPI ranks runs %s, which cannot start: %s\n",
               program.c_str(), std::strerror(errno));
  return omnisteer::cli::kExitFailure;
}

// the subcommand: the first argument that is not an option
bool IsSweep(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (argv[i][0] == '-') continue;
    return std::string(argv[i]) == "sweep";
  }
  return false;
}

}  // namespace
#endif

int main(int argc, char** argv) {
  using namespace omnisteer::cli;
#ifdef OMNISTEER_MPI_PROGRAM
  if (omnisteer::sweep::LaunchedByMpi() && IsSweep(argc, argv)) return ExecMpiSweep(argv);
#endif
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
  add(&RegisterKeysCommand);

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
  } catch (const omnisteer::OutputError& e) {
    std::fprintf(stderr, "error: cannot write the output: %s\n", e.what());
    return kExitCannotWrite;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitFailure;
  }
  return kExitFailure;
}
