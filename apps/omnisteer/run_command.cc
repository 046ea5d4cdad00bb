// `omnisteer run [SCENARIO.yaml] [-o DIR]`: one scenario through the vehicle model — open loop
// (`inputs:`, a design study of §3.2) or closed loop (`trajectory:`, the control stack of §4.3);
// writes DIR/timeseries.csv, DIR/summary.json, DIR/run.json (and DIR/reference.csv in closed
// loop; io/run_description.h) into a fresh folder that replaces DIR as a whole once every file
// is written (io/output_folder.h: never a mix with an earlier run, nothing left on failure, a
// folder that is not a run folder refused), with --report DIR/report.html, and prints a short
// summary table (docs/scenario_files.md, docs/design_studies.md, docs/closed_loop.md).

#include <fmt/format.h>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "apps/omnisteer/command.h"
#include "omnisteer/core/diagnostics.h"
#include "omnisteer/io/closed_loop_output.h"
#include "omnisteer/io/csv_writer.h"
#include "omnisteer/io/json_summary.h"
#include "omnisteer/io/output_folder.h"
#include "omnisteer/io/run_description.h"
#include "omnisteer/io/run_files.h"
#include "omnisteer/report/report_page.h"
#include "omnisteer/scenario/data_dir.h"
#include "omnisteer/io/mat_file.h"
#include "omnisteer/sim/closed_loop_run.h"
#include "omnisteer/sim/scenario_file.h"
#include "omnisteer/sim/scenario_run.h"
#include "omnisteer/sweep/overrides.h"

namespace omnisteer::cli {

namespace {

namespace fs = std::filesystem;

// `omnisteer run` without a file: the ISO 3888-2 double lane change, robot mode, 30 km/h
constexpr char kDefaultScenario[] = "scenarios/thesis/iso3888_2_robot.yaml";

struct RunCommandOptions {
  std::string scenario;    // scenario file; empty: the default study
  std::string output_dir;  // empty: out/<scenario name>
  bool no_time_series = false;
  double time_limit = 0.0;  // wall-clock limit [s], 0: none
  bool quiet = false;
  bool report = false;  // also write DIR/report.html
  bool mat = false;     // also write DIR/timeseries.mat
  std::vector<std::string> overrides;  // --set KEY=VALUE, in order
};

// `--report`: DIR/report.html of the run just written (also after a run that ended early)
void WriteRunReport(const RunCommandOptions& o, const fs::path& dir) {
  if (!o.report) return;
  const fs::path out = dir / "report.html";
  const report::ReportResult r = report::WriteReport({dir}, out);
  std::printf("  %-34s %s (%.1f MB)\n", "report", out.string().c_str(),
              static_cast<double>(r.bytes) / 1e6);
}

// Work beside the simulation (files that depend on the setup only) runs on a thread of its own
// where there is a second hardware thread, else when its result is asked for.
std::launch BesideTheRun() {
  return std::thread::hardware_concurrency() > 1 ? std::launch::async : std::launch::deferred;
}

// A reference the vehicle cannot drive is still run (a study may ask for more than the motors
// give, acceleration_braking.yaml), but the run says so first, on stderr: each infeasible finding
// of the report `validate` prints.
void WarnIfInfeasible(const sim::ScenarioSpec& spec, const sim::ClosedLoopSetup& setup) {
  if (setup.spec.command) return;
  const FeasibilityReport report = sim::CheckScenarioFeasibility(spec, setup);
  if (report.feasible()) return;
  std::fprintf(stderr,
               "warning: the reference is infeasible for this vehicle (omnisteer validate prints "
               "the whole report); running it anyway:\n");
  for (const Finding& f : report.findings) {
    if (f.severity == Severity::kInfeasible) std::fprintf(stderr, "  %s\n", f.message.c_str());
  }
}

// `--mat` or `output: {mat: true}`: DIR/timeseries.mat from the time series just written and the
// summary (io/mat_file.h), before summary.json, so a folder with summary.json is complete
void WriteMat(const RunCommandOptions& o, const sim::ScenarioSpec& spec,
              const nlohmann::json& summary, const fs::path& dir) {
  if (!o.mat && !spec.write_mat) return;
  io::WriteTimeSeriesMat(dir / "timeseries.csv", summary, dir / "timeseries.mat");
}

// summary.json, written last, names the run and lists the size and hash of its other files
// (io/run_files.h): the report refuses a folder whose files are not all of this run
nlohmann::json Stamped(nlohmann::json summary, const std::string& run_id, const fs::path& dir) {
  summary["run_id"] = run_id;
  summary["files"] = io::StampFiles(dir, {"run.json", "reference.csv", "speed_profile.csv", "timeseries.csv"});
  return summary;
}

int RunClosedLoop(const RunCommandOptions& o, const sim::ScenarioSpec& spec,
                  io::RunOutputFolder& folder) {
  const fs::path& dir = folder.path();
  sim::ClosedLoopSetup setup = sim::MakeClosedLoopScenario(spec);
  setup.wall_time_limit = o.time_limit;
  WarnIfInfeasible(spec, setup);
  // run.json and reference.csv describe the setup, which the run only reads: written while the
  // loop runs
  const std::string run_id = io::NewRunId();
  std::future<void> description = std::async(BesideTheRun(), [&setup, &spec, &dir, &run_id, &o] {
    io::RunDescription d = io::ClosedLoopRunDescription(spec.name, setup);
    d.run_id = run_id;
    d.overrides = o.overrides;
    if (spec.closed_loop && !spec.closed_loop->command) {
      d.lateral_acceleration_limit_g = spec.closed_loop->trajectory.lateral_acceleration_limit_g;
    }
    io::WriteRunDescription(d, dir);
  });
  // run.json is written first, while the loop runs: when it failed, that is the failure to
  // report, not one of the files after it
  std::exception_ptr failure;
  sim::ClosedLoopSummary summary;
  try {
    std::unique_ptr<io::CsvWriter> csv;
    if (!o.no_time_series) {
      csv = std::make_unique<io::CsvWriter>(dir / "timeseries.csv");
    }
    summary = sim::RunClosedLoop(setup, csv.get());
    csv.reset();
  } catch (...) {
    failure = std::current_exception();
  }
  try {
    description.get();
  } catch (...) {
    failure = std::current_exception();
  }
  if (failure) std::rethrow_exception(failure);
  const nlohmann::json summary_json =
      Stamped(io::ClosedLoopSummaryToJson(summary, spec, setup.vehicle.params()), run_id, dir);
  WriteMat(o, spec, summary_json, dir);
  io::WriteJsonAtomically(summary_json, dir / "summary.json");
  folder.Commit();
  if (!o.quiet) {
    std::fputs(io::FormatClosedLoopSummary(summary, setup.vehicle.params()).c_str(), stdout);
    std::printf("  %-34s %s\n", "output", folder.target().string().c_str());
  }
  if (!o.no_time_series) WriteRunReport(o, folder.target());
  switch (summary.termination) {
    case sim::Termination::kGoalReached:
    case sim::Termination::kDuration:
      return kExitOk;
    default:
      std::fprintf(stderr, "run ended early: %s (%s)\n", sim::TerminationName(summary.termination),
                   summary.termination_detail.c_str());
      return kExitLimitExceeded;
  }
}

int Run(const RunCommandOptions& o) {
  if (o.report && o.no_time_series) {
    throw InputError("--report", "the report draws the time series: drop --no-time-series");
  }
  if (o.mat && o.no_time_series) {
    throw InputError("--mat", "timeseries.mat holds the time series: drop --no-time-series");
  }
  std::string file = o.scenario;
  if (file.empty()) {
    const std::optional<fs::path> found = FindDataFile(kDefaultScenario);
    if (!found) {
      throw InputError("", std::string("no scenario given and the default ") + kDefaultScenario +
                               " was not found (set OMNISTEER_DATA_DIR)");
    }
    file = found->string();
  }
  const sim::ScenarioSpec spec =
      sweep::ReadScenarioWithOverrides(file, sweep::ParseOverrides(o.overrides));
  for (const Problem& w : spec.warnings) std::fprintf(stderr, "warning: %s\n", w.ToString().c_str());
  if (spec.write_mat && o.no_time_series) {
    throw InputError("output.mat", "timeseries.mat holds the time series: drop --no-time-series "
                                   "or set output: {mat: false}");
  }
  // the run's files go into a folder of their own, which replaces DIR when they are complete
  io::RunOutputFolder folder(
      o.output_dir.empty() ? fs::path("out") / spec.name : fs::path(o.output_dir), "-o");
  if (spec.closed_loop) return RunClosedLoop(o, spec, folder);
  const fs::path& dir = folder.path();

  const sim::ScenarioSetup setup = sim::MakeScenarioSetup(spec);
  sim::RunOptions options;
  options.wall_time_limit = o.time_limit;
  const std::string run_id = io::NewRunId();
  std::unique_ptr<io::CsvWriter> csv;
  if (!o.no_time_series) csv = std::make_unique<io::CsvWriter>(dir / "timeseries.csv");
  const sim::RunSummary summary = sim::RunScenario(setup, options, csv.get());
  csv.reset();
  io::RunDescription description;
  description.kind = "open_loop";
  description.scenario = spec.name;
  description.run_id = run_id;
  description.overrides = o.overrides;
  description.vehicle = &setup.vehicle.params();
  description.steering_torque_min = -setup.spec.inputs.steer.servo.max_torque;
  description.steering_torque_max = setup.spec.inputs.steer.servo.max_torque;
  io::WriteRunDescription(description, dir);
  const nlohmann::json summary_json = Stamped(io::SummaryToJson(summary, spec), run_id, dir);
  WriteMat(o, spec, summary_json, dir);
  io::WriteJsonAtomically(summary_json, dir / "summary.json");
  folder.Commit();

  if (!o.quiet) {
    std::fputs(sim::FormatSummaryTable(summary).c_str(), stdout);
    std::printf("  %-34s %s\n", "output", folder.target().string().c_str());
  }
  if (!o.no_time_series) WriteRunReport(o, folder.target());
  if (summary.termination != sim::Termination::kCompleted) {
    std::fprintf(stderr, "run ended early: %s (%s)\n", sim::TerminationName(summary.termination),
                 summary.termination_detail.c_str());
    return kExitLimitExceeded;
  }
  return kExitOk;
}

}  // namespace

CommandRunner RegisterRunCommand(CLI::App& app) {
  auto options = std::make_shared<RunCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "run",
      "Run a scenario through the vehicle model: open loop (inputs:) or closed loop "
      "(trajectory:); writes DIR/timeseries.csv, DIR/summary.json and DIR/run.json (with "
      "--report also DIR/report.html). Exit 0: completed (goal "
      "reached or duration), 2: bad input, 3: the run ended on a monitor fault, a non-finite "
      "state or the time limit.");
  sub->add_option(
      "scenario", options->scenario,
      std::string("scenario file (YAML, docs/scenario_files.md); default: ") + kDefaultScenario);
  sub->add_option("-o,--output", options->output_dir,
                  "output directory, replaced as a whole by the run's files (created; refused "
                  "when it holds files that are not a run's); default: out/<scenario name>");
  sub->add_flag("--no-time-series", options->no_time_series,
                "write only summary.json (no timeseries.csv)");
  sub->add_option("--set", options->overrides,
                  "KEY=VALUE: change one scenario key (the key paths of sweeps, e.g. "
                  "vehicle.mass=350, trajectory.speed_kmh=35); repeatable, applied in order, "
                  "recorded in run.json")
      ->allow_extra_args(false);
  sub->add_option("--time-limit", options->time_limit,
                  "wall-clock limit of the run [s] (0: none); reaching it exits with 3")
      ->check(CLI::NonNegativeNumber);
  sub->add_flag("-q,--quiet", options->quiet, "no summary table on stdout");
  sub->add_flag("--mat", options->mat,
                "also write DIR/timeseries.mat (MATLAB v5: one variable per channel, `units` and "
                "`summary` structs; the scenario key output: {mat: true} does the same)");
  sub->add_flag("--report", options->report,
                "also write DIR/report.html (omnisteer report DIR); needs the time series");
  return [options] { return Run(*options); };
}

}  // namespace omnisteer::cli
