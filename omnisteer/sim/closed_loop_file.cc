#include "omnisteer/sim/closed_loop_file.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "omnisteer/core/units.h"
#include "omnisteer/scenario/trajectory_generator_file.h"
#include "omnisteer/scenario/vehicle_file.h"

namespace omnisteer::sim {

namespace {

constexpr NumberRule kUnbounded{};
constexpr NumberRule kNonNegative{.min_inclusive = 0.0};

void Set(YamlReader& r, const YAML::Node& node, const char* key, const std::string& path,
         double* value, double scale = 1.0, const NumberRule& rule = kUnbounded) {
  if (auto v = r.Number(node, key, path, rule)) *value = *v * scale;
}

void ReadPoles(YamlReader& r, const YAML::Node& node, const std::string& path, double* poles,
               std::size_t count) {
  if (!YamlReader::Has(node, "observer_poles")) return;
  const std::string p = YamlReader::Join(path, "observer_poles");
  const YAML::Node list = node["observer_poles"];
  if (!r.ExpectSequence(list, p)) return;
  if (list.size() != count) {
    r.Report(list, p,
             "found " + std::to_string(list.size()) + " poles, expected " + std::to_string(count));
    return;
  }
  for (std::size_t i = 0; i < count; ++i) {
    if (auto v = r.NumberValue(list[i], YamlReader::Index(p, i), kUnbounded)) poles[i] = *v;
  }
}

void ReadTable(YamlReader& r, const YAML::Node& node, const char* key, const std::string& path,
               InterpolationTable* table) {
  if (!YamlReader::Has(node, key)) return;
  const std::string p = YamlReader::Join(path, key);
  const YAML::Node t = node[key];
  if (!r.ExpectMap(t, p)) return;
  r.CheckKeys(t, p, {"breakpoints", "values"});
  for (const char* part : {"breakpoints", "values"}) {
    const std::string pp = YamlReader::Join(p, part);
    const YAML::Node list = t[part];
    if (!list.IsDefined()) {
      r.Report(t, pp, "required key is missing");
      continue;
    }
    if (!r.ExpectSequence(list, pp)) continue;
    std::vector<double>& out =
        std::string(part) == "breakpoints" ? table->breakpoints : table->values;
    out.clear();
    for (std::size_t i = 0; i < list.size(); ++i) {
      out.push_back(r.NumberValue(list[i], YamlReader::Index(pp, i), kUnbounded).value_or(0.0));
    }
  }
}

void ReadController(YamlReader& r, const YAML::Node& node, motion_control::MotionControllerParams* c) {
  const std::string path = "controller";
  if (!r.ExpectMap(node, path)) return;
  r.CheckKeys(node, path,
              {"preset",
               "period_s",
               "steering_law",
               "max_velocity_deviation_error",
               "p_v",
               "k_v",
               "t_pt1_v",
               "t_pt2_v",
               "stop_controller",
               "stop_distance",
               "speed_reference",
               "speed_reference_lead_s",
               "stop_deceleration_mps2",
               "braking_deceleration_mps2",
               "braking_lag_s",
               "stop_turn_rate_per_m",
               "look_ahead_points",
               "number_of_user_points_ahead",
               "smooth_user_point_cap",
               "p_table",
               "ratio_table",
               "max_direction_correction",
               "body_angle_target",
               "body_angle_feed_forward",
               "max_phi_error",
               "epsilon",
               "u",
               "t_csim",
               "backward_window_rows",
               "tracker",
               "look_ahead_time_s",
               "look_ahead_min_m",
               "cross_track_gain_per_m",
               "cross_track_damping_s",
               "heading_gain_per_s",
               "heading_look_ahead_time_s",
               "slip_gain_rad_per_mps2",
               "path_window_m",
               "max_direction_rate_rad_s",
               "hold_compensation",
               "t_steering_angle_s",
               "hold_speed_mps",
               "t_current_angle_s",
               "t_current_rotation_s",
               "steering",
               "wheel",
               "monitors",
               "flips",
               "drive"});
  // a preset first, the keys after it change it
  if (auto v = r.String(node, "preset", path, {"default", "thesis"})) {
    *c = motion_control::PresetControllerParams(*v == "thesis" ? motion_control::ControllerPreset::kThesis
                                                        : motion_control::ControllerPreset::kDefault);
  }
  Set(r, node, "period_s", path, &c->period);
  if (auto v = r.String(node, "steering_law", path, {"thesis", "equivalent_control"})) {
    c->steering_law =
        *v == "thesis" ? motion_control::SteeringLaw::kThesis : motion_control::SteeringLaw::kEquivalentControl;
  }
  TwistControllerParams& t = c->twist;
  Set(r, node, "max_velocity_deviation_error", path, &t.speed.max_velocity_deviation_error);
  Set(r, node, "p_v", path, &t.speed.p_v);
  Set(r, node, "k_v", path, &t.speed.k_v);
  Set(r, node, "t_pt1_v", path, &t.speed.t_pt1_v);
  Set(r, node, "t_pt2_v", path, &t.speed.t_pt2_v);
  if (auto v = r.Bool(node, "stop_controller", path)) t.speed.stop_controller = *v;
  Set(r, node, "stop_distance", path, &t.speed.stop_distance);
  if (auto v = r.String(node, "speed_reference", path, {"located_row", "time"})) {
    t.speed.reference = *v == "time" ? SpeedReference::kTime : SpeedReference::kLocatedRow;
  }
  Set(r, node, "speed_reference_lead_s", path, &t.speed.reference_lead);
  Set(r, node, "stop_deceleration_mps2", path, &t.speed.stop_deceleration);
  Set(r, node, "braking_lag_s", path, &t.speed.braking_lag);
  if (YamlReader::Has(node, "stop_turn_rate_per_m") && node["stop_turn_rate_per_m"].IsScalar() &&
      node["stop_turn_rate_per_m"].Scalar() == "off") {
    t.stop_turn_rate = std::numeric_limits<double>::infinity();
  } else {
    Set(r, node, "stop_turn_rate_per_m", path, &t.stop_turn_rate);
  }
  if (YamlReader::Has(node, "braking_deceleration_mps2")) {
    if (node["braking_deceleration_mps2"].IsScalar() &&
        node["braking_deceleration_mps2"].Scalar() == "off") {
      t.speed.braking_deceleration = std::numeric_limits<double>::infinity();
    } else {
      Set(r, node, "braking_deceleration_mps2", path, &t.speed.braking_deceleration);
    }
  }
  constexpr long long kBig = 1000000000LL;
  if (auto v = r.Integer(node, "look_ahead_points", path, -kBig, kBig)) {
    t.direction.look_ahead_points = static_cast<int>(*v);
  }
  if (auto v = r.Integer(node, "number_of_user_points_ahead", path, -kBig, kBig)) {
    t.direction.number_of_user_points_ahead = static_cast<int>(*v);
  }
  if (auto v = r.Bool(node, "smooth_user_point_cap", path)) t.direction.smooth_user_point_cap = *v;
  ReadTable(r, node, "p_table", path, &t.direction.p_table);
  ReadTable(r, node, "ratio_table", path, &t.direction.ratio_table);
  Set(r, node, "max_direction_correction", path, &t.direction.max_direction_correction);
  if (auto v = r.String(node, "body_angle_target", path, {"geometric", "integrated"})) {
    t.body_angle.target =
        *v == "geometric" ? BodyAngleTarget::kGeometric : BodyAngleTarget::kIntegrated;
  }
  Set(r, node, "max_phi_error", path, &t.body_angle.max_phi_error);
  if (auto v = r.Bool(node, "body_angle_feed_forward", path)) t.body_angle.feed_forward = *v;
  Set(r, node, "epsilon", path, &t.body_angle.epsilon);
  Set(r, node, "u", path, &t.body_angle.u);
  Set(r, node, "t_csim", path, &t.body_angle.t_csim);
  if (auto v = r.Integer(node, "backward_window_rows", path, -kBig, kBig)) {
    t.locator.backward_window_rows = static_cast<int>(*v);
  }
  if (auto v = r.String(node, "tracker", path, {"thesis", "improved"})) {
    t.tracker = *v == "improved" ? TrackerLaw::kImproved : TrackerLaw::kThesis;
  }
  Set(r, node, "look_ahead_time_s", path, &t.path.look_ahead_time);
  Set(r, node, "look_ahead_min_m", path, &t.path.look_ahead_min);
  Set(r, node, "cross_track_gain_per_m", path, &t.path.cross_track_gain);
  Set(r, node, "cross_track_damping_s", path, &t.path.cross_track_damping);
  Set(r, node, "heading_gain_per_s", path, &t.path.heading_gain);
  Set(r, node, "heading_look_ahead_time_s", path, &t.path.heading_look_ahead_time);
  Set(r, node, "slip_gain_rad_per_mps2", path, &t.path.slip_gain);
  Set(r, node, "path_window_m", path, &t.path.path_window);
  if (YamlReader::Has(node, "max_direction_rate_rad_s") &&
      node["max_direction_rate_rad_s"].IsScalar() &&
      node["max_direction_rate_rad_s"].Scalar() == "off") {
    t.path.max_direction_rate = std::numeric_limits<double>::infinity();
  } else {
    Set(r, node, "max_direction_rate_rad_s", path, &t.path.max_direction_rate);
  }
  if (auto v = r.Bool(node, "hold_compensation", path)) t.path.hold_compensation = *v;
  Set(r, node, "t_steering_angle_s", path, &c->steering_target_filter.time_constant);
  Set(r, node, "hold_speed_mps", path, &c->layout.hold_speed);
  Set(r, node, "t_current_angle_s", path, &c->current_angle_filter.time_constant);
  Set(r, node, "t_current_rotation_s", path, &c->current_rotation_filter.time_constant);

  if (const YAML::Node s = node["steering"]; s.IsDefined()) {
    const std::string p = "controller.steering";
    if (r.ExpectMap(s, p)) {
      r.CheckKeys(s, p,
                  {"inertia_kgm2", "U_s", "p", "epsilon", "max_torque_nm", "min_torque_nm",
                   "max_angle_error_deg", "observer_poles"});
      Set(r, s, "inertia_kgm2", p, &c->steering.inertia);
      c->steering_observer.inertia = c->steering.inertia;
      Set(r, s, "U_s", p, &c->steering.U_s);
      Set(r, s, "p", p, &c->steering.p);
      Set(r, s, "epsilon", p, &c->steering.epsilon);
      Set(r, s, "max_torque_nm", p, &c->steering.max_torque);
      Set(r, s, "min_torque_nm", p, &c->steering.min_torque);
      Set(r, s, "max_angle_error_deg", p, &c->steering.max_angle_error, kPi / 180.0);
      ReadPoles(r, s, p, c->steering_observer.poles.data(), 3);
    }
  }
  if (const YAML::Node w = node["wheel"]; w.IsDefined()) {
    const std::string p = "controller.wheel";
    if (r.ExpectMap(w, p)) {
      r.CheckKeys(
          w, p,
          {"inertia_kgm2", "P_motion", "I_motion", "a_w_motion", "motor_max_torque_nm",
           "motor_min_torque_nm", "max_speed_error_rad_s", "warning_delay_s", "observer_poles"});
      Set(r, w, "inertia_kgm2", p, &c->wheel.inertia);
      c->wheel_observer.inertia = c->wheel.inertia;
      Set(r, w, "P_motion", p, &c->wheel.P_motion);
      Set(r, w, "I_motion", p, &c->wheel.I_motion);
      Set(r, w, "a_w_motion", p, &c->wheel.a_w_motion);
      Set(r, w, "motor_max_torque_nm", p, &c->wheel.motor_max_torque);
      Set(r, w, "motor_min_torque_nm", p, &c->wheel.motor_min_torque);
      Set(r, w, "max_speed_error_rad_s", p, &c->wheel.max_speed_error);
      Set(r, w, "warning_delay_s", p, &c->wheel.warning_delay);
      ReadPoles(r, w, p, c->wheel_observer.poles.data(), 2);
    }
  }
  if (const YAML::Node m = node["monitors"]; m.IsDefined()) {
    const std::string p = "controller.monitors";
    if (r.ExpectMap(m, p)) {
      r.CheckKeys(m, p,
                  {"stop_on_fault", "steering_saturation_time_s", "stop_deceleration_mps2",
                   "standstill_speed_mps", "stop_brake_torque_nm", "max_reorientation_time_s",
                   "arrival_distance_m", "pose_timeout_s", "steering_response_time_s",
                   "steering_response_error_deg", "steering_response_torque_nm",
                   "wheel_speed_stale_time_s", "stale_wheel_speed_rad_s", "torque_loss_time_s",
                   "torque_loss_fraction", "torque_loss_min_torque_nm",
                   "circulating_energy_window_s", "circulating_energy_share",
                   "circulating_energy_min_power_w"});
      if (auto v = r.Bool(m, "stop_on_fault", p)) c->monitors.stop_on_fault = *v;
      Set(r, m, "steering_saturation_time_s", p, &c->monitors.steering_saturation_time);
      Set(r, m, "stop_deceleration_mps2", p, &c->monitors.stop_deceleration);
      Set(r, m, "standstill_speed_mps", p, &c->monitors.standstill_speed);
      Set(r, m, "stop_brake_torque_nm", p, &c->monitors.stop_brake_torque);
      Set(r, m, "max_reorientation_time_s", p, &c->monitors.max_reorientation_time);
      Set(r, m, "arrival_distance_m", p, &c->monitors.arrival_distance);
      Set(r, m, "pose_timeout_s", p, &c->monitors.pose_timeout);
      Set(r, m, "steering_response_time_s", p, &c->monitors.steering_response_time);
      Set(r, m, "steering_response_error_deg", p, &c->monitors.steering_response_error,
          kPi / 180.0);
      Set(r, m, "steering_response_torque_nm", p, &c->monitors.steering_response_torque);
      Set(r, m, "wheel_speed_stale_time_s", p, &c->monitors.wheel_speed_stale_time);
      Set(r, m, "stale_wheel_speed_rad_s", p, &c->monitors.stale_wheel_speed);
      Set(r, m, "torque_loss_time_s", p, &c->monitors.torque_loss_time);
      Set(r, m, "torque_loss_fraction", p, &c->monitors.torque_loss_fraction);
      Set(r, m, "torque_loss_min_torque_nm", p, &c->monitors.torque_loss_min_torque);
      Set(r, m, "circulating_energy_window_s", p, &c->monitors.circulating_energy_window);
      Set(r, m, "circulating_energy_share", p, &c->monitors.circulating_energy_share);
      Set(r, m, "circulating_energy_min_power_w", p,
          &c->monitors.circulating_energy_min_power);
    }
  }
  if (const YAML::Node d = node["drive"]; d.IsDefined()) {
    const std::string p = "controller.drive";
    if (r.ExpectMap(d, p)) {
      r.CheckKeys(d, p,
                  {"allocation", "acceleration_filter_s", "min_load_share", "slip_band",
                   "slip_band_min_rad_s", "nominal_friction", "min_friction",
                   "friction_recovery_s"});
      if (auto v = r.String(d, "allocation", p, {"load", "per_wheel"})) {
        c->drive.mode = *v == "per_wheel" ? motion_control::DriveAllocation::kPerWheel
                                          : motion_control::DriveAllocation::kLoad;
      }
      Set(r, d, "acceleration_filter_s", p, &c->drive.acceleration_filter);
      Set(r, d, "min_load_share", p, &c->drive.min_load_share);
      Set(r, d, "slip_band", p, &c->drive.slip.band);
      Set(r, d, "slip_band_min_rad_s", p, &c->drive.slip.band_min);
      Set(r, d, "nominal_friction", p, &c->drive.nominal_friction);
      Set(r, d, "min_friction", p, &c->drive.min_friction);
      Set(r, d, "friction_recovery_s", p, &c->drive.friction_recovery);
    }
  }
  if (const YAML::Node f = node["flips"]; f.IsDefined()) {
    const std::string p = "controller.flips";
    if (r.ExpectMap(f, p)) {
      r.CheckKeys(f, p,
                  {"staggered", "first_angle_deg", "last_angle_deg", "diagonal_pairs",
                   "slow_margin_deg", "slow_share"});
      if (auto v = r.Bool(f, "staggered", p)) c->flips.staggered = *v;
      if (auto v = r.Bool(f, "diagonal_pairs", p)) c->flips.diagonal_pairs = *v;
      Set(r, f, "first_angle_deg", p, &c->flips.first_angle, kPi / 180.0);
      Set(r, f, "last_angle_deg", p, &c->flips.last_angle, kPi / 180.0);
      Set(r, f, "slow_margin_deg", p, &c->flips.slow_margin, kPi / 180.0);
      Set(r, f, "slow_share", p, &c->flips.slow_share);
    }
  }
}

void ReadChannel(YamlReader& r, const YAML::Node& node, const char* key, const char* unit,
                 double scale, SensorChannel* channel) {
  if (!YamlReader::Has(node, key)) return;
  const std::string p = YamlReader::Join("sensors", key);
  const YAML::Node c = node[key];
  if (!r.ExpectMap(c, p)) return;
  const std::string noise = std::string("noise_") + unit;
  const std::string quantum = std::string("quantum_") + unit;
  r.CheckKeys(c, p, {noise, quantum});
  // checked here, in the file's unit and under the file's key (Validate would name the SI value)
  Set(r, c, noise.c_str(), p, &channel->noise, scale, kNonNegative);
  Set(r, c, quantum.c_str(), p, &channel->quantum, scale, kNonNegative);
}

void ReadSensors(YamlReader& r, const YAML::Node& node, SensorParams* s) {
  if (!r.ExpectMap(node, "sensors")) return;
  r.CheckKeys(
      node, "sensors",
      {"position", "yaw", "velocity", "steer_angle", "wheel_speed", "delay_periods", "seed"});
  const double deg = kPi / 180.0;
  ReadChannel(r, node, "position", "m", 1.0, &s->position);
  ReadChannel(r, node, "yaw", "deg", deg, &s->yaw);
  ReadChannel(r, node, "velocity", "mps", 1.0, &s->velocity);
  ReadChannel(r, node, "steer_angle", "deg", deg, &s->steer_angle);
  ReadChannel(r, node, "wheel_speed", "rad_s", 1.0, &s->wheel_speed);
  if (auto v = r.Integer(node, "delay_periods", "sensors", -1000, 1000)) {
    s->delay_periods = static_cast<int>(*v);
  }
  if (auto v = r.Integer(node, "seed", "sensors", 0, (1LL << 53))) {
    s->seed = static_cast<std::uint64_t>(*v);
  }
}

}  // namespace

std::vector<FaultSpec> ReadFaults(YamlReader& r, const YAML::Node& node, double duration,
                                  int wheel_count) {
  std::vector<FaultSpec> faults;
  const std::string path = "faults";
  if (!r.ExpectSequence(node, path)) return faults;
  if (node.size() > kMaxFaults) {
    r.Report(node, path,
             "found " + std::to_string(node.size()) + " faults, expected at most " +
                 std::to_string(kMaxFaults));
    return faults;
  }
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node f = node[i];
    const std::string p = YamlReader::Index(path, i);
    if (!r.ExpectMap(f, p)) continue;
    r.CheckKeys(f, p, {"type", "wheel", "at_s", "duration_s", "value"});
    FaultSpec fault;
    const std::optional<std::string> type =
        r.String(f, "type", p,
                 {"steering_motor_blocked", "steering_motor_lost", "drive_motor_lost",
                  "wheel_speed_sensor_frozen", "steering_angle_sensor_frozen", "pose_dropout",
                  "mu_drop"},
                 true);
    if (type) {
      for (int k = 0; k < kFaultTypeCount; ++k) {
        if (*type == FaultTypeNames()[static_cast<std::size_t>(k)]) {
          fault.type = static_cast<FaultType>(k);
        }
      }
    }
    if (auto at = r.RequiredNumber(f, "at_s", p,
                                   {.min_inclusive = 0.0, .max_exclusive = duration})) {
      fault.at_s = *at;
    }
    if (auto d = r.Number(f, "duration_s", p, {.min_exclusive = 0.0, .max_inclusive = 1e5})) {
      fault.duration_s = *d;
    }
    if (!type) continue;  // the rules below depend on the type
    const std::string name = *type;
    switch (WheelRuleOf(fault.type)) {
      case FaultWheel::kNone:
        if (YamlReader::Has(f, "wheel")) {
          r.Report(f["wheel"], YamlReader::Join(p, "wheel"),
                   "found a wheel, expected none: " + name + " acts on the whole vehicle");
        }
        break;
      case FaultWheel::kRequired:
      case FaultWheel::kOptional: {
        const bool required = WheelRuleOf(fault.type) == FaultWheel::kRequired;
        if (auto w = r.Integer(f, "wheel", p, 0, std::max(0, wheel_count - 1), required)) {
          fault.wheel = static_cast<int>(*w);
        }
        break;
      }
    }
    if (fault.type == FaultType::kMuDrop) {
      if (auto v = r.RequiredNumber(f, "value", p,
                                    {.min_inclusive = 0.0, .max_inclusive = kMaxFaultMu})) {
        fault.value = *v;
      }
    } else if (YamlReader::Has(f, "value")) {
      r.Report(f["value"], YamlReader::Join(p, "value"),
               "found a value, expected none: only mu_drop takes one (the friction coefficient)");
    }
    if (fault.type == FaultType::kPoseDropout && !YamlReader::Has(f, "duration_s")) {
      r.Report(f, YamlReader::Join(p, "duration_s"),
               "required key is missing: pose_dropout lasts duration_s [s]");
    }
    faults.push_back(fault);
  }
  return faults;
}

ClosedLoopScenarioSpec ReadClosedLoopSections(YamlReader& r, const YAML::Node& root,
                                              const plant::VehicleParams& vehicle) {
  ClosedLoopScenarioSpec spec;
  spec.controller = motion_control::PresetControllerParams(motion_control::ControllerPreset::kDefault);
  if (YamlReader::Has(root, "trajectory")) {
    // the ISO 3888-2 track is laid out for the scenario's vehicle: the footprint's width, i.e.
    // the wheel track plus one tyre width
    std::optional<double> width;
    if (!vehicle.wheels.empty() && vehicle.tyre.dimension.width > 0.0) {
      const Footprint footprint = VehicleFootprint(vehicle);
      width = footprint.left - footprint.right;
    }
    TrajectorySection section =
        ReadTrajectorySection(r, root["trajectory"], "trajectory", width);
    spec.trajectory = std::move(section.spec);
    spec.track = std::move(section.iso3888_track);
  }
  if (const YAML::Node c = root["controller"]; c.IsDefined()) {
    ReadController(r, c, &spec.controller);
  }
  if (const YAML::Node s = root["sensors"]; s.IsDefined()) ReadSensors(r, s, &spec.sensors);
  if (auto v =
          r.Number(root, "goal_tolerance", "", {.min_exclusive = 0.0, .max_inclusive = 100.0})) {
    spec.goal_tolerance = *v;
  }
  // every parameter through the blocks' Validate functions (layout: checked with the vehicle)
  motion_control::MotionControllerParams check = spec.controller;
  check.layout = ThesisRobotLayout();
  AddValidationProblems(r, motion_control::Validate(check));
  AddValidationProblems(r, Validate(spec.sensors));
  return spec;
}

}  // namespace omnisteer::sim
