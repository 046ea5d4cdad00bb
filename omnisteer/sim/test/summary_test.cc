#include "omnisteer/sim/summary.h"

#include <gtest/gtest.h>

#include <cmath>

#include "omnisteer/scenario/vehicle_file.h"

namespace omnisteer::sim {
namespace {

plant::VehicleParams Robot() {
  static const plant::VehicleParams robot = plant::ThesisRobotParams(LoadScenarioTyre("", "."));
  return robot;
}

// one step of 0.5 s with the given drive torques [N m] and spin rates [rad/s] at the wheels
void Fold(const plant::VehicleParams& vehicle, const OpenLoopParams& rig,
          const std::array<double, 4>& torque, const std::array<double, 4>& spin, double t,
          SummaryState* state) {
  plant::VehicleOutput out;
  out.wheel_count = 4;
  for (int i = 0; i < 4; ++i) {
    out.wheels[i].drive_torque = torque[i];
    out.wheels[i].spin_rate = spin[i];
    out.wheels[i].fz = 700.0;
    out.wheels[i].in_contact = true;
  }
  SummaryParams params;
  params.plant_step = 0.5;
  AccumulateSummary(params, vehicle, rig, out, OpenLoopOutput{}, t, state);
}

// By hand: wheel powers T·Ω of +100, +50, −30 and −10 W for 0.5 s put 75 J in, take 20 J back,
// and 20 J flow from the two driving wheels into the two braking ones; then all four driving
// (+40 W each) for 0.5 s: 80 J more in, nothing back. Energy in 155 J, circulating 20 J.
TEST(SummaryTest, MotorEnergyInBackAndCirculatingBetweenTheWheels) {
  const plant::VehicleParams vehicle = Robot();
  OpenLoopParams rig;
  rig.wheel_count = 4;
  SummaryState state = StartSummary("energy");
  Fold(vehicle, rig, {10.0, 5.0, -3.0, 1.0}, {10.0, 10.0, 10.0, -10.0}, 0.5, &state);
  Fold(vehicle, rig, {4.0, 4.0, -4.0, -4.0}, {10.0, 10.0, -10.0, -10.0}, 1.0, &state);
  const RunSummary s = FinishSummary(vehicle, state);
  EXPECT_NEAR(s.drive_energy_wh, 155.0 / 3600.0, 1e-15);
  EXPECT_NEAR(s.regenerated_energy_wh, 20.0 / 3600.0, 1e-15);
  EXPECT_NEAR(s.circulating_energy_wh, 20.0 / 3600.0, 1e-15);
  EXPECT_NEAR(s.circulating_energy_share, 20.0 / 155.0, 1e-12);
}

// Nothing driven: no share (NaN, JSON null), not 0 of 0
TEST(SummaryTest, WithoutEnergyInTheShareIsUndefined) {
  const plant::VehicleParams vehicle = Robot();
  OpenLoopParams rig;
  rig.wheel_count = 4;
  SummaryState state = StartSummary("coast");
  Fold(vehicle, rig, {0.0, 0.0, 0.0, 0.0}, {10.0, 10.0, 10.0, 10.0}, 0.5, &state);
  const RunSummary s = FinishSummary(vehicle, state);
  EXPECT_EQ(s.drive_energy_wh, 0.0);
  EXPECT_TRUE(std::isnan(s.circulating_energy_share));
}

}  // namespace
}  // namespace omnisteer::sim
