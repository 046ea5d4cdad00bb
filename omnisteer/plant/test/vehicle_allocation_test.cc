// Step allocates nothing: global operator new is counted around the stepping loop.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "omnisteer/plant/test/vehicle_test_util.h"
#include "omnisteer/plant/vehicle_model.h"
#include "omnisteer/core/test/allocation_counter.h"

namespace omnisteer::plant {
namespace {

TEST(VehicleAllocationTest, StepAllocatesNothing) {
  const VehicleModel& p = testing::Robot();
  RoadSpec spec;
  spec.rough = true;
  const Road rough(spec);
  const Road flat;
  VehicleState s = InitialState(p, rough, Pose2{}, 8.0);
  VehicleInput in;
  for (int i = 0; i < 4; ++i) {
    in.motor_torque[i] = 10.0;
    in.steer_torque[i] = 5.0;
    in.brake_torque[i] = 1.0;
  }
  const long before = omnisteer::test_support::g_allocation_calls.load();
  for (int k = 0; k < 2000; ++k) {
    const VehicleOutput out = Step(p, k % 2 == 0 ? rough : flat, in, 1e-3, &s);
    ASSERT_TRUE(out.finite);
  }
  EXPECT_EQ(omnisteer::test_support::g_allocation_calls.load() - before, 0);
}

}  // namespace
}  // namespace omnisteer::plant
