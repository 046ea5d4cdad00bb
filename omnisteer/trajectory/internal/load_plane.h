#pragma once
/// @file
/// The quasi-static wheel loads of a rigid body on its wheels (internal to `trajectory`: the
/// feasibility report and the speed profile share it, so both see the same loads).
///
/// The loads lie on a plane over the wheel positions, Fz_i = c0 + c1·x_i + c2·y_i (x_i, y_i in
/// the body frame B at the CoG), with ΣFz = m·g, Σx_i·Fz_i = −h·F_x and Σy_i·Fz_i = −h·F_y: the
/// moments about the CoG of a force F_B at the road, h the CoG height. Four wheels at ±l/2, ±w/2
/// give Fz_i = m·g/4 ∓ h·F_x/(2l) ∓ h·F_y/(2w).

#include <Eigen/Core>
#include <Eigen/LU>
#include <vector>

#include "omnisteer/geometry/pose.h"

namespace omnisteer::internal {

/// The plane's coefficients for any force; the inverse of Σ (1, x, y)ᵀ(1, x, y) is compiled once.
class LoadPlane {
 public:
  LoadPlane() = default;
  /// Needs three wheels not on one line (the caller checks).
  explicit LoadPlane(const std::vector<Vector2>& positions_B) {
    Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
    for (const Vector2& p : positions_B) {
      const Eigen::Vector3d row(1.0, p.x(), p.y());
      a += row * row.transpose();
    }
    inverse_ = a.inverse();
  }

  /// (c0, c1, c2) for a weight `weight` = m·g [N], CoG height `cog_height` [m] and the force
  /// `force_B` [N] the tyres carry in B.
  [[nodiscard]] Eigen::Vector3d Coefficients(double weight, double cog_height,
                                             const Vector2& force_B) const {
    const Eigen::Vector3d rhs(weight, -cog_height * force_B.x(), -cog_height * force_B.y());
    return inverse_ * rhs;
  }

  /// The load [N] at the wheel at `p` (B) of a plane's coefficients.
  [[nodiscard]] static double LoadAt(const Eigen::Vector3d& c, const Vector2& p) {
    return c(0) + c(1) * p.x() + c(2) * p.y();
  }

 private:
  Eigen::Matrix3d inverse_ = Eigen::Matrix3d::Identity();
};

}  // namespace omnisteer::internal
