#pragma once
/// @file
/// Body angle control of the twist block (§4.3.4.4, eq. 4.28–4.35, Fig. 4.16–4.19).
///
/// Block "calculating_omega_b".
///   input   measured yaw φ_current [rad]; the locator's output (index, fraction)
///   params  BodyAngleControllerParams (Tab. B.1, T_csim of Tab. B.3)
///   state   BodyAngleControllerState: unwrapped angles, the integrated target, two PT1 filters
///   output  BodyAngleControllerOutput: target φ, error e, yaw-rate command ω_b, error flag
///
/// Target φ, two variants:
///  - geometric (default, eq. 4.28–4.29): ψ = direction of P_{n+1} − P_n, the segment the robot
///    is on (atan2 instead of arccos plus a quadrant fix), β linear between the two rows at the
///    located fraction, φ_target = ψ − β;
///  - integrated (eq. 2.19, 4.30–4.32): ω_b = ω_traj − ω_c with ω_traj = v·κ at the located row
///    (eq. 4.31, v of the table) and ω_c = Δβ/Δt of the table at the located row
///    (eq. 4.30; between user points with β linear in time this is Δβ/Δt between them);
///    φ_target(t_{k+1}) = φ_target(t_k) + Δt·ω_b, starting from the measured yaw at the first step
///    (the thesis's "Lage des Roboters zu Beginn").
/// Both angles are unwrapped (continuous over ±π, so a full body turn is one ramp), pass a PT1
/// with time constant T_csim and give the error (eq. 4.33)
///   e = PT1(φ_target) − PT1(φ_current),
/// and the first-order sliding mode with the boundary layer ε (eq. 4.34–4.35)
///   ω_b = U·e/(|e| + ε).
/// Tracking a target that turns at a constant rate ω (|ω| < U), the loop φ' = ω_b settles where
/// U·e/(|e| + ε) = ω, i.e. |e| = ε·|ω|/(U − |ω|) (≈ ε·|ω|/U for |ω| ≪ U).
/// With `feed_forward` (not in the thesis; off by default) the target's own rate along the
/// table, ω_traj − ω_c (eq. 4.30–4.31, the rate of φ = ψ − β for both variants), is added:
///   ω_b = (ω_traj − ω_c) + U·e/(|e| + ε),
/// so a target turning at a constant rate is followed with e → 0 instead of the lag above, and
/// the whole of U is left for disturbances.
/// The error flag is raised when |e| > max_phi_error.

#include <cmath>

#include "omnisteer/core/pt1.h"
#include "omnisteer/tracking/locator.h"
#include "omnisteer/trajectory/reference_table.h"

namespace omnisteer {

/// How the target body angle is obtained (§4.3.4.4).
enum class BodyAngleTarget {
  kGeometric,   ///< φ = ψ − β, eq. 4.28–4.29
  kIntegrated,  ///< φ = ∫(ω_traj − ω_c) dt + φ0, eq. 4.30–4.32
};

/// Parameters of the body angle controller (Tab. B.1 names in snake_case).
struct BodyAngleControllerParams {
  BodyAngleTarget target = BodyAngleTarget::kGeometric;
  double u = 0.65;             ///< U, gain of the sliding mode [rad/s], > 0
  double epsilon = 0.01;       ///< ε, boundary layer [rad], > 0
  double max_phi_error = 0.5;  ///< bound on |e| [rad]
  double t_csim = 0.005;       ///< PT1 time constant on both angles [s] (= Δt_step, Tab. B.3)
  bool feed_forward = true;    ///< add the target's rate ω_traj − ω_c (see the file comment)
};

/// State of the body angle controller.
struct BodyAngleControllerState {
  bool initialised = false;
  double phi_target = 0.0;   ///< last target, unwrapped [rad] (the integral of the kIntegrated
                             ///< variant)
  double phi_current = 0.0;  ///< last measured yaw, unwrapped [rad]
  Pt1State target_filter;    ///< PT1 on φ_target (T_csim)
  Pt1State current_filter;   ///< PT1 on φ_current (T_csim)
};

/// Inputs of one step.
struct BodyAngleControllerInput {
  double yaw = 0.0;        ///< measured body yaw φ_current in W [rad]
  LocatorOutput location;  ///< this step's locator output
};

/// Outputs of one step.
struct BodyAngleControllerOutput {
  double psi = 0.0;                   ///< ψ, direction of the located segment in W [rad]
  double beta = 0.0;                  ///< β at the located position [rad]
  double omega_trajectory = 0.0;      ///< ω_traj = v·κ [rad/s] (eq. 4.31)
  double omega_c = 0.0;               ///< Δβ/Δt [rad/s] (eq. 4.30)
  double phi_target = 0.0;            ///< target φ, unwrapped [rad]
  double phi_target_filtered = 0.0;   ///< after the PT1 [rad]
  double phi_current_filtered = 0.0;  ///< measured φ, unwrapped, after the PT1 [rad]
  double error = 0.0;                 ///< e, eq. 4.33 [rad]
  double omega_b = 0.0;               ///< yaw-rate command, eq. 4.35 [rad/s], CCW positive
  bool error_flag = false;            ///< |e| > max_phi_error
};

/// The smoothed first-order sliding mode law ω_b = U·e/(|e| + ε) (eq. 4.35).
[[nodiscard]] inline double SlidingModeRate(double u, double epsilon, double error) noexcept {
  return u * error / (std::abs(error) + epsilon);
}

/// One step over `dt` [s] (eq. 4.28–4.35). `noexcept`, allocation-free.
[[nodiscard]] BodyAngleControllerOutput Step(const BodyAngleControllerParams& params,
                                             const ReferenceTable& table,
                                             const BodyAngleControllerInput& input, double dt,
                                             BodyAngleControllerState* state) noexcept;

}  // namespace omnisteer
