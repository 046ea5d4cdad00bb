#include "omnisteer/sim/open_loop.h"

#include <algorithm>
#include <cmath>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/core/units.h"

namespace omnisteer::sim {

namespace {

std::string WheelKey(const plant::VehicleParams& vehicle, std::size_t i) {
  return vehicle.wheels[i].name.empty() ? std::to_string(i) : vehicle.wheels[i].name;
}

void CheckProfile(const ProfileSpec& p, const std::string& key, std::vector<std::string>* out) {
  auto finite = [&](double v, const char* what) {
    if (!std::isfinite(v)) out->push_back(key + "." + what + ": must be finite");
  };
  finite(p.value, "value");
  finite(p.final_value, "final_value");
  finite(p.start_time, "start_time");
  finite(p.amplitude, "amplitude");
  if (p.kind == ProfileSpec::Kind::kRamp && !(p.duration >= 0.0)) {
    out->push_back(key + ".duration: must be >= 0, found " + std::to_string(p.duration));
  }
  if (p.kind == ProfileSpec::Kind::kSine && !(p.period > 0.0)) {
    out->push_back(key + ".period: must be > 0, found " + std::to_string(p.period));
  }
}

// Ackermann map of one front wheel: angle, d/dδ and d²/dδ²
struct AckermannSample {
  double angle = 0.0, d1 = 0.0, d2 = 0.0;
};

AckermannSample Ackermann(double arm, double lateral, double wheelbase, double delta) noexcept {
  const double s = std::sin(delta), c = std::cos(delta);
  const double n = arm * s, d = wheelbase * c - lateral * s;
  const double dn = arm * c, dd = -wheelbase * s - lateral * c;
  const double q = n * n + d * d;
  AckermannSample a;
  a.angle = std::atan2(n, d);
  a.d1 = arm * wheelbase / q;
  a.d2 = -arm * wheelbase * 2.0 * (n * dn + d * dd) / (q * q);
  return a;
}

}  // namespace

ProfileSample EvaluateProfile(const ProfileSpec& p, double t) noexcept {
  ProfileSample s;
  switch (p.kind) {
    case ProfileSpec::Kind::kConstant:
      s.value = p.value;
      break;
    case ProfileSpec::Kind::kStep:
      s.value = t < p.start_time ? p.value : p.final_value;
      break;
    case ProfileSpec::Kind::kRamp: {
      if (t < p.start_time) {
        s.value = p.value;
      } else if (t >= p.start_time + p.duration) {
        s.value = p.final_value;
      } else {
        const double slope = (p.final_value - p.value) / p.duration;
        s.value = p.value + slope * (t - p.start_time);
        s.rate = slope;
      }
      break;
    }
    case ProfileSpec::Kind::kSine: {
      s.value = p.value;
      if (t >= p.start_time) {
        const double w = 2.0 * kPi / p.period;
        const double phase = w * (t - p.start_time);
        s.value += p.amplitude * std::sin(phase);
        s.rate = p.amplitude * w * std::cos(phase);
        s.acceleration = -p.amplitude * w * w * std::sin(phase);
      }
      break;
    }
  }
  return s;
}

double StaticRollingRadius(const plant::VehicleModel& vehicle) noexcept {
  // mean static deflection of the wheels (the model's statics)
  const std::size_t n = std::min(vehicle.wheel_count(), kMaxVehicleWheels);
  double rho = 0.0;
  for (std::size_t i = 0; i < n; ++i) rho += vehicle.derived().static_deflection[i];
  if (n > 0) rho /= static_cast<double>(n);
  return plant::EffectiveRollingRadius(vehicle.params(), rho);
}

std::vector<std::string> ValidateOpenLoopSpec(const OpenLoopSpec& spec,
                                              const plant::VehicleParams& vehicle) {
  std::vector<std::string> out;
  const std::size_t n = vehicle.wheels.size();
  if (spec.drive.size() > n) {
    out.push_back("inputs.drive: " + std::to_string(spec.drive.size()) +
                  " wheel drives for a vehicle with " + std::to_string(n) + " wheels");
  }
  if (spec.brake.size() > n) {
    out.push_back("inputs.brake: " + std::to_string(spec.brake.size()) +
                  " wheel brakes for a vehicle with " + std::to_string(n) + " wheels");
  }
  for (std::size_t i = 0; i < std::min(n, spec.drive.size()); ++i) {
    const DriveSpec& d = spec.drive[i];
    const std::string key = "inputs.drive." + WheelKey(vehicle, i);
    if (d.mode == DriveMode::kTorque) CheckProfile(d.motor_torque, key + ".motor_torque_nm", &out);
    if (d.mode == DriveMode::kSpeedServo) {
      CheckProfile(d.speed, key + ".speed_kmh", &out);
      if (!(d.gains.kp >= 0.0) || !(d.gains.ki >= 0.0) || !std::isfinite(d.gains.kp) ||
          !std::isfinite(d.gains.ki)) {
        out.push_back(key + ".servo: gains must be finite and >= 0");
      }
    }
  }
  for (std::size_t i = 0; i < std::min(n, spec.brake.size()); ++i) {
    CheckProfile(spec.brake[i], "inputs.brake." + WheelKey(vehicle, i) + ".torque_nm", &out);
  }
  const SteerSpec& s = spec.steer;
  if (!(s.servo.bandwidth_hz > 0.0) || !std::isfinite(s.servo.bandwidth_hz)) {
    out.push_back("inputs.steer.servo.bandwidth_hz: must be > 0");
  }
  if (!(s.servo.damping_ratio > 0.0) || !std::isfinite(s.servo.damping_ratio)) {
    out.push_back("inputs.steer.servo.damping_ratio: must be > 0");
  }
  if (!(s.servo.max_torque > 0.0) || !std::isfinite(s.servo.max_torque)) {
    out.push_back("inputs.steer.servo.max_torque_nm: must be > 0");
  }
  if (s.layout == SteerLayout::kAllWheels || s.layout == SteerLayout::kFrontAckermann) {
    CheckProfile(s.angle, "inputs.steer.angle_deg", &out);
  }
  if (s.layout == SteerLayout::kPerWheel) {
    if (s.wheel_angles.size() != n) {
      out.push_back("inputs.steer.angles_deg: found " + std::to_string(s.wheel_angles.size()) +
                    " wheel angles, expected one per wheel (" + std::to_string(n) + ")");
    }
    for (std::size_t i = 0; i < std::min(n, s.wheel_angles.size()); ++i) {
      CheckProfile(s.wheel_angles[i], "inputs.steer.angles_deg." + WheelKey(vehicle, i), &out);
    }
  }
  if (s.layout == SteerLayout::kFrontAckermann) {
    int front = 0, rear = 0;
    for (const plant::WheelParams& w : vehicle.wheels) (w.position_B.x() > 0.0 ? front : rear)++;
    if (front == 0 || rear == 0) {
      out.push_back(
          "inputs.steer.layout: front_ackermann needs wheels ahead of (x > 0) and behind "
          "(x <= 0) the CoG, found " +
          std::to_string(front) + " and " + std::to_string(rear));
    }
  }
  return out;
}

void ApplySteerLayout(const OpenLoopSpec& spec, plant::VehicleParams* vehicle) {
  if (spec.steer.layout != SteerLayout::kFrontAckermann) return;
  for (plant::WheelParams& w : vehicle->wheels) {
    if (w.position_B.x() <= 0.0) w.steer_locked = true;
  }
}

OpenLoopParams MakeOpenLoopParams(const OpenLoopSpec& spec, const plant::VehicleModel& vehicle) {
  const std::vector<std::string> problems = ValidateOpenLoopSpec(spec, vehicle.params());
  if (!problems.empty()) {
    std::vector<Problem> list;
    for (const std::string& p : problems) list.push_back(Problem{"", 0, 0, "", p});
    throw InputError(std::move(list));
  }
  OpenLoopParams p;
  p.layout = spec.steer.layout;
  p.angle = spec.steer.angle;
  p.max_steer_torque = spec.steer.servo.max_torque;
  p.rolling_radius = StaticRollingRadius(vehicle);
  p.motor = vehicle.params().motor;
  const std::size_t n = std::min(vehicle.wheel_count(), kMaxVehicleWheels);
  p.wheel_count = static_cast<int>(n);

  // axle positions for the Ackermann map
  double x_front = 0.0, x_rear = 0.0;
  int front = 0, rear = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = vehicle.params().wheels[i].position_B.x();
    if (x > 0.0) {
      x_front += x;
      ++front;
    } else {
      x_rear += x;
      ++rear;
    }
  }
  if (front > 0) x_front /= front;
  if (rear > 0) x_rear /= rear;
  p.wheelbase = x_front - x_rear;

  const double wn = 2.0 * kPi * spec.steer.servo.bandwidth_hz;
  for (std::size_t i = 0; i < n; ++i) {
    const plant::WheelParams& w = vehicle.params().wheels[i];
    OpenLoopWheelParams& q = p.wheels[i];
    if (i < spec.drive.size()) q.drive = spec.drive[i];
    if (i < spec.brake.size()) {
      q.brake = spec.brake[i];
      q.has_brake = true;
    }
    q.steer_inertia = w.steer_inertia;
    q.steer_damping = w.steer_damping;
    q.steer_kp = w.steer_inertia * wn * wn;
    q.steer_kd = 2.0 * spec.steer.servo.damping_ratio * wn * w.steer_inertia;
    q.ackermann_arm = w.position_B.x() - x_rear;
    q.lateral = w.position_B.y();
    q.x = w.position_B.x();
    switch (spec.steer.layout) {
      case SteerLayout::kNone:
        q.steered = false;
        break;
      case SteerLayout::kAllWheels:
        q.steered = !w.steer_locked;
        break;
      case SteerLayout::kPerWheel:
        q.steered = !w.steer_locked;
        q.angle = spec.steer.wheel_angles[i];
        break;
      case SteerLayout::kFrontAckermann:
        q.steered = w.position_B.x() > 0.0 && !w.steer_locked;
        if (q.steered && spec.steer.angle.kind == ProfileSpec::Kind::kConstant) {
          // the map SteerTargets would compute at every step, the same numbers
          const AckermannSample m = Ackermann(q.ackermann_arm, q.lateral, p.wheelbase,
                                              EvaluateProfile(p.angle, 0.0).value);
          q.ackermann_fixed = true;
          q.ackermann_angle = m.angle;
          q.ackermann_d1 = m.d1;
          q.ackermann_d2 = m.d2;
        }
        break;
    }
  }
  return p;
}

void SteerTargets(const OpenLoopParams& params, double t, double* angles, double* rates,
                  double* accelerations) noexcept {
  const ProfileSample delta = EvaluateProfile(params.angle, t);
  for (std::size_t i = 0; i < kMaxVehicleWheels; ++i) {
    double a = 0.0, r = 0.0, acc = 0.0;
    if (static_cast<int>(i) < params.wheel_count) {
      const OpenLoopWheelParams& w = params.wheels[i];
      switch (params.layout) {
        case SteerLayout::kNone:
          break;
        case SteerLayout::kAllWheels:
          a = delta.value;
          r = delta.rate;
          acc = delta.acceleration;
          break;
        case SteerLayout::kPerWheel: {
          const ProfileSample s = EvaluateProfile(w.angle, t);
          a = s.value;
          r = s.rate;
          acc = s.acceleration;
          break;
        }
        case SteerLayout::kFrontAckermann:
          if (w.steered) {
            const AckermannSample m =
                w.ackermann_fixed
                    ? AckermannSample{w.ackermann_angle, w.ackermann_d1, w.ackermann_d2}
                    : Ackermann(w.ackermann_arm, w.lateral, params.wheelbase, delta.value);
            a = m.angle;
            r = m.d1 * delta.rate;
            acc = m.d2 * delta.rate * delta.rate + m.d1 * delta.acceleration;
          }
          break;
      }
    }
    if (angles != nullptr) angles[i] = a;
    if (rates != nullptr) rates[i] = r;
    if (accelerations != nullptr) accelerations[i] = acc;
  }
}

OpenLoopOutput StepOpenLoop(const OpenLoopParams& params, double t,
                            const plant::VehicleState& vehicle_state, double dt,
                            OpenLoopState* state) noexcept {
  OpenLoopOutput out;
  StepOpenLoop(params, t, vehicle_state, dt, state, &out);
  return out;
}

void StepOpenLoop(const OpenLoopParams& params, double t, const plant::VehicleState& vehicle_state,
                  double dt, OpenLoopState* state, OpenLoopOutput* output) noexcept {
  OpenLoopOutput& out = *output;
  out = OpenLoopOutput{};
  std::array<double, kMaxVehicleWheels> angle{}, rate{}, accel{};
  SteerTargets(params, t, angle.data(), rate.data(), accel.data());
  for (int i = 0; i < params.wheel_count; ++i) {
    const OpenLoopWheelParams& w = params.wheels[i];
    const plant::WheelState& ws = vehicle_state.wheels[i];
    OpenLoopWheelOutput& wo = out.wheels[i];

    // steering: PD on the angle with inertia and damping feed-forward, torque-limited
    if (w.steered) {
      const double demand = w.steer_inertia * accel[i] + w.steer_damping * rate[i] +
                            w.steer_kp * (angle[i] - ws.steer_angle) +
                            w.steer_kd * (rate[i] - ws.steer_rate);
      const double limited = std::clamp(demand, -params.max_steer_torque, params.max_steer_torque);
      wo.steer_target = angle[i];
      wo.steer_torque_demand = demand;
      wo.steer_saturated = limited != demand;
      out.input.steer_torque[i] = limited;
    } else {
      wo.steer_target = ws.steer_angle;
    }

    // drive
    switch (w.drive.mode) {
      case DriveMode::kNone:
        break;
      case DriveMode::kTorque:
        out.input.motor_torque[i] = EvaluateProfile(w.drive.motor_torque, t).value;
        break;
      case DriveMode::kSpeedServo: {
        // PI on the wheel rate, anti-windup by conditional integration
        const double v_target = EvaluateProfile(w.drive.speed, t).value;
        double target = v_target / params.rolling_radius;
        const double vx = vehicle_state.velocity_B.x(), vy = vehicle_state.velocity_B.y();
        const double speed = std::hypot(vx, vy);
        if (w.drive.gains.kinematic_targets && speed > 0.5) {
          // the wheel's free-rolling rate when the CoG moves at v_target on its present path
          const double r = vehicle_state.angular_velocity_B.z();
          const double wx = vx - r * w.lateral, wy = vy + r * w.x;
          const double along = wx * std::cos(ws.steer_angle) + wy * std::sin(ws.steer_angle);
          target = v_target * along / (speed * params.rolling_radius);
        }
        const double error = target - ws.spin_rate;
        const double to_motor = 1.0 / (params.motor.gear_ratio * params.motor.gear_efficiency);
        const double limit = plant::MotorTorqueLimit(params.motor, std::abs(ws.spin_rate));
        const double lower = params.motor.regenerative ? -limit : 0.0;
        double& integral = state->speed_integral[i];
        const double unlimited =
            (w.drive.gains.kp * error + w.drive.gains.ki * integral) * to_motor;
        const double motor = std::clamp(unlimited, lower, limit);
        const bool saturated = motor != unlimited;
        if (!saturated || (unlimited > limit && error < 0.0) ||
            (unlimited < lower && error > 0.0)) {
          integral += error * dt;
        }
        wo.wheel_rate_target = target;
        wo.drive_saturated = saturated;
        out.input.motor_torque[i] = motor;
        break;
      }
    }

    // brake
    if (w.has_brake) out.input.brake_torque[i] = std::max(0.0, EvaluateProfile(w.brake, t).value);
  }
}

}  // namespace omnisteer::sim
