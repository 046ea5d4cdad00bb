#pragma once
/// @file
/// Faults injected into a closed-loop run (scenario section `faults:`, docs/closed_loop.md
/// "Fault injection"). The simulation harness applies them between the controller, the sensor
/// stage and the plant; the controller never sees this list, it judges only what it measures.
///
///   steering_motor_blocked        the steering joint of `wheel` locks at its angle
///   steering_motor_lost           no steering torque reaches the joint of `wheel`
///   drive_motor_lost              no motor torque reaches `wheel` (its friction brake still acts)
///   wheel_speed_sensor_frozen     the wheel speed of `wheel` holds the last value it delivered
///   steering_angle_sensor_frozen  the steering angle of `wheel` holds its last value
///   pose_dropout                  no new pose (position, yaw, velocity) for `duration_s`
///   mu_drop                       the friction under `wheel` (all wheels without one) is `value`
///
/// A fault acts from `at_s` for `duration_s` (open-ended without it; pose_dropout needs it).
/// Everything is deterministic: a fault is on at controller time t when at_s ≤ t < at_s +
/// duration_s, and at plant time t on the plant side likewise.

#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace omnisteer::sim {

/// The kinds of fault.
enum class FaultType {
  kSteeringMotorBlocked,
  kSteeringMotorLost,
  kDriveMotorLost,
  kWheelSpeedSensorFrozen,
  kSteeringAngleSensorFrozen,
  kPoseDropout,
  kMuDrop,
};
inline constexpr int kFaultTypeCount = 7;

/// The file's name of a fault type, e.g. "steering_motor_blocked".
[[nodiscard]] const char* FaultTypeName(FaultType type) noexcept;

/// Every fault type name, in enum order.
[[nodiscard]] const std::array<const char*, kFaultTypeCount>& FaultTypeNames() noexcept;

/// Whether the type acts on one wheel (`wheel` required), on all (pose_dropout: no `wheel`) or on
/// one or all (mu_drop: `wheel` optional).
enum class FaultWheel { kRequired, kNone, kOptional };
[[nodiscard]] FaultWheel WheelRuleOf(FaultType type) noexcept;

/// One injected fault.
struct FaultSpec {
  FaultType type = FaultType::kSteeringMotorBlocked;
  int wheel = -1;      ///< wheel index; −1: none / every wheel (mu_drop)
  double at_s = 0.0;   ///< start [s]
  double duration_s = std::numeric_limits<double>::infinity();  ///< [s], ∞: to the end
  double value = 0.0;  ///< mu_drop: the friction coefficient [-]
};

/// Whether `fault` acts at time t.
[[nodiscard]] inline bool FaultActive(const FaultSpec& fault, double t) noexcept {
  return t >= fault.at_s && t < fault.at_s + fault.duration_s;
}

/// Largest number of faults of one run (the loop's fixed-capacity bookkeeping).
inline constexpr std::size_t kMaxFaults = 32;

/// Range of a mu_drop's `value`.
inline constexpr double kMaxFaultMu = 2.0;

/// Problems of `faults` for a run of `duration` with `wheel_count` wheels, each
/// "faults[i].key: found …, expected …"; empty when valid.
[[nodiscard]] std::vector<std::string> ValidateFaults(const std::vector<FaultSpec>& faults,
                                                      double duration, int wheel_count);

/// What became of one injected fault in a run.
struct InjectedFault {
  FaultSpec fault;
  bool applied = false;         ///< the run reached at_s
  double detected_at_s = -1.0;  ///< the first fault monitor event at or after at_s; −1: none
  int monitor = -1;             ///< that event's monitor (motion_control::Monitor), −1: none
  int monitor_wheel = -1;       ///< that event's wheel, −1: the vehicle
};

}  // namespace omnisteer::sim
