// A whole design study (full acceleration, 20 s at a 1 ms step) through the run loop, without
// output and with the time series and summary written (run from the project root).

#include <benchmark/benchmark.h>

#include <filesystem>

#include "omnisteer/io/csv_writer.h"
#include "omnisteer/io/json_summary.h"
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
  for (auto _ : state) {
    s = sim::RunScenario(setup, {}, nullptr);
    benchmark::DoNotOptimize(s.final_speed_mps);
  }
  Report(state, s);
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

}  // namespace
