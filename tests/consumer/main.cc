// Uses the installed omnisteer library: inverse kinematics of the thesis robot for a strafe.
#include <array>
#include <cmath>
#include <cstdio>

#include "omnisteer/kinematics/inverse_kinematics.h"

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
  std::printf("omnisteer consumer: strafe gives 90 deg on all %zu wheels\n", commands.size());
  return 0;
}
