#pragma once
/// @file
/// Drive-torque allocation: how the body's drive-force demand is split among the wheels
/// (docs/closed_loop.md, "How the drive torques are split"). Not in the thesis, whose four
/// wheel-speed loops (§4.3.5.3) each hold their own speed.
///
/// Why. Four wheels on one rigid body show in their speeds only the wrench their tyre forces
/// make together. A torque pattern that makes no body wrench — the front wheels braking while
/// the rear ones drive, or the diagonal pattern — changes no wheel speed beyond the slip it
/// costs, so four per-wheel PI loops with observer feed-forward (eq. 4.42–4.45) neither see nor
/// control it: each observer estimates its own tyre's torque, the commands follow the
/// estimates, and the split drifts wherever the spin-up left it. Energy then flows from the
/// driving motors into the braking ones.
///
/// What. Per wheel i with heading δ_i (the measured steering angle; positive Ω rolls along
/// u_i = (cos δ_i, sin δ_i)) at r_i = (x_i, y_i) from the CoG, a drive torque τ_i makes the
/// force τ_i/R along u_i. The body wrench of the torques is, up to 1/R,
///   G·τ,   G = [cos δ_i; sin δ_i; (x_i·sin δ_i − y_i·cos δ_i)/ℓ]  (3 × n),
/// with ℓ the RMS wheel distance from the CoG, so that the three rows are alike in size. With
/// weights W = diag(w_i), w_i the wheel's estimated normal load, the projection
///   Π·τ = W·Gᵀ·(G·W·Gᵀ)⁺·G·τ
/// is the torque vector of least Σ τ_i²/w_i that makes the same wrench as τ: Π keeps what τ
/// asks of the body and splits it by load, and it drops every pattern that makes no wrench.
/// (G·W·Gᵀ)⁺ is taken on the eigen-directions of G·W·Gᵀ: a direction whose eigenvalue is above
/// 0.2 of the largest is kept, one below 0.05 is dropped, and one in between is kept in part,
/// smoothly (a wrench the wheels' headings can make only by fighting — the lateral force of
/// four almost parallel wheels — is left to the steering).
///
/// The motion controller keeps less: only the wrench along the motion asked, the direction d of
/// the commanded twist (v_x, v_y, Ω·ℓ),
///   Π·τ = W·Gᵀ·d·(dᵀ·G·W·Gᵀ·d)⁻¹·dᵀ·G·τ,
/// so every wheel's torque is its weight times its own speed along the motion (Gᵀ·d): no wheel
/// drives while another brakes, and a lateral force or a yaw moment that does no work on the
/// motion — a car-mode corner's inner wheels braking against the outer — is left to the
/// steering, which makes it without energy. (The full projection above serves until a motion
/// has been asked.)
///
/// The wheel-speed loops (eq. 4.43–4.45) then read, per wheel,
///   τ_i = sat([Π·(J·P·e + J·u + M̂_r)]_i + J·P·b_i),   e_i = ω_t,i − ω_i,
///   u ← Π·(u + dt·(I·e + a_w·ΔM)),            ΔM = Π·(τ − τ_unsat),
/// with b_i the wheel's slip beyond its band (SlipBand, 0 inside it): the whole demand, the
/// common drive force, is split by load, each wheel's own loop only limits its slip, and the
/// integral parts keep no pattern that makes no wrench. A wheel at its motor limit does not
/// integrate an error that drives it further into the limit (conditional integration, on top
/// of the thesis's slow back-calculation). A torque beyond a
/// motor's limit is given, in the same way, to the wheels below theirs (one pass).
///
/// Friction. The weights are the loads times a friction estimate μ̂_i per wheel. A wheel beyond
/// its slip band is at its friction limit: its tyre force is what its observer's restoring
/// torque says, so μ̂_i falls to |M̂_r,i|/(R·F̂_z,i) at once; inside the band μ̂_i recovers towards
/// nominal_friction with the time constant friction_recovery. On a μ-split road the wheels on the
/// slippery side so get their share of the braking, not the others'. (UpdateFrictionEstimate)
///
/// Loads. The quasi-static loads are the least-norm solution of Σ F_z,i = m·g,
/// Σ F_z,i·x_i = −m·h·a_x, Σ F_z,i·y_i = −m·h·a_y (load transfer by the body acceleration a_B,
/// CoG height h), each at least min_load_share of the static m·g/n. a_B is the measured CoG
/// velocity's rate through a first-order filter (acceleration_filter_s), rotated into B.
///
/// Scenario keys (prefix `controller.drive`): allocation (`load`, default, or `per_wheel`: the
/// thesis's four independent loops), acceleration_filter_s, min_load_share, slip_band,
/// slip_band_min_rad_s, nominal_friction, min_friction, friction_recovery_s. Mass and CoG height
/// come from the vehicle.
///
/// Every function here is `noexcept`, allocation-free and deterministic.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "omnisteer/wheel_control/wheel_speed_controller.h"
#include "omnisteer/geometry/pose.h"

namespace omnisteer::motion_control {

/// How the drive torques are split (see the file comment).
enum class DriveAllocation {
  kPerWheel,  ///< the thesis: four independent speed loops
  kLoad,      ///< the body's demand split by load (default)
};

/// The slip band of a wheel's own loop: a wheel whose speed Ω differs from its ground rate
/// Ω_g = u_i·(v_B + ω × r_i)/R (the measured body motion at the wheel, along its heading) by
/// more than band·|Ω_g| + band_min — spinning or locking — gets J·P times the excess taken off
/// (or given back); inside the band it turns as the allocation and the tyre make it.
struct SlipBand {
  double band = 0.1;      ///< share of the ground rate [-] (about the tyre's peak slip)
  double band_min = 1.0;  ///< at standstill [rad/s]
};

/// Parameters of the allocation.
struct DriveAllocationParams {
  DriveAllocation mode = DriveAllocation::kLoad;
  double mass = 296.09;               ///< m [kg]; the closed loop takes the vehicle's
  double cog_height = 0.2536;         ///< h [m]; the closed loop takes the vehicle's
  double gravity = 9.80665;           ///< g [m/s²]
  double acceleration_filter = 0.05;  ///< time constant on the measured acceleration [s]
  double min_load_share = 0.05;       ///< floor of a load estimate, share of m·g/n [-]
  SlipBand slip;
  /// friction estimate per wheel: μ assumed where nothing is known, its floor, and how fast an
  /// estimate lowered by a slipping wheel recovers (first order) [-, -, s]
  double nominal_friction = 1.0;
  double min_friction = 0.05;
  double friction_recovery = 1.0;
};

/// The statics of the wheel positions, computed once: (A·Aᵀ)⁺ with A = [1; x_i; y_i].
struct WheelLoadModel {
  Eigen::Matrix3d pinv = Eigen::Matrix3d::Zero();
};
[[nodiscard]] WheelLoadModel MakeWheelLoadModel(std::span<const Vector2> positions_B) noexcept;

/// Least-norm quasi-static wheel loads [N] for the body acceleration a_B [m/s², B] (see the
/// file comment); `loads` has one entry per position. `model` is MakeWheelLoadModel(positions_B).
void EstimateWheelLoads(const DriveAllocationParams& params, const WheelLoadModel& model,
                        std::span<const Vector2> positions_B, const Vector2& acceleration_B,
                        std::span<double> loads) noexcept;

/// ℓ: the RMS distance of the wheels from the CoG [m] (1 without wheels).
[[nodiscard]] double DriveLength(std::span<const Vector2> positions_B) noexcept;

/// The projection Π of the file comment for the given headings and weights (n ≤ 16).
class DriveProjection {
 public:
  /// With a non-zero `direction` d (a twist (v_x, v_y, Ω·ℓ) in B), Π keeps only the wrench
  /// component along d: Π·x = W·Gᵀ·d·(dᵀ·G·W·Gᵀ·d)⁻¹·dᵀ·G·x.
  DriveProjection(std::span<const Vector2> positions_B, std::span<const double> headings,
                  std::span<const double> weights,
                  const Eigen::Vector3d& direction = Eigen::Vector3d::Zero()) noexcept;
  /// x ← Π·x (x has one entry per wheel).
  void Apply(std::span<double> x) const noexcept;
  /// The body wrench G·x: force along B x and y, and the yaw moment over ℓ (see above).
  [[nodiscard]] Eigen::Vector3d Wrench(std::span<const double> x) const noexcept;

 private:
  static constexpr std::size_t kMax = 16;
  std::size_t n_ = 0;
  double g_[3][kMax] = {};
  double w_[kMax] = {};
  Eigen::Matrix3d pinv_ = Eigen::Matrix3d::Zero();  ///< (G·W·Gᵀ)⁺, smoothly truncated
};

/// One step of the n wheel-speed loops with load allocation (see the file comment): the same
/// inputs, outputs and flags as n calls of the wheel-speed controller's Step. A wheel with
/// `rolling_free[i]` (re-orienting after a flip) rolls freely — no torque, its integral part
/// cleared — and takes no part in the allocation: the others carry the body.
void StepAllocatedWheels(const WheelSpeedControllerParams& params,
                         std::span<const Vector2> positions_B, std::span<const double> headings,
                         std::span<const double> loads, const Eigen::Vector3d& direction,
                         const SlipBand& slip, std::span<const double> ground_rates,
                         std::span<const bool> rolling_free,
                         std::span<const WheelSpeedControllerInput> inputs, double dt,
                         std::span<WheelSpeedControllerState> states,
                         std::span<WheelSpeedControllerOutput> outputs) noexcept;

/// The change of a wheel's speed [rad/s] that brings a wheel turning at `speed` over the ground
/// rate `ground_rate` back into its slip band: negative when it spins, positive when it locks,
/// 0 inside the band (or with a NaN ground rate).
[[nodiscard]] double SlipBeyondBand(const SlipBand& band, double speed,
                                    double ground_rate) noexcept;
/// Whether a wheel is beyond its slip band (SlipBeyondBand ≠ 0).
[[nodiscard]] bool BeyondSlipBand(const SlipBand& band, double speed, double ground_rate) noexcept;

/// The recovery of a friction estimate over one step of dt [s]: 1 − exp(−dt/friction_recovery)
/// (1 without recovery time, 0 for dt ≤ 0); computed once per controller.
[[nodiscard]] double FrictionRecoveryGain(const DriveAllocationParams& params, double dt) noexcept;

/// One step of a wheel's friction estimate (see the file comment): `slipping` from
/// BeyondSlipBand, the observer's restoring torque [N m], the wheel radius [m], the load estimate
/// [N] and FrictionRecoveryGain; returns the new estimate.
[[nodiscard]] double UpdateFrictionEstimate(const DriveAllocationParams& params, double estimate,
                                            bool slipping, double restoring_torque,
                                            double wheel_radius, double load,
                                            double recovery_gain) noexcept;

/// Problems of `params`, each "controller.drive.key: found …, expected …".
[[nodiscard]] std::vector<std::string> Validate(const DriveAllocationParams& params);

}  // namespace omnisteer::motion_control
