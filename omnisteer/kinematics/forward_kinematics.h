#pragma once
/// @file
/// Forward kinematics and mobility analysis of N steered standard wheels
/// (§2.2.1.1–2.2.2, eq. 2.10–2.16).

#include <span>

#include "omnisteer/kinematics/wheel_layout.h"

namespace omnisteer {

/// Body twist estimated from measured steering angles and wheel-centre speeds.
struct ForwardKinematicsResult {
  Twist2 twist_B;             ///< least-squares twist about the CoG
  double residual_rms = 0.0;  ///< RMS of the wheel-velocity residuals [m/s]: 0 for a rigid,
                              ///< slip-free motion; grows with slip or inconsistent angles
  bool well_posed = true;     ///< false when the 3 unknowns are not determined (fewer than 2
                              ///< distinct wheel positions)
};

/// Least squares over all wheels of v + ω × r_i = s_i·(cos δ_i, sin δ_i).
/// `steer_angles` [rad] and `speeds` (signed wheel-centre speeds [m/s]) have one entry per wheel,
/// at most kMaxWheels wheels (checked). Allocation-free, noexcept.
ForwardKinematicsResult ForwardKinematics(const WheelLayout& layout,
                                          std::span<const double> steer_angles,
                                          std::span<const double> speeds) noexcept;

/// Degrees of freedom of the wheel configuration (§2.2.1.2).
struct MobilityResult {
  int rank = 0;                    ///< rank of C1(δ) (non-slip constraints, eq. 2.10, 2.12)
  int degree_of_mobility = 0;      ///< δ_m = 3 − rank (eq. 2.14)
  int degree_of_steerability = 0;  ///< δ_s = rank of the steered-wheel rows (eq. 2.15); all wheels
                                   ///< are steered here, so δ_s = rank
  double smallest_singular_value = 0.0;  ///< of C1, for how close the configuration is to losing
                                         ///< rank (σ3; 0 for fewer than 3 wheels)
  /// σ1 ≥ σ2 ≥ σ3 of C1; the missing ones are 0 for fewer than 3 wheels.
  Eigen::Vector3d singular_values = Eigen::Vector3d::Zero();
  bool has_icr = false;             ///< an ICR exists at a finite point (rank 2 and ω ≠ 0)
  Vector2 icr_B = Vector2::Zero();  ///< instantaneous centre of rotation in B [m] when has_icr
  bool translation_only = false;  ///< rank 2 with ω = 0: the wheels are parallel (ICR at infinity)
  int nearest_wheel = -1;         ///< wheel closest to the ICR (−1 when no ICR)
  double icr_to_wheel_distance = 0.0;  ///< its distance [m]
  /// The ICR lies within `singular_distance` of a wheel centre, or the rank dropped below 2
  /// (e.g. two wheels with the ICR on their axis line).
  bool singular = false;
};

/// Rows of C1 for the given angles: (−sin δ_i, cos δ_i, x_i cos δ_i + y_i sin δ_i), so that
/// C1 · t_B = 0 for every slip-free twist t_B = (vx, vy, ω). Writes N×3 row-major into `c1`
/// (at least 3N entries).
void ConstraintMatrix(const WheelLayout& layout, std::span<const double> steer_angles,
                      std::span<double> c1) noexcept;

/// Rank (tolerance `rank_tolerance` relative to the largest singular value), δ_m, δ_s, the ICR and
/// whether the configuration is singular (ICR within `singular_distance` [m] of a wheel centre).
/// At most kMaxWheels wheels (checked); JacobiSVD on a fixed-capacity matrix, allocation-free.
MobilityResult AnalyseMobility(const WheelLayout& layout, std::span<const double> steer_angles,
                               double singular_distance = 0.05,
                               double rank_tolerance = 1e-9) noexcept;

/// ICR of a twist about the CoG, in B: (−vy/ω, vx/ω). Returns false when |ω| is ~0.
bool TwistIcr(const Twist2& twist_B, Vector2* icr_B) noexcept;

}  // namespace omnisteer
