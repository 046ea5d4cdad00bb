#include "omnisteer/sim/run_loop.h"

#include <fmt/format.h>

#include <cmath>

namespace omnisteer::sim {

plant::VehicleOutput OutputOfState(const plant::VehicleModel& vehicle,
                                   const plant::VehicleState& s) {
  plant::VehicleOutput out;
  const Eigen::Vector3d x_W = s.orientation_WB * Eigen::Vector3d::UnitX();
  out.pose = Pose2{s.position_W.x(), s.position_W.y(), std::atan2(x_W.y(), x_W.x())};
  out.twist_B = Twist2{s.velocity_B.x(), s.velocity_B.y(), s.angular_velocity_B.z()};
  out.speed = std::hypot(s.velocity_B.x(), s.velocity_B.y());
  out.wheel_count = static_cast<int>(vehicle.wheel_count());
  for (int i = 0; i < out.wheel_count; ++i) {
    out.wheels[i].steer_angle = s.wheels[i].steer_angle;
    out.wheels[i].steer_rate = s.wheels[i].steer_rate;
    out.wheels[i].spin_rate = s.wheels[i].spin_rate;
  }
  return out;
}

std::string NonFiniteDetail(const plant::VehicleState& s, int wheel_count, double t) {
  auto bad = [](double v) { return !std::isfinite(v); };
  std::string what = "state";
  if (bad(s.position_W.x()) || bad(s.position_W.y()) || bad(s.position_W.z())) {
    what = "chassis position";
  } else if (bad(s.velocity_B.norm())) {
    what = "chassis velocity";
  } else if (bad(s.angular_velocity_B.norm()) || bad(s.orientation_WB.norm())) {
    what = "chassis rotation";
  } else {
    for (int i = 0; i < wheel_count; ++i) {
      const plant::WheelState& w = s.wheels[i];
      if (bad(w.steer_angle) || bad(w.steer_rate)) {
        what = fmt::format("steering of wheel {}", i);
        break;
      }
      if (bad(w.spin_rate)) {
        what = fmt::format("spin rate of wheel {}", i);
        break;
      }
      if (bad(w.slip.kappa) || bad(w.slip.tan_alpha) || bad(w.bore_angle)) {
        what = fmt::format("tyre state of wheel {}", i);
        break;
      }
    }
  }
  return fmt::format("{} non-finite at t = {:.4f} s", what, t);
}

std::string WallTimeDetail(double limit, double t) {
  return fmt::format("wall-clock limit of {} s reached at t = {:.3f} s", limit, t);
}

}  // namespace omnisteer::sim
