#include "omnisteer/motion_control/motion_controller.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/core/param_check.h"
#include "omnisteer/core/units.h"

namespace omnisteer::motion_control {

namespace {

void Append(std::vector<std::string>* problems, const std::vector<std::string>& more) {
  problems->insert(problems->end(), more.begin(), more.end());
}

// records a rising edge of (monitor, wheel) in the log; clears the bit when inactive
void Monitor1(MotionControllerState* state, double time, Monitor monitor, int wheel, bool active,
              double value, bool fault, MotionControllerOutput* out) {
  unsigned& bits = state->active[static_cast<int>(monitor)];
  const unsigned bit = 1u << static_cast<unsigned>(wheel + 1);
  if (!active) {
    bits &= ~bit;
    return;
  }
  if (fault) {
    out->fault = true;
  } else {
    out->warning = true;
  }
  if ((bits & bit) != 0u) return;
  bits |= bit;
  MonitorLog& log = state->log;
  if (log.count < MonitorLog::kCapacity) {
    log.events[log.count++] = {time, monitor, wheel, value, fault};
  } else {
    ++log.dropped;
  }
}

bool Finite(const RobotMeasurement& m, std::size_t n) {
  bool ok = std::isfinite(m.time) && std::isfinite(m.pose_W.x) && std::isfinite(m.pose_W.y) &&
            std::isfinite(m.pose_W.theta) && std::isfinite(m.velocity_W.x()) &&
            std::isfinite(m.velocity_W.y());
  for (std::size_t i = 0; i < n; ++i) {
    ok = ok && std::isfinite(m.steer_angle[i]) && std::isfinite(m.wheel_speed[i]);
  }
  return ok;
}

// moves `value` towards 0 by at most `step` (≥ 0)
double TowardsZero(double value, double step) {
  if (value > step) return value - step;
  if (value < -step) return value + step;
  return 0.0;
}

// Staggered early flips (see the header): at most one wheel (or one diagonal pair) starts a
// flip per period, and none while another wheel re-orients; wheel i flips once |δ_IK| passes
// its threshold (thresholds and partners: MakeMotionController).
template <std::size_t N>
void StaggerFlips(const MotionControllerModel& model, const MotionControllerState& state,
                  std::array<WheelCommand, N>& ik) noexcept {
  const MotionControllerParams& p = model.params;
  const std::size_t n = model.wheel_count;
  for (std::size_t i = 0; i < n; ++i) {
    if (state.wheels[i].reorientation_time >= 0.0) return;
  }
  // flips wheel c to its other setting when that lies within the stops
  auto flip = [&](WheelCommand& c) {
    const double angle = c.steer_angle > 0.0 ? c.steer_angle - kPi : c.steer_angle + kPi;
    if (angle < p.layout.min_steer_angle || angle > p.layout.max_steer_angle) return false;
    c.travel += angle - c.steer_angle;
    c.steer_angle = angle;
    c.speed = -c.speed;
    c.wheel_rate = -c.wheel_rate;
    c.reversed = !c.reversed;
    return true;
  };
  for (std::size_t i = 0; i < n; ++i) {
    WheelCommand& c = ik[i];
    if (c.held || c.unreachable || std::abs(c.steer_angle) < model.flip_threshold[i]) continue;
    if (!flip(c)) continue;
    const std::size_t partner = model.flip_partner[i];
    if (partner < n && !ik[partner].held && !ik[partner].unreachable &&
        std::abs(ik[partner].steer_angle) > 0.5 * kPi) {
      (void)flip(ik[partner]);
    }
    return;  // one flip (or one pair) at a time
  }
}

// the body's motion as the drive allocation needs it: the CoG velocity in B, and the measured
// velocity's rate and the yaw's rate through the first-order filter drive.acceleration_filter
// (both zero on the first step)
struct BodyMotion {
  Vector2 acceleration_B = Vector2::Zero();
  Vector2 velocity_B = Vector2::Zero();
  double yaw_rate = 0.0;
};
BodyMotion EstimateBodyMotion(const MotionControllerModel& model, const RobotMeasurement& m,
                              double dt, MotionControllerState* state) noexcept {
  Vector2 rate = Vector2::Zero();
  double yaw_rate = 0.0;
  if (state->has_last_velocity && dt > 0.0) {
    rate = (m.velocity_W - state->last_velocity_W) / dt;
    yaw_rate = WrapToPi(m.pose_W.theta - state->last_yaw) / dt;
  }
  state->last_velocity_W = m.velocity_W;
  state->last_yaw = m.pose_W.theta;
  state->has_last_velocity = true;
  const Pt1Model& filter = model.acceleration_filter;
  const double ax = Step(filter, rate.x(), &state->motion_filter[0]);
  const double ay = Step(filter, rate.y(), &state->motion_filter[1]);
  BodyMotion motion;
  motion.acceleration_B = Rotate(Vector2(ax, ay), -m.pose_W.theta);
  motion.velocity_B = Rotate(m.velocity_W, -m.pose_W.theta);
  motion.yaw_rate = Step(filter, yaw_rate, &state->motion_filter[2]);
  return motion;
}

}  // namespace

const char* MonitorName(Monitor monitor) noexcept {
  switch (monitor) {
    case Monitor::kSpeedDeviation:
      return "speed_deviation";
    case Monitor::kBodyAngleError:
      return "body_angle_error";
    case Monitor::kSteeringAngleError:
      return "steering_angle_error";
    case Monitor::kSteeringTorqueSaturation:
      return "steering_torque_saturation";
    case Monitor::kSteeringRange:
      return "steering_range";
    case Monitor::kNonFinite:
      return "non_finite";
    case Monitor::kDriveTorqueSaturation:
      return "drive_torque_saturation";
    case Monitor::kWheelSpeedError:
      return "wheel_speed_error";
    case Monitor::kPoseTimeout:
      return "pose_timeout";
    case Monitor::kSteeringResponse:
      return "steering_response";
    case Monitor::kWheelSpeedStale:
      return "wheel_speed_stale";
    case Monitor::kSteeringTorqueLoss:
      return "steering_torque_loss";
    case Monitor::kDriveTorqueLoss:
      return "drive_torque_loss";
    case Monitor::kCirculatingEnergy:
      return "circulating_energy";
  }
  return "unknown";
}

std::vector<std::string> Validate(const MotionControllerParams& params) {
  std::vector<std::string> problems;
  param_check::RequirePositive(&problems, "controller", "period_s", params.period, "s");
  Append(&problems, omnisteer::Validate(params.twist));
  for (const std::string& p : ValidateLayout(params.layout)) {
    problems.push_back("vehicle: " + p);
  }
  if (params.layout.positions_B.size() > kMaxControlWheels) {
    problems.push_back("vehicle.wheels: found " + std::to_string(params.layout.positions_B.size()) +
                       " wheels, expected at most " + std::to_string(kMaxControlWheels));
  }
  param_check::RequirePositive(&problems, "controller", "t_steering_angle_s",
                               params.steering_target_filter.time_constant, "s");
  param_check::RequirePositive(&problems, "controller", "t_current_angle_s",
                               params.current_angle_filter.time_constant, "s");
  param_check::RequirePositive(&problems, "controller", "t_current_rotation_s",
                               params.current_rotation_filter.time_constant, "s");
  Append(&problems, omnisteer::Validate(params.steering));
  SteeringObserverParams so = params.steering_observer;
  so.period = params.period > 0.0 ? params.period : so.period;
  Append(&problems, omnisteer::Validate(so));
  Append(&problems, omnisteer::Validate(params.wheel));
  Append(&problems, Validate(params.drive));
  WheelObserverParams wo = params.wheel_observer;
  wo.period = params.period > 0.0 ? params.period : wo.period;
  Append(&problems, omnisteer::Validate(wo));
  const MonitorParams& m = params.monitors;
  param_check::RequireNonNegative(&problems, "controller.monitors", "steering_saturation_time_s",
                                  m.steering_saturation_time, "s");
  param_check::RequirePositive(&problems, "controller.monitors", "stop_deceleration_mps2",
                               m.stop_deceleration, "m/s^2");
  param_check::RequirePositive(&problems, "controller.monitors", "standstill_speed_mps",
                               m.standstill_speed, "m/s");
  const FlipParams& f = params.flips;
  if (f.staggered) {
    const double stop = std::min(params.layout.max_steer_angle, -params.layout.min_steer_angle);
    if (!(std::isfinite(f.first_angle) && f.first_angle > 0.5 * kPi && f.first_angle <= stop)) {
      problems.push_back("controller.flips.first_angle_deg: found " +
                         FormatSixDigits(f.first_angle * 180.0 / kPi) +
                         "°, expected a value in (90°, " + FormatSixDigits(stop * 180.0 / kPi) +
                         "°] (the nearer steering stop)");
    }
    if (!(std::isfinite(f.last_angle) && f.last_angle >= f.first_angle && f.last_angle <= stop)) {
      problems.push_back("controller.flips.last_angle_deg: found " +
                         FormatSixDigits(f.last_angle * 180.0 / kPi) +
                         "°, expected a value in [first_angle_deg = " +
                         FormatSixDigits(f.first_angle * 180.0 / kPi) + "°, " +
                         FormatSixDigits(stop * 180.0 / kPi) + "°]");
    }
  }
  if (!(std::isfinite(m.arrival_distance) && m.arrival_distance >= 0.0)) {
    problems.push_back("controller.monitors.arrival_distance_m: found " +
                       FormatSixDigits(m.arrival_distance) +
                       " m, expected a finite value >= 0 (0: no hold at the goal)");
  }
  param_check::RequireNonNegative(&problems, "controller.flips", "slow_margin_deg", f.slow_margin,
                                  "rad");
  if (!(f.slow_share > 0.0 && f.slow_share <= 1.0)) {
    problems.push_back("controller.flips.slow_share: found " + FormatSixDigits(f.slow_share) +
                       ", expected a share in (0, 1]");
  }
  param_check::RequireNonNegative(&problems, "controller.monitors", "max_reorientation_time_s",
                                  m.max_reorientation_time, "s");
  param_check::RequireNonNegative(&problems, "controller.monitors", "stop_brake_torque_nm",
                                  m.stop_brake_torque, "N m");
  param_check::RequireNonNegative(&problems, "controller.monitors", "pose_timeout_s",
                                  m.pose_timeout, "s");
  param_check::RequireNonNegative(&problems, "controller.monitors", "circulating_energy_window_s",
                                  m.circulating_energy_window, "s");
  param_check::RequireNonNegative(&problems, "controller.monitors",
                                  "circulating_energy_min_power_w", m.circulating_energy_min_power,
                                  "W");
  if (!(m.circulating_energy_share >= 0.0 && m.circulating_energy_share <= 1.0)) {
    problems.push_back("controller.monitors.circulating_energy_share: found " +
                       FormatSixDigits(m.circulating_energy_share) +
                       ", expected a share in [0, 1]");
  }
  param_check::RequireNonNegative(&problems, "controller.monitors", "steering_response_time_s",
                                  m.steering_response_time, "s");
  param_check::RequireNonNegative(&problems, "controller.monitors", "steering_response_error_deg",
                                  m.steering_response_error, "rad");
  param_check::RequireNonNegative(&problems, "controller.monitors", "steering_response_torque_nm",
                                  m.steering_response_torque, "N m");
  param_check::RequireNonNegative(&problems, "controller.monitors", "wheel_speed_stale_time_s",
                                  m.wheel_speed_stale_time, "s");
  param_check::RequireNonNegative(&problems, "controller.monitors", "stale_wheel_speed_rad_s",
                                  m.stale_wheel_speed, "rad/s");
  param_check::RequireNonNegative(&problems, "controller.monitors", "torque_loss_time_s",
                                  m.torque_loss_time, "s");
  param_check::RequireNonNegative(&problems, "controller.monitors", "torque_loss_fraction",
                                  m.torque_loss_fraction, "");
  param_check::RequireNonNegative(&problems, "controller.monitors", "torque_loss_min_torque_nm",
                                  m.torque_loss_min_torque, "N m");
  return problems;
}

MotionControllerModel MakeMotionController(const MotionControllerParams& params) {
  ThrowIfAnyText(Validate(params));
  MotionControllerModel model;
  model.params = params;
  model.params.steering_observer.period = params.period;
  model.params.wheel_observer.period = params.period;
  model.steering_observer = MakeSteeringObserverModel(model.params.steering_observer);
  model.wheel_observer = MakeWheelObserverModel(model.params.wheel_observer);
  model.wheel_count = params.layout.positions_B.size();
  model.loads = MakeWheelLoadModel(params.layout.positions_B);
  model.friction_recovery_gain = FrictionRecoveryGain(params.drive, params.period);
  model.circulating_gain =
      params.monitors.circulating_energy_window > 0.0
          ? -std::expm1(-params.period / params.monitors.circulating_energy_window)
          : 0.0;
  model.steering_target_filter = MakePt1Model(params.steering_target_filter, params.period);
  model.current_angle_filter = MakePt1Model(params.current_angle_filter, params.period);
  model.current_rotation_filter = MakePt1Model(params.current_rotation_filter, params.period);
  model.acceleration_filter = MakePt1Model(Pt1Params{params.drive.acceleration_filter}, params.period);
  const std::size_t n = model.wheel_count;
  const std::vector<Vector2>& r = params.layout.positions_B;
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t partner = n;
    if (params.flips.diagonal_pairs) {  // the wheel opposite i through the CoG, if any
      double best = 0.2 * r[i].norm();
      for (std::size_t j = 0; j < n; ++j) {
        if (j != i && (r[j] + r[i]).norm() < best) {
          best = (r[j] + r[i]).norm();
          partner = j;
        }
      }
    }
    model.flip_partner[i] = partner;
    const std::size_t slot = partner < i ? partner : i;  // a pair uses its first wheel's slot
    const double fraction = n > 1 ? static_cast<double>(slot) / static_cast<double>(n - 1) : 0.0;
    model.flip_threshold[i] =
        params.flips.first_angle + fraction * (params.flips.last_angle - params.flips.first_angle);
  }
  return model;
}

MotionControllerParams PresetControllerParams(ControllerPreset preset) {
  MotionControllerParams p;
  if (preset == ControllerPreset::kThesis) {
    p.steering_law = SteeringLaw::kThesis;
    p.drive.mode = DriveAllocation::kPerWheel;
    p.twist.body_angle.feed_forward = false;
    p.twist.speed.braking_deceleration = std::numeric_limits<double>::infinity();
    return p;
  }
  p.twist.direction.look_ahead_points = 80;
  p.twist.stop_turn_rate = 0.3;
  p.flips.slow_margin = 30.0 * kPi / 180.0;
  p.twist.body_angle.epsilon = 0.1;
  p.steering.p = 20.0;
  p.steering.U_s = 100.0;
  p.wheel.P_motion = 10.0;
  p.wheel.I_motion = 25.0;
  return p;
}

void RequestStop(MotionControllerState* state, double time) noexcept {
  if (state->mode != ControlMode::kTracking) return;
  state->mode = ControlMode::kStopping;
  if (state->fault_time < 0.0) state->fault_time = time;
}

namespace {

// Step and StepTwist: the twist comes from the twist block (table) or is given (commanded).
MotionControllerOutput StepImpl(const MotionControllerModel& model, const ReferenceTable* table,
                                const Twist2* commanded, const RobotMeasurement& measurement,
                                MotionControllerState* state) noexcept {
  const MotionControllerParams& p = model.params;
  const std::size_t n = model.wheel_count;
  const double dt = p.period;
  const double t = measurement.time;
  MotionControllerOutput out;

  // a robot without a valid measurement cannot be controlled: zero torques, brakes, fault
  if (!Finite(measurement, n)) {
    Monitor1(state, t, Monitor::kNonFinite, -1, true, 0.0, true, &out);
    for (std::size_t i = 0; i < n; ++i) {
      out.commands.brake_torque[i] = p.monitors.stop_brake_torque;
      state->wheels[i].steer_torque = 0.0;
      state->wheels[i].drive_torque = 0.0;
    }
    if (p.monitors.stop_on_fault) RequestStop(state, t);
    out.mode = state->mode;
    return out;
  }

  if (!state->initialised) {
    // start from where the wheels are: no start-up jump of the steering targets
    for (std::size_t i = 0; i < n; ++i) {
      const double delta = std::clamp(measurement.steer_angle[i], p.layout.min_steer_angle,
                                      p.layout.max_steer_angle);
      state->wheels[i].ik_angle = delta;
      state->wheels[i].steer_target = delta;
      state->wheels[i].target_filter = Pt1State{delta, true};
      state->wheels[i].speed_target = measurement.wheel_speed[i];
      // no earlier measurement: the first step does not count as a repeated value
      state->wheels[i].last_steer_angle = std::numeric_limits<double>::quiet_NaN();
      state->wheels[i].last_wheel_speed = std::numeric_limits<double>::quiet_NaN();
    }
    state->initialised = true;
  }

  // pose timeout: the localisation's stamp has not moved on for pose_timeout (an unstamped
  // measurement is not judged)
  if (!std::isnan(measurement.pose_time)) {
    state->pose_age = measurement.pose_time == state->last_pose_time ? state->pose_age + dt : 0.0;
    state->last_pose_time = measurement.pose_time;
    Monitor1(state, t, Monitor::kPoseTimeout, -1,
             p.monitors.pose_timeout > 0.0 && state->pose_age >= p.monitors.pose_timeout - 1e-12,
             state->pose_age, true, &out);
  }

  // wheels fighting each other: the motors' power in and what flows from wheel to wheel, by
  // the commands of the last period and the measured wheel speeds
  if (p.monitors.circulating_energy_window > 0.0) {
    double power_in = 0.0;
    double power_back = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double power = state->wheels[i].drive_torque * measurement.wheel_speed[i];
      if (power > 0.0) {
        power_in += power;
      } else {
        power_back -= power;
      }
    }
    const double k = model.circulating_gain;
    state->drive_power_in += k * (power_in - state->drive_power_in);
    state->circulating_power += k * (std::min(power_in, power_back) - state->circulating_power);
    const bool judged = state->drive_power_in > p.monitors.circulating_energy_min_power;
    const double share = judged ? state->circulating_power / state->drive_power_in : 0.0;
    Monitor1(state, t, Monitor::kCirculatingEnergy, -1,
             judged && share > p.monitors.circulating_energy_share, share, false, &out);
  }

  const double speed = measurement.velocity_W.norm();
  std::array<WheelCommand, kMaxControlWheels> ik{};
  std::array<double, kMaxControlWheels> previous{};

  if (state->mode == ControlMode::kTracking) {
    // twist of the robot (§4.3.4) or the commanded one, then the wheel targets (§4.3.5.1)
    if (commanded != nullptr) {
      out.twist_B = *commanded;
    } else {
      const TwistControllerInput twist_input{measurement.pose_W, measurement.velocity_W, t};
      out.twist = Step(p.twist, *table, twist_input, dt, &state->twist);
      out.twist_B = out.twist.twist_B;
    }
    for (std::size_t i = 0; i < n; ++i) previous[i] = state->wheels[i].ik_angle;
    if (p.flips.slow_margin > 0.0) {
      // slowing through the stops: the wheel nearest to the stop it approaches sets the pace
      double share = 1.0;
      for (std::size_t i = 0; i < n; ++i) {
        const WheelControlState& w = state->wheels[i];
        const bool towards_max = w.ik_step > 0.0;
        const double margin = towards_max ? p.layout.max_steer_angle - w.ik_angle
                                          : w.ik_angle - p.layout.min_steer_angle;
        if (w.ik_step != 0.0 && margin < p.flips.slow_margin) {
          share = std::min(share, std::max(p.flips.slow_share, margin / p.flips.slow_margin));
        }
      }
      out.twist_B = {share * out.twist_B.vx, share * out.twist_B.vy, share * out.twist_B.omega};
    }
    (void)InverseKinematics(p.layout, out.twist_B, std::span<const double>(previous.data(), n),
                            std::span<WheelCommand>(ik.data(), n));
    if (p.flips.staggered) StaggerFlips(model, *state, ik);
    if (commanded == nullptr) {
      Monitor1(state, t, Monitor::kSpeedDeviation, -1, out.twist.speed.deviation_error,
               out.twist.speed.reference_filtered - out.twist.speed.measured_filtered, true, &out);
      Monitor1(state, t, Monitor::kBodyAngleError, -1, out.twist.body_angle.error_flag,
               out.twist.body_angle.error, true, &out);
      // the goal is the last user point; distance in the plane (a robot that overran the goal
      // stands beyond the last row, where the along-path distance is clamped to 0)
      const std::vector<ReferenceRow>& rows = table->rows();
      const ReferenceRow& goal =
          table->user_rows().empty() ? rows.back() : rows[table->user_rows().back()];
      const double to_goal =
          Vector2(measurement.pose_W.x - goal.x, measurement.pose_W.y - goal.y).norm();
      if (p.monitors.arrival_distance > 0.0 && to_goal <= p.monitors.arrival_distance &&
          speed < p.monitors.standstill_speed && state->mode == ControlMode::kTracking) {
        state->mode = ControlMode::kArrived;
        for (std::size_t i = 0; i < n; ++i) state->wheels[i].wheel = WheelSpeedControllerState{};
      }
    }
  } else if (state->mode == ControlMode::kStopping && speed < p.monitors.standstill_speed) {
    state->mode = ControlMode::kStopped;
  }

  // the targets of every wheel first: the drive allocation needs them all
  std::array<double, kMaxControlWheels> target_rate_of{};
  std::array<bool, kMaxControlWheels> out_of_range_of{};
  for (std::size_t i = 0; i < n; ++i) {
    WheelControlState& w = state->wheels[i];
    WheelDiagnostics& d = out.wheels[i];
    const double delta = measurement.steer_angle[i];

    // targets: PT1 on the IK angle while tracking; frozen angle and a speed ramp while stopping
    double& target_rate = target_rate_of[i];
    if (state->mode == ControlMode::kTracking) {
      // an IK flip (a jump of the target by more than 90°) starts a re-orientation
      if (IsFlip(ik[i])) {
        w.reorientation_time = 0.0;
      }
      w.ik_step = IsFlip(ik[i]) ? 0.0 : ik[i].steer_angle - w.ik_angle;
      w.ik_angle = ik[i].steer_angle;
      w.steer_target = Step(model.steering_target_filter, ik[i].steer_angle, &w.target_filter);
      target_rate = Derivative(model.steering_target_filter, ik[i].steer_angle, w.target_filter);
      w.speed_target = ik[i].wheel_rate;
      if (w.reorientation_time >= 0.0) {
        w.speed_target *= std::max(std::cos(w.steer_target - delta), 0.0);
      }
      const bool out_of_range = ik[i].unreachable || ik[i].steer_angle < p.layout.min_steer_angle ||
                                ik[i].steer_angle > p.layout.max_steer_angle;
      out_of_range_of[i] = out_of_range;
    } else if (state->mode == ControlMode::kStopping) {
      w.speed_target =
          TowardsZero(w.speed_target, p.monitors.stop_deceleration / p.layout.wheel_radius * dt);
    } else {
      w.speed_target = 0.0;
    }
    d.steer_target = w.steer_target;
    d.steer_target_rate = target_rate;
    d.speed_target = w.speed_target;
  }

  // wheel speed: observers, then the PI loops, each on its own or allocated by load
  std::array<WheelObserverOutput, kMaxControlWheels> wo{};
  std::array<WheelSpeedControllerOutput, kMaxControlWheels> wc{};
  for (std::size_t i = 0; i < n; ++i) {
    WheelControlState& w = state->wheels[i];
    wo[i] = Step(model.wheel_observer, {measurement.wheel_speed[i], w.drive_torque}, dt,
                 &w.wheel_observer);
  }
  if (p.drive.mode == DriveAllocation::kPerWheel) {
    for (std::size_t i = 0; i < n; ++i) {
      WheelControlState& w = state->wheels[i];
      wc[i] = Step(p.wheel, {w.speed_target, measurement.wheel_speed[i], wo[i].restoring_torque},
                   dt, &w.wheel);
    }
  } else {
    const BodyMotion motion = EstimateBodyMotion(model, measurement, dt, state);
    std::array<double, kMaxControlWheels> loads{};
    std::array<WheelSpeedControllerInput, kMaxControlWheels> inputs{};
    std::array<WheelSpeedControllerState, kMaxControlWheels> states{};
    std::array<bool, kMaxControlWheels> rolling_free{};
    std::array<double, kMaxControlWheels> ground_rates{};
    std::array<double, kMaxControlWheels> capacity{};
    const std::span<const Vector2> positions(p.layout.positions_B.data(), n);
    EstimateWheelLoads(p.drive, model.loads, positions, motion.acceleration_B,
                       std::span<double>(loads.data(), n));
    for (std::size_t i = 0; i < n; ++i) {
      inputs[i] = {state->wheels[i].speed_target, measurement.wheel_speed[i],
                   wo[i].restoring_torque};
      states[i] = state->wheels[i].wheel;
      rolling_free[i] = state->wheels[i].reorientation_time >= 0.0;
      // the wheel centre's measured velocity along the wheel's heading, as a wheel rate
      const Vector2& r = p.layout.positions_B[i];
      const Vector2 centre = motion.velocity_B + motion.yaw_rate * Vector2(-r.y(), r.x());
      ground_rates[i] = centre.dot(UnitVector(measurement.steer_angle[i])) / p.layout.wheel_radius;
      // the wheel's friction as far as its slip shows it; the weight is what it can carry
      double& mu = state->wheels[i].friction_estimate;
      if (mu < 0.0) mu = p.drive.nominal_friction;
      const bool slipping =
          BeyondSlipBand(p.drive.slip, measurement.wheel_speed[i], ground_rates[i]);
      mu = UpdateFrictionEstimate(p.drive, mu, slipping && !rolling_free[i], wo[i].restoring_torque,
                                  p.layout.wheel_radius, loads[i], model.friction_recovery_gain);
      out.wheels[i].friction_estimate = mu;
      capacity[i] = loads[i] * mu;
      out.wheels[i].load_estimate = loads[i];
    }
    // the motion asked for (the last one while stopping)
    const Twist2& twist = out.twist_B;
    const Eigen::Vector3d asked(twist.vx, twist.vy, twist.omega * DriveLength(positions));
    if (state->mode == ControlMode::kTracking && asked.norm() > 1e-3) {
      state->drive_direction = asked.normalized();
    }
    StepAllocatedWheels(p.wheel, positions,
                        std::span<const double>(measurement.steer_angle.data(), n),
                        std::span<const double>(capacity.data(), n), state->drive_direction,
                        p.drive.slip, std::span<const double>(ground_rates.data(), n),
                        std::span<const bool>(rolling_free.data(), n),
                        std::span<const WheelSpeedControllerInput>(inputs.data(), n), dt,
                        std::span<WheelSpeedControllerState>(states.data(), n),
                        std::span<WheelSpeedControllerOutput>(wc.data(), n));
    for (std::size_t i = 0; i < n; ++i) state->wheels[i].wheel = states[i];
  }

  for (std::size_t i = 0; i < n; ++i) {
    WheelControlState& w = state->wheels[i];
    WheelDiagnostics& d = out.wheels[i];
    const double delta = measurement.steer_angle[i];
    const double omega = measurement.wheel_speed[i];
    const double target_rate = target_rate_of[i];
    if (state->mode == ControlMode::kTracking) {
      Monitor1(state, t, Monitor::kSteeringRange, static_cast<int>(i), out_of_range_of[i],
               ik[i].steer_angle, true, &out);
    }

    // steering: observer on the torque held over the last period, then the sliding mode
    const SteeringObserverOutput so =
        Step(model.steering_observer, {delta, w.steer_torque}, dt, &w.steering_observer);
    double feed_forward = so.restoring_torque;
    if (p.steering_law == SteeringLaw::kEquivalentControl) {
      feed_forward += p.steering.inertia * p.steering.p * (target_rate - so.rate);
    }
    const double integral_before = w.steering.integral;
    const SteeringControllerOutput sc = Step(
        p.steering, {w.steer_target, target_rate, delta, so.rate, feed_forward}, dt, &w.steering);
    // a re-orientation is a slew far from the sliding surface: the super-twisting integral
    // would wind up over it and overshoot the new angle, so it holds its value meanwhile
    if (w.reorientation_time >= 0.0) w.steering.integral = integral_before;
    d.steer_restoring_torque = so.restoring_torque;
    d.sigma = sc.sigma;
    d.steer_saturated = sc.saturated;

    d.drive_restoring_torque = wo[i].restoring_torque;
    d.drive_saturated = wc[i].saturated;

    double steer_torque = sc.torque;
    double drive_torque = wc[i].torque;
    double brake_torque = 0.0;
    if (state->mode == ControlMode::kStopped || state->mode == ControlMode::kArrived) {
      drive_torque = 0.0;
      brake_torque = p.monitors.stop_brake_torque;
    }
    const bool finite = std::isfinite(steer_torque) && std::isfinite(drive_torque);
    Monitor1(state, t, Monitor::kNonFinite, static_cast<int>(i), !finite, 0.0, true, &out);
    if (!finite) {
      steer_torque = 0.0;
      drive_torque = 0.0;
      brake_torque = p.monitors.stop_brake_torque;
    }

    // monitors of the wheel (§4.3.5.2–4.3.5.3)
    const double angle_error =
        Step(model.current_angle_filter, sc.angle_error, &w.angle_monitor_filter);
    bool reorienting = false;
    if (w.reorientation_time >= 0.0) {
      w.reorientation_time += dt;
      // there when the wheel is near the flipped IK angle itself (not only its filtered target)
      // and the monitor's filtered error has come down too
      const double half_bound = 0.5 * p.steering.max_angle_error;
      if ((std::abs(WrapToPi(w.ik_angle - delta)) < half_bound &&
           std::abs(angle_error) < half_bound) ||
          w.reorientation_time > p.monitors.max_reorientation_time) {
        w.reorientation_time = -1.0;  // there, or out of time: the monitors judge again
      } else {
        reorienting = true;
      }
    }
    d.reorienting = reorienting;
    Monitor1(state, t, Monitor::kSteeringAngleError, static_cast<int>(i),
             !reorienting && std::abs(angle_error) > p.steering.max_angle_error, angle_error, true,
             &out);
    w.saturation_time = sc.saturated && !reorienting ? w.saturation_time + dt : 0.0;
    Monitor1(state, t, Monitor::kSteeringTorqueSaturation, static_cast<int>(i),
             sc.saturated && w.saturation_time >= p.monitors.steering_saturation_time - 1e-12,
             sc.unsaturated_torque, true, &out);
    Monitor1(state, t, Monitor::kDriveTorqueSaturation, static_cast<int>(i),
             wc[i].saturation_warning, wc[i].unsaturated_torque, false, &out);
    const double speed_error =
        Step(model.current_rotation_filter, wc[i].speed_error, &w.rotation_monitor_filter);
    Monitor1(state, t, Monitor::kWheelSpeedError, static_cast<int>(i),
             !reorienting && std::abs(speed_error) > p.wheel.max_speed_error, speed_error, false,
             &out);

    // monitors of faults the thesis does not watch for (docs/closed_loop.md, "Fault injection"),
    // judged on the measurements and on the commands of the last period (w.*_torque)
    const MonitorParams& mp = p.monitors;
    auto held = [dt](bool condition, double* time) {
      *time = condition ? *time + dt : 0.0;
      return *time;
    };
    const bool steer_still = delta == w.last_steer_angle &&
                             std::abs(w.steer_target - delta) > mp.steering_response_error;
    if (!steer_still) w.steer_still_torque = w.steer_torque;  // the command it stops under
    const double still = held(steer_still, &w.steer_still_time);
    Monitor1(state, t, Monitor::kSteeringResponse, static_cast<int>(i),
             mp.steering_response_time > 0.0 && still >= mp.steering_response_time - 1e-12 &&
                 std::abs(w.steer_torque - w.steer_still_torque) > mp.steering_response_torque,
             w.steer_target - delta, true, &out);
    const bool wheel_still = omega == w.last_wheel_speed && std::abs(omega) > mp.stale_wheel_speed;
    const double stale = held(wheel_still, &w.wheel_still_time);
    Monitor1(state, t, Monitor::kWheelSpeedStale, static_cast<int>(i),
             mp.wheel_speed_stale_time > 0.0 && stale >= mp.wheel_speed_stale_time - 1e-12, omega,
             true, &out);
    w.last_steer_angle = delta;
    w.last_wheel_speed = omega;
    auto lost = [&mp](double effort, double demand) {
      return !std::isnan(effort) && std::abs(demand) >= mp.torque_loss_min_torque &&
             std::abs(effort) < mp.torque_loss_fraction * std::abs(demand);
    };
    const double steer_lost =
        held(lost(measurement.steer_effort[i], w.steer_torque), &w.steer_loss_time);
    Monitor1(state, t, Monitor::kSteeringTorqueLoss, static_cast<int>(i),
             mp.torque_loss_time > 0.0 && steer_lost >= mp.torque_loss_time - 1e-12,
             measurement.steer_effort[i], true, &out);
    const bool motor_can = std::abs(omega) < 0.99 * mp.motor_top_wheel_speed &&
                           (mp.motor_regenerative || w.drive_torque * omega >= 0.0);
    const double drive_lost =
        held(motor_can && lost(measurement.drive_effort[i], w.drive_torque / p.wheel.gear_ratio),
             &w.drive_loss_time);
    Monitor1(state, t, Monitor::kDriveTorqueLoss, static_cast<int>(i),
             mp.torque_loss_time > 0.0 && drive_lost >= mp.torque_loss_time - 1e-12,
             measurement.drive_effort[i], true, &out);

    w.steer_torque = steer_torque;
    w.drive_torque = drive_torque;
    out.commands.steer_torque[i] = steer_torque;
    out.commands.drive_torque[i] = drive_torque;
    out.commands.motor_torque[i] = drive_torque / p.wheel.gear_ratio;
    out.commands.brake_torque[i] = brake_torque;
  }

  if (out.fault && p.monitors.stop_on_fault) RequestStop(state, t);
  out.mode = state->mode;
  return out;
}

}  // namespace

MotionControllerOutput Step(const MotionControllerModel& model, const ReferenceTable& table,
                            const RobotMeasurement& measurement,
                            MotionControllerState* state) noexcept {
  return StepImpl(model, &table, nullptr, measurement, state);
}

MotionControllerOutput StepTwist(const MotionControllerModel& model, const Twist2& twist_B,
                                 const RobotMeasurement& measurement,
                                 MotionControllerState* state) noexcept {
  // a non-finite command is a fault like a non-finite measurement: stop, do not steer to NaN
  if (!(std::isfinite(twist_B.vx) && std::isfinite(twist_B.vy) && std::isfinite(twist_B.omega))) {
    RobotMeasurement invalid = measurement;
    invalid.pose_W.x = std::numeric_limits<double>::quiet_NaN();
    return StepImpl(model, nullptr, &twist_B, invalid, state);
  }
  return StepImpl(model, nullptr, &twist_B, measurement, state);
}

}  // namespace omnisteer::motion_control
