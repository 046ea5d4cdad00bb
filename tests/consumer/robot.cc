// A robot's program on the installed library through omnisteer::robot alone: a reference built
// in code (no scenario file) and the wheel commands of inverse kinematics for a strafe.
#include <array>
#include <cmath>
#include <cstdio>

#include "omnisteer/kinematics/inverse_kinematics.h"
#include "omnisteer/trajectory/reference_builder.h"

int main() {
  omnisteer::TrajectorySpec spec;
  for (double x : {0.0, 10.0}) {
    omnisteer::Waypoint w;
    w.position_W = omnisteer::Vector2(x, 0.0);
    w.speed = 2.0;
    spec.waypoints.push_back(w);
  }
  const omnisteer::ReferenceTable table = omnisteer::BuildReference(spec);
  if (std::abs(table.length() - 10.0) > 1e-12 || std::abs(table.duration() - 5.0) > 1e-12) {
    std::printf("unexpected trajectory: %g m, %g s\n", table.length(), table.duration());
    return 1;
  }
  const omnisteer::WheelLayout layout = omnisteer::ThesisRobotLayout();
  std::array<double, 4> previous{};
  std::array<omnisteer::WheelCommand, 4> commands{};
  omnisteer::InverseKinematics(layout, omnisteer::Twist2{0.0, 1.0, 0.0}, previous, commands);
  for (const auto& c : commands) {
    if (std::abs(c.steer_angle - omnisteer::kPi / 2) > 1e-12) return 1;
  }
  std::printf("omnisteer robot consumer: %zu-row reference, strafe at 90 deg\n", table.size());
  return 0;
}
