// Step functions of the wheel_control module: one wheel's steering and drive controllers with their
// observers, each alone and the four-wheel set the loop runs every controller period.

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>

#include "omnisteer/wheel_control/steering_controller.h"
#include "omnisteer/wheel_control/steering_observer.h"
#include "omnisteer/wheel_control/wheel_observer.h"
#include "omnisteer/wheel_control/wheel_speed_controller.h"
#include "omnisteer/core/pt1.h"

namespace omnisteer {
namespace {

constexpr double kH = 0.005;

void BM_SteeringController(benchmark::State& state) {
  const SteeringControllerParams params;
  SteeringControllerState s;
  int k = 0;
  for (auto _ : state) {
    const double t = kH * (k++ & 1023);
    benchmark::DoNotOptimize(Step(params, {0.3, 0.0, 0.3 * std::sin(t), 0.1, 2.0}, kH, &s));
  }
}
BENCHMARK(BM_SteeringController);

void BM_SteeringObserver(benchmark::State& state) {
  const SteeringObserverModel model = MakeSteeringObserverModel({});
  SteeringObserverState s;
  int k = 0;
  for (auto _ : state) {
    const double t = kH * (k++ & 1023);
    benchmark::DoNotOptimize(Step(model, {0.3 * std::sin(t), 5.0}, kH, &s));
  }
}
BENCHMARK(BM_SteeringObserver);

void BM_WheelSpeedController(benchmark::State& state) {
  const WheelSpeedControllerParams params;
  WheelSpeedControllerState s;
  int k = 0;
  for (auto _ : state) {
    const double t = kH * (k++ & 1023);
    benchmark::DoNotOptimize(Step(params, {20.0, 20.0 + std::sin(t), 10.0}, kH, &s));
  }
}
BENCHMARK(BM_WheelSpeedController);

void BM_WheelObserver(benchmark::State& state) {
  const WheelObserverModel model = MakeWheelObserverModel({});
  WheelObserverState s;
  int k = 0;
  for (auto _ : state) {
    const double t = kH * (k++ & 1023);
    benchmark::DoNotOptimize(Step(model, {20.0 + std::sin(t), 30.0}, kH, &s));
  }
}
BENCHMARK(BM_WheelObserver);

// four wheels: steering target PT1, both observers, both controllers
void BM_FourWheelActuators(benchmark::State& state) {
  const SteeringControllerParams steering;
  const WheelSpeedControllerParams wheel;
  const SteeringObserverModel steering_model = MakeSteeringObserverModel({});
  const WheelObserverModel wheel_model = MakeWheelObserverModel({});
  const Pt1Model filter = MakePt1Model(Pt1Params{0.05}, kH);
  std::array<Pt1State, 4> fs{};
  std::array<SteeringObserverState, 4> so{};
  std::array<SteeringControllerState, 4> sc{};
  std::array<WheelObserverState, 4> wo{};
  std::array<WheelSpeedControllerState, 4> wc{};
  std::array<double, 4> steer_torque{}, drive_torque{};
  int k = 0;
  for (auto _ : state) {
    const double t = kH * (k++ & 1023);
    for (int i = 0; i < 4; ++i) {
      const double raw = 0.3 * std::sin(t + i);
      const double target = Step(filter, raw, &fs[i]);
      const SteeringObserverOutput se =
          Step(steering_model, {0.9 * raw, steer_torque[i]}, kH, &so[i]);
      steer_torque[i] =
          Step(steering,
               {target, Derivative(filter, raw, fs[i]), 0.9 * raw, se.rate, se.restoring_torque},
               kH, &sc[i])
              .torque;
      const WheelObserverOutput we = Step(wheel_model, {20.0 + raw, drive_torque[i]}, kH, &wo[i]);
      drive_torque[i] = Step(wheel, {20.0, 20.0 + raw, we.restoring_torque}, kH, &wc[i]).torque;
    }
    benchmark::DoNotOptimize(steer_torque.data());
    benchmark::DoNotOptimize(drive_torque.data());
  }
}
BENCHMARK(BM_FourWheelActuators);

}  // namespace
}  // namespace omnisteer
