// Speed of the vehicle model: one step of the four-wheel model with combined-slip relaxed
// tyres (1 ms), on a flat and on a rough (ISO 8608 class C) road.

#include <benchmark/benchmark.h>

#include <cmath>

#include "bench/hardware_counters.h"
#include "omnisteer/plant/tyre/magic_formula_params.h"
#include "omnisteer/plant/vehicle_model.h"

namespace {

using omnisteer::plant::VehicleModel;

const VehicleModel& Model() {
  static const VehicleModel model = omnisteer::plant::ThesisRobotModel(
      omnisteer::plant::LoadMagicFormulaParams("data/tyres/robot_10in.tir"));
  return model;
}

void RunSteps(benchmark::State& state, const omnisteer::plant::Road& road) {
  const VehicleModel& p = Model();
  omnisteer::plant::VehicleState s =
      omnisteer::plant::InitialState(p, road, omnisteer::Pose2{}, 8.0);
  omnisteer::plant::VehicleInput in;
  for (int i = 0; i < 4; ++i) {
    in.motor_torque[i] = 4.0;
    in.steer_torque[i] = 2.0 * (i % 2 == 0 ? 1.0 : -1.0);
  }
  long k = 0;
  // one output overwritten by every step, as the simulation loops keep it
  omnisteer::plant::VehicleOutput out;
  omnisteer::bench::HardwareCounters counters;
  counters.Start();
  for (auto _ : state) {
    omnisteer::plant::Step(p, road, in, 1e-3, &s, &out);
    benchmark::DoNotOptimize(out);
    // restart a long run before it leaves the rough section
    if (++k % 20000 == 0) s = omnisteer::plant::InitialState(p, road, omnisteer::Pose2{}, 8.0);
  }
  counters.Stop();
  state.counters["realtime_factor"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * 1e-3, benchmark::Counter::kIsRate);
  counters.Report(state, static_cast<double>(state.iterations()), "step");
}

void BM_VehicleStepFlat(benchmark::State& state) {
  const omnisteer::plant::Road road;
  RunSteps(state, road);
}
BENCHMARK(BM_VehicleStepFlat);

void BM_VehicleStepRough(benchmark::State& state) {
  omnisteer::plant::RoadSpec spec;
  spec.rough = true;
  const omnisteer::plant::Road road(spec);
  RunSteps(state, road);
}
BENCHMARK(BM_VehicleStepRough);

}  // namespace
