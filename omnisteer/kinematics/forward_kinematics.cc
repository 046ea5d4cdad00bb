#include "omnisteer/kinematics/forward_kinematics.h"

#include <Eigen/SVD>
#include <array>
#include <cmath>

#include "omnisteer/core/check.h"
#include "omnisteer/kinematics/inverse_kinematics.h"

namespace omnisteer {

namespace {

constexpr int kMaxRows = static_cast<int>(kMaxWheels);

/// C1 with at most kMaxWheels rows, stored inline so that nothing allocates.
using ConstraintRows = Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kMaxRows, 3>;

// |omega| below this fraction of |v| puts the ICR at infinity (farther than 1e12 lengths)
constexpr double kInfiniteIcrRatio = 1e-12;

}  // namespace

ForwardKinematicsResult ForwardKinematics(const WheelLayout& layout,
                                          std::span<const double> steer_angles,
                                          std::span<const double> speeds) noexcept {
  const std::size_t n = layout.positions_B.size();
  OMNISTEER_CHECK(n <= kMaxWheels);
  OMNISTEER_CHECK(steer_angles.size() == n);
  OMNISTEER_CHECK(speeds.size() == n);

  ForwardKinematicsResult result;
  if (n == 0) {
    result.well_posed = false;
    return result;
  }
  const double count = static_cast<double>(n);

  // measured wheel-centre velocities w_i = s_i (cos d_i, sin d_i) and the wheel centroid
  std::array<Vector2, kMaxWheels> measured;
  Vector2 centroid = Vector2::Zero();
  Vector2 mean_velocity = Vector2::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    measured[i] = speeds[i] * UnitVector(steer_angles[i]);
    centroid += layout.positions_B[i];
    mean_velocity += measured[i];
  }
  centroid /= count;
  mean_velocity /= count;

  // normal equations of the 2N rows [1 0 -y_i; 0 1 x_i] t = w_i, written about the centroid,
  // where the 3x3 normal matrix is diag(N, N, sum |r_i - c|^2)
  double spread = 0.0;     // sum |r_i - c|^2
  double magnitude = 0.0;  // sum |r_i|^2, the scale for the rank test
  double moment = 0.0;     // sum (r_i - c) x w_i
  for (std::size_t i = 0; i < n; ++i) {
    const Vector2 arm = layout.positions_B[i] - centroid;
    spread += arm.squaredNorm();
    magnitude += layout.positions_B[i].squaredNorm();
    moment += Cross(arm, measured[i]);
  }
  result.well_posed = spread > 1e-12 * magnitude;
  const double omega = result.well_posed ? moment / spread : 0.0;

  // back from the centroid to the CoG: v_cog = v_c + omega x (0 - c)
  result.twist_B = {mean_velocity.x() + omega * centroid.y(),
                    mean_velocity.y() - omega * centroid.x(), omega};

  // RMS over the 2N scalar equations
  double squared = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    squared += (WheelVelocity(result.twist_B, layout.positions_B[i]) - measured[i]).squaredNorm();
  }
  result.residual_rms = std::sqrt(squared / (2.0 * count));
  return result;
}

void ConstraintMatrix(const WheelLayout& layout, std::span<const double> steer_angles,
                      std::span<double> c1) noexcept {
  const std::size_t n = layout.positions_B.size();
  OMNISTEER_CHECK(steer_angles.size() == n);
  OMNISTEER_CHECK(c1.size() >= 3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const double c = std::cos(steer_angles[i]);
    const double s = std::sin(steer_angles[i]);
    const Vector2& r = layout.positions_B[i];
    // eq. 2.10 in ISO axes: the wheel's lateral velocity is zero
    c1[3 * i + 0] = -s;
    c1[3 * i + 1] = c;
    c1[3 * i + 2] = r.x() * c + r.y() * s;
  }
}

MobilityResult AnalyseMobility(const WheelLayout& layout, std::span<const double> steer_angles,
                               double singular_distance, double rank_tolerance) noexcept {
  const std::size_t n = layout.positions_B.size();
  OMNISTEER_CHECK(n <= kMaxWheels);
  OMNISTEER_CHECK(steer_angles.size() == n);

  MobilityResult result;
  if (n == 0) {
    result.degree_of_mobility = 3;
    result.singular = true;
    return result;
  }

  ConstraintRows c1(static_cast<Eigen::Index>(n), 3);
  for (std::size_t i = 0; i < n; ++i) {
    const double c = std::cos(steer_angles[i]);
    const double s = std::sin(steer_angles[i]);
    const Vector2& r = layout.positions_B[i];
    const auto row = static_cast<Eigen::Index>(i);
    c1(row, 0) = -s;
    c1(row, 1) = c;
    c1(row, 2) = r.x() * c + r.y() * s;
  }

  // rank of C1 (eq. 2.12) from its singular values, relative to the largest
  const Eigen::JacobiSVD<ConstraintRows> svd(c1, Eigen::ComputeFullV);
  const auto& sigma = svd.singularValues();
  const Eigen::Index count = sigma.size();
  for (Eigen::Index k = 0; k < count; ++k) {
    result.singular_values[k] = sigma[k];
    if (sigma[k] > rank_tolerance * sigma[0]) ++result.rank;
  }
  result.smallest_singular_value = count == 3 ? sigma[2] : 0.0;
  result.degree_of_mobility = 3 - result.rank;  // eq. 2.14
  result.degree_of_steerability = result.rank;  // eq. 2.15, every wheel is steered

  if (result.rank == 2) {
    // the one slip-free twist direction spans the null space of C1
    const Eigen::Vector3d t = svd.matrixV().col(2);
    const Twist2 direction{t[0], t[1], t[2]};
    if (TwistIcr(direction, &result.icr_B)) {
      result.has_icr = true;
      for (std::size_t i = 0; i < n; ++i) {
        const double d = (layout.positions_B[i] - result.icr_B).norm();
        if (result.nearest_wheel < 0 || d < result.icr_to_wheel_distance) {
          result.nearest_wheel = static_cast<int>(i);
          result.icr_to_wheel_distance = d;
        }
      }
    } else {
      result.translation_only = true;
    }
  }
  // near a wheel centre the steering rates explode (eq. 2.36, section 2.2.2)
  result.singular =
      result.rank < 2 || (result.has_icr && result.icr_to_wheel_distance <= singular_distance);
  return result;
}

bool TwistIcr(const Twist2& twist_B, Vector2* icr_B) noexcept {
  const double speed = Vector2(twist_B.vx, twist_B.vy).norm();
  if (!(std::abs(twist_B.omega) > kInfiniteIcrRatio * speed) || twist_B.omega == 0.0) {
    return false;
  }
  // the point whose velocity v + omega x p vanishes
  // (+ 0.0 turns a negative zero into a plain one)
  *icr_B = {-twist_B.vy / twist_B.omega + 0.0, twist_B.vx / twist_B.omega + 0.0};
  return true;
}

}  // namespace omnisteer
