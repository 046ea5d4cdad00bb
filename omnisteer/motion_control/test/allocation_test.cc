// Contract: the motion controller's Step never touches the heap. The global operator new of
// this test program is counted (allocation_counter.h).

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <new>

#include "omnisteer/motion_control/motion_controller.h"
#include "omnisteer/core/test/allocation_counter.h"
#include "omnisteer/trajectory/generators.h"
#include "omnisteer/trajectory/reference_builder.h"

namespace omnisteer::motion_control {
namespace {

TEST(ControlAllocationTest, StepDoesNotAllocate) {
  Iso3888Spec spec;
  const ReferenceTable table = BuildReference(GenerateIso3888(spec));
  const MotionControllerModel model = MakeMotionController({});
  MotionControllerState state;
  double sink = 0.0;
  MotionControllerState twist_state;
  const omnisteer::test_support::AllocationCounter counter;
  for (int k = 0; k < 3000; ++k) {
    RobotMeasurement m;
    m.time = 0.005 * k;
    m.pose_W = Pose2{0.04 * k - 30.0, 0.3 * std::sin(0.01 * k), 0.02 * std::sin(0.03 * k)};
    m.velocity_W = Vector2(8.0, 0.5 * std::cos(0.01 * k));
    for (std::size_t i = 0; i < 4; ++i) {
      m.steer_angle[i] = 0.1 * std::sin(0.02 * k);
      m.wheel_speed[i] = 38.0;
    }
    if (k == 2000) RequestStop(&state, m.time);  // the stop path too
    const MotionControllerOutput out = Step(model, table, m, &state);
    sink += out.commands.steer_torque[0] + out.commands.drive_torque[3];
    const MotionControllerOutput commanded =
        StepTwist(model, Twist2{2.0, 0.1 * std::sin(0.01 * k), 0.05}, m, &twist_state);
    sink += commanded.commands.steer_torque[1];
  }
  EXPECT_EQ(counter.count(), 0);
  EXPECT_TRUE(std::isfinite(sink));
}

// The counter sees every form of operator new a step could reach: plain, array, over-aligned
// and nothrow (an allocation-free step that the counter could miss would prove nothing).
TEST(ControlAllocationTest, TheCounterCountsEveryFormOfNew) {
  struct alignas(64) Wide {
    double x[8];
  };
  const omnisteer::test_support::AllocationCounter counter;
  void* blocks[6] = {
      ::operator new(8),
      ::operator new[](16),
      ::operator new (sizeof(Wide), std::align_val_t{alignof(Wide)}),
      ::operator new[](3 * sizeof(Wide), std::align_val_t{alignof(Wide)}),
      ::operator new(8, std::nothrow),
      ::operator new (sizeof(Wide), std::align_val_t{alignof(Wide)}, std::nothrow),
  };
  // the blocks escape, so no call can be left out
  asm volatile("" : : "r"(blocks) : "memory");
  EXPECT_EQ(counter.count(), 6);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(blocks[2]) % alignof(Wide), 0u);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(blocks[3]) % alignof(Wide), 0u);
  ::operator delete(blocks[0]);
  ::operator delete[](blocks[1]);
  ::operator delete (blocks[2], std::align_val_t{alignof(Wide)});
  ::operator delete[](blocks[3], std::align_val_t{alignof(Wide)});
  ::operator delete(blocks[4]);
  ::operator delete (blocks[5], std::align_val_t{alignof(Wide)});
}

}  // namespace
}  // namespace omnisteer::motion_control
