// The composed motion controller (twist → inverse kinematics → steering and wheel-speed control
// with observers, monitors) for the thesis robot on the ISO 3888-2 reference: one 5 ms step.
#include <benchmark/benchmark.h>

#include <cmath>

#include "bench/hardware_counters.h"
#include "omnisteer/motion_control/motion_controller.h"
#include "omnisteer/trajectory/generators.h"
#include "omnisteer/trajectory/reference_builder.h"

namespace {

using namespace omnisteer;
using namespace omnisteer::motion_control;

void BM_MotionControllerStep(benchmark::State& state) {
  const ReferenceTable table = BuildReference(GenerateIso3888(Iso3888Spec{}));
  const MotionControllerModel model = MakeMotionController({});
  MotionControllerState controller;
  long k = 0;
  bench::HardwareCounters counters;
  counters.Start();
  for (auto _ : state) {
    // a robot driving along the lane change at 30 km/h with a small offset
    RobotMeasurement m;
    m.time = 0.005 * static_cast<double>(k % 4000);
    m.pose_W = Pose2{8.3 * m.time - 20.0, 0.05 * std::sin(m.time), 0.0};
    m.velocity_W = Vector2(8.3, 0.0);
    for (std::size_t i = 0; i < 4; ++i) {
      m.steer_angle[i] = 0.0;
      m.wheel_speed[i] = 8.3 / 0.215;
    }
    if (k % 4000 == 0) controller = MotionControllerState{};
    const MotionControllerOutput out = Step(model, table, m, &controller);
    benchmark::DoNotOptimize(out);
    ++k;
  }
  counters.Stop();
  counters.Report(state, static_cast<double>(state.iterations()), "step");
}
BENCHMARK(BM_MotionControllerStep);

}  // namespace
