#include "omnisteer/sim/sensors.h"

#include <algorithm>
#include <cmath>

#include "omnisteer/core/param_check.h"
#include "omnisteer/core/random.h"

namespace omnisteer::sim {

namespace {

// uniform in (0, 1): SplitMix64 of the state, which then advances by its increment
double Uniform(SensorState* s) {
  const std::uint64_t bits = SplitMix64(s->rng);
  s->rng += 0x9e3779b97f4a7c15ULL;
  return OpenUnitInterval(bits);
}

double Gaussian(SensorState* s) {
  if (s->have_spare) {
    s->have_spare = false;
    return s->spare;
  }
  const double u1 = Uniform(s), u2 = Uniform(s);
  const NormalPair pair = BoxMuller(u1, u2);
  s->spare = pair.second;
  s->have_spare = true;
  return pair.first;
}

double Apply(const SensorChannel& c, double x, SensorState* s) {
  if (c.noise > 0.0) x += c.noise * Gaussian(s);
  if (c.quantum > 0.0) x = c.quantum * std::round(x / c.quantum);
  return x;
}

void CheckChannel(std::vector<std::string>* problems, const char* name, const SensorChannel& c) {
  const std::string prefix = std::string("sensors.") + name;
  param_check::RequireNonNegative(problems, prefix, "noise", c.noise, "");
  param_check::RequireNonNegative(problems, prefix, "quantum", c.quantum, "");
}

}  // namespace

std::vector<std::string> Validate(const SensorParams& params) {
  std::vector<std::string> problems;
  CheckChannel(&problems, "position", params.position);
  CheckChannel(&problems, "yaw", params.yaw);
  CheckChannel(&problems, "velocity", params.velocity);
  CheckChannel(&problems, "steer_angle", params.steer_angle);
  CheckChannel(&problems, "wheel_speed", params.wheel_speed);
  if (params.delay_periods < 0 || params.delay_periods > kMaxSensorDelay) {
    problems.push_back("sensors.delay_periods: found " + std::to_string(params.delay_periods) +
                       ", expected an integer in [0, " + std::to_string(kMaxSensorDelay) + "]");
  }
  return problems;
}

namespace {

// the measurement as delivered: frozen channels and a pose dropout hold the last delivered value
motion_control::RobotMeasurement Deliver(const motion_control::RobotMeasurement& m, const SensorFaults* faults,
                                  SensorState* state) noexcept {
  motion_control::RobotMeasurement out = m;
  if (faults != nullptr && state->delivered) {
    const motion_control::RobotMeasurement& last = state->last;
    for (std::size_t i = 0; i < motion_control::kMaxControlWheels; ++i) {
      if (faults->steer_angle_frozen[i]) out.steer_angle[i] = last.steer_angle[i];
      if (faults->wheel_speed_frozen[i]) out.wheel_speed[i] = last.wheel_speed[i];
    }
    if (faults->pose_dropout) {
      out.pose_W = last.pose_W;
      out.velocity_W = last.velocity_W;
      out.pose_time = last.pose_time;
    }
  }
  state->last = out;
  state->delivered = true;
  return out;
}

}  // namespace

motion_control::RobotMeasurement Measure(const SensorParams& params, const plant::VehicleOutput& output,
                                  double time, SensorState* state,
                                  const SensorFaults* faults) noexcept {
  if (!state->seeded) {
    state->rng = params.seed;
    state->seeded = true;
  }
  motion_control::RobotMeasurement m;
  m.time = time;
  m.pose_time = time;
  m.pose_W.x = Apply(params.position, output.pose.x, state);
  m.pose_W.y = Apply(params.position, output.pose.y, state);
  m.pose_W.theta = Apply(params.yaw, output.pose.theta, state);
  // body velocity rotated into W
  const double c = std::cos(output.pose.theta), s = std::sin(output.pose.theta);
  const double vx = c * output.twist_B.vx - s * output.twist_B.vy;
  const double vy = s * output.twist_B.vx + c * output.twist_B.vy;
  m.velocity_W = Vector2(Apply(params.velocity, vx, state), Apply(params.velocity, vy, state));
  const int n = std::min<int>(output.wheel_count, static_cast<int>(motion_control::kMaxControlWheels));
  for (int i = 0; i < n; ++i) {
    m.steer_angle[i] = Apply(params.steer_angle, output.wheels[i].steer_angle, state);
    m.wheel_speed[i] = Apply(params.wheel_speed, output.wheels[i].spin_rate, state);
    // the motors' current feedback: the torque each applied over the last plant step
    m.steer_effort[i] = output.wheels[i].steer_torque;
    m.drive_effort[i] = output.wheels[i].motor_torque;
  }
  if (params.delay_periods <= 0) return Deliver(m, faults, state);

  // delay line: write the new sample, return the one delay_periods back (or the oldest)
  const int size = kMaxSensorDelay + 1;
  state->line[state->head] = m;
  state->head = (state->head + 1) % size;
  if (state->filled < size) ++state->filled;
  const int back = std::min(params.delay_periods, state->filled - 1);
  const int index = ((state->head - 1 - back) % size + size) % size;
  motion_control::RobotMeasurement delayed = state->line[index];
  delayed.time = time;  // the controller's clock runs on (the pose keeps its stamp)
  return Deliver(delayed, faults, state);
}

}  // namespace omnisteer::sim
