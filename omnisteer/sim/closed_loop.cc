#include "omnisteer/sim/closed_loop.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/core/pt1.h"
#include "omnisteer/core/units.h"
#include "omnisteer/scenario/yaml_reader.h"
#include "omnisteer/tracking/locator.h"

namespace omnisteer::sim {

namespace {


// largest (or smallest) y of the footprint polygon within the slab x ∈ [a, b]
bool SlabExtent(const std::array<Vector2, 4>& corners, double a, double b, double* y_max,
                double* y_min) {
  bool any = false;
  auto take = [&](double y) {
    *y_max = any ? std::max(*y_max, y) : y;
    *y_min = any ? std::min(*y_min, y) : y;
    any = true;
  };
  for (int k = 0; k < 4; ++k) {
    const Vector2& p = corners[k];
    const Vector2& q = corners[(k + 1) % 4];
    if (p.x() >= a && p.x() <= b) take(p.y());
    for (double x : {a, b}) {
      if ((p.x() - x) * (q.x() - x) < 0.0)
        take(p.y() + (q.y() - p.y()) * (x - p.x()) / (q.x() - p.x()));
    }
  }
  return any;
}

}  // namespace

Footprint VehicleFootprint(const plant::VehicleParams& vehicle) {
  Footprint f{-1e9, 1e9, -1e9, 1e9};
  const double r = vehicle.tyre.dimension.unloaded_radius;
  const double half_width = 0.5 * vehicle.tyre.dimension.width;
  for (const plant::WheelParams& w : vehicle.wheels) {
    f.front = std::max(f.front, w.position_B.x() + r);
    f.rear = std::min(f.rear, w.position_B.x() - r);
    f.left = std::max(f.left, w.position_B.y() + half_width);
    f.right = std::min(f.right, w.position_B.y() - half_width);
  }
  return f;
}

bool IsWholeMultiple(double step, double plant_step) noexcept {
  if (!(step > 0.0) || !(plant_step > 0.0)) return false;
  const double ratio = step / plant_step;
  return std::abs(ratio - std::round(ratio)) <= 1e-6 * ratio && std::round(ratio) >= 1.0;
}

WheelLayout VehicleLayout(const plant::VehicleParams& vehicle, WheelLayout base) {
  base.positions_B.clear();
  base.names.clear();
  for (const plant::WheelParams& w : vehicle.wheels) {
    base.positions_B.push_back(w.position_B);
    base.names.push_back(w.name);
  }
  if (!vehicle.wheels.empty()) {
    base.min_steer_angle = vehicle.wheels.front().min_steer_angle;
    base.max_steer_angle = vehicle.wheels.front().max_steer_angle;
  }
  return base;
}

VehicleLimits VehicleLimitsOf(const plant::VehicleModel& model,
                              std::shared_ptr<const plant::Road> road) {
  const plant::VehicleParams& vehicle = model.params();
  const plant::VehicleDerived& derived = model.derived();
  VehicleLimits limits;
  limits.mass = vehicle.mass;
  limits.cog_height = vehicle.cog_height;
  limits.gravity = vehicle.gravity;
  const std::size_t n = vehicle.wheels.size();
  double deflection = 0.0;
  double spin_inertia = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    deflection += derived.static_deflection[i];
    spin_inertia += derived.spin_inertia[i];
  }
  deflection /= static_cast<double>(std::max<std::size_t>(1, n));
  limits.wheel_radius = plant::EffectiveRollingRadius(vehicle, deflection);
  limits.spin_inertia = spin_inertia;
  const plant::MotorParams& m = vehicle.motor;
  limits.motor_peak_torque = m.peak_torque;
  limits.gear_ratio = m.gear_ratio;
  limits.gear_efficiency = m.gear_efficiency;
  limits.base_wheel_speed = m.base_wheel_speed;
  limits.max_wheel_speed = m.max_wheel_speed;
  limits.regenerative = m.regenerative;
  limits.brake_torque = vehicle.brake.max_torque;
  limits.rolling_resistance_arm = derived.rolling_resistance_arm;
  limits.air_drag_area = vehicle.air_drag_area;
  limits.air_density = vehicle.air_density;
  limits.tyre_friction_x = derived.peak_friction_x;
  limits.tyre_friction_y = derived.peak_friction_y;
  if (road) {
    limits.road_mu = road->UniformSample().mu;
    if (!road->IsUniform()) {
      limits.road_mu_at = [road](double x, double y) { return road->At(x, y).mu; };
    }
  }
  return limits;
}

std::vector<ConeWindow> MakeConeWindows(const Iso3888Track& track) {
  std::vector<ConeWindow> windows(track.cones.size());
  for (std::size_t i = 0; i < track.cones.size(); ++i) {
    const Cone& cone = track.cones[i];
    ConeWindow& w = windows[i];
    w.y = cone.y;
    // the lane and the line the cone stands on
    const LaneBoundary* lane = nullptr;
    for (const LaneBoundary& l : track.lanes) {
      if (cone.x < l.x_start - 1e-9 || cone.x > l.x_end + 1e-9) continue;
      if (std::abs(cone.y - l.y_left) < 1e-9) {
        lane = &l;
        w.left = true;
      } else if (std::abs(cone.y - l.y_right) < 1e-9) {
        lane = &l;
        w.left = false;
      }
    }
    if (lane == nullptr) continue;
    // spacing: the nearest neighbour on the same line
    double spacing = lane->x_end - lane->x_start;
    for (std::size_t j = 0; j < track.cones.size(); ++j) {
      if (j == i || std::abs(track.cones[j].y - cone.y) > 1e-9) continue;
      const double d = std::abs(track.cones[j].x - cone.x);
      if (track.cones[j].x >= lane->x_start - 1e-9 && track.cones[j].x <= lane->x_end + 1e-9 &&
          d > 1e-9) {
        spacing = std::min(spacing, d);
      }
    }
    w.on_lane = true;
    w.x_min = std::max(lane->x_start, cone.x - 0.5 * spacing);
    w.x_max = std::min(lane->x_end, cone.x + 0.5 * spacing);
  }
  return windows;
}

SortedConeWindows SortConeWindows(const std::vector<ConeWindow>& windows) {
  SortedConeWindows sorted;
  for (std::size_t i = 0; i < windows.size(); ++i) {
    if (windows[i].on_lane) sorted.cone.push_back(i);
  }
  std::stable_sort(sorted.cone.begin(), sorted.cone.end(), [&](std::size_t a, std::size_t b) {
    return windows[a].x_min < windows[b].x_min;
  });
  for (const std::size_t i : sorted.cone) {
    sorted.windows.push_back(windows[i]);
    sorted.max_width = std::max(sorted.max_width, windows[i].x_max - windows[i].x_min);
  }
  return sorted;
}

int CountConesHit(const SortedConeWindows& windows, const Footprint& footprint, const Pose2& pose,
                  std::vector<char>* hit) noexcept {
  if (windows.windows.empty()) return 0;  // no ISO 3888-2 track
  // the footprint lies within its circumcircle about the CoG: a window the circle does not
  // reach, or whose line it does not cross, is not touched (the exact test below would say
  // the same), and while no window is left the corners are not computed
  const double reach_x = std::max(footprint.front, -footprint.rear);
  const double reach_y = std::max(footprint.left, -footprint.right);
  const double reach = std::sqrt(reach_x * reach_x + reach_y * reach_y) + 1e-9;
  const std::vector<ConeWindow>& w_sorted = windows.windows;
  // windows that start before x − reach − (widest window) end before x − reach
  const auto first =
      std::lower_bound(w_sorted.begin(), w_sorted.end(), pose.x - reach - windows.max_width,
                       [](const ConeWindow& w, double x) { return w.x_min < x; });
  std::array<Vector2, 4> corners;
  double fx_min = 0.0, fx_max = 0.0;
  bool have_corners = false;
  int newly = 0;
  for (auto it = first; it != w_sorted.end() && it->x_min <= pose.x + reach; ++it) {
    const ConeWindow& w = *it;
    const std::size_t cone = windows.cone[static_cast<std::size_t>(it - w_sorted.begin())];
    if (cone >= hit->size() || (*hit)[cone] || pose.x - reach > w.x_max ||
        (w.left ? pose.y + reach <= w.y : pose.y - reach >= w.y)) {
      continue;
    }
    if (!have_corners) {
      const double c = std::cos(pose.theta), s = std::sin(pose.theta);
      auto world = [&](double x, double y) {
        return Vector2(pose.x + c * x - s * y, pose.y + s * x + c * y);
      };
      corners = {world(footprint.front, footprint.left), world(footprint.rear, footprint.left),
                 world(footprint.rear, footprint.right), world(footprint.front, footprint.right)};
      fx_min = fx_max = corners[0].x();
      for (const Vector2& p : corners) {
        fx_min = std::min(fx_min, p.x());
        fx_max = std::max(fx_max, p.x());
      }
      have_corners = true;
    }
    if (fx_max < w.x_min || fx_min > w.x_max) continue;
    double y_max = 0.0, y_min = 0.0;
    if (!SlabExtent(corners, w.x_min, w.x_max, &y_max, &y_min)) continue;
    if ((w.left && y_max > w.y) || (!w.left && y_min < w.y)) {
      (*hit)[cone] = 1;
      ++newly;
    }
  }
  return newly;
}

plant::VehicleState InitialStateOnTable(const plant::VehicleModel& vehicle,
                                        const plant::Road& road, const ReferenceTable& table) {
  if (table.user_point_count() == 0) throw InputError("trajectory", "the reference is empty");
  const ReferenceRow& r = table.rows()[table.user_rows().front()];
  const double psi = std::atan2(r.ty, r.tx);
  const double yaw = psi - r.beta;
  // the velocity points along ψ, i.e. at β in the body frame: wheels at β, speed along body x
  // only in car mode (InitialState moves along body x)
  std::vector<double> angles(vehicle.wheel_count(), r.beta);
  const double speed = std::abs(r.beta) < 1e-12 ? r.v : 0.0;
  return plant::InitialState(vehicle, road, Pose2{r.x, r.y, yaw}, speed, angles);
}

ClosedLoopSetup MakeClosedLoopSetup(std::string name, const plant::VehicleModel& vehicle,
                                    std::shared_ptr<const plant::Road> road,
                                    const plant::VehicleState& initial_state, ClosedLoopSpec spec,
                                    double duration, double plant_step, double controller_period,
                                    double output_step) {
  ClosedLoopSetup setup;
  setup.name = std::move(name);
  setup.vehicle = vehicle;
  const plant::VehicleParams& v = vehicle.params();
  setup.road = std::move(road);
  setup.initial_state = initial_state;
  setup.duration = duration;
  setup.plant_step = plant_step;
  {
    Diagnostics problems;
    if (!IsWholeMultiple(controller_period, plant_step)) {
      problems.Add("controller.period_s", "found " + FormatNumber(controller_period) +
                                              " s, expected a whole multiple of plant_step (" +
                                              FormatNumber(plant_step) + " s)");
    }
    problems.AddTexts(Validate(spec.sensors));
    problems.AddTexts(
        ValidateFaults(spec.faults, duration, static_cast<int>(v.wheels.size())));
    if (!spec.command && spec.table.size() < 4) {
      problems.Add("trajectory", "the reference has fewer than 4 rows");
    }
    if (spec.command) {
      if (!(spec.command->speed_filter >= 0.0 && std::isfinite(spec.command->speed_filter))) {
        problems.Add("command.speed_filter_s", "found " + FormatNumber(spec.command->speed_filter) +
                                                   ", expected a time constant ≥ 0 s");
      }
    }
    problems.ThrowIfAny();
  }
  setup.controller_every = std::max<long long>(1, std::llround(controller_period / plant_step));
  setup.output_every = std::max<long long>(1, std::llround(output_step / plant_step));
  setup.tick_count = std::llround(duration / plant_step);

  // the controller's kinematics are the vehicle's: wheel positions, stops, rolling radius
  motion_control::MotionControllerParams& c = spec.controller;
  c.period = controller_period;
  c.layout = VehicleLayout(v, c.layout);
  double deflection = 0.0;
  for (std::size_t i = 0; i < v.wheels.size(); ++i) {
    deflection += vehicle.derived().static_deflection[i];
  }
  deflection /= static_cast<double>(std::max<std::size_t>(1, v.wheels.size()));
  c.layout.wheel_radius = plant::EffectiveRollingRadius(v, deflection);
  c.wheel.gear_ratio = v.motor.gear_ratio;
  if (std::isnan(c.twist.speed.braking_deceleration)) {
    // the braking curve at 80 % of the deceleration the drive motors give (speed_controller.h)
    const plant::MotorParams& motor = v.motor;
    const double force = static_cast<double>(v.wheels.size()) * motor.peak_torque *
                         motor.gear_ratio * motor.gear_efficiency / c.layout.wheel_radius;
    c.twist.speed.braking_deceleration = 0.8 * force / v.mass;
  }
  c.drive.mass = v.mass;
  c.drive.cog_height = v.cog_height;
  c.drive.gravity = v.gravity;
  c.monitors.motor_top_wheel_speed = v.motor.max_wheel_speed;
  c.monitors.motor_regenerative = v.motor.regenerative;
  setup.controller = motion_control::MakeMotionController(c);
  setup.spec = std::move(spec);
  return setup;
}

namespace {

// The motion controller as the driver of the run loop (run_loop.h), with the fault injection and
// the tracking metrics of the file comment of closed_loop.h
class ClosedLoopDriver {
 public:
  static constexpr RunKind kKind = RunKind::kClosedLoop;
  static constexpr EndTime kEndTime = EndTime::kStartPlusStep;

  explicit ClosedLoopDriver(const ClosedLoopSetup& setup)
      : setup_(setup),
        table_(setup.spec.table),
        n_(setup.vehicle.wheel_count()),
        tracking_(!setup.spec.command.has_value()),
        locator_params_(setup.spec.controller.twist.locator),
        footprint_(VehicleFootprint(setup.vehicle.params())),
        cone_hit_(setup.spec.track ? setup.spec.track->cones.size() : 0, 0),
        cone_windows_(SortConeWindows(setup.spec.track ? MakeConeWindows(*setup.spec.track)
                                                       : std::vector<ConeWindow>{})),
        goal_(tracking_ ? table_.rows()[table_.user_rows().back()] : ReferenceRow{}),
        goal_tolerance_squared_(Square(setup.spec.goal_tolerance)),
        speed_filter_(MakePt1Model(Pt1Params{tracking_ ? 0.0 : setup.spec.command->speed_filter},
                                   static_cast<double>(setup.controller_every) * setup.plant_step)),
        ideal_(OutputOfState(setup.vehicle, setup.initial_state).pose),
        controller_dt_(static_cast<double>(setup.controller_every) * setup.plant_step),
        faults_(setup.spec.faults),
        have_faults_(!faults_.empty()) {
    // without noise, rounding or delay on the position the controller's locator sees the true
    // position; while it locates every controller step from the same state as the metric's,
    // its result is taken instead of a second search
    const SensorParams& sensors = setup.spec.sensors;
    exact_position_ = sensors.position.noise == 0.0 && sensors.position.quantum == 0.0 &&
                      sensors.delay_periods <= 0;
    // the controller steers every wheel
    for (std::size_t i = 0; i < n_; ++i) demands_[i].steered = true;
  }

  // at the controller ticks: measure, step the controller (or the commanded twist), the
  // tracking metrics on the true position
  const plant::VehicleInput& Command(long long tick, double t,
                                     const plant::VehicleState& /*state*/,
                                     const plant::VehicleOutput& output) noexcept {
    if (tick % setup_.controller_every != 0) return input_;
    if (have_faults_) {
      sensor_faults_ = SensorFaults{};
      for (const FaultSpec& f : faults_) {
        if (!FaultActive(f, t)) continue;
        const auto w = static_cast<std::size_t>(std::max(f.wheel, 0));
        if (f.type == FaultType::kSteeringAngleSensorFrozen) sensor_faults_.steer_angle_frozen[w] = true;
        if (f.type == FaultType::kWheelSpeedSensorFrozen) sensor_faults_.wheel_speed_frozen[w] = true;
        if (f.type == FaultType::kPoseDropout) sensor_faults_.pose_dropout = true;
      }
    }
    const motion_control::RobotMeasurement m = Measure(
        setup_.spec.sensors, output, t, &sensor_state_, have_faults_ ? &sensor_faults_ : nullptr);
    const bool controller_locates = controller_state_.mode == motion_control::ControlMode::kTracking;
    if (tracking_) {
      command_ = motion_control::Step(setup_.controller, table_, m, &controller_state_);
    } else {
      const TwistCommandSpec& c = *setup_.spec.command;
      const double v = Step(speed_filter_, EvaluateProfile(c.speed, t).value, &speed_filter_state_);
      const double direction = EvaluateProfile(c.direction, t).value;
      const double omega = EvaluateProfile(c.yaw_rate, t).value;
      const Twist2 twist{v * std::cos(direction), v * std::sin(direction), omega};
      command_ = motion_control::StepTwist(setup_.controller, twist, m, &controller_state_);
      // the pose the command leads to, followed exactly (reference of the time series)
      const double heading = ideal_.theta + direction;
      commanded_reference_.x = ideal_.x;
      commanded_reference_.y = ideal_.y;
      commanded_reference_.tx = std::cos(heading);
      commanded_reference_.ty = std::sin(heading);
      commanded_reference_.beta = direction;
      commanded_reference_.v = v;
      commanded_reference_.t = t;
      ideal_.x += controller_dt_ * v * std::cos(heading);
      ideal_.y += controller_dt_ * v * std::sin(heading);
      ideal_.theta += controller_dt_ * omega;
    }
    for (std::size_t i = 0; i < n_; ++i) {
      input_.steer_torque[i] = command_.commands.steer_torque[i];
      input_.motor_torque[i] = command_.commands.motor_torque[i];
      input_.brake_torque[i] = command_.commands.brake_torque[i];
      demands_[i].steer_target = command_.wheels[i].steer_target;
      demands_[i].steer_torque_demand = command_.commands.steer_torque[i];
      demands_[i].steer_saturated = command_.wheels[i].steer_saturated;
      max_abs_drive_torque_command_ =
          std::max(max_abs_drive_torque_command_, std::abs(command_.commands.drive_torque[i]));
    }
    // metrics of the tracking on the true position
    if (tracking_) {
      if (exact_position_ && locators_in_step_ && controller_locates &&
          command_.twist.location.valid) {
        // the controller's locator, from the same state, saw the true position: its result
        // is the metric's, and its state is kept for the steps it does not locate
        cross_track_ = command_.twist.location.cross_track_error;
        locator_state_ = controller_state_.twist.locator;
      } else {
        const LocatorOutput where =
            Step(locator_params_, table_, Vector2(output.pose.x, output.pose.y), &locator_state_);
        cross_track_ = where.cross_track_error;
        locators_in_step_ = false;
      }
    }
    if (tracking_ && controller_state_.mode == motion_control::ControlMode::kTracking) {
      max_abs_cross_track_error_ = std::max(max_abs_cross_track_error_, std::abs(cross_track_));
      sum_sq_ += cross_track_ * cross_track_;
      ++samples_;
      max_abs_body_angle_error_ =
          std::max(max_abs_body_angle_error_, std::abs(command_.twist.body_angle.error));
    }
    return input_;
  }

  // the plant-side faults at the step's start time t (see the file comment of closed_loop.h)
  const plant::VehicleInput& Plant(double t, const plant::VehicleInput& input) noexcept {
    if (!have_faults_) return input;
    faulted_input_ = input;
    for (const FaultSpec& f : faults_) {
      if (!FaultActive(f, t)) continue;
      const auto w = static_cast<std::size_t>(std::max(f.wheel, 0));
      switch (f.type) {
        case FaultType::kSteeringMotorBlocked:
          faulted_input_.steer_held[w] = true;
          break;
        case FaultType::kSteeringMotorLost:
          faulted_input_.steer_torque[w] = 0.0;
          break;
        case FaultType::kDriveMotorLost:
          faulted_input_.motor_torque[w] = 0.0;
          break;
        case FaultType::kMuDrop:
          for (std::size_t i = 0; i < n_; ++i) {
            if (f.wheel < 0 || i == w) faulted_input_.friction_override[i] = f.value;
          }
          break;
        default:
          break;  // the sensor faults act at the controller samples
      }
    }
    return faulted_input_;
  }

  std::span<const WheelDemand> Demands() const noexcept { return {demands_.data(), n_}; }

  // cones every plant step; the controller's stop and the goal end the run
  bool AfterStep(const plant::VehicleOutput& output, double t_end, Termination* termination,
                 std::string* detail) {
    CountConesHit(cone_windows_, footprint_, output.pose, &cone_hit_);
    if (controller_state_.mode == motion_control::ControlMode::kStopped) {
      *termination = Termination::kMonitorFault;
      *detail = fmt::format("fault at t = {:.3f} s, stopped at t = {:.3f} s",
                            controller_state_.fault_time, t_end);
      return true;
    }
    if (tracking_ &&
        (controller_state_.mode == motion_control::ControlMode::kTracking ||
         controller_state_.mode == motion_control::ControlMode::kArrived) &&
        Square(output.pose.x - goal_.x) + Square(output.pose.y - goal_.y) <=
            goal_tolerance_squared_ &&
        output.speed < setup_.spec.controller.monitors.standstill_speed) {
      *termination = Termination::kGoalReached;
      *detail = fmt::format("goal reached at t = {:.3f} s", t_end);
      time_to_goal_ = t_end;
      return true;
    }
    return false;
  }

  void Describe(double t, RunSample* sample) const {
    sample->controller = &command_;
    sample->reference = tracking_ ? table_.AtTime(t) : commanded_reference_;
    sample->cross_track_error = cross_track_;
  }

  Termination AtDuration(std::string* detail) const {
    if (controller_state_.fault_time >= 0.0) {
      *detail = fmt::format("fault at t = {:.3f} s, duration ended during the controlled stop",
                            controller_state_.fault_time);
      return Termination::kMonitorFault;
    }
    *detail = fmt::format("duration of {} s reached", setup_.duration);
    return Termination::kDuration;
  }

  // the closed-loop figures of the run, on top of the metrics
  void Summarize(const plant::VehicleOutput& output, ClosedLoopSummary* result) const {
    result->tracking = tracking_;
    result->max_abs_cross_track_error_m = max_abs_cross_track_error_;
    result->rms_cross_track_error_m =
        samples_ > 0 ? std::sqrt(sum_sq_ / static_cast<double>(samples_)) : 0.0;
    result->final_position_error_m =
        tracking_ ? std::hypot(output.pose.x - goal_.x, output.pose.y - goal_.y) : 0.0;
    result->max_abs_body_angle_error_rad = max_abs_body_angle_error_;
    result->max_abs_drive_torque_command_nm = max_abs_drive_torque_command_;
    result->time_to_goal_s = time_to_goal_;
    if (setup_.spec.track) {
      result->cones_hit = static_cast<int>(std::count(cone_hit_.begin(), cone_hit_.end(), 1));
    }
    const motion_control::MonitorLog& log = controller_state_.log;
    result->monitor_events.assign(log.events.begin(), log.events.begin() + log.count);
    result->monitor_events_dropped = log.dropped;
  }

 private:
  const ClosedLoopSetup& setup_;
  const ReferenceTable& table_;
  std::size_t n_;
  bool tracking_;
  // controller
  motion_control::MotionControllerState controller_state_;
  motion_control::MotionControllerOutput command_;
  SensorState sensor_state_;
  plant::VehicleInput input_;  ///< the command, held between the controller ticks
  std::array<WheelDemand, kMaxVehicleWheels> demands_{};
  // tracking metrics on the true position
  LocatorParams locator_params_;
  LocatorState locator_state_;
  bool exact_position_ = false;
  bool locators_in_step_ = true;
  double cross_track_ = 0.0;  ///< S_e at the last controller tick [m]
  double sum_sq_ = 0.0;       ///< Σ S_e² while tracking [m²]
  long long samples_ = 0;
  double max_abs_cross_track_error_ = 0.0;   ///< [m]
  double max_abs_body_angle_error_ = 0.0;    ///< [rad]
  double max_abs_drive_torque_command_ = 0.0;  ///< at the wheel [N m]
  double time_to_goal_ = std::numeric_limits<double>::quiet_NaN();  ///< [s]
  // cones (ISO 3888-2)
  Footprint footprint_;
  std::vector<char> cone_hit_;
  SortedConeWindows cone_windows_;
  ReferenceRow goal_;
  double goal_tolerance_squared_;  ///< [m²]
  // commanded twist: the speed's PT1 and the ideal pose the command leads to
  Pt1State speed_filter_state_;
  Pt1Model speed_filter_;
  Pose2 ideal_;
  ReferenceSample commanded_reference_;
  double controller_dt_;  ///< [s]
  // fault injection
  const std::vector<FaultSpec>& faults_;
  bool have_faults_;
  plant::VehicleInput faulted_input_;
  SensorFaults sensor_faults_;
};

}  // namespace

ClosedLoopSummary RunClosedLoop(const ClosedLoopSetup& setup, Recorder* recorder) {
  const double dt = setup.plant_step;
  MetricsParams metrics_params;
  metrics_params.plant_step = dt;
  RunMetrics metrics(metrics_params, setup.vehicle.params());
  ClosedLoopDriver driver(setup);
  LoopSetup loop;
  loop.vehicle = &setup.vehicle;
  loop.road = setup.road.get();
  loop.initial_state = &setup.initial_state;
  loop.plant_step = dt;
  loop.tick_count = setup.tick_count;
  loop.output_every = setup.output_every;
  loop.wall_time_limit = setup.wall_time_limit;
  const LoopEnd end = RunLoop(loop, driver, metrics, recorder);

  ClosedLoopSummary result;
  result.run = metrics.Report();
  result.run.scenario = setup.name;
  result.run.simulated_time_s = static_cast<double>(end.ticks) * dt;
  result.run.step_count = end.ticks;
  result.run.plant_warnings = end.state.warnings;
  result.run.wall_time_s = end.wall_time_s;
  result.run.real_time_factor =
      result.run.wall_time_s > 0.0 ? result.run.simulated_time_s / result.run.wall_time_s : 0.0;
  result.termination = end.termination;
  result.termination_detail = end.detail;
  driver.Summarize(end.output, &result);
  // what became of each injected fault: the first fault event at or after its start
  const std::vector<FaultSpec>& faults = setup.spec.faults;
  int undetected = -1;
  for (std::size_t f = 0; f < faults.size(); ++f) {
    InjectedFault injected;
    injected.fault = faults[f];
    injected.applied = faults[f].at_s < result.run.simulated_time_s;
    for (const motion_control::MonitorEvent& e : result.monitor_events) {
      if (!e.fault || e.time < faults[f].at_s) continue;
      injected.detected_at_s = e.time;
      injected.monitor = static_cast<int>(e.monitor);
      injected.monitor_wheel = e.wheel;
      break;
    }
    if (injected.applied && injected.detected_at_s < 0.0 && undetected < 0) {
      undetected = static_cast<int>(f);
    }
    result.injected_faults.push_back(injected);
  }
  if (undetected >= 0 && (result.termination == Termination::kGoalReached ||
                          result.termination == Termination::kDuration)) {
    const FaultSpec& f = faults[static_cast<std::size_t>(undetected)];
    result.termination_detail =
        fmt::format("faults[{}] {} at t = {:.3f} s was not detected; {} ({})", undetected,
                    FaultTypeName(f.type), f.at_s, TerminationName(result.termination), end.detail);
    result.termination = Termination::kFaultUndetected;
  }
  result.run.termination = result.termination;
  result.run.termination_detail = result.termination_detail;
  return result;
}

}  // namespace omnisteer::sim
