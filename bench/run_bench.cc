// Whole runs (run from the project root): a design study (full acceleration, 20 s at a 1 ms step)
// through the open-loop run loop, and the default closed-loop manoeuvre (ISO 3888-2, robot mode,
// 30 km/h) — the co-simulation loop alone, and everything `omnisteer run` does in the process:
// read the scenario, build the reference and the setup, run, write timeseries.csv,
// summary.json, run.json and reference.csv; and the `omnisteer run` program itself.

#include <benchmark/benchmark.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "bench/hardware_counters.h"
#include "omnisteer/io/closed_loop_output.h"
#include "omnisteer/io/csv_writer.h"
#include "omnisteer/io/json_summary.h"
#include "omnisteer/io/run_description.h"
#include "omnisteer/sim/closed_loop_run.h"
#include "omnisteer/sim/scenario_file.h"
#include "omnisteer/sim/scenario_run.h"

namespace {

using namespace omnisteer;

const sim::ScenarioSetup& Setup() {
  static const sim::ScenarioSetup setup =
      sim::MakeScenarioSetup(sim::ReadScenarioFile("scenarios/design/full_acceleration.yaml"));
  return setup;
}

void Report(benchmark::State& state, const sim::RunSummary& s) {
  state.counters["real_time_factor"] = s.real_time_factor;
  state.counters["us_per_step"] = s.wall_time_s * 1e6 / static_cast<double>(s.step_count);
}

void BM_FullAccelerationNoOutput(benchmark::State& state) {
  const sim::ScenarioSetup& setup = Setup();
  sim::RunSummary s;
  bench::HardwareCounters counters;
  counters.Start();
  for (auto _ : state) {
    s = sim::RunScenario(setup, {}, nullptr);
    benchmark::DoNotOptimize(s.final_speed_mps);
  }
  counters.Stop();
  Report(state, s);
  counters.Report(state, static_cast<double>(state.iterations() * s.step_count), "step");
}
BENCHMARK(BM_FullAccelerationNoOutput)->Unit(benchmark::kMillisecond);

void BM_FullAccelerationWithOutput(benchmark::State& state) {
  const sim::ScenarioSetup& setup = Setup();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "omnisteer_run_bench";
  std::filesystem::create_directories(dir);
  sim::RunSummary s;
  for (auto _ : state) {
    {
      io::CsvWriter csv(dir / "timeseries.csv");
      s = sim::RunScenario(setup, {}, &csv);
    }
    io::WriteJsonAtomically(io::SummaryToJson(s, setup.spec), dir / "summary.json");
  }
  Report(state, s);
}
BENCHMARK(BM_FullAccelerationWithOutput)->Unit(benchmark::kMillisecond);

constexpr char kDefaultManoeuvre[] = "scenarios/thesis/iso3888_2_robot.yaml";

void ReportClosedLoop(benchmark::State& state, const sim::ClosedLoopSummary& s,
                      double wall_per_run_s) {
  state.counters["simulated_s"] = s.run.simulated_time_s;
  // real-time factor of what the benchmark times (loop only, or the whole run)
  state.counters["real_time_factor"] = s.run.simulated_time_s / wall_per_run_s;
  state.counters["us_per_plant_step"] =
      wall_per_run_s * 1e6 / static_cast<double>(s.run.step_count);
}

// the co-simulation loop of the default manoeuvre: plant 1 ms, controller 5 ms, no recorder
void BM_Iso3888ClosedLoopNoOutput(benchmark::State& state) {
  static const sim::ClosedLoopSetup setup =
      sim::MakeClosedLoopScenario(sim::ReadScenarioFile(kDefaultManoeuvre));
  sim::ClosedLoopSummary s;
  bench::HardwareCounters counters;
  counters.Start();
  for (auto _ : state) {
    s = sim::RunClosedLoop(setup, nullptr);
    benchmark::DoNotOptimize(s.max_abs_cross_track_error_m);
  }
  counters.Stop();
  ReportClosedLoop(state, s, s.run.wall_time_s);
  counters.Report(state, static_cast<double>(state.iterations() * s.run.step_count), "plant_step");
}
BENCHMARK(BM_Iso3888ClosedLoopNoOutput)->Unit(benchmark::kMillisecond);

// `omnisteer run` of the default manoeuvre inside the process: scenario file, reference,
// setup, loop, timeseries.csv at the scenario's output step and summary.json
void BM_Iso3888WholeRun(benchmark::State& state) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "omnisteer_run_bench";
  std::filesystem::create_directories(dir);
  sim::ClosedLoopSummary s;
  using Clock = std::chrono::steady_clock;
  const auto seconds = [](Clock::duration d) { return std::chrono::duration<double>(d).count(); };
  double total = 0.0;
  double read = 0.0;  // the phases: scenario file, setup (reference, controller, road), loop
  double set_up = 0.0;
  double loop = 0.0;
  long long runs = 0;
  for (auto _ : state) {
    const auto start = Clock::now();
    const sim::ScenarioSpec spec = sim::ReadScenarioFile(kDefaultManoeuvre);
    const auto read_end = Clock::now();
    const sim::ClosedLoopSetup setup = sim::MakeClosedLoopScenario(spec);
    const auto setup_end = Clock::now();
    {
      io::ClosedLoopCsvWriter csv(dir / "timeseries.csv");
      s = sim::RunClosedLoop(setup, &csv);
    }
    io::WriteJsonAtomically(io::ClosedLoopSummaryToJson(s, spec, setup.vehicle.params()),
                            dir / "summary.json");
    io::WriteRunDescription(io::ClosedLoopRunDescription(spec.name, setup), dir);
    const auto end = Clock::now();
    total += seconds(end - start);
    read += seconds(read_end - start);
    set_up += seconds(setup_end - read_end);
    loop += s.run.wall_time_s;
    ++runs;
  }
  ReportClosedLoop(state, s, total / static_cast<double>(runs));
  // where the time goes, per run [ms]: the loop with its recorder, and the rest (the files'
  // completion, summary.json, run.json, reference.csv)
  const double n = static_cast<double>(runs);
  state.counters["read_ms"] = 1e3 * read / n;
  state.counters["setup_ms"] = 1e3 * set_up / n;
  state.counters["loop_ms"] = 1e3 * loop / n;
  state.counters["rest_ms"] = 1e3 * (total - read - set_up - loop) / n;
}
BENCHMARK(BM_Iso3888WholeRun)->Unit(benchmark::kMillisecond);

// the README's main job without --report: the program `omnisteer run -o DIR --quiet` on its
// built-in default manoeuvre, from process start to exit (wall time; the simulated time is
// read from the summary.json it wrote)
void BM_CliRunDefault(benchmark::State& state) {
  const std::string dir = (std::filesystem::temp_directory_path() / "omnisteer_cli_bench").string();
  const std::string program = OMNISTEER_CLI;
  std::string a0 = "omnisteer", a1 = "run", a2 = "-o", a3 = "--quiet";
  std::string a_dir = dir;
  char* argv[] = {a0.data(), a1.data(), a2.data(), a_dir.data(), a3.data(), nullptr};
  for (auto _ : state) {
    pid_t pid = 0;
    if (posix_spawn(&pid, program.c_str(), nullptr, nullptr, argv, environ) != 0) {
      state.SkipWithError("cannot start the omnisteer program");
      return;
    }
    int status = 0;
    waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      state.SkipWithError("omnisteer run failed");
      return;
    }
  }
  std::ifstream summary(dir + "/summary.json");
  const double simulated = nlohmann::json::parse(summary).at("simulated_time_s").get<double>();
  state.counters["simulated_s"] = simulated;
  state.counters["real_time_factor"] = benchmark::Counter(
      simulated * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CliRunDefault)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
