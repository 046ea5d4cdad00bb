// Uses the installed omnisteer library: inverse kinematics of the thesis robot for a strafe, and
// a reference trajectory read from YAML text.
#include <array>
#include <cmath>
#include <cstdio>

#include "omnisteer/kinematics/inverse_kinematics.h"
#include "omnisteer/scenario/trajectory_file.h"
#include "omnisteer/trajectory/reference_builder.h"

int main() {
  const omnisteer::WheelLayout layout = omnisteer::ThesisRobotLayout();
  std::array<double, 4> previous{};
  std::array<omnisteer::WheelCommand, 4> commands{};
  omnisteer::InverseKinematics(layout, omnisteer::Twist2{0.0, 1.0, 0.0}, previous, commands);
  for (const auto& c : commands) {
    if (std::abs(c.steer_angle - omnisteer::kPi / 2) > 1e-12 || std::abs(c.speed - 1.0) > 1e-12) {
      std::printf("unexpected wheel command %g rad, %g m/s\n", c.steer_angle, c.speed);
      return 1;
    }
  }
  // 10 m straight at 2 m/s: 5 s
  const omnisteer::TrajectorySpec spec = omnisteer::ReadTrajectoryYaml(
      "waypoints:\n  - {x: 0, y: 0, v: 2.0}\n  - {x: 10, y: 0, v: 2.0}\n", "inline.yaml");
  const omnisteer::ReferenceTable table = omnisteer::BuildReference(spec);
  if (std::abs(table.length() - 10.0) > 1e-12 || std::abs(table.duration() - 5.0) > 1e-12) {
    std::printf("unexpected trajectory: %g m, %g s\n", table.length(), table.duration());
    return 1;
  }
  std::printf("omnisteer consumer: strafe gives 90 deg on all %zu wheels; %zu-row trajectory\n",
              commands.size(), table.size());
  return 0;
}
