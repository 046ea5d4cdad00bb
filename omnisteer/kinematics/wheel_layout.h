#pragma once
/// @file
/// Where the steered wheels are and how far they may turn (§2.2, Tab. B.3–B.4).
///
/// Frames and signs: positions are of the steering axes (= wheel centres, the
/// robot has no kingpin offset) in the body frame B (ISO 8855: x forward, y left),
/// relative to the centre of gravity. A steering angle δ is the direction of the
/// wheel's rolling direction measured from the body x-axis, counter-clockwise
/// positive, in radians; δ = 0 is straight ahead.

#include <cstddef>
#include <string>
#include <vector>

#include "omnisteer/geometry/pose.h"

namespace omnisteer {

/// Largest number of wheels the allocation-free kinematics handles.
inline constexpr std::size_t kMaxWheels = 16;

/// Immutable geometry of N steered standard wheels.
struct WheelLayout {
  std::vector<Vector2> positions_B;  ///< wheel centres in B relative to the CoG [m]
  std::vector<std::string> names;    ///< e.g. "fl"; same length as positions_B
  double wheel_radius = 0.215;       ///< rolling radius used to turn speeds into wheel rates [m]
  double min_steer_angle = DegToRad(-135.0);  ///< lower steering stop [rad]
  double max_steer_angle = DegToRad(135.0);   ///< upper steering stop [rad]
  /// Below this wheel-centre speed [m/s] the steering angle cannot be determined from the
  /// twist and the previous angle is held (§4.3.5.1, "trigger2").
  double hold_speed = 1e-6;
};

/// The thesis robot (thesis Tab. B.4 translated to ISO axes, docs/conventions.md): wheels fl, fr, rl, rr at
/// x = +0.5021 (front) / −0.4979 (rear), y = ±0.5, radius 0.215 m, ±135° steering range.
[[nodiscard]] WheelLayout ThesisRobotLayout();

/// Problems of a layout (fewer than 2 wheels, more than kMaxWheels, non-finite or coincident
/// positions, non-positive radius, empty or inverted steering range, name count mismatch), each
/// as "key: found …, expected …". Empty when valid.
[[nodiscard]] std::vector<std::string> ValidateLayout(const WheelLayout& layout);

}  // namespace omnisteer
