// The tracking steps allocate nothing: global operator new is counted around them.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "omnisteer/core/units.h"
#include "omnisteer/tracking/test/tables.h"
#include "omnisteer/tracking/twist_controller.h"
#include "omnisteer/core/test/allocation_counter.h"

namespace omnisteer {
namespace {

TEST(TrackingAllocationTest, TwistStepsAllocateNothing) {
  const ReferenceTable table = testing::ArcThenLine(0.1, kPi / 2.0, 10.0, 2.0, BodyMode::kRobot);
  for (BodyAngleTarget target : {BodyAngleTarget::kGeometric, BodyAngleTarget::kIntegrated}) {
    TwistControllerParams params;
    params.body_angle.target = target;
    params.speed.reference =
        target == BodyAngleTarget::kGeometric ? SpeedReference::kLocatedRow : SpeedReference::kTime;
    TwistControllerState state;
    Pose2 pose{0.0, 0.2, 0.1};
    const long before = omnisteer::test_support::g_allocation_calls.load();
    for (int k = 0; k < 3000; ++k) {
      const TwistControllerOutput out =
          Step(params, table, {pose, {2.0, 0.0}, k * 0.005}, 0.005, &state);
      const Twist2 t_W = BodyToWorld(out.twist_B, pose.theta);
      pose = {pose.x + 0.005 * t_W.vx, pose.y + 0.005 * t_W.vy, pose.theta + 0.005 * t_W.omega};
    }
    EXPECT_EQ(omnisteer::test_support::g_allocation_calls.load() - before, 0);
  }
}

}  // namespace
}  // namespace omnisteer
