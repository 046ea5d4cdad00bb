// Sweep throughput on the default manoeuvre (ISO 3888-2, robot mode, 30 km/h) with 1 and 2
// worker threads, and the cost of one run outside the simulation loop: building the variant
// (YAML override, scenario checks, reference, controller), the summary JSON, the CSV row and the
// atomic record file. Run from the project root. The process-count figures (1 and 2 MPI ranks)
// come from bench/sweep_throughput.sh.

#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>

#include "omnisteer/io/closed_loop_output.h"
#include "omnisteer/sim/closed_loop_run.h"
#include "omnisteer/sweep/results_dir.h"
#include "omnisteer/sweep/sweep_file.h"
#include "omnisteer/sweep/sweep_runner.h"
#include "omnisteer/sweep/variant_run.h"

namespace {

using namespace omnisteer;
namespace fs = std::filesystem;

const sweep::SweepSpec& Spec() {
  static const sweep::SweepSpec spec = sweep::ReadSweepFile("bench/sweeps/iso3888_2_repeat.yaml");
  return spec;
}

// runs/s of a 48-run sweep of the default manoeuvre with `threads` workers
void BM_SweepThroughput(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const fs::path dir = fs::temp_directory_path() / "omnisteer_sweep_bench";
  sweep::SweepOptions options;
  options.jobs = threads;
  options.progress = false;
  sweep::SweepStats stats;
  long long runs = 0;
  for (auto _ : state) {
    fs::remove_all(dir);
    stats = sweep::RunSweep(Spec(), dir, options);
    runs += stats.ran;
  }
  state.counters["runs_per_s"] = benchmark::Counter(static_cast<double>(runs), benchmark::Counter::kIsRate);
  state.counters["outside_simulation_pct"] = 100.0 * stats.Overhead();
  fs::remove_all(dir);
}
BENCHMARK(BM_SweepThroughput)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(2);

// one run split into build, simulation and output
void BM_RunOverheadOutsideSimulation(benchmark::State& state) {
  using Clock = std::chrono::steady_clock;
  const fs::path dir = fs::temp_directory_path() / "omnisteer_sweep_bench_overhead";
  fs::remove_all(dir);
  fs::create_directories(dir / "runs");
  const std::vector<std::string> columns = sweep::SummaryColumns(true);
  sweep::VariantBuilder builder(Spec());
  double setup_s = 0.0;
  double simulation_s = 0.0;
  double output_s = 0.0;
  long long id = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    const sim::ScenarioSpec spec = builder.Scenario(id % 48);
    const sim::ClosedLoopSetup setup = sim::MakeClosedLoopScenario(spec);
    const auto t1 = Clock::now();
    const sim::ClosedLoopSummary summary = sim::RunClosedLoop(setup, nullptr);
    const auto t2 = Clock::now();
    nlohmann::json record = {{"run_id", id % 48}, {"status", "passed"}, {"reason", ""},
                             {"seed", spec.seed}, {"variant", {{"seed", std::to_string(id % 48 + 1)}}}};
    record["summary"] = io::ClosedLoopSummaryToJson(summary, spec, setup.vehicle.params());
    const std::string row = sweep::CsvLine(sweep::RecordCells(record, Spec(), columns));
    sweep::WriteRunRecord(dir, record);
    benchmark::DoNotOptimize(row.data());
    const auto t3 = Clock::now();
    setup_s += std::chrono::duration<double>(t1 - t0).count();
    simulation_s += std::chrono::duration<double>(t2 - t1).count();
    output_s += std::chrono::duration<double>(t3 - t2).count();
    ++id;
  }
  const double n = static_cast<double>(id);
  state.counters["setup_ms"] = 1e3 * setup_s / n;
  state.counters["simulation_ms"] = 1e3 * simulation_s / n;
  state.counters["output_ms"] = 1e3 * output_s / n;
  state.counters["outside_simulation_pct"] =
      100.0 * (setup_s + output_s) / (setup_s + simulation_s + output_s);
  fs::remove_all(dir);
}
BENCHMARK(BM_RunOverheadOutsideSimulation)->Unit(benchmark::kMillisecond)->Iterations(8);

}  // namespace
