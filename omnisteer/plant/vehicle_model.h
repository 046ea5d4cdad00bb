#pragma once
/// @file
/// The full vehicle model that replaces the thesis's ADAMS/Car model (§3.1, §3.4, §4.3.6,
/// Tab. B.4): a rigid chassis in 3-D (6 DOF) carrying N wheels at fixed hard points (no
/// suspension, only the tyre's vertical compliance), each with a steering DOF and a spin DOF,
/// Magic Formula tyres with relaxation, hub motors through a gear, friction brakes, on a road.
///
/// Ports (one `Step` per plant period, default 1 ms):
///   input  — `VehicleInput`: per wheel steering torque [N m] (at the steering axis), motor
///            torque demand [N m] (motor side, before the gear), brake torque demand [N m];
///   state  — `VehicleState`: chassis pose and twist, per wheel steering angle and rate, spin
///            rate, transient tyre slips and bore-torque state;
///   output — `VehicleOutput`: everything the thesis plots, per step.
///
/// Frames: world W (z up); body B at the CoG (ISO 8855: x forward, y left, z up). A wheel's
/// steering angle δ is measured from body x about body z (CCW positive). Tyre forces follow
/// the ISO/TYDEX convention of omnisteer/plant/tyre/magic_formula.h and act at the contact
/// point.
///
/// Modelling choices (see docs/vehicle_model.md):
///  - the chassis mass and inertia are those of the whole vehicle, wheels included (Fig. 3.5);
///    the steering and spin inertias enter only their own DOF equations (the gyroscopic and
///    the J_s·ψ̈ couplings of the wheels are neglected); the chassis receives the tyre force,
///    the joint reactions (steering: Mz + bore torque − J_s·δ̈; spin: motor and brake reactions
///    and the part Re·Fx of the tyre force's moment that the spin DOF takes);
///  - the steering axis is vertical through the wheel centre (no caster, no scrub radius), so
///    the steering joint sees the tyre's aligning moment Mz and the bore torque;
///  - motor and brake reactions act on the chassis about the wheel's spin axis (hub motors);
///  - integration: semi-implicit (symplectic) Euler, the tyre relaxation exactly over dt,
///    brake and steering-joint friction as discrete-time Coulomb friction (no creep).
///
/// `Step` is `noexcept` and allocation-free. A non-finite state is not thrown: it is flagged
/// in `VehicleOutput::finite` and the caller ends the run.

#include <Eigen/Geometry>
#include <array>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "omnisteer/core/lane_types.h"
#include "omnisteer/core/units.h"
#include "omnisteer/geometry/pose.h"
#include "omnisteer/plant/road/road.h"
#include "omnisteer/plant/tyre/magic_formula.h"
#include "omnisteer/plant/tyre/magic_formula_params.h"
#include "omnisteer/plant/tyre/relaxation.h"

namespace omnisteer::plant {

/// Largest wheel count of the allocation-free model.
inline constexpr std::size_t kMaxVehicleWheels = 8;

/// Hub motor with gear: constant torque up to the base speed, then constant power up to the top
/// speed, zero beyond; symmetric for braking (regenerative) when `regenerative`.
struct MotorParams {
  double peak_torque = 20.0;       ///< motor-side peak torque [N m] (Tab. B.3: ±20 N m)
  double gear_ratio = 7.0;         ///< wheel speed = motor speed / gear_ratio (7:1 planetary)
  double gear_efficiency = 0.95;   ///< torque at the wheel = motor torque · ratio · efficiency
  double base_wheel_speed = 40.0;  ///< wheel rate where constant power begins [rad/s]
  double max_wheel_speed = 66.0;   ///< wheel rate at top speed [rad/s] (50 km/h / 0.21 m)
  bool regenerative = true;        ///< braking torque available from the motor
  double rotor_inertia = 0.0;      ///< motor rotor inertia [kg m^2]; reflected as ratio² · it
};

/// Per-wheel friction brake.
struct BrakeParams {
  double max_torque = 400.0;  ///< largest brake torque at the wheel [N m]
};

/// One wheel at a fixed hard point.
struct WheelParams {
  std::string name;                           ///< e.g. "fl"
  Vector2 position_B{0.0, 0.0};               ///< wheel centre x, y in B relative to the CoG [m]
  double steer_inertia = 3.2674;              ///< about the steering axis [kg m^2] (Tab. B.4)
  double spin_inertia = 1.3154;               ///< about the spin axis [kg m^2] (Tab. B.4)
  double steer_damping = 2.0;                 ///< viscous damping of the steering joint [N m s/rad]
  double steer_friction = 1.0;                ///< Coulomb friction of the steering joint [N m]
  double min_steer_angle = DegToRad(-135.0);  ///< steering stop [rad]
  double max_steer_angle = DegToRad(135.0);   ///< steering stop [rad]
  bool steer_locked = false;  ///< joint locked at its initial angle (pre-study rear axle)
  bool mirror_tyre = false;   ///< use the tyre mirrored (right-hand side of the vehicle)
};

/// Passes of kLaneWidth wheels that cover kMaxVehicleWheels.
inline constexpr std::size_t kWheelBatches = (kMaxVehicleWheels + kLaneWidth - 1) / kLaneWidth;

/// The per-wheel constants of kLaneWidth wheels, one per lane (lane k of batch b is wheel
/// kLaneWidth·b + k; lanes past the last wheel are inactive and hold harmless values). Aligned
/// to kLanesAlignment whatever the instruction set, so that its layout is the same in every
/// build (omnisteer/core/lane_types.h).
struct alignas(kLanesAlignment) WheelLanes {
  LaneMask active{};                 ///< the lane is a wheel
  Lanes x{}, y{};                    ///< wheel centre in B [m]
  Lanes mirror = {1.0, 1.0, 1.0, 1.0};  ///< −1: mirrored tyre
  Lanes steer_inertia = {1.0, 1.0, 1.0, 1.0}, inv_steer_inertia = {1.0, 1.0, 1.0, 1.0};
  Lanes steer_damping{}, steer_friction{};     ///< [N m s/rad], [N m]
  Lanes min_steer_angle{}, max_steer_angle{};  ///< [rad]
  LaneMask steer_free{};                       ///< joint not locked
  Lanes spin_inertia = {1.0, 1.0, 1.0, 1.0}, inv_spin_inertia = {1.0, 1.0, 1.0, 1.0};
};

/// Per-step constants a `VehicleModel` derives from its `VehicleParams` when it is made. See
/// docs/vehicle_model.md for each formula.
struct VehicleDerived {
  /// wheel-centre z in B [m] so that at rest on flat ground the CoG is at cog_height (static
  /// tyre deflection included)
  double wheel_centre_z_B = 0.0;
  Eigen::Matrix3d inertia_inverse_B = Eigen::Matrix3d::Zero();  ///< I⁻¹ [1/(kg m^2)]
  std::array<double, kMaxVehicleWheels> static_load{};          ///< Fz at rest on flat ground [N]
  std::array<double, kMaxVehicleWheels> static_deflection{};    ///< ρ at rest [m]
  std::array<double, kMaxVehicleWheels> spin_inertia{};         ///< J_w + ratio²·J_rotor [kg m^2]
  std::array<WheelLanes, kWheelBatches> wheel_lanes{};          ///< the wheels, per lane
  double static_pitch = 0.0;     ///< pitch at rest on flat ground [rad] (uneven static deflection)
  double static_roll = 0.0;      ///< roll at rest on flat ground [rad]
  double unloaded_radius = 0.0;  ///< R0 [m]
  double vertical_stiffness = 0.0;   ///< kz [N/m]
  double vertical_damping = 0.0;     ///< cz [N s/m]
  double contact_half_length = 0.0;  ///< a = √(2·R0·ρ_static) [m] (mean static deflection)
  double contact_half_width = 0.0;   ///< b = WIDTH/2 [m]
  double bore_radius = 0.0;          ///< r_bore = (2/3)·√(4ab/π) [m]: M_bore ≤ μ·Fz·r_bore
  double bore_stiffness = 0.0;       ///< k_bore [N m/rad]
  double bore_damping = 0.0;         ///< c_bore [N m s/rad]
  double bore_relaxation_length = 0.0;  ///< σ_bore = a [m] (brush model)
  double patch_damping_x = 0.0;         ///< c_x: carcass damping of the longitudinal patch [N s/m]
  double patch_damping_y = 0.0;         ///< c_y: carcass damping of the lateral patch [N s/m]
  double peak_friction_x = 0.0;         ///< PDX1·LMUX: limit of |Fx|/(μ·Fz) with patch damping
  double peak_friction_y = 0.0;         ///< PDY1·LMUY: limit of |Fy|/(μ·Fz) with patch damping
  /// R0·QSY1·LMY [m]: below VXLOW the part of the rolling resistance that the Magic Formula
  /// fades out acts as Coulomb friction of up to this·Fz·(1 − |Vx|/VXLOW) on the spin DOF
  double rolling_resistance_arm = 0.0;
  double low_speed = 1.0;                    ///< VXLOW [m/s]
  TyreModel tyre;                            ///< `VehicleParams::tyre`, compiled
  RelaxationConstants relaxation_constants;  ///< `relaxation` with tan(max_abs_alpha)
};

/// The vehicle's spec (SI), as a scenario file gives it: what a user sets. Checked by
/// `ValidateVehicleParams` and compiled into a `VehicleModel`, which is what the step takes.
struct VehicleParams {
  double mass = 296.09;        ///< total mass [kg] (Tab. B.4)
  double cog_height = 0.2536;  ///< CoG height above flat ground at rest [m] (Fig. 3.5)
  Eigen::Matrix3d inertia_B = Eigen::Matrix3d::Zero();  ///< about the CoG in B [kg m^2]
  std::vector<WheelParams> wheels;
  MagicFormulaParams tyre;  ///< the same tyre on every wheel
  RelaxationParams relaxation;
  MotorParams motor;
  BrakeParams brake;
  double gravity = 9.80665;    ///< [m/s^2]
  double air_drag_area = 0.0;  ///< c_w·A [m^2] (0: no aerodynamic drag)
  double air_density = 1.2;    ///< [kg/m^3]
  int contact_samples = 5;     ///< road samples averaged over the contact length
  /// damping ratio of the contact-patch (carcass) springs Kx/σκ against the reflected wheel
  /// inertia J/Re² and Kyα/σα against the static corner mass; sets c_x, c_y [-]
  double patch_damping_ratio = 0.5;
  /// torsional stiffness of the contact patch [N m/rad]; 0: brush model |Kyα(Fz0)|·a/3
  double bore_stiffness = 0.0;
  double bore_damping_ratio = 0.5;  ///< of the patch twist spring against J_s [-]
};

/// The compiled vehicle: its spec and the per-step constants derived from it, made once and
/// immutable afterwards (a changed field is a new model, so nothing can go stale). Every step
/// takes one.
class VehicleModel {
 public:
  /// No vehicle (no wheels): a step refuses it (`VehicleOutput::finite` false). For a holder
  /// that is assigned its model later.
  VehicleModel() = default;
  /// Validates `params` (throws `InputError` with every problem of ValidateVehicleParams) and
  /// derives the constants: the static loads from the rigid-plane statics
  /// Fz_i = kz·(a + b·x_i + c·y_i) with ΣFz = m·g, ΣFz·x = ΣFz·y = 0, the wheel-centre height
  /// so that the CoG sits at cog_height at rest, I⁻¹, the tyre's constants, patch and bore
  /// constants.
  explicit VehicleModel(VehicleParams params);

  [[nodiscard]] const VehicleParams& params() const noexcept { return params_; }
  [[nodiscard]] const VehicleDerived& derived() const noexcept { return derived_; }
  /// Wheels of the model (0 for no vehicle).
  [[nodiscard]] std::size_t wheel_count() const noexcept { return params_.wheels.size(); }

 private:
  VehicleParams params_;
  VehicleDerived derived_;
};

/// The thesis robot (Tab. B.4, Fig. 3.5 in ISO axes: Ixx 134.0, Iyy 308.9, Izz 302.7,
/// Ixz 37.6 kg m^2 — sign translated from the thesis frame and written down in docs) with the
/// given tyre: the spec, for a caller that changes fields before making a model of it.
[[nodiscard]] VehicleParams ThesisRobotParams(const MagicFormulaParams& tyre);

/// The model of the thesis robot, `VehicleModel(ThesisRobotParams(tyre))`.
[[nodiscard]] VehicleModel ThesisRobotModel(const MagicFormulaParams& tyre);

/// Which checks ValidateVehicleParams makes: all, or those that do not need the tyre (for a
/// vehicle whose tyre data could not be read: the tyre's data and the statics, which stand on
/// its vertical stiffness, are left out).
enum class VehicleChecks { kAll, kWithoutTyre };

/// Problems ("key: found …, expected …" with scenario-file key names such as
/// `vehicle.mass`, `vehicle.wheels[2].x`): non-positive mass, an inertia tensor that is not
/// symmetric positive definite or violates the triangle inequality, wheels not around the CoG
/// (CoG not strictly inside the convex hull of the wheel centres), fewer than 3 or more than
/// kMaxVehicleWheels wheels (a rigid chassis without suspension needs 3 to stand), coincident
/// wheels, non-positive inertias, negative damping, …
[[nodiscard]] std::vector<std::string> ValidateVehicleParams(
    const VehicleParams& params, VehicleChecks checks = VehicleChecks::kAll);

/// Per-wheel state.
struct WheelState {
  double steer_angle = 0.0;  ///< δ [rad]
  double steer_rate = 0.0;   ///< δ̇ [rad/s]
  double spin_rate = 0.0;    ///< Ω [rad/s], positive rolls forward along the wheel heading
  RelaxationState slip;      ///< transient κ', tan α'
  double bore_angle = 0.0;   ///< torsional deflection of the contact patch [rad] (bore torque)
  double road_height = 0.0;  ///< enveloped road height under the wheel at the last step [m]
                             ///< (its change over a step gives the road's vertical rate)
};

/// What the steps had to correct in their inputs, counted as MuJoCo counts `mjData.warning`:
/// each counter is a number of wheel-steps (one wheel in one step) since the state was made, so
/// a run's summary can say that its results stand on inputs outside what the model covers.
struct VehicleWarnings {
  /// a tyre input at or beyond the .tir file's range, taken at the range's end (a loaded wheel
  /// only): the transient slip κ' or α' held at its bound by the relaxation (KPUMIN/KPUMAX,
  /// ALPMIN/ALPMAX), Fz above FZMAX, γ outside CAMMIN…CAMMAX
  long long tyre_input_clamped = 0;
  /// a non-finite steering, motor or brake torque of the input, applied as 0
  long long non_finite_input_zeroed = 0;
  /// a wheel off the ground (Fz = 0)
  long long wheel_lifted = 0;
};

/// Full state. Positions in W, velocities in B.
struct VehicleState {
  Eigen::Vector3d position_W = Eigen::Vector3d::Zero();  ///< CoG [m]
  /// Aligned to 32 bytes whatever the instruction set: Eigen aligns a quaternion to 32 with
  /// AVX and to 16 without, which would give this struct another alignment in a user's build
  /// than in the library's.
  alignas(32) Eigen::Quaterniond orientation_WB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d velocity_B = Eigen::Vector3d::Zero();          ///< CoG velocity in B [m/s]
  Eigen::Vector3d angular_velocity_B = Eigen::Vector3d::Zero();  ///< in B [rad/s]
  std::array<WheelState, kMaxVehicleWheels> wheels{};
  double time = 0.0;  ///< [s]
  VehicleWarnings warnings;  ///< counted by every step (they do not change the motion)
};

/// A state at rest on the road at (x, y) with yaw `yaw`, wheels at `steer_angles` (empty:
/// all 0), settled vertically (static deflection), moving at `speed` [m/s] along the body x-axis
/// with wheel spin rates matching it (free rolling).
[[nodiscard]] VehicleState InitialState(const VehicleModel& model, const Road& road,
                                        const Pose2& pose, double speed,
                                        std::span<const double> steer_angles = {});

/// Inputs held over one step, per wheel (entries beyond the wheel count are ignored).
struct VehicleInput {
  std::array<double, kMaxVehicleWheels> steer_torque{};  ///< at the steering axis [N m]
  std::array<double, kMaxVehicleWheels> motor_torque{};  ///< motor side demand [N m], limited
  std::array<double, kMaxVehicleWheels> brake_torque{};  ///< demand ≥ 0 [N m], limited
  /// the friction coefficient at a wheel's patch instead of the road's (a fault injected by
  /// the simulation, sim/faults.h mu_drop); NaN (the default): the road's
  std::array<double, kMaxVehicleWheels> friction_override = NoFrictionOverride();
  /// a steering joint held where it stands, as if locked (a seized joint: a fault injected by
  /// the simulation, sim/faults.h steering_blocked); false (the default): as the model has it
  std::array<bool, kMaxVehicleWheels> steer_held{};

  [[nodiscard]] static constexpr std::array<double, kMaxVehicleWheels> NoFrictionOverride() {
    std::array<double, kMaxVehicleWheels> a{};
    for (double& x : a) x = std::numeric_limits<double>::quiet_NaN();
    return a;
  }
};

/// Per-wheel outputs of one step.
struct WheelOutput {
  double steer_angle = 0.0;       ///< δ [rad]
  double steer_rate = 0.0;        ///< [rad/s]
  double spin_rate = 0.0;         ///< Ω [rad/s]
  double fz = 0.0;                ///< vertical load [N] (0 when lifted)
  double fx = 0.0;                ///< longitudinal tyre force [N]
  double fy = 0.0;                ///< lateral tyre force [N]
  double mz = 0.0;                ///< aligning moment [N m]
  double bore_torque = 0.0;       ///< bore (patch twist) torque on the steering joint [N m]
  double slip_ratio = 0.0;        ///< κ' (transient) [-]
  double slip_angle = 0.0;        ///< α' (transient) [rad]
  double camber = 0.0;            ///< γ [rad]
  double motor_torque = 0.0;      ///< applied motor-side torque after limits [N m]
  double drive_torque = 0.0;      ///< applied torque at the wheel [N m]
  double brake_torque = 0.0;      ///< applied brake torque at the wheel (signed, opposing Ω) [N m]
  double steer_torque = 0.0;      ///< applied steering torque [N m]
  double effective_radius = 0.0;  ///< Re [m]
  double mu = 0.0;                ///< road friction at the patch (0: no wheel)
  double contact_x = 0.0, contact_y = 0.0;  ///< contact point in W [m]
  bool in_contact = false;
  bool motor_saturated = false;
};

/// Everything one step produces.
struct VehicleOutput {
  Pose2 pose;                      ///< planar pose of the CoG (x, y, yaw) in W
  double z = 0.0;                  ///< CoG height [m]
  double roll = 0.0, pitch = 0.0;  ///< [rad] (ZYX Euler angles of orientation_WB)
  Twist2 twist_B;                  ///< planar velocity of the CoG in B (vx, vy, yaw rate)
  Eigen::Vector3d acceleration_B = Eigen::Vector3d::Zero();  ///< CoG acceleration in B [m/s^2]
  double speed = 0.0;                                        ///< |planar CoG velocity| [m/s]
  std::array<WheelOutput, kMaxVehicleWheels> wheels{};
  int wheel_count = 0;
  int wheels_lifted = 0;          ///< wheels with Fz = 0
  double kinetic_energy = 0.0;    ///< chassis + wheel spin + wheel steer [J]
  double potential_energy = 0.0;  ///< m·g·z + Σ ½·kz·ρ² (tyre springs) [J]
  double dissipated_power = 0.0;  ///< tyre slip + rolling resistance + damping + brakes [W]
  double drive_power = 0.0;       ///< Σ drive torque · Ω + Σ steer torque · δ̇ [W]
  bool finite = true;             ///< false: the state became non-finite (the run must end)
};

/// Whether a step computes the energy terms of `VehicleOutput` (kinetic and potential energy,
/// dissipated and drive power: the energy balance of the tests and of a user's own checks).
/// A loop that reads none of them skips them (they are then 0); the motion is the same to
/// the bit either way.
enum class Energies { kComputed, kSkipped };

/// Advances the vehicle by `dt` [s].
VehicleOutput Step(const VehicleModel& model, const Road& road, const VehicleInput& input,
                   double dt, VehicleState* state) noexcept;

/// The same step writing into `out`, for a loop that keeps one output: every vehicle field and
/// every field of the first `wheel_count` wheels is overwritten (the entries beyond are left
/// as they are; a refused step, with no vehicle or dt not > 0, sets only `wheel_count`,
/// `wheels_lifted` and `finite` = false). Bit-identical to the form above.
void Step(const VehicleModel& model, const Road& road, const VehicleInput& input, double dt,
          VehicleState* state, VehicleOutput* out,
          Energies energies = Energies::kComputed) noexcept;

/// The output of `state` itself, as the row of a time series at its instant (t = 0 of a run):
/// the chassis pose, height, roll, pitch, twist and speed and every wheel's steering angle,
/// steering rate and spin rate are those of `state`; the loads, tyre forces and moments, slips,
/// applied torques, contact points and the CoG acceleration are those the step from `state`
/// with `input` computes (its forces act at the instant of `state`; the relaxed slips are the
/// step's). `state` is not changed; a copy of it is stepped. `dt` as for `Step`.
[[nodiscard]] VehicleOutput OutputAtState(const VehicleModel& model, const Road& road,
                                          const VehicleInput& input, double dt,
                                          const VehicleState& state) noexcept;

/// Effective rolling radius at tyre deflection `deflection` [m] (PAC2002 with BREFF, DREFF,
/// FREFF: Re = R0 − (Fz0/Cz)·(DREFF·atan(BREFF·ρd) + FREFF·ρd), ρd = ρ·Cz/Fz0; without them
/// Re = R0 − ρ/3).
[[nodiscard]] double EffectiveRollingRadius(const VehicleParams& params,
                                            double deflection) noexcept;
/// Whether `EffectiveRollingRadius` takes an atan (the file has BREFF, DREFF or FREFF).
[[nodiscard]] inline bool EffectiveRollingRadiusHasAtan(const VehicleParams& params) noexcept {
  const TyreVerticalParams& v = params.tyre.vertical;
  return v.breff != 0.0 || v.dreff != 0.0 || v.freff != 0.0;
}
/// Largest motor-side torque the motor can give at wheel rate `wheel_rate` [rad/s] (≥ 0).
[[nodiscard]] double MotorTorqueLimit(const MotorParams& motor, double wheel_rate) noexcept;
}  // namespace omnisteer::plant
