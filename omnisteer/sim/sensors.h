#pragma once
/// @file
/// The sensor stage between the plant and the controller: turns a plant output into the
/// RobotMeasurement a robot would see, with optional noise, delay and quantisation (all off by
/// default, so the controller then sees the plant's values exactly).
///
/// Ports: input  — plant::VehicleOutput at a controller sample and the controller clock;
///        output — motion_control::RobotMeasurement;
///        state  — SensorState: the random generator and the delay line;
///        params — SensorParams (scenario section `sensors:`).
///
/// Per channel c with noise σ_c and quantum q_c:
///   m = q_c·round((x + σ_c·n)/q_c)   (q_c = 0: no rounding),   n ~ N(0, 1)
/// n from a splitmix64 generator and Box–Muller (deterministic and identical on every platform
/// for the same seed). The delay returns the measurement taken `delay_periods` controller
/// periods earlier (the first one is repeated until the line is full).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "omnisteer/motion_control/motion_controller.h"
#include "omnisteer/plant/vehicle_model.h"

namespace omnisteer::sim {

/// Largest delay of the allocation-free delay line [controller periods].
inline constexpr int kMaxSensorDelay = 32;

/// Noise (1-σ) and quantisation per channel; 0 switches it off.
struct SensorChannel {
  double noise = 0.0;    ///< standard deviation, unit of the channel
  double quantum = 0.0;  ///< resolution, unit of the channel
};

/// Parameters of the sensor stage (keys under `sensors:`).
struct SensorParams {
  SensorChannel position;     ///< x, y [m]                      (sensors.position)
  SensorChannel yaw;          ///< φ [rad]                       (sensors.yaw, file in deg)
  SensorChannel velocity;     ///< each velocity component [m/s] (sensors.velocity)
  SensorChannel steer_angle;  ///< δ [rad]                       (sensors.steer_angle, deg)
  SensorChannel wheel_speed;  ///< Ω [rad/s]                     (sensors.wheel_speed)
  int delay_periods = 0;      ///< delay [controller periods], 0 … kMaxSensorDelay
  std::uint64_t seed = 1;     ///< seed of the noise
};

/// Sensor faults at one controller sample (the fault injection of sim/faults.h): a frozen
/// channel delivers the value it delivered last; a pose dropout delivers the last pose and
/// velocity with their old stamp (`pose_time`).
struct SensorFaults {
  std::array<bool, motion_control::kMaxControlWheels> steer_angle_frozen{};
  std::array<bool, motion_control::kMaxControlWheels> wheel_speed_frozen{};
  bool pose_dropout = false;
  [[nodiscard]] bool Any() const noexcept {
    for (std::size_t i = 0; i < motion_control::kMaxControlWheels; ++i) {
      if (steer_angle_frozen[i] || wheel_speed_frozen[i]) return true;
    }
    return pose_dropout;
  }
};

/// State of the sensor stage.
struct SensorState {
  std::uint64_t rng = 0;
  bool seeded = false;
  bool have_spare = false;
  double spare = 0.0;
  std::array<motion_control::RobotMeasurement, kMaxSensorDelay + 1> line{};
  int head = 0;    ///< next slot to write
  int filled = 0;  ///< valid entries in the line
  motion_control::RobotMeasurement last{};  ///< the measurement delivered last (frozen channels)
  bool delivered = false;            ///< `last` holds one
};

/// Problems of `params` ("sensors.key: found …, expected …").
[[nodiscard]] std::vector<std::string> Validate(const SensorParams& params);

/// The measurement at controller time `time` from the plant output, its pose stamped with the
/// time it was taken (`pose_time`; a delayed sample keeps its stamp). With `faults`, the frozen
/// channels and a pose dropout act on the delivered measurement (after noise and delay; the
/// noise generator advances as without them). noexcept, allocation-free.
[[nodiscard]] motion_control::RobotMeasurement Measure(const SensorParams& params,
                                                const plant::VehicleOutput& output, double time,
                                                SensorState* state,
                                                const SensorFaults* faults = nullptr) noexcept;

}  // namespace omnisteer::sim
