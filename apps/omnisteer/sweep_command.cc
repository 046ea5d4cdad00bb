// `omnisteer sweep SWEEP.yaml [-o DIR]`: every variant of a base scenario (docs/sweeps.md), one
// row each in DIR/results.csv; on the threads of this machine, or over the ranks of
// `mpirun -np N omnisteer sweep …` when built with MPI. Resumes a killed sweep in the same DIR.

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "apps/omnisteer/command.h"
#include "omnisteer/core/diagnostics.h"
#include "omnisteer/io/mat_file.h"
#include "omnisteer/report/sweep_folder.h"
#include "omnisteer/sweep/sweep_file.h"
#include "omnisteer/sweep/sweep_runner.h"
#include "omnisteer/sweep/variant_run.h"
#include "omnisteer/sweep/variants.h"
#ifdef OMNISTEER_HAVE_MPI
#include "omnisteer/sweep/mpi_sweep.h"
#endif

namespace omnisteer::cli {

namespace {

namespace fs = std::filesystem;

struct SweepCommandOptions {
  std::string sweep_file;
  std::string output_dir;  // empty: out/<sweep name>
  int jobs = 0;
  double run_time_limit = 0.0;
  std::string progress = "auto";
  bool quiet = false;
  bool mat = false;  // also DIR/results.mat
  long long export_run = -1;  // --export N: print run N's scenario instead of sweeping
  std::vector<std::string> retry;
};

// `--export N`: run N of the sweep as a complete scenario file on stdout, with a header saying
// where it comes from (the variation's values) and how to run it; nothing is run
int ExportVariant(const sweep::SweepSpec& spec, long long run_id, const std::string& sweep_file) {
  const long long runs = sweep::RunCount(spec);
  if (run_id >= runs) {
    throw InputError("--export", "found run " + std::to_string(run_id) + ", expected 0 to " +
                                     std::to_string(runs - 1) + " (the sweep has " +
                                     std::to_string(runs) + " runs)");
  }
  sweep::VariantBuilder builder(spec);
  std::string error;
  const std::string text = builder.ScenarioText(run_id, &error);
  if (!error.empty()) throw InputError("--export", "run " + std::to_string(run_id) + ": " + error);
  (void)builder.Scenario(run_id);  // a bad variant is an error here, as in the sweep's row
  std::string header = "# run " + std::to_string(run_id) + " of the sweep " + sweep_file +
                       " (" + spec.name + "), base " + spec.base_file.string() + ":\n";
  const std::vector<std::string> cells = builder.Cells(run_id);
  for (std::size_t i = 0; i < spec.variations.size(); ++i) {
    header += "#   " + spec.variations[i].key + " = " + cells[i] + "\n";
  }
  header += "# rerun it: omnisteer sweep " + sweep_file + " --export " + std::to_string(run_id) +
            " > run_" + std::to_string(run_id) + ".yaml && omnisteer run run_" +
            std::to_string(run_id) + ".yaml\n# (a file path in it is relative to " +
            (spec.base_file.parent_path().empty() ? std::string(".")
                                                  : spec.base_file.parent_path().string()) +
            "/, the base's folder)\n";
  std::fputs(header.c_str(), stdout);
  std::fputs(text.c_str(), stdout);
  std::fputs("\n", stdout);
  return kExitOk;
}

// `--mat`: DIR/results.mat from the finished results.csv (io/mat_file.h)
void WriteResultsMat(const SweepCommandOptions& o, const fs::path& dir) {
  if (!o.mat) return;
  const report::SweepFolder folder = report::ReadSweepFolder(dir);
  std::vector<std::string> names;
  for (const report::SweepColumn& c : folder.columns) names.push_back(c.name);
  io::WriteMatTable(names, folder.rows, dir / "results.mat");
  if (!o.quiet) {
    std::printf("  MATLAB table                       %s\n", (dir / "results.mat").string().c_str());
  }
}

// the final report of rank 0 / the only process
void PrintReport(const sweep::SweepSpec& spec, const fs::path& dir, const sweep::SweepStats& s,
                 int processes) {
  std::printf("sweep %s: %lld runs, %lld resumed, %lld run now in %.2f s on %d worker thread%s "
              "(%d process%s)\n",
              spec.name.c_str(), s.total, s.skipped, s.ran, s.wall_s, s.workers,
              s.workers == 1 ? "" : "s", processes, processes == 1 ? "" : "es");
  if (s.ran > 0) {
    std::printf("  throughput                         %.3f runs/s\n", s.RunsPerSecond());
    std::printf("  mean simulation time per run       %.4f s\n",
                s.simulation_s / static_cast<double>(s.ran));
    std::printf("  outside the simulation             %.1f %% of the worker time\n",
                100.0 * s.Overhead());
    const std::string cause = s.CoreShareCause();
    std::printf("  CPU time per run                   %.4f s (the workers had %.0f %% of their "
                "cores%s%s)\n",
                s.cpu_s / static_cast<double>(s.ran), 100.0 * s.CpuShare(),
                cause.empty() ? "" : ": ", cause.c_str());
  }
  std::string statuses;
  for (const auto& [status, count] : s.by_status) {
    statuses += (statuses.empty() ? "" : ", ") + status + " " + std::to_string(count);
  }
  std::printf("  rows by status                     %s\n", statuses.c_str());
  std::printf("  table                              %s\n", (dir / "results.csv").string().c_str());
}

int Run(const SweepCommandOptions& o) {
  const bool under_mpi = sweep::LaunchedByMpi();
  [[maybe_unused]] const int rank = under_mpi ? sweep::MpiRankFromEnvironment() : 0;
  sweep::SweepSpec spec;
  try {
    spec = sweep::ReadSweepFile(o.sweep_file);
  } catch (const InputError& e) {
    if (!under_mpi) throw;
#ifdef OMNISTEER_HAVE_MPI
    try {
      sweep::RejectSweepOverMpi(e.what());  // rank 0 says why, the others wait for it
    } catch (const sweep::SweepRejectedOverMpi&) {
      return kExitBadInput;
    }
#else
    if (rank != 0) return kExitBadInput;  // rank 0 says why
    throw;
#endif
  }
  if (o.export_run >= 0) return ExportVariant(spec, o.export_run, o.sweep_file);
  const fs::path dir = o.output_dir.empty() ? fs::path("out") / spec.name : fs::path(o.output_dir);

  sweep::SweepOptions options;
  options.jobs = o.jobs;
  options.run_time_limit = o.run_time_limit;
  const bool tty = isatty(fileno(stderr)) != 0;
  options.progress = o.progress != "none" && !o.quiet;
  options.progress_bar = o.progress == "bar" || (o.progress == "auto" && tty);
  options.retry.insert(o.retry.begin(), o.retry.end());

  const char* size_text = std::getenv("OMPI_COMM_WORLD_SIZE");
  const int mpi_size = size_text != nullptr ? std::atoi(size_text) : 1;
#ifdef OMNISTEER_HAVE_MPI
  if (under_mpi) {
    sweep::MpiSweepResult r;
    try {
      r = sweep::RunSweepOverMpi(spec, dir, options);
    } catch (const sweep::SweepRejectedOverMpi&) {
      return kExitBadInput;  // rank 0 has said why
    }
    if (r.rank == 0 && !o.quiet) PrintReport(spec, dir, r.stats, r.size);
    if (r.rank == 0) WriteResultsMat(o, dir);
    return kExitOk;
  }
#else
  if (under_mpi && mpi_size > 1) {
    if (rank != 0) return kExitBadInput;
    throw InputError("", "this omnisteer was built without MPI: run the sweep in one process "
                         "(it uses every core with --jobs), or build with libopenmpi-dev");
  }
#endif
  (void)mpi_size;
  const sweep::SweepStats stats = sweep::RunSweep(spec, dir, options);
  if (!o.quiet) PrintReport(spec, dir, stats, 1);
  WriteResultsMat(o, dir);
  return kExitOk;
}

}  // namespace

CommandRunner RegisterSweepCommand(CLI::App& app) {
  auto options = std::make_shared<SweepCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "sweep",
      "Run every variant of a base scenario (a sweep file: grids, lists or seeded random samples "
      "of any scenario key) and write one row per run to DIR/results.csv; a rerun into the same "
      "DIR resumes. Under `mpirun -np N` the runs spread over the ranks. Exit 0: every run has "
      "its row (failed runs included, with their reason), 2: bad input.");
  sub->add_option("sweep", options->sweep_file, "sweep file (YAML, docs/sweeps.md)")->required();
  sub->add_option("-o,--output", options->output_dir,
                  "output directory (created; resumed when it holds this sweep); default: "
                  "out/<sweep name>");
  sub->add_option("-j,--jobs", options->jobs,
                  "worker threads per process (default: the cores, divided by the MPI ranks on "
                  "the node)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--run-time-limit", options->run_time_limit,
                  "wall-clock limit of each run [s] (0: none); a run reaching it is a "
                  "time_limit row")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--progress", options->progress,
                  "auto (a bar on a terminal, else lines), bar, lines or none")
      ->check(CLI::IsMember({"auto", "bar", "lines", "none"}));
  sub->add_option("--retry", options->retry,
                  "on resume, run again the recorded runs with these statuses (e.g. time_limit "
                  "error)")
      ->check(CLI::IsMember({"passed", "monitor_fault", "non_finite", "time_limit", "bad_variant",
                             "error"}));
  sub->add_flag("-q,--quiet", options->quiet, "no progress and no report");
  sub->add_option("--export", options->export_run,
                  "print run N of the sweep as a complete scenario file (the base with run N's "
                  "values set) on stdout and run nothing; `omnisteer run` of it reproduces the "
                  "row")
      ->check(CLI::NonNegativeNumber);
  sub->add_flag("--mat", options->mat,
                "also write DIR/results.mat (MATLAB v5): a column vector per numeric column of "
                "results.csv, a cell column per text column");
  return [options] { return Run(*options); };
}

}  // namespace omnisteer::cli
