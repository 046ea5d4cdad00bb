// Step functions of the kinematics module: IK for 4 and 8 wheels, FK, mobility analysis.

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <vector>

#include "omnisteer/kinematics/forward_kinematics.h"
#include "omnisteer/kinematics/inverse_kinematics.h"

namespace omnisteer {
namespace {

WheelLayout Layout(int wheels) {
  if (wheels == 4) return ThesisRobotLayout();
  WheelLayout layout;
  for (int i = 0; i < wheels; ++i) {
    layout.positions_B.push_back(0.6 * UnitVector(2.0 * kPi / wheels * i + 0.1));
    layout.names.push_back("w" + std::to_string(i));
  }
  return layout;
}

// a slowly turning twist, so every step sees a new heading and some flips
Twist2 TwistAt(int k) {
  const double t = 0.01 * k;
  return {1.0 + 0.5 * std::sin(t), 0.4 * std::cos(0.7 * t), 0.8 * std::sin(0.3 * t)};
}

void BM_InverseKinematics(benchmark::State& state) {
  const WheelLayout layout = Layout(static_cast<int>(state.range(0)));
  const std::size_t n = layout.positions_B.size();
  std::vector<double> previous(n, 0.0);
  std::vector<WheelCommand> commands(n);
  int k = 0;
  for (auto _ : state) {
    const InverseKinematicsStatus status =
        InverseKinematics(layout, TwistAt(k++), previous, commands);
    for (std::size_t i = 0; i < n; ++i) previous[i] = commands[i].steer_angle;
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(commands.data());
  }
}
BENCHMARK(BM_InverseKinematics)->Arg(4)->Arg(8);

void BM_ForwardKinematics(benchmark::State& state) {
  const WheelLayout layout = Layout(static_cast<int>(state.range(0)));
  const std::size_t n = layout.positions_B.size();
  std::vector<double> previous(n, 0.0), angles(n), speeds(n);
  std::vector<WheelCommand> commands(n);
  InverseKinematics(layout, {0.8, 0.3, 0.5}, previous, commands);
  for (std::size_t i = 0; i < n; ++i) {
    angles[i] = commands[i].steer_angle;
    speeds[i] = commands[i].speed;
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(angles.data());
    const ForwardKinematicsResult r = ForwardKinematics(layout, angles, speeds);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_ForwardKinematics)->Arg(4)->Arg(8);

void BM_AnalyseMobility(benchmark::State& state) {
  const WheelLayout layout = Layout(static_cast<int>(state.range(0)));
  const std::size_t n = layout.positions_B.size();
  std::vector<double> previous(n, 0.0), angles(n);
  std::vector<WheelCommand> commands(n);
  InverseKinematics(layout, {0.8, 0.3, 0.5}, previous, commands);
  for (std::size_t i = 0; i < n; ++i) angles[i] = commands[i].steer_angle;
  for (auto _ : state) {
    benchmark::DoNotOptimize(angles.data());
    const MobilityResult m = AnalyseMobility(layout, angles);
    benchmark::DoNotOptimize(m);
  }
}
BENCHMARK(BM_AnalyseMobility)->Arg(4)->Arg(8);

void BM_SteeringRates(benchmark::State& state) {
  const WheelLayout layout = Layout(4);
  std::array<double, 4> rates{};
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(SteeringRates(layout, TwistAt(k++), {0.1, -0.2, 0.3}, rates));
    benchmark::DoNotOptimize(rates.data());
  }
}
BENCHMARK(BM_SteeringRates);

}  // namespace
}  // namespace omnisteer
