#pragma once
/// @file
/// Wheel-speed control of one driven wheel: PI with back-calculation anti-windup and
/// restoring-torque feed-forward (§4.3.5.3, eq. 4.42–4.45, Fig. 4.26–4.27, Tab. B.3).
///
/// Ports: input  — target wheel speed ω_t (from the IK, eq. 4.37), measured wheel speed ω and the
///                 restoring torque M̂_r (from the wheel observer, wheel_observer.h);
///        output — drive torque M at the wheel [N m] (saturated), M_res, the error and the flags;
///        state  — the integral part u_i [rad/s²] and two persistence timers;
///        params — WheelSpeedControllerParams; period — the controller period dt (T_csim).
///
/// Maths. The wheel about its spin axis is J·ω̇ = M − M_r (eq. 4.42). With
///   e = ω_t − ω                                        (eq. 4.43)
///   M_res = J·(P_motion·e + u_i)                        (eq. 4.44)
///   M = sat(M_res + M̂_r),  sat to gear_ratio·[motor_min_torque, motor_max_torque]
/// (±20 N m at the motor, 7:1 gear → ±140 N m at the wheel). The integral part carries the
/// back-calculation term of Horn (2015) (eq. 4.45):
///   u̇_i = I_motion·e + a_w_motion·ΔM,   ΔM = M − (M_res + M̂_r)  [N m],
/// ΔM = 0 unless the limit acts. Eq. 4.45 prints a_w·ΔM next to the integral; it is taken inside
/// it here, as in Horn's scheme and Fig. 4.27, because added outside it would not stop the
/// integral from winding up. While saturated with a constant error e the integral tends to
///   u_i* = (I_motion·e + a_w·(M_lim − M̂_r − J·P_motion·e)) / (a_w·J)
/// with the rate a_w·J [1/s]; with the thesis's a_w = 0.05 that is 1/15 s⁻¹ for J = 1.3154, so the
/// back-calculation bounds the integral but acts slowly (see docs and the tests).
///
/// Discretisation: torque held over the period (zero-order hold); u_i by forward Euler,
/// u_i ← u_i + dt·(I·e + a_w·ΔM), formed after the torque of this step; stable for
/// dt·a_w·J < 2 (a contraction for dt·a_w·J ≤ 1; 3.3e-4 with the defaults).
///
/// Flags (§4.3.5.3): |e| > max_speed_error and the torque limit, each also as a warning once it
/// has persisted for warning_delay. A warning, not a stop: the robot may simply be asked for an
/// acceleration it cannot deliver.
///
/// Scenario keys (prefix `controller.wheel`): inertia_kgm2, P_motion, I_motion, a_w_motion,
/// motor_max_torque_nm, motor_min_torque_nm, gear_ratio, max_speed_error_rad_s, warning_delay_s.

#include <string>
#include <string_view>
#include <vector>

namespace omnisteer {

/// Parameters of the wheel-speed controller; defaults from Tab. B.3 and B.4 where they exist.
struct WheelSpeedControllerParams {
  double inertia = 1.3154;          ///< J_ω about the spin axis [kg m²] (Tab. B.4)
  double P_motion = 2.0;            ///< proportional gain [1/s] (Tab. B.3)
  double I_motion = 0.5;            ///< integral gain [1/s²] (Tab. B.3)
  double a_w_motion = 0.05;         ///< back-calculation gain [1/(N m s)·rad/s²] (Tab. B.3)
  double motor_max_torque = 20.0;   ///< max_powertrain_torque at the motor [N m] (Tab. B.3)
  double motor_min_torque = -20.0;  ///< min_powertrain_torque at the motor [N m] (Tab. B.3,
                                    ///< printed without its sign)
  double gear_ratio = 7.0;          ///< planetary gear, wheel torque = ratio·motor torque (§3.1)
  /// Speed error above which the flag is raised [rad/s]. Not in Tab. B.3: the 5 m/s of
  /// max_velocity_deviation_error (Tab. B.1) at the 0.215 m wheel radius.
  double max_speed_error = 5.0 / 0.215;
  /// How long a flag must hold before it becomes a warning [s]; not in the thesis (0 = at once).
  double warning_delay = 0.2;
};

/// Inputs of one controller step.
struct WheelSpeedControllerInput {
  double target_speed = 0.0;      ///< ω_t, wheel speed target [rad/s], positive rolls forward
  double speed = 0.0;             ///< ω, measured wheel speed [rad/s]
  double restoring_torque = 0.0;  ///< M̂_r, observer estimate [N m], positive resists rolling
};

/// State of the controller.
struct WheelSpeedControllerState {
  double integral = 0.0;          ///< u_i, integral part of the PI [rad/s²] (eq. 4.45)
  double speed_error_time = 0.0;  ///< how long |e| > max_speed_error has held [s]
  double saturation_time = 0.0;   ///< how long the torque limit has held [s]
};

/// Outputs of one controller step.
struct WheelSpeedControllerOutput {
  double torque = 0.0;                ///< M, drive torque at the wheel, within the limits [N m]
  double unsaturated_torque = 0.0;    ///< M_res + M̂_r before the limit [N m]
  double resultant_torque = 0.0;      ///< M_res = J·(P·e + u_i) (eq. 4.44) [N m]
  double speed_error = 0.0;           ///< e = ω_t − ω [rad/s] (eq. 4.43)
  bool saturated = false;             ///< the limit acted this step
  bool speed_error_exceeded = false;  ///< |e| > max_speed_error this step
  bool saturation_warning = false;    ///< saturated for at least warning_delay
  bool speed_error_warning = false;   ///< |e| > max_speed_error for at least warning_delay
};

/// One step of the wheel-speed controller over the period dt [s] (dt ≤ 0 forms the torque and
/// leaves the state unchanged). noexcept, allocation-free.
[[nodiscard]] WheelSpeedControllerOutput Step(const WheelSpeedControllerParams& params,
                                              const WheelSpeedControllerInput& input, double dt,
                                              WheelSpeedControllerState* state) noexcept;

/// Problems of `params`, each "key: found …, expected …" with the keys listed above under
/// `prefix` (default `controller.wheel`). Rejects non-finite values, inertia, P_motion,
/// I_motion, motor_max_torque, gear_ratio or max_speed_error ≤ 0, motor_min_torque ≥ 0,
/// a_w_motion or warning_delay < 0.
[[nodiscard]] std::vector<std::string> Validate(const WheelSpeedControllerParams& params,
                                                std::string_view prefix = "controller.wheel");

}  // namespace omnisteer
