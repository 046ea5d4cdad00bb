#include "omnisteer/sim/metrics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "omnisteer/core/units.h"
#include "omnisteer/scenario/vehicle_file.h"

namespace omnisteer::sim {
namespace {

plant::VehicleParams Robot() {
  static const plant::VehicleParams robot = plant::ThesisRobotParams(LoadScenarioTyre("", "."));
  return robot;
}

MetricsParams HalfSecondSteps() {
  MetricsParams params;
  params.plant_step = 0.5;
  return params;
}

// one step of 0.5 s with the given drive torques [N m] and spin rates [rad/s] at the wheels
void Fold(const std::array<double, 4>& torque, const std::array<double, 4>& spin, double t,
          RunMetrics* metrics) {
  plant::VehicleOutput out;
  out.wheel_count = 4;
  for (int i = 0; i < 4; ++i) {
    out.wheels[i].drive_torque = torque[i];
    out.wheels[i].spin_rate = spin[i];
    out.wheels[i].fz = 700.0;
    out.wheels[i].in_contact = true;
  }
  const std::array<WheelDemand, 4> demands{};
  metrics->Accumulate(out, demands, t);
}

// By hand: wheel powers T·Ω of +100, +50, −30 and −10 W for 0.5 s put 75 J in, take 20 J back,
// and 20 J flow from the two driving wheels into the two braking ones; then all four driving
// (+40 W each) for 0.5 s: 80 J more in, nothing back. Energy in 155 J, circulating 20 J.
TEST(MetricsTest, MotorEnergyInBackAndCirculatingBetweenTheWheels) {
  const plant::VehicleParams vehicle = Robot();
  RunMetrics metrics(HalfSecondSteps(), vehicle);
  Fold({10.0, 5.0, -3.0, 1.0}, {10.0, 10.0, 10.0, -10.0}, 0.5, &metrics);
  Fold({4.0, 4.0, -4.0, -4.0}, {10.0, 10.0, -10.0, -10.0}, 1.0, &metrics);
  const RunSummary s = metrics.Report();
  EXPECT_NEAR(s.drive_energy_wh, 155.0 / 3600.0, 1e-15);
  EXPECT_NEAR(s.regenerated_energy_wh, 20.0 / 3600.0, 1e-15);
  EXPECT_NEAR(s.circulating_energy_wh, 20.0 / 3600.0, 1e-15);
  EXPECT_NEAR(s.circulating_energy_share, 20.0 / 155.0, 1e-12);
}

// Nothing driven: no share (NaN, JSON null), not 0 of 0
TEST(MetricsTest, WithoutEnergyInTheShareIsUndefined) {
  const plant::VehicleParams vehicle = Robot();
  RunMetrics metrics(HalfSecondSteps(), vehicle);
  Fold({0.0, 0.0, 0.0, 0.0}, {10.0, 10.0, 10.0, 10.0}, 0.5, &metrics);
  const RunSummary s = metrics.Report();
  EXPECT_EQ(s.drive_energy_wh, 0.0);
  EXPECT_TRUE(std::isnan(s.circulating_energy_share));
}

// The extremes are taken in m/s² and rad and converted at the end: the same doubles as the
// extremes of the converted values (x → x/g and x → x·180/π round monotonically); only the
// steered wheels' demands count
TEST(MetricsTest, ConvertsAtTheEndToTheExtremesOfTheConvertedValues) {
  const plant::VehicleParams vehicle = Robot();
  MetricsParams params;
  RunMetrics metrics(params, vehicle);
  const std::array<double, 5> ax = {0.3, 7.123456789, -4.987654321, 6.9, 1e-3};
  const std::array<double, 5> roll = {0.01, -0.1234567, 0.05, 0.1234566, 0.0};
  std::array<WheelDemand, 4> demands{};
  demands[0].steered = true;
  double max_g = 0.0, min_g = 0.0, max_roll_deg = 0.0;
  for (std::size_t k = 0; k < ax.size(); ++k) {
    plant::VehicleOutput out;
    out.wheel_count = 4;
    out.acceleration_B.x() = ax[k];
    out.roll = roll[k];
    for (int i = 0; i < 4; ++i) out.wheels[i].in_contact = true;
    demands[0].steer_torque_demand = 10.0 * static_cast<double>(k);
    demands[1].steer_torque_demand = 1e3;  // not steered: not counted
    metrics.Accumulate(out, demands, 0.001 * static_cast<double>(k + 1));
    max_g = std::max(max_g, ax[k] / kGravity);
    min_g = std::min(min_g, ax[k] / kGravity);
    max_roll_deg = std::max(max_roll_deg, std::abs(RadToDeg(roll[k])));
  }
  const RunSummary s = metrics.Report();
  EXPECT_EQ(s.max_longitudinal_acceleration_g, max_g);
  EXPECT_EQ(s.min_longitudinal_acceleration_g, min_g);
  EXPECT_EQ(s.max_abs_roll_deg, max_roll_deg);
  EXPECT_EQ(s.max_abs_steering_torque_demand_nm, 40.0);
  EXPECT_EQ(s.step_count, 5);
}

}  // namespace
}  // namespace omnisteer::sim
