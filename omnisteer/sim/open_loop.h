#pragma once
/// @file
/// Open-loop inputs for the design studies of §3.2: what the thesis's ADAMS/Car pre-study did
/// with its built-in drivers (full throttle, "hold 50 km/h", a fixed or sinusoidal steering
/// angle on an Ackermann front axle with the rear wheels fixed), as a rig that turns time
/// profiles into the plant's torques.
///
/// Block `OpenLoopRig` (one `StepOpenLoop` per plant period):
///   params — `OpenLoopParams` (built by `MakeOpenLoopParams` from an `OpenLoopSpec` and the
///            vehicle), immutable;
///   input  — the time t [s] and the measured wheel states (steering angle and rate, spin rate)
///            of `plant::VehicleState`;
///   state  — `OpenLoopState`: the integrators of the wheel-speed servos;
///   output — `OpenLoopOutput`: the `plant::VehicleInput` to apply over the next step, and per
///            wheel the steering target, the unsaturated steering torque demand, the wheel-rate
///            target and saturation flags.
///
/// Drive, per wheel, one of
///  - `kTorque`: motor-side torque [N m] as a profile of time (the plant applies its
///    torque–speed limit, so a constant peak torque is "full acceleration to top speed");
///  - `kSpeedServo`: PI on the wheel rate towards Ω*, v* a target vehicle speed profile and
///    Re the effective rolling radius at the mean static tyre deflection
///    (`plant::EffectiveRollingRadius`, MF 5.2 with BREFF, DREFF, FREFF). With
///    `kinematic_targets` (default) each wheel's target is its free-rolling rate when the CoG
///    moves at v* along its measured path:
///      Ω*_i = v*·(v_i·e_i)/(|v|·Re),  v_i = v + ω × r_i (measured body velocity and yaw rate),
///    e_i the wheel's heading (below 0.5 m/s, or without kinematic targets: Ω* = v*/Re). Equal
///    targets on all wheels (`kinematic_targets: false`) act like locked axles in a curve:
///    the inner wheels drive, the outer brake, and the yaw moment of that scrub resists the
///    turn. The law:
///      T_wheel = kp·(Ω* − Ω) + ki·∫(Ω* − Ω)dt,  motor torque = T_wheel/(gear_ratio·η),
///    limited to ±MotorTorqueLimit (negative only with a regenerative motor) with conditional
///    integration as anti-windup (the integrator stops while the output saturates in the
///    direction of the error).
///    Defaults kp = 100 N m/(rad/s), ki = 500 N m/rad at the wheel: with the wheel's spin inertia
///    and a quarter of the vehicle's mass reflected through Re (≈ 4.6 kg m² for the thesis
///    robot) the loop has a time constant of ≈ 50 ms and removes a constant load torque in a
///    few tenths of a second.
///
/// Steering, by layout:
///  - `kPerWheel`: one angle profile per wheel; `kAllWheels`: one profile for every wheel (robot
///    mode, crab motion);
///  - `kFrontAckermann`: the pre-study vehicle: one steering angle δ(t), the front wheels
///    (x > 0 in B) at the Ackermann angles about a centre on the rear-axle line,
///      tan δ_i = L_i·tan δ/(L − y_i·tan δ),  L_i = x_i − x_rear,  L = x_front − x_rear,
///    (x_front, x_rear the mean x of the front and rear wheels), the rear wheels locked straight
///    (`WheelParams::steer_locked`, set by `ApplySteerLayout`);
///  - `kNone`: no steering torque (the wheels caster freely).
/// Each steered wheel follows its target through a position servo, PD with feed-forward:
///      M = J·δ̈* + d·δ̇* + kp·(δ* − δ) + kd·(δ̇* − δ̇),  |M| ≤ max_torque (60 N m, Tab. B.3),
/// J the wheel's steering inertia and d its joint damping; kp = J·ωn², kd = 2·ζ·ωn·J with
/// the bandwidth ωn = 2π·8 Hz and ζ = 1 by default (kp ≈ 8.3e3 N m/rad, kd ≈ 330 N m s/rad
/// for J = 3.2674 kg m²), well inside the stability bound of a 1 ms step (ωn·dt = 0.05). The
/// steering targets' rates and accelerations are analytic (chain rule through the Ackermann
/// map: dδ_i/dδ = L_i·L/(N² + D²) with N = L_i·sin δ, D = L·cos δ − y_i·sin δ).
///
/// Brakes: per wheel a brake torque demand [N m] at the wheel (≥ 0) as a profile of time.
///
/// Profiles of time (`ProfileSpec`): constant; step from `value` to `final_value` at
/// `start_time`; ramp from `value` at `start_time` to `final_value` at
/// `start_time + duration`; sine `value + amplitude·sin(2π·(t − start_time)/period)` from
/// `start_time` (`value` before).
///
/// `StepOpenLoop` is `noexcept` and allocation-free.

#include <array>
#include <string>
#include <vector>

#include "omnisteer/plant/vehicle_model.h"

namespace omnisteer::sim {

using plant::kMaxVehicleWheels;

/// A scalar signal of time.
struct ProfileSpec {
  enum class Kind { kConstant, kStep, kRamp, kSine };
  Kind kind = Kind::kConstant;
  double value = 0.0;        ///< constant value; value before the step/ramp; sine offset
  double final_value = 0.0;  ///< value after the step / at the end of the ramp
  double start_time = 0.0;   ///< [s] step time, ramp start, sine start
  double duration = 0.0;     ///< ramp duration [s] (0: a step)
  double amplitude = 0.0;    ///< sine amplitude
  double period = 1.0;       ///< sine period [s] (> 0)
};

/// A profile's value and its first two time derivatives at one instant.
struct ProfileSample {
  double value = 0.0;
  double rate = 0.0;          ///< d/dt [1/s]
  double acceleration = 0.0;  ///< d²/dt² [1/s²]
};

/// The profile at time `t` [s] (rates are those of the piecewise-smooth curve; 0 at kinks).
[[nodiscard]] ProfileSample EvaluateProfile(const ProfileSpec& profile, double t) noexcept;

/// How a wheel is driven.
enum class DriveMode { kNone, kTorque, kSpeedServo };

/// Gains of the wheel-speed servo, at the wheel.
struct WheelSpeedServoGains {
  double kp = 100.0;              ///< [N m/(rad/s)]
  double ki = 500.0;              ///< [N m/rad]
  bool kinematic_targets = true;  ///< per-wheel free-rolling targets (see the file comment)
};

/// Drive of one wheel.
struct DriveSpec {
  DriveMode mode = DriveMode::kNone;
  ProfileSpec motor_torque;  ///< kTorque: motor-side torque demand [N m]
  ProfileSpec speed;         ///< kSpeedServo: target vehicle speed [m/s]
  WheelSpeedServoGains gains;
};

/// Steering layouts (see the file comment).
enum class SteerLayout { kNone, kPerWheel, kAllWheels, kFrontAckermann };

/// Steering position servo (see the file comment for the law).
struct SteerServoSpec {
  double bandwidth_hz = 8.0;   ///< ωn/2π [Hz] (> 0)
  double damping_ratio = 1.0;  ///< ζ (> 0)
  double max_torque = 60.0;    ///< torque limit [N m] (Tab. B.3)
};

/// Steering of the vehicle.
struct SteerSpec {
  SteerLayout layout = SteerLayout::kNone;
  ProfileSpec angle;                      ///< kAllWheels, kFrontAckermann: δ(t) [rad]
  std::vector<ProfileSpec> wheel_angles;  ///< kPerWheel: one per wheel [rad]
  SteerServoSpec servo;
};

/// Everything the rig is told, per wheel where it applies (vectors sized to the wheel count).
struct OpenLoopSpec {
  std::vector<DriveSpec> drive;  ///< one per wheel (missing entries: not driven)
  SteerSpec steer;
  std::vector<ProfileSpec> brake;  ///< brake torque at the wheel [N m], one per wheel
};

/// Per-wheel constants of the rig.
struct OpenLoopWheelParams {
  DriveSpec drive;
  ProfileSpec brake;
  bool has_brake = false;
  bool steered = false;        ///< a target is followed (false: no steering torque)
  ProfileSpec angle;           ///< kPerWheel target [rad]
  double ackermann_arm = 0.0;  ///< L_i = x_i − x_rear [m] (kFrontAckermann)
  double lateral = 0.0;        ///< y_i [m] (kFrontAckermann)
  /// kFrontAckermann with a constant δ: the map at that δ, computed once (angle [rad], its
  /// first and second derivatives by δ)
  bool ackermann_fixed = false;
  double ackermann_angle = 0.0, ackermann_d1 = 0.0, ackermann_d2 = 0.0;
  double x = 0.0;              ///< wheel centre x in B [m] (kinematic speed targets)
  double steer_kp = 0.0;       ///< [N m/rad]
  double steer_kd = 0.0;       ///< [N m s/rad]
  double steer_inertia = 0.0;  ///< J [kg m²] (feed-forward)
  double steer_damping = 0.0;  ///< d [N m s/rad] (feed-forward)
};

/// Immutable rig parameters.
struct OpenLoopParams {
  SteerLayout layout = SteerLayout::kNone;
  ProfileSpec angle;       ///< δ(t) of kAllWheels / kFrontAckermann [rad]
  double wheelbase = 0.0;  ///< L [m] (kFrontAckermann)
  double max_steer_torque = 60.0;
  double rolling_radius = 0.2;  ///< Re at the static load [m] (wheel-speed servo)
  plant::MotorParams motor;
  int wheel_count = 0;
  std::array<OpenLoopWheelParams, kMaxVehicleWheels> wheels{};
};

/// Problems of a spec for this vehicle ("inputs.…: …"); empty when valid.
[[nodiscard]] std::vector<std::string> ValidateOpenLoopSpec(const OpenLoopSpec& spec,
                                                            const plant::VehicleParams& vehicle);

/// Locks the steering of the rear wheels (x ≤ 0) for kFrontAckermann; other layouts unchanged.
void ApplySteerLayout(const OpenLoopSpec& spec, plant::VehicleParams* vehicle);

/// Builds the rig; throws InputError with the problems of ValidateOpenLoopSpec.
[[nodiscard]] OpenLoopParams MakeOpenLoopParams(const OpenLoopSpec& spec,
                                                const plant::VehicleModel& vehicle);

/// The effective rolling radius at the mean static tyre deflection [m].
[[nodiscard]] double StaticRollingRadius(const plant::VehicleModel& vehicle) noexcept;

/// The steering angle targets at time `t` (wheels beyond the count: 0); `rates` and
/// `accelerations` may be null.
void SteerTargets(const OpenLoopParams& params, double t, double* angles, double* rates,
                  double* accelerations) noexcept;

/// The rig's state.
struct OpenLoopState {
  std::array<double, kMaxVehicleWheels> speed_integral{};  ///< ∫(Ω* − Ω)dt [rad]
};

/// Per-wheel outputs of one rig step.
struct OpenLoopWheelOutput {
  double steer_target = 0.0;         ///< δ* [rad]
  double steer_torque_demand = 0.0;  ///< servo torque before the limit [N m]
  bool steer_saturated = false;
  double wheel_rate_target = 0.0;  ///< Ω* of the speed servo [rad/s] (0 when not used)
  bool drive_saturated = false;    ///< the speed servo hit the motor limit
};

/// Outputs of one rig step.
struct OpenLoopOutput {
  plant::VehicleInput input;
  std::array<OpenLoopWheelOutput, kMaxVehicleWheels> wheels{};
};

/// The inputs for the step that starts at time `t` from the measured state `vehicle_state`.
OpenLoopOutput StepOpenLoop(const OpenLoopParams& params, double t,
                            const plant::VehicleState& vehicle_state, double dt,
                            OpenLoopState* state) noexcept;

/// The same step writing into `output` (every field overwritten), for a loop that keeps one
/// output. Bit-identical to the form above.
void StepOpenLoop(const OpenLoopParams& params, double t, const plant::VehicleState& vehicle_state,
                  double dt, OpenLoopState* state, OpenLoopOutput* output) noexcept;

}  // namespace omnisteer::sim
