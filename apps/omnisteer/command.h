#pragma once
/// @file
/// The contract between `main` and each subcommand of the `omnisteer` tool.
///
/// Each subcommand lives in its own `*_command.cc` and registers itself on the
/// CLI11 app with `Register<Name>Command(app)`. It returns a callback that runs
/// the command after parsing and returns the process exit code:
///   0 success (and, where a verdict applies, feasible / passed),
///   2 bad input (the message names file, key or line, found and expected),
///   3 a limit was exceeded (infeasible trajectory, failed verdict),
///   4 the output cannot be written (OutputError: no permission, a full disk; the path named).
/// Commands write results to files they are given and a report to stdout; errors go to stderr.

#include <CLI/CLI.hpp>
#include <functional>

namespace omnisteer::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitLimitExceeded = 3;
inline constexpr int kExitCannotWrite = 4;

using CommandRunner = std::function<int()>;

/// `omnisteer trajectory FILE.yaml [--csv OUT.csv]`
CommandRunner RegisterTrajectoryCommand(CLI::App& app);
/// `omnisteer kinematics [--wheels ...] --twist vx,vy,omega [--cor x,y] [--json]`
CommandRunner RegisterKinematicsCommand(CLI::App& app);
/// `omnisteer tire FILE.tir --fz N --kappa K --alpha A [--gamma G] [--vx V] --csv OUT.csv`
CommandRunner RegisterTireCommand(CLI::App& app);
/// `omnisteer run [SCENARIO.yaml] [-o DIR] [--no-time-series] [--time-limit S] [--report]`
CommandRunner RegisterRunCommand(CLI::App& app);
/// `omnisteer validate SCENARIO.yaml`
CommandRunner RegisterValidateCommand(CLI::App& app);
/// `omnisteer sweep SWEEP.yaml [-o DIR] [--jobs N] [--run-time-limit S] [--progress MODE]`
CommandRunner RegisterSweepCommand(CLI::App& app);
/// `omnisteer limit SCENARIO.yaml --key K --range A:B --until "EXPR" [--tolerance T] [-o DIR]`
CommandRunner RegisterLimitCommand(CLI::App& app);
/// `omnisteer keys [--markdown]`
CommandRunner RegisterKeysCommand(CLI::App& app);
/// `omnisteer report DIR [DIR2 ...] [-o report.html] [--png OUTDIR]`
CommandRunner RegisterReportCommand(CLI::App& app);

}  // namespace omnisteer::cli
