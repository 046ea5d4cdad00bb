#include "omnisteer/sim/faults.h"

#include <cmath>

#include "omnisteer/core/diagnostics.h"

namespace omnisteer::sim {

namespace {

constexpr std::array<const char*, kFaultTypeCount> kNames = {
    "steering_motor_blocked",    "steering_motor_lost",          "drive_motor_lost",
    "wheel_speed_sensor_frozen", "steering_angle_sensor_frozen", "pose_dropout",
    "mu_drop"};

}  // namespace

const char* FaultTypeName(FaultType type) noexcept {
  const int i = static_cast<int>(type);
  return i >= 0 && i < kFaultTypeCount ? kNames[static_cast<std::size_t>(i)] : "unknown";
}

const std::array<const char*, kFaultTypeCount>& FaultTypeNames() noexcept { return kNames; }

FaultWheel WheelRuleOf(FaultType type) noexcept {
  switch (type) {
    case FaultType::kPoseDropout:
      return FaultWheel::kNone;
    case FaultType::kMuDrop:
      return FaultWheel::kOptional;
    default:
      return FaultWheel::kRequired;
  }
}

std::vector<std::string> ValidateFaults(const std::vector<FaultSpec>& faults, double duration,
                                        int wheel_count) {
  std::vector<std::string> problems;
  if (faults.size() > kMaxFaults) {
    problems.push_back("faults: found " + std::to_string(faults.size()) +
                       " faults, expected at most " + std::to_string(kMaxFaults));
  }
  for (std::size_t i = 0; i < faults.size(); ++i) {
    const FaultSpec& f = faults[i];
    const std::string at = "faults[" + std::to_string(i) + "].";
    const FaultWheel rule = WheelRuleOf(f.type);
    if (rule == FaultWheel::kNone && f.wheel >= 0) {
      problems.push_back(at + "wheel: found " + std::to_string(f.wheel) + ", expected no wheel (" +
                         FaultTypeName(f.type) + " acts on the whole vehicle)");
    } else if ((rule == FaultWheel::kRequired && (f.wheel < 0 || f.wheel >= wheel_count)) ||
               (rule == FaultWheel::kOptional && f.wheel >= wheel_count)) {
      problems.push_back(at + "wheel: found " + std::to_string(f.wheel) +
                         ", expected a wheel index in [0, " + std::to_string(wheel_count - 1) +
                         "]");
    }
    if (!(std::isfinite(f.at_s) && f.at_s >= 0.0 && f.at_s < duration)) {
      problems.push_back(at + "at_s: found " + FormatNumber(f.at_s) + " s, expected a time in [0, " +
                         FormatNumber(duration) + ") s (the scenario's duration)");
    }
    if (!(f.duration_s > 0.0) || std::isnan(f.duration_s)) {
      problems.push_back(at + "duration_s: found " + FormatNumber(f.duration_s) +
                         " s, expected a time > 0 s");
    }
    if (f.type == FaultType::kPoseDropout && !std::isfinite(f.duration_s)) {
      problems.push_back(at + "duration_s: pose_dropout needs a finite duration_s [s]");
    }
    if (f.type == FaultType::kMuDrop && !(f.value >= 0.0 && f.value <= kMaxFaultMu)) {
      problems.push_back(at + "value: found " + FormatNumber(f.value) +
                         ", expected a friction coefficient in [0, " + FormatNumber(kMaxFaultMu) +
                         "]");
    }
  }
  return problems;
}

}  // namespace omnisteer::sim
