// tracking: one step of the twist controller (locate, body angle, direction, speed) on the
// clothoid-free S-bend used in the tests, with the robot driving along the path

#include <benchmark/benchmark.h>

#include "omnisteer/core/units.h"
#include "omnisteer/tracking/twist_controller.h"
#include "omnisteer/tracking/test/tables.h"

namespace omnisteer {
namespace {


void BM_TwistControllerStep(benchmark::State& bench) {
  const ReferenceTable table = testing::SBend(2.0, 2.0);
  TwistControllerParams params;
  if (bench.range(0) == 1) params.body_angle.target = BodyAngleTarget::kIntegrated;
  TwistControllerState state;
  Pose2 pose{0.0, -0.2, 0.0};
  int k = 0;
  for (auto _ : bench) {
    const TwistControllerOutput out =
        Step(params, table, {pose, {2.0, 0.0}, k * 0.005}, 0.005, &state);
    benchmark::DoNotOptimize(out);
    // a kinematic robot, restarted at the goal
    const Twist2 t_W = BodyToWorld(out.twist_B, pose.theta);
    pose = {pose.x + 0.005 * t_W.vx, pose.y + 0.005 * t_W.vy, pose.theta + 0.005 * t_W.omega};
    if (++k == 7000) {
      k = 0;
      pose = {0.0, -0.2, 0.0};
      state = {};
    }
  }
}
BENCHMARK(BM_TwistControllerStep)->Arg(0)->Arg(1);

void BM_LocatorStep(benchmark::State& bench) {
  const ReferenceTable table = testing::SBend(2.0, 2.0);
  LocatorState state;
  const std::size_t n = table.size() - 6;
  std::size_t k = 0;
  for (auto _ : bench) {
    const ReferenceRow& r = table.rows()[3 + k];
    benchmark::DoNotOptimize(Step(LocatorParams{}, table, {r.x + 0.003, r.y + 0.1}, &state));
    if (++k == n) k = 0;
  }
}
BENCHMARK(BM_LocatorStep);

}  // namespace
}  // namespace omnisteer
