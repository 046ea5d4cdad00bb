#include "omnisteer/kinematics/wheel_layout.h"

#include <cmath>

#include "omnisteer/core/diagnostics.h"

namespace omnisteer {

namespace {

std::string Point(const Vector2& p) {
  return "(" + FormatSixDigits(p.x()) + ", " + FormatSixDigits(p.y()) + ")";
}

std::string Key(const char* name, std::size_t index) {
  return std::string(name) + "[" + std::to_string(index) + "]";
}

// two wheel centres closer than this [m] are one point
constexpr double kCoincidentDistance = 1e-9;

}  // namespace

WheelLayout ThesisRobotLayout() {
  WheelLayout layout;
  // tab. B.4 in ISO axes: front axle 0.5021 m ahead of the CoG, rear 0.4979 m behind
  layout.positions_B = {{0.5021, 0.5}, {0.5021, -0.5}, {-0.4979, 0.5}, {-0.4979, -0.5}};
  layout.names = {"fl", "fr", "rl", "rr"};
  layout.wheel_radius = 0.215;
  layout.min_steer_angle = DegToRad(-135.0);
  layout.max_steer_angle = DegToRad(135.0);
  return layout;
}

std::vector<std::string> ValidateLayout(const WheelLayout& layout) {
  std::vector<std::string> problems;
  const std::size_t n = layout.positions_B.size();

  // wheel count
  if (n < 2) {
    problems.push_back("positions: found " + std::to_string(n) + (n == 1 ? " wheel" : " wheels") +
                       ", expected at least 2");
  } else if (n > kMaxWheels) {
    problems.push_back("positions: found " + std::to_string(n) + " wheels, expected at most " +
                       std::to_string(kMaxWheels));
  }

  // finite, distinct positions
  for (std::size_t i = 0; i < n; ++i) {
    const Vector2& p = layout.positions_B[i];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) {
      problems.push_back(Key("positions", i) + ": found " + Point(p) +
                         ", expected finite coordinates [m]");
      continue;
    }
    for (std::size_t j = 0; j < i; ++j) {
      const Vector2& q = layout.positions_B[j];
      if (q.allFinite() && (p - q).norm() <= kCoincidentDistance) {
        problems.push_back(Key("positions", i) + ": found " + Point(p) + ", coincident with " +
                           Key("positions", j) + "; expected distinct wheel centres");
        break;
      }
    }
  }

  if (layout.names.size() != n) {
    problems.push_back("names: found " + std::to_string(layout.names.size()) + " names, expected " +
                       std::to_string(n) + " (one per wheel)");
  }

  if (!std::isfinite(layout.wheel_radius) || layout.wheel_radius <= 0.0) {
    problems.push_back("wheel_radius: found " + FormatSixDigits(layout.wheel_radius) +
                       ", expected a finite value > 0 [m]");
  }

  // steering stops: finite, within [-pi, pi] (angles are reported in (-pi, pi]), not inverted
  const double lo = layout.min_steer_angle;
  const double hi = layout.max_steer_angle;
  bool stops_ok = true;
  if (!std::isfinite(lo) || lo < -kPi || lo > kPi) {
    problems.push_back("min_steer_angle: found " + FormatSixDigits(lo) +
                       " rad, expected a finite value within [-pi, pi]");
    stops_ok = false;
  }
  if (!std::isfinite(hi) || hi < -kPi || hi > kPi) {
    problems.push_back("max_steer_angle: found " + FormatSixDigits(hi) +
                       " rad, expected a finite value within [-pi, pi]");
    stops_ok = false;
  }
  if (stops_ok && !(lo < hi)) {
    problems.push_back("max_steer_angle: found " + FormatSixDigits(hi) +
                       " rad, expected greater than " + "min_steer_angle " + FormatSixDigits(lo) +
                       " rad (an empty or inverted range)");
  }

  if (!std::isfinite(layout.hold_speed) || layout.hold_speed < 0.0) {
    problems.push_back("hold_speed: found " + FormatSixDigits(layout.hold_speed) +
                       ", expected a finite value >= 0 [m/s]");
  }
  return problems;
}

}  // namespace omnisteer
