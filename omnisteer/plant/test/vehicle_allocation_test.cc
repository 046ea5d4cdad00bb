// Step allocates nothing: global operator new is counted around the stepping loop.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "omnisteer/plant/test/vehicle_test_util.h"
#include "omnisteer/plant/vehicle_model.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace omnisteer::plant {
namespace {

TEST(VehicleAllocationTest, StepAllocatesNothing) {
  const VehicleParams& p = testing::Robot();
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
  const long before = g_allocations.load();
  for (int k = 0; k < 2000; ++k) {
    const VehicleOutput out = Step(p, k % 2 == 0 ? rough : flat, in, 1e-3, &s);
    ASSERT_TRUE(out.finite);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
}

}  // namespace
}  // namespace omnisteer::plant
