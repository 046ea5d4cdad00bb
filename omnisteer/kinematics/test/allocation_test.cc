// Contract: the step functions of the kinematics module never touch the heap.
// The global operator new of this test program is counted (allocation_counter.h).

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cstdlib>
#include <new>
#include <span>

#include "omnisteer/kinematics/forward_kinematics.h"
#include "omnisteer/kinematics/inverse_kinematics.h"
#include "omnisteer/core/test/allocation_counter.h"

namespace omnisteer {
namespace {

TEST(KinematicsAllocationTest, StepFunctionsDoNotAllocate) {
  const WheelLayout layout = ThesisRobotLayout();
  std::array<double, 4> previous{0.0, 0.0, 0.0, 0.0};
  std::array<WheelCommand, 4> commands{};
  std::array<double, 4> angles{}, speeds{}, rates{};
  std::array<double, 12> c1{};
  double sink = 0.0;

  const omnisteer::test_support::AllocationCounter counter;
  for (int k = 0; k < 50; ++k) {
    const Twist2 twist{0.5 + 0.01 * k, 0.2 * std::sin(0.3 * k), 0.8 * std::cos(0.2 * k)};
    InverseKinematics(layout, twist, previous, commands);
    InverseKinematicsAbout(layout, twist, layout.positions_B[k % 4], previous, commands);
    for (std::size_t i = 0; i < 4; ++i) {
      previous[i] = angles[i] = commands[i].steer_angle;
      speeds[i] = commands[i].speed;
    }
    sink += ForwardKinematics(layout, angles, speeds).residual_rms;
    sink += AnalyseMobility(layout, angles).smallest_singular_value;
    ConstraintMatrix(layout, angles, c1);
    sink += SteeringRates(layout, twist, {0.1, 0.0, 0.2}, rates);
  }
  const long counted = counter.count();

  EXPECT_EQ(counted, 0);
  EXPECT_TRUE(std::isfinite(sink));
}

TEST(KinematicsAllocationTest, CounterSeesAnAllocation) {
  const omnisteer::test_support::AllocationCounter counter;
  // a direct call: a new-expression could be elided by the compiler
  void* p = ::operator new(512);
  ::operator delete(p);
  EXPECT_EQ(counter.count(), 1);
}

}  // namespace
}  // namespace omnisteer
