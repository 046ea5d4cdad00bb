// Contract: the step functions of the wheel_control module (and the PT1 filter) never touch the
// heap; the global operator new of this test program is counted (allocation_counter.h).

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "omnisteer/wheel_control/steering_controller.h"
#include "omnisteer/wheel_control/steering_observer.h"
#include "omnisteer/wheel_control/wheel_observer.h"
#include "omnisteer/wheel_control/wheel_speed_controller.h"
#include "omnisteer/core/pt1.h"
#include "omnisteer/core/test/allocation_counter.h"

namespace omnisteer {
namespace {

TEST(ActuatorsAllocationTest, StepFunctionsDoNotAllocate) {
  const SteeringControllerParams steering;
  const WheelSpeedControllerParams wheel;
  const SteeringObserverModel steering_model = MakeSteeringObserverModel({});
  const WheelObserverModel wheel_model = MakeWheelObserverModel({});
  const Pt1Model filter_nominal = MakePt1Model(Pt1Params{0.05}, 0.005);
  const Pt1Model filter_off = MakePt1Model(Pt1Params{0.05}, 0.002);
  SteeringControllerState sc;
  SteeringObserverState so;
  WheelSpeedControllerState wc;
  WheelObserverState wo;
  Pt1State fs;
  double sink = 0.0, steer_torque = 0.0, drive_torque = 0.0;

  const omnisteer::test_support::AllocationCounter counter;
  for (int k = 0; k < 200; ++k) {
    const double t = 0.005 * k;
    // the off-nominal period on every fourth step exercises the on-the-fly gains
    const double dt = k % 4 == 3 ? 0.002 : 0.005;
    const Pt1Model& filter = k % 4 == 3 ? filter_off : filter_nominal;
    const double target = Step(filter, 0.3 * std::sin(t), &fs);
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
  EXPECT_EQ(counter.count(), 0);
  EXPECT_TRUE(std::isfinite(sink));
}

TEST(ActuatorsAllocationTest, CounterSeesAnAllocation) {
  const omnisteer::test_support::AllocationCounter counter;
  void* p = ::operator new(256);
  ::operator delete(p);
  EXPECT_EQ(counter.count(), 1);
}

}  // namespace
}  // namespace omnisteer
