// Contract: the step functions of the actuators module (and the PT1 filter) never touch the
// heap. The global operator new of this test program counts calls while `counting` is set.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "omnisteer/actuators/steering_controller.h"
#include "omnisteer/actuators/steering_observer.h"
#include "omnisteer/actuators/wheel_observer.h"
#include "omnisteer/actuators/wheel_speed_controller.h"
#include "omnisteer/core/pt1.h"

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace

// new and delete forward to malloc and free; gcc flags that pairing once they are inlined
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  if (counting.load()) allocations.fetch_add(1);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return ::operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace omnisteer {
namespace {

TEST(ActuatorsAllocationTest, StepFunctionsDoNotAllocate) {
  const SteeringControllerParams steering;
  const WheelSpeedControllerParams wheel;
  const SteeringObserverModel steering_model = MakeSteeringObserverModel({});
  const WheelObserverModel wheel_model = MakeWheelObserverModel({});
  const Pt1Params filter{0.05};
  SteeringControllerState sc;
  SteeringObserverState so;
  WheelSpeedControllerState wc;
  WheelObserverState wo;
  Pt1State fs;
  double sink = 0.0, steer_torque = 0.0, drive_torque = 0.0;

  allocations = 0;
  counting = true;
  for (int k = 0; k < 200; ++k) {
    const double t = 0.005 * k;
    // the off-nominal period on every fourth step exercises the on-the-fly gains
    const double dt = k % 4 == 3 ? 0.002 : 0.005;
    const double target = Step(filter, 0.3 * std::sin(t), dt, &fs);
    const SteeringObserverOutput se =
        Step(steering_model, {0.1 * std::sin(t), steer_torque}, dt, &so);
    const SteeringControllerOutput s =
        Step(steering,
             {target, Derivative(filter, 0.3 * std::sin(t), fs), 0.1 * std::sin(t), se.rate,
              se.restoring_torque + (k % 7 == 0 ? 100.0 : 0.0)},
             dt, &sc);
    steer_torque = s.torque;
    const WheelObserverOutput we = Step(wheel_model, {10.0 + t, drive_torque}, dt, &wo);
    const WheelSpeedControllerOutput w =
        Step(wheel, {12.0 + 50.0 * (k % 3), 10.0 + t, we.restoring_torque}, dt, &wc);
    drive_torque = w.torque;
    sink += s.torque + w.torque;
  }
  counting = false;
  EXPECT_EQ(allocations.load(), 0);
  EXPECT_TRUE(std::isfinite(sink));
}

TEST(ActuatorsAllocationTest, CounterSeesAnAllocation) {
  allocations = 0;
  counting = true;
  void* p = ::operator new(256);
  counting = false;
  ::operator delete(p);
  EXPECT_EQ(allocations.load(), 1);
}

}  // namespace
}  // namespace omnisteer
