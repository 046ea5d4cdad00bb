#pragma once
/// @file
/// The complete controller of Fig. 4.1: reference trajectory → twist (§4.3.3–4.3.4) → inverse
/// kinematics with PT1 steering targets (§4.3.5.1) → per wheel steering observer + super-twisting
/// steering controller (§4.3.5.2) and wheel observer + PI speed controller (§4.3.5.3) → four
/// steering torques and four drive torques, with the thesis's error outputs as monitors.
///
/// Ports (ROS-shaped, so that the same code runs on a robot; nothing here includes plant/):
///   input   RobotMeasurement: time, pose (x, y, yaw) and planar CoG velocity in W, per wheel the
///           steering angle and the wheel speed — only what a robot measures
///   output  MotionControllerOutput: WheelCommands {steer_torque[], drive_torque[], motor_torque[],
///           brake_torque[]} and the diagnostics the thesis plots
///   state   MotionControllerState: every block's state, the previous commands, the monitor log
///   params  MotionControllerParams (the blocks' defaults; PresetControllerParams gives the
///           default and the thesis presets); the reference table by reference
///   period  params.period (T_csim = 5 ms, Tab. B.3); the caller holds the commands (ZOH)
///
/// Per step, per wheel i:
///   twist_B = TwistStep(measurement)                               (§4.3.4)
///   δ_ik,i, ω_ik,i = InverseKinematics(twist_B, δ_ik,prev)          (eq. 4.36–4.37, hold, short
///   way) δ_t,i = PT1(δ_ik,i; T_steering_angle),  δ̇_t,i = (δ_ik,i − δ_t,i)/T   (§4.3.5.1) [δ̂, δ̂̇,
///   M̂_r] = SteeringObserver(δ_i, M_prev,i)                (eq. B.21–B.33) M_δ,i =
///   SuperTwisting(δ_t, δ̇_t, δ, δ̂̇, M̂_r [+ J·p·ė])           (eq. 4.39–4.41, see below) [ω̂, M̂_rω] =
///   WheelObserver(ω_i, M_ω,prev,i)                    (eq. B.34–B.45) M_ω,i = PI(ω_ik,i, ω_i,
///   M̂_rω)                                  (eq. 4.43–4.45)
///
/// Drive allocation (controller.drive, drive_allocation.h; default `load`): the wheel-speed PI
/// loops' demand is split among the wheels by load and friction along the motion asked, each
/// wheel's own loop only limits its slip; `per_wheel` runs the thesis's four independent loops.
///
/// Steering law (controller.steering_law): `thesis` is eq. 4.41 as printed,
///   M = sat(J·(λ·s(σ)·√|σ| + z) + M̂_r);
/// `equivalent_control` (default) adds the equivalent-control term of σ̇ = p·ė + ë,
///   M = sat(J·(p·ė + λ·s(σ)·√|σ| + z) + M̂_r),
/// so that the super-twisting terms only have to reject the observer's error. The term enters
/// through the feed-forward input of the steering controller, so its anti-windup sees it.
/// docs/closed_loop.md gives the evidence for the default.
///
/// Monitors (§4.3.5.3, the thesis's error outputs). Faults: speed deviation (eq. 4.21 bound),
/// body-angle error (max_phi_error), steering-angle error (30°), steering-torque saturation
/// (held for monitors.steering_saturation_time), steering range (a target outside the stops or
/// unreachable), a non-finite measurement or command. Warnings: drive-torque saturation and
/// wheel-speed error (held for controller.wheel.warning_delay_s). Each rising edge of a monitor
/// (per wheel) is written to a fixed-capacity log with time, monitor, wheel and value.
///
/// Monitors of faults the thesis does not watch for (docs/closed_loop.md, "Fault injection"),
/// faults all, judged on the measurement alone: pose timeout (the pose's stamp has not moved on
/// for monitors.pose_timeout), steering response (the steering angle identical, bit for bit, for
/// monitors.steering_response_time while the target is more than steering_response_error away
/// and the last command above steering_response_torque: a blocked joint or a frozen sensor),
/// stale wheel speed (identical for monitors.wheel_speed_stale_time while |Ω| >
/// stale_wheel_speed), steering and drive torque loss (a motor reports, as its JointState
/// effort, less than torque_loss_fraction of the torque commanded over the last period, for
/// torque_loss_time). A measurement without a pose stamp or without motor efforts (NaN) is not
/// judged by the monitors that need them.
///
/// Re-orientation after an IK flip: where the short-way rule or a steering stop makes the IK
/// target jump by more than 90° in one step (a wheel reverses its drive direction, e.g. at the
/// stops of a body that turns all the way round, §4.4.5.2), the wheel has to slew through up to
/// 180° — at the 60 N m limit that takes about 0.8 s for the thesis's wheel. That is a
/// commanded manoeuvre, not a fault: while it lasts (until the filtered angle error is back
/// under half its bound, at most monitors.max_reorientation_time), the steering-angle-error and
/// steering-saturation monitors (and the wheel-speed-error warning) of that wheel are held, and its
/// speed target is scaled by max(cos e, 0) so a wheel that points the wrong way does not drive;
/// with the load allocation the wheel rolls freely (no drive torque). A wheel that does not get
/// there in time faults as before.
///
/// Staggered early flips (flips.staggered, off by default): a body that keeps turning against its
/// path (§4.4.5.2) drives every wheel towards the same steering stop at nearly the same time, and
/// four wheels slewing through 180° at once leave nothing to hold the path or the body angle. So
/// a wheel whose IK angle has passed its own threshold |δ| ≥ θ_i on the way to a stop flips early
/// (δ ∓ π, drive reversed) — if the flipped angle lies within the stops and no other wheel is
/// re-orienting. The thresholds are spread evenly from flips.first_angle (wheel 0) to
/// flips.last_angle (the last wheel); both lie above 90°, so a flipped wheel sits 2θ_i − 180°
/// inside the other threshold and does not flip back (hysteresis). A wheel that reaches its stop
/// while another re-orients still flips at the stop, as without the option. With
/// flips.diagonal_pairs (the default) a wheel flips together with the wheel opposite it through
/// the CoG: the two slide across their path at the same time, and the yaw moments of their
/// sliding forces (r × F and (−r) × F) cancel, where one wheel alone would yaw the body.
///
/// Controlled stop (after a fault, or on request): the twist block is no longer used; the steering
/// targets are frozen where they are; each wheel's speed target ramps to 0 from its last value
/// with the wheel-rate slope monitors.stop_deceleration/r_wheel; the steering and speed loops keep
/// running. Once the measured CoG speed is below monitors.standstill_speed the robot is
/// `stopped`: speed targets 0 and the holding brake monitors.stop_brake_torque_nm on every wheel.
///
/// Arrival (following a reference, not a commanded twist): once the measured CoG is within
/// monitors.arrival_distance of the goal (the last user point) and the measured CoG speed below
/// monitors.standstill_speed, the robot has `arrived`: no fault; the steering targets freeze, the
/// speed targets and the drive torques are 0, the wheel-speed integrators are cleared and the
/// holding brake monitors.stop_brake_torque_nm acts on every wheel, so four speed loops do not
/// hold opposing torques against each other while the robot stands at its goal.
///
/// The step is `noexcept`, allocation-free and deterministic (no clocks, no statics).

#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "omnisteer/wheel_control/steering_controller.h"
#include "omnisteer/wheel_control/steering_observer.h"
#include "omnisteer/wheel_control/wheel_observer.h"
#include "omnisteer/wheel_control/wheel_speed_controller.h"
#include "omnisteer/motion_control/drive_allocation.h"
#include "omnisteer/core/pt1.h"
#include "omnisteer/geometry/pose.h"
#include "omnisteer/kinematics/inverse_kinematics.h"
#include "omnisteer/kinematics/wheel_layout.h"
#include "omnisteer/tracking/twist_controller.h"
#include "omnisteer/trajectory/reference_table.h"

namespace omnisteer::motion_control {

/// Largest wheel count of the allocation-free controller.
inline constexpr std::size_t kMaxControlWheels = 8;

/// Which steering law (see the file comment).
enum class SteeringLaw {
  kThesis,             ///< eq. 4.41 as printed
  kEquivalentControl,  ///< eq. 4.41 plus J·p·ė
};

/// What a robot measures (sensor_msgs/JointState + nav_msgs/Odometry in the planar case).
struct RobotMeasurement {
  double time = 0.0;                                    ///< controller clock [s]
  Pose2 pose_W;                                         ///< CoG x, y [m] and yaw φ [rad] in W
  Vector2 velocity_W = Vector2::Zero();                 ///< CoG velocity in W [m/s]
  std::array<double, kMaxControlWheels> steer_angle{};  ///< δ_i from body x, CCW [rad]
  std::array<double, kMaxControlWheels> wheel_speed{};  ///< Ω_i, positive rolls forward [rad/s]
  /// the stamp of the pose and velocity (when the localisation took them) [s]; NaN: unstamped
  /// (the pose-timeout monitor then does not judge)
  double pose_time = std::numeric_limits<double>::quiet_NaN();
  /// the torque each steering motor reports it applies (JointState effort, from its current)
  /// [N m]; NaN: not measured (the steering-torque-loss monitor then does not judge)
  std::array<double, kMaxControlWheels> steer_effort = Unmeasured();
  /// the motor-side torque each drive motor reports it applies [N m]; NaN: not measured
  std::array<double, kMaxControlWheels> drive_effort = Unmeasured();

  [[nodiscard]] static constexpr std::array<double, kMaxControlWheels> Unmeasured() {
    std::array<double, kMaxControlWheels> a{};
    for (double& x : a) x = std::numeric_limits<double>::quiet_NaN();
    return a;
  }
};

/// Per-wheel commands, held by the caller over the period.
struct WheelCommands {
  std::array<double, kMaxControlWheels> steer_torque{};  ///< at the steering axis [N m]
  std::array<double, kMaxControlWheels> drive_torque{};  ///< at the wheel [N m]
  std::array<double, kMaxControlWheels> motor_torque{};  ///< motor side = drive/gear_ratio [N m]
  std::array<double, kMaxControlWheels> brake_torque{};  ///< holding brake, ≥ 0 [N m]
};

/// The monitors of §4.3.5.3.
enum class Monitor {
  kSpeedDeviation,            ///< |v_f − v_current,f| > max_velocity_deviation_error (fault)
  kBodyAngleError,            ///< |e_φ| > max_phi_error (fault)
  kSteeringAngleError,        ///< |δ_t − δ| > max_steering_angle_error (fault)
  kSteeringTorqueSaturation,  ///< steering torque at its limit for a while (fault)
  kSteeringRange,             ///< target outside the steering stops (fault)
  kNonFinite,                 ///< non-finite measurement or command (fault)
  kDriveTorqueSaturation,     ///< drive torque at its limit (warning)
  kWheelSpeedError,           ///< wheel speed error above its bound (warning)
  kPoseTimeout,               ///< no new pose stamp for pose_timeout_s (fault)
  kSteeringResponse,          ///< steering angle unchanged while steered away from it (fault)
  kWheelSpeedStale,           ///< wheel speed unchanged bit for bit while it turns (fault)
  kSteeringTorqueLoss,        ///< the steering motor reports no torque while commanded (fault)
  kDriveTorqueLoss,           ///< the drive motor reports no torque while commanded (fault)
  /// energy flowing from the driving wheels' motors into the braking ones above a share of the
  /// energy put in, over a window (warning)
  kCirculatingEnergy,
};
inline constexpr int kMonitorCount = 14;

/// Snake-case name of a monitor, e.g. "steering_angle_error".
[[nodiscard]] const char* MonitorName(Monitor monitor) noexcept;

/// One logged monitor event.
struct MonitorEvent {
  double time = 0.0;  ///< controller clock [s]
  Monitor monitor = Monitor::kSpeedDeviation;
  int wheel = -1;      ///< wheel index, −1 for a vehicle-level monitor
  double value = 0.0;  ///< the monitored value (SI: m/s, rad, N m)
  bool fault = false;  ///< true: fault (controlled stop), false: warning
};

/// Fixed-capacity event log (no allocation in the step).
struct MonitorLog {
  static constexpr std::size_t kCapacity = 64;
  std::array<MonitorEvent, kCapacity> events{};
  std::size_t count = 0;  ///< events stored
  long long dropped = 0;  ///< events that did not fit
};

/// Settings of the monitors and of the controlled stop (not in the thesis; documented defaults).
struct MonitorParams {
  bool stop_on_fault = true;              ///< a fault starts the controlled stop
  double steering_saturation_time = 0.3;  ///< saturation must persist this long [s]
  double stop_deceleration = 3.0;         ///< ramp of the speed targets [m/s²] (≈ 0.3 g)
  double standstill_speed = 0.05;         ///< below it the robot counts as standing [m/s]
  double stop_brake_torque = 100.0;       ///< holding brake per wheel when stopped [N m]
  /// longest re-orientation of a wheel after an IK flip (see the file comment) [s]
  double max_reorientation_time = 2.0;
  /// arrival: within this distance of the goal along the path and standing, the robot holds
  /// (see the file comment) [m]; 0 switches the hold off
  double arrival_distance = 0.1;
  // The monitors of faults the thesis does not watch for (docs/closed_loop.md, "Fault
  // injection"); a time of 0 switches its monitor off.
  double pose_timeout = 0.1;  ///< no new pose stamp for this long [s]
  /// the steering angle identical, bit for bit, for this long [s] while the filtered target is
  /// more than steering_response_error away and the commanded torque has moved by more than
  /// steering_response_torque from the one the angle stopped under: the joint does not answer a
  /// change of its torque (blocked) or its sensor does not. A healthy joint stuck by its
  /// friction against the tyre's aligning moment moves again once the command changes by more
  /// than the joint friction (1 N m), so that stick phase is not taken for a fault.
  double steering_response_time = 0.1;
  double steering_response_error = 1.0 * 3.14159265358979323846 / 180.0;  ///< [rad]
  double steering_response_torque = 5.0;                                  ///< [N m]
  /// the wheel speed identical, bit for bit, for this long [s] while |Ω| > stale_wheel_speed
  double wheel_speed_stale_time = 0.05;
  double stale_wheel_speed = 1.0;  ///< [rad/s]
  /// a motor reports less than torque_loss_fraction of the torque commanded over the last
  /// period, with the command at least torque_loss_min_torque, for this long [s]
  double torque_loss_time = 0.05;
  double torque_loss_fraction = 0.1;    ///< [-]
  double torque_loss_min_torque = 0.1;  ///< steering axis / drive motor side [N m]
  /// what the drive-torque-loss monitor knows of the drive motor (the closed loop sets both from
  /// the vehicle): beyond 99 % of its top wheel speed, or braking a motor without
  /// regeneration, a motor gives no torque and is not judged
  double motor_top_wheel_speed = std::numeric_limits<double>::infinity();  ///< [rad/s]
  bool motor_regenerative = true;
  /// Wheels fighting each other (warning): with P_i = commanded drive torque of the last period
  /// × measured wheel speed, P₊ = Σ positive P_i and P₋ = −Σ negative P_i, both through a
  /// first-order filter of time constant circulating_energy_window (an exponential sliding
  /// window); the share min(P₊, P₋)/P₊ above circulating_energy_share while P₊ is above
  /// circulating_energy_min_power. A window of 0 switches it off.
  double circulating_energy_window = 1.0;      ///< [s]
  double circulating_energy_share = 0.1;       ///< [-], in [0, 1]
  double circulating_energy_min_power = 20.0;  ///< [W]
};

/// Staggered early flips of wheels turning towards a steering stop (see the file comment).
struct FlipParams {
  bool staggered = false;
  double first_angle = 100.0 * 3.14159265358979323846 / 180.0;  ///< θ of wheel 0 [rad], > 90°
  double last_angle = 125.0 * 3.14159265358979323846 / 180.0;   ///< θ of the last wheel [rad]
  /// flip each wheel together with the wheel opposite it through the CoG (their sliding
  /// forces' yaw moments cancel); the pair takes the threshold of its lower-numbered wheel
  bool diagonal_pairs = true;
  /// Slowing through the stops: while a wheel's IK angle approaches a steering stop and is
  /// closer to it than slow_margin, the commanded twist is scaled by
  /// max(slow_share, margin left / slow_margin) (its direction, and so every steering angle,
  /// unchanged), so the wheel reaches the stop — and flips — slowly, while the others carry the
  /// robot; the robot then speeds up again. 0 switches it off.
  double slow_margin = 0.0;  ///< [rad]
  double slow_share = 0.1;   ///< [-], in (0, 1]
};

/// All parameters of the motion controller.
struct MotionControllerParams {
  double period = 0.005;  ///< T_csim, controller period [s] (Tab. B.3)
  TwistControllerParams twist;
  WheelLayout layout = ThesisRobotLayout();  ///< wheel positions, radius, stops, hold speed
  Pt1Params steering_target_filter{0.05};    ///< T_steering_angle (Tab. B.3)
  Pt1Params current_angle_filter{0.1};       ///< T_current_angle on δ for the monitors (Tab. B.3)
  Pt1Params current_rotation_filter{0.1};    ///< T_current_rotation on Ω for the monitors
  SteeringLaw steering_law = SteeringLaw::kEquivalentControl;
  SteeringControllerParams steering;
  SteeringObserverParams steering_observer;
  WheelSpeedControllerParams wheel;
  WheelObserverParams wheel_observer;
  DriveAllocationParams drive;  ///< how the drive torques are split (drive_allocation.h)
  MonitorParams monitors;
  FlipParams flips;
};

/// Which set of defaults (scenario key controller.preset).
enum class ControllerPreset {
  /// what a scenario without a `controller:` section gets: the blocks' defaults with the tuned
  /// gains of docs/closed_loop.md ("Tuning": look-ahead 80 rows, body-angle ε 0.1 rad, steering
  /// p 20 1/s and U_s 100, wheel P 10 1/s and I 25 1/s²), the load allocation of the drive
  /// torques, the body-angle target's rate fed forward, the equivalent-control steering law and
  /// the braking curve
  kDefault,
  /// Tab. B.1–B.3 exactly: the thesis's gains, eq. 4.41 as printed, four independent wheel-speed
  /// loops, no body-angle feed-forward, no braking curve
  kThesis,
};

/// The parameters of a preset. MotionControllerParams{} holds the blocks' own defaults, which
/// are the thesis's gains with this project's additions; these two are the complete sets.
[[nodiscard]] MotionControllerParams PresetControllerParams(ControllerPreset preset);

/// The compiled controller: parameters and observer gains (MakeMotionController).
struct MotionControllerModel {
  MotionControllerParams params;
  SteeringObserverModel steering_observer;
  WheelObserverModel wheel_observer;
  std::size_t wheel_count = 0;
  WheelLoadModel loads;                 ///< the statics of the wheel positions (drive allocation)
  double friction_recovery_gain = 0.0;  ///< FrictionRecoveryGain at the period
  double circulating_gain = 0.0;        ///< 1 − exp(−period/circulating_energy_window); 0: off
  Pt1Model steering_target_filter;      ///< T_steering_angle at the period
  Pt1Model current_angle_filter;        ///< T_current_angle at the period
  Pt1Model current_rotation_filter;     ///< T_current_rotation at the period
  Pt1Model acceleration_filter;         ///< drive.acceleration_filter at the period
  /// staggered flips, fixed by the layout: each wheel's threshold |δ| [rad] and the wheel that
  /// flips with it (its diagonal partner with flips.diagonal_pairs; wheel_count when none)
  std::array<double, kMaxControlWheels> flip_threshold{};
  std::array<std::size_t, kMaxControlWheels> flip_partner{};
};

/// Operating mode.
enum class ControlMode {
  kTracking,  ///< following the reference
  kStopping,  ///< controlled stop after a fault
  kStopped,   ///< standing after a controlled stop, brakes held
  kArrived,   ///< standing at the goal, brakes held (no fault)
};

/// Per-wheel state.
struct WheelControlState {
  double ik_angle = 0.0;  ///< last IK target before the PT1 (the IK's previous angle) [rad]
  Pt1State target_filter;
  Pt1State angle_monitor_filter;
  Pt1State rotation_monitor_filter;
  SteeringObserverState steering_observer;
  SteeringControllerState steering;
  WheelObserverState wheel_observer;
  WheelSpeedControllerState wheel;
  double steer_torque = 0.0;         ///< command of the last step [N m]
  double drive_torque = 0.0;         ///< command of the last step [N m]
  double speed_target = 0.0;         ///< last wheel-rate target [rad/s]
  double steer_target = 0.0;         ///< last filtered steering target [rad]
  double saturation_time = 0.0;      ///< steering torque saturated for this long [s]
  double reorientation_time = -1.0;  ///< time since an IK flip while re-orienting [s]; −1: not
  double last_steer_angle = 0.0;     ///< δ measured at the last step [rad]
  double last_wheel_speed = 0.0;     ///< Ω measured at the last step [rad/s]
  double steer_still_time = 0.0;     ///< steering-response condition held for this long [s]
  double steer_still_torque = 0.0;   ///< the steering command the angle stopped under [N m]
  double wheel_still_time = 0.0;     ///< wheel-speed-stale condition held for this long [s]
  double steer_loss_time = 0.0;      ///< steering-torque-loss condition held this long [s]
  double drive_loss_time = 0.0;      ///< drive-torque-loss condition held this long [s]
  double friction_estimate = -1.0;   ///< the drive allocation's μ̂ [-]; < 0: not yet started
  double ik_step = 0.0;              ///< change of the IK angle in the last step [rad]
};

/// Full state of the controller (one per run).
struct MotionControllerState {
  TwistControllerState twist;
  std::array<WheelControlState, kMaxControlWheels> wheels{};
  ControlMode mode = ControlMode::kTracking;
  bool initialised = false;
  double fault_time = -1.0;  ///< first fault [s], −1 if none
  double last_pose_time = std::numeric_limits<double>::quiet_NaN();  ///< pose stamp last seen
  double pose_age = 0.0;           ///< time since the pose stamp last changed [s]
  double drive_power_in = 0.0;     ///< P₊ through the circulating-energy window [W]
  double circulating_power = 0.0;  ///< min(P₊, P₋) through the same window [W]
  /// the drive allocation's acceleration estimate: the last measured velocity and the filters
  Vector2 last_velocity_W = Vector2::Zero();
  double last_yaw = 0.0;  ///< [rad]
  bool has_last_velocity = false;
  std::array<Pt1State, 3> motion_filter{};  ///< a_x, a_y in W and the yaw rate
  /// the direction of the last motion asked, (v_x, v_y, Ω·ℓ) in B, normalised; 0: none yet
  Eigen::Vector3d drive_direction = Eigen::Vector3d::Zero();
  /// active monitors, one bit per (monitor, wheel + 1) for edge detection
  std::array<unsigned, kMonitorCount> active{};
  MonitorLog log;
};

/// Per-wheel diagnostics.
struct WheelDiagnostics {
  double steer_target = 0.0;            ///< δ_t after the PT1 [rad]
  double steer_target_rate = 0.0;       ///< δ̇_t [rad/s]
  double speed_target = 0.0;            ///< wheel-rate target [rad/s]
  double steer_restoring_torque = 0.0;  ///< M̂_r,δ [N m]
  double drive_restoring_torque = 0.0;  ///< M̂_r,ω [N m]
  double load_estimate = 0.0;           ///< the drive allocation's normal load F̂_z [N]
  double friction_estimate = 0.0;       ///< the drive allocation's friction μ̂ [-]
  double sigma = 0.0;                   ///< σ of the steering law [rad/s]
  bool steer_saturated = false;
  bool drive_saturated = false;
  bool reorienting = false;  ///< re-orienting after an IK flip (see the file comment)
};

/// Result of one step.
struct MotionControllerOutput {
  WheelCommands commands;
  std::array<WheelDiagnostics, kMaxControlWheels> wheels{};
  TwistControllerOutput twist;  ///< S_e, look-ahead, v_target, φ_target, … (tracking mode)
  Twist2 twist_B;               ///< the body twist given to the IK [m/s, rad/s, B]
  ControlMode mode = ControlMode::kTracking;
  bool fault = false;    ///< a fault monitor fired this step
  bool warning = false;  ///< a warning monitor fired this step
};

/// Validates `params` (throws InputError listing every problem of Validate) and compiles it.
[[nodiscard]] MotionControllerModel MakeMotionController(const MotionControllerParams& params);

/// Every problem of `params`, each "controller.key: found …, expected …"; empty when valid.
[[nodiscard]] std::vector<std::string> Validate(const MotionControllerParams& params);

/// One controller step; dt is the model's period. `noexcept`, allocation-free, deterministic.
[[nodiscard]] MotionControllerOutput Step(const MotionControllerModel& model,
                                          const ReferenceTable& table,
                                          const RobotMeasurement& measurement,
                                          MotionControllerState* state) noexcept;

/// One step following a commanded body twist `twist_B` (vx, vy about the CoG in B [m/s], ω
/// [rad/s]) instead of the reference: the motion controller of §4.3.5 alone, as in the thesis's
/// steering-angle and wheel-speed tests (§4.4.1–4.4.2) or behind a robot's velocity command.
/// The speed-deviation and body-angle monitors need a reference and stay silent; a non-finite
/// twist is handled like a non-finite measurement. `noexcept`, allocation-free, deterministic.
[[nodiscard]] MotionControllerOutput StepTwist(const MotionControllerModel& model,
                                               const Twist2& twist_B,
                                               const RobotMeasurement& measurement,
                                               MotionControllerState* state) noexcept;

/// Starts the controlled stop (as a fault does); a no-op when already stopping or stopped.
void RequestStop(MotionControllerState* state, double time) noexcept;

}  // namespace omnisteer::motion_control
