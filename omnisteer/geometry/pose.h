#pragma once
/// @file
/// Planar value types named after their ROS messages (geometry_msgs/Pose2D,
/// geometry_msgs/Twist restricted to the plane) and angle helpers.
///
/// Frames: W is the world (x, y in the ground plane, z up); B is the vehicle
/// body (ISO 8855: x forward, y left, z up, origin at the centre of gravity).
/// Angles are radians, counter-clockwise positive about +z.

#include <Eigen/Core>
#include <cmath>

#include "omnisteer/core/units.h"

namespace omnisteer {

/// A 2-D vector [m] or [m/s]; the frame is in the variable's name (`p_W`, `v_B`).
using Vector2 = Eigen::Vector2d;

/// Wraps an angle to (−π, π].
[[nodiscard]] inline double WrapToPi(double angle) {
  // already within: remainder would return it unchanged (n = 0), without its cost
  if (angle > -kPi && angle <= kPi) return angle;
  double a = std::remainder(angle, 2.0 * kPi);  // in [−π, π]
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

/// The signed smallest rotation from `from` to `to`, in (−π, π].
[[nodiscard]] inline double AngleDifference(double to, double from) { return WrapToPi(to - from); }

/// Rotates `v` counter-clockwise by `angle` [rad].
[[nodiscard]] inline Vector2 Rotate(const Vector2& v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

/// Unit vector at `angle` [rad] from the x-axis.
[[nodiscard]] inline Vector2 UnitVector(double angle) { return {std::cos(angle), std::sin(angle)}; }

/// z-component of the 2-D cross product a × b.
[[nodiscard]] inline double Cross(const Vector2& a, const Vector2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// Pose of the body in the world (geometry_msgs/Pose2D).
struct Pose2 {
  double x = 0.0;      ///< position of the body origin in W [m]
  double y = 0.0;      ///< position of the body origin in W [m]
  double theta = 0.0;  ///< yaw φ of the body x-axis from the world x-axis [rad], CCW positive
};

/// Planar rigid-body velocity (geometry_msgs/Twist: linear.x, linear.y, angular.z).
/// The frame is given by whoever produces it; the controller's twists are in B.
struct Twist2 {
  double vx = 0.0;     ///< velocity of the reference point along x [m/s]
  double vy = 0.0;     ///< velocity of the reference point along y [m/s]
  double omega = 0.0;  ///< yaw rate about +z [rad/s], CCW positive
};

/// Component-wise comparison with an absolute tolerance (no tolerance operator==).
[[nodiscard]] inline bool IsNear(const Twist2& a, const Twist2& b, double tol) {
  return std::abs(a.vx - b.vx) <= tol && std::abs(a.vy - b.vy) <= tol &&
         std::abs(a.omega - b.omega) <= tol;
}
[[nodiscard]] inline bool IsNear(const Pose2& a, const Pose2& b, double tol) {
  return std::abs(a.x - b.x) <= tol && std::abs(a.y - b.y) <= tol &&
         std::abs(AngleDifference(a.theta, b.theta)) <= tol;
}

/// Expresses a world-frame twist in the body frame of a body at yaw `theta` (eq. 2.2–2.3).
[[nodiscard]] inline Twist2 WorldToBody(const Twist2& t_W, double theta) {
  const Vector2 v = Rotate({t_W.vx, t_W.vy}, -theta);
  return {v.x(), v.y(), t_W.omega};
}
/// Expresses a body-frame twist in the world frame.
[[nodiscard]] inline Twist2 BodyToWorld(const Twist2& t_B, double theta) {
  const Vector2 v = Rotate({t_B.vx, t_B.vy}, theta);
  return {v.x(), v.y(), t_B.omega};
}

}  // namespace omnisteer
