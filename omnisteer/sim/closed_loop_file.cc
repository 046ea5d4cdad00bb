#include "omnisteer/sim/closed_loop_file.h"

#include <algorithm>
#include <cmath>
#include <array>
#include <limits>
#include <utility>

#include "omnisteer/core/units.h"
#include "omnisteer/scenario/trajectory_generator_file.h"
#include "omnisteer/scenario/vehicle_file.h"

namespace omnisteer::sim {

namespace {

using motion_control::MotionControllerParams;
using Controller = SectionSchema<MotionControllerParams>;
using Sensors = SectionSchema<SensorParams>;

constexpr NumberRule kUnbounded{};
constexpr NumberRule kNonNegative{.min_inclusive = 0.0};
constexpr NumberRule kPositive{.min_exclusive = 0.0};
constexpr NumberRule kNegative{.max_exclusive = 0.0};
constexpr NumberRule kShare{.min_inclusive = 0.0, .max_inclusive = 1.0};
constexpr NumberRule kPositiveShare{.min_exclusive = 0.0, .max_inclusive = 1.0};
constexpr long long kBig = 1000000000LL;
constexpr double kDeg = kPi / 180.0;

// `observer_poles`: a list of `count` numbers into poles[0..count-1]
template <std::size_t N>
Controller::ReadFn PolesReader(std::array<double, N>& (*field)(MotionControllerParams&)) {
  return [field](YamlReader& r, const YAML::Node& map, const std::string& key,
                 const std::string& path, MotionControllerParams& c) {
    const std::string p = YamlReader::Join(path, key);
    const YAML::Node list = map[key];
    if (!r.ExpectSequence(list, p)) return;
    if (list.size() != N) {
      r.Report(list, p,
               "found " + std::to_string(list.size()) + " poles, expected " + std::to_string(N));
      return;
    }
    for (std::size_t i = 0; i < N; ++i) {
      if (auto v = r.NumberValue(list[i], YamlReader::Index(p, i), kUnbounded)) field(c)[i] = *v;
    }
  };
}

template <std::size_t N>
Controller::ShowFn PolesShower(std::array<double, N>& (*field)(MotionControllerParams&)) {
  return [field](const MotionControllerParams& c) {
    std::string out = "[";
    for (std::size_t i = 0; i < N; ++i) {
      out += (i == 0 ? "" : ", ") +
             FormatReferenceNumber(field(const_cast<MotionControllerParams&>(c))[i]);
    }
    return out + "]";
  };
}

// a table {breakpoints: [...], values: [...]}
Controller::ReadFn TableReader(InterpolationTable& (*field)(MotionControllerParams&)) {
  return [field](YamlReader& r, const YAML::Node& map, const std::string& key,
                 const std::string& path, MotionControllerParams& c) {
    const std::string p = YamlReader::Join(path, key);
    const YAML::Node t = map[key];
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
          std::string(part) == "breakpoints" ? field(c).breakpoints : field(c).values;
      out.clear();
      for (std::size_t i = 0; i < list.size(); ++i) {
        out.push_back(r.NumberValue(list[i], YamlReader::Index(pp, i), kUnbounded).value_or(0.0));
      }
    }
  };
}

Controller::ShowFn TableShower(InterpolationTable& (*field)(MotionControllerParams&)) {
  return [field](const MotionControllerParams& c) {
    const InterpolationTable& t = field(const_cast<MotionControllerParams&>(c));
    const auto list = [](const std::vector<double>& v) {
      std::string out = "[";
      for (std::size_t i = 0; i < v.size(); ++i) {
        out += (i == 0 ? "" : ", ") + FormatReferenceNumber(v[i]);
      }
      return out + "]";
    };
    return "{breakpoints: " + list(t.breakpoints) + ", values: " + list(t.values) + "}";
  };
}

Controller SteeringSchema() {
  Controller s("steering", "the steering-angle controller and observer of each wheel");
  s.Number("inertia_kgm2", "kg m^2",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, steering.inertia), kPositive,
           "J_δ, wheel inertia about the steering axis (the observer's too)");
  s.Number("U_s", "-", OMNISTEER_SCHEMA_FIELD(MotionControllerParams, steering.U_s), kPositive,
           "U_s, super-twisting gain: λ = √U_s, W = 1.1·U_s");
  s.Number("p", "1/s", OMNISTEER_SCHEMA_FIELD(MotionControllerParams, steering.p), kPositive,
           "slope of the sliding surface σ = p·e + ė");
  s.Number("epsilon", "rad/s", OMNISTEER_SCHEMA_FIELD(MotionControllerParams, steering.epsilon),
           kPositive, "ε, boundary layer of the smoothed sign");
  s.Number("max_torque_nm", "N m",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, steering.max_torque), kPositive,
           "largest steering torque");
  s.Number("min_torque_nm", "N m",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, steering.min_torque), kNegative,
           "smallest (most negative) steering torque");
  s.Number("max_angle_error_deg", "deg",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, steering.max_angle_error), kPositive,
           "steering-angle error above which the wheel's flag is raised", kDeg);
  s.Custom("observer_poles", "list of 3 numbers", "1/s", "< 0 each",
           PolesReader<3>(OMNISTEER_SCHEMA_FIELD(MotionControllerParams, steering_observer.poles)),
           PolesShower<3>(OMNISTEER_SCHEMA_FIELD(MotionControllerParams, steering_observer.poles)),
           "λ_Bδ1,2,3, the steering observer's poles");
  // the observer models the same joint
  s.After([](MotionControllerParams& c) { c.steering_observer.inertia = c.steering.inertia; });
  return s;
}

Controller WheelSchema() {
  Controller w("wheel", "the wheel-speed controller and observer of each wheel");
  w.Number("inertia_kgm2", "kg m^2", OMNISTEER_SCHEMA_FIELD(MotionControllerParams, wheel.inertia),
           kPositive, "J_ω about the spin axis (the observer's too)");
  w.Number("P_motion", "1/s", OMNISTEER_SCHEMA_FIELD(MotionControllerParams, wheel.P_motion),
           kPositive, "proportional gain");
  w.Number("I_motion", "1/s^2", OMNISTEER_SCHEMA_FIELD(MotionControllerParams, wheel.I_motion),
           kPositive, "integral gain");
  w.Number("a_w_motion", "1/(N m s) rad/s^2",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, wheel.a_w_motion), kNonNegative,
           "back-calculation (anti-windup) gain");
  w.Number("motor_max_torque_nm", "N m",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, wheel.motor_max_torque), kPositive,
           "largest drive torque at the motor");
  w.Number("motor_min_torque_nm", "N m",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, wheel.motor_min_torque), kNegative,
           "smallest (most negative) drive torque at the motor");
  w.Number("max_speed_error_rad_s", "rad/s",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, wheel.max_speed_error), kPositive,
           "wheel-speed error above which the wheel's flag is raised");
  w.Number("warning_delay_s", "s",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, wheel.warning_delay), kNonNegative,
           "how long a flag must hold before it becomes a warning (0: at once)");
  w.Custom("observer_poles", "list of 2 numbers", "1/s", "< 0 each",
           PolesReader<2>(OMNISTEER_SCHEMA_FIELD(MotionControllerParams, wheel_observer.poles)),
           PolesShower<2>(OMNISTEER_SCHEMA_FIELD(MotionControllerParams, wheel_observer.poles)),
           "the wheel observer's poles");
  w.After([](MotionControllerParams& c) { c.wheel_observer.inertia = c.wheel.inertia; });
  return w;
}

Controller MonitorsSchema() {
  Controller m("monitors", "the fault monitors and the controlled stop (docs/closed_loop.md)");
  m.Bool("stop_on_fault", OMNISTEER_SCHEMA_FIELD(MotionControllerParams, monitors.stop_on_fault),
         "a fault starts the controlled stop");
  m.Number("steering_saturation_time_s", "s",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, monitors.steering_saturation_time),
           kNonNegative, "steering saturation must persist this long to be a fault");
  m.Number("stop_deceleration_mps2", "m/s^2",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, monitors.stop_deceleration), kPositive,
           "ramp of the speed targets in the controlled stop");
  m.Number("standstill_speed_mps", "m/s",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, monitors.standstill_speed), kPositive,
           "below it the robot counts as standing");
  m.Number("stop_brake_torque_nm", "N m",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, monitors.stop_brake_torque), kNonNegative,
           "holding brake per wheel when stopped");
  m.Number("max_reorientation_time_s", "s",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, monitors.max_reorientation_time),
           kNonNegative, "longest re-orientation of a wheel after an IK flip");
  m.Number("arrival_distance_m", "m",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, monitors.arrival_distance), kNonNegative,
           "within it of the goal and standing the robot holds (0: no hold)");
  m.Number("pose_timeout_s", "s",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, monitors.pose_timeout), kNonNegative,
           "no new pose stamp for this long is a fault (0: off)");
  m.Number("steering_response_time_s", "s",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, monitors.steering_response_time),
           kNonNegative,
           "a steering angle frozen this long against its target and torque is a fault (0: off)");
  m.Number("steering_response_error_deg", "deg",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, monitors.steering_response_error),
           kNonNegative, "the target's distance that counts for steering_response", kDeg);
  m.Number("steering_response_torque_nm", "N m",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, monitors.steering_response_torque),
           kNonNegative, "the torque change that counts for steering_response");
  m.Number("wheel_speed_stale_time_s", "s",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, monitors.wheel_speed_stale_time),
           kNonNegative,
           "a wheel speed frozen this long above stale_wheel_speed is a fault (0: off)");
  m.Number("stale_wheel_speed_rad_s", "rad/s",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, monitors.stale_wheel_speed), kNonNegative,
           "the wheel speed above which a frozen one counts");
  m.Number("torque_loss_time_s", "s",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, monitors.torque_loss_time), kNonNegative,
           "a motor short of its commanded torque this long is a fault (0: off)");
  m.Number("torque_loss_fraction", "-",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, monitors.torque_loss_fraction),
           kNonNegative, "the share of the commanded torque below which a motor is short");
  m.Number("torque_loss_min_torque_nm", "N m",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, monitors.torque_loss_min_torque),
           kNonNegative, "the smallest commanded torque that is judged");
  m.Number("circulating_energy_window_s", "s",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, monitors.circulating_energy_window),
           kNonNegative, "filter time of the wheels-fighting warning (0: off)");
  m.Number("circulating_energy_share", "-",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, monitors.circulating_energy_share),
           kShare, "share of circulating power above which the wheels fight");
  m.Number("circulating_energy_min_power_w", "W",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, monitors.circulating_energy_min_power),
           kNonNegative, "the driving power below which the share is not judged");
  return m;
}

Controller DriveSchema() {
  Controller d("drive", "how the drive torques are split (drive_allocation.h)");
  d.Choice("allocation", OMNISTEER_SCHEMA_FIELD(MotionControllerParams, drive.mode),
           {{"load", motion_control::DriveAllocation::kLoad},
            {"per_wheel", motion_control::DriveAllocation::kPerWheel}},
           "split by the wheels' loads, or each wheel's own speed controller");
  d.Number("acceleration_filter_s", "s",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, drive.acceleration_filter), kNonNegative,
           "filter time of the acceleration the loads are estimated from");
  d.Number("min_load_share", "-",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, drive.min_load_share), kPositiveShare,
           "the smallest share of the mean load a wheel is given");
  d.Number("slip_band", "-", OMNISTEER_SCHEMA_FIELD(MotionControllerParams, drive.slip.band),
           kNonNegative, "slip band as a share of the ground rate");
  d.Number("slip_band_min_rad_s", "rad/s",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, drive.slip.band_min), kNonNegative,
           "slip band at standstill");
  d.Number("nominal_friction", "-",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, drive.nominal_friction), kPositive,
           "the friction coefficient assumed at the start");
  d.Number("min_friction", "-", OMNISTEER_SCHEMA_FIELD(MotionControllerParams, drive.min_friction),
           kUnbounded, "the lowest friction the estimate goes to")
      .Range("(0, nominal_friction]");
  d.Number("friction_recovery_s", "s",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, drive.friction_recovery), kNonNegative,
           "time the friction estimate takes to recover");
  return d;
}

Controller FlipsSchema() {
  Controller f("flips", "re-orienting the wheels after an IK flip (docs/closed_loop.md)");
  f.Bool("staggered", OMNISTEER_SCHEMA_FIELD(MotionControllerParams, flips.staggered),
         "flip the wheels one after another, each at its own threshold");
  f.Bool("diagonal_pairs", OMNISTEER_SCHEMA_FIELD(MotionControllerParams, flips.diagonal_pairs),
         "flip each wheel together with the wheel opposite it through the CoG");
  f.Number("first_angle_deg", "deg",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, flips.first_angle), kUnbounded,
           "flip threshold of wheel 0", kDeg)
      .Range("(90, the steering stop)");
  f.Number("last_angle_deg", "deg",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, flips.last_angle), kUnbounded,
           "flip threshold of the last wheel", kDeg)
      .Range("[first_angle_deg, the steering stop)");
  f.Number("slow_margin_deg", "deg",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, flips.slow_margin), kNonNegative,
           "slow the twist while a wheel is this close to its stop (0: off)", kDeg);
  f.Number("slow_share", "-", OMNISTEER_SCHEMA_FIELD(MotionControllerParams, flips.slow_share),
           kPositiveShare, "the smallest share the twist is slowed to");
  return f;
}

Controller MakeControllerSchema() {
  Controller c("controller", "the motion controller; every key optional (Tab. B.1–B.3)");
  c.Custom(
      "preset", "one of default \\| thesis", "", "",
      [](YamlReader& r, const YAML::Node& map, const std::string& key, const std::string& path,
         MotionControllerParams& p) {
        // read first: the keys after it change it
        if (auto v = r.String(map, key, path, {"default", "thesis"})) {
          p = motion_control::PresetControllerParams(
              *v == "thesis" ? motion_control::ControllerPreset::kThesis
                             : motion_control::ControllerPreset::kDefault);
        }
      },
      [](const MotionControllerParams&) { return std::string("default"); },
      "the values every other key starts from (thesis: Tab. B.1–B.3 exactly)");
  c.Number("period_s", "s", OMNISTEER_SCHEMA_FIELD(MotionControllerParams, period), kPositive,
           "T_csim, the controller period (a whole multiple of plant_step)");
  c.Choice("steering_law", OMNISTEER_SCHEMA_FIELD(MotionControllerParams, steering_law),
           {{"thesis", motion_control::SteeringLaw::kThesis},
            {"equivalent_control", motion_control::SteeringLaw::kEquivalentControl}},
           "eq. 4.41 as printed, or with the equivalent control added");
  c.Number("max_velocity_deviation_error_mps", "m/s",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.speed.max_velocity_deviation_error),
           kPositive, "bound on the speed error")
      .Alias("max_velocity_deviation_error");
  c.Number("p_v", "-", OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.speed.p_v), kUnbounded,
           "gain of the speed controller, eq. 4.21");
  c.Number("k_v", "1/s", OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.speed.k_v), kPositive,
           "gain of the stop controller, eq. 4.22");
  c.Number("t_pt1_v_s", "s", OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.speed.t_pt1_v),
           kPositive, "PT1 time constant on the reference speed v(t)")
      .Alias("t_pt1_v");
  c.Number("t_pt2_v_s", "s", OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.speed.t_pt2_v),
           kPositive, "PT1 time constant on the current speed")
      .Alias("t_pt2_v");
  c.Bool("stop_controller",
         OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.speed.stop_controller),
         "use the stop controller (eq. 4.22) near the goal");
  c.Number("stop_distance_m", "m",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.speed.stop_distance), kNonNegative,
           "distance to the goal below which the stop controller acts")
      .Alias("stop_distance");
  c.Choice("speed_reference", OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.speed.reference),
           {{"located_row", SpeedReference::kLocatedRow}, {"time", SpeedReference::kTime}},
           "where v(t) is sampled: at the located row, or at the run's time");
  c.Number("speed_reference_lead_s", "s",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.speed.reference_lead), kNonNegative,
           "located_row: v is read this far ahead in table time");
  c.Number("stop_deceleration_mps2", "m/s^2",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.speed.stop_deceleration), kPositive,
           "fastest fall of the speed target while stopping");
  c.Number("braking_lag_s", "s",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.speed.braking_lag), kNonNegative,
           "response time the braking curve is begun early by");
  c.NumberOrOff("stop_turn_rate_per_m", "1/m",
                OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.stop_turn_rate), kNonNegative,
                "while stopping, |ω| at most this times the speed target (off: no limit)");
  c.NumberOrOff("braking_deceleration_mps2", "m/s^2",
                OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.speed.braking_deceleration),
                kPositive, "a_b of the braking curve √(2·a_b·d) towards the goal (off: none)")
      .WhenUnset("80 % of the motors' force / mass");
  c.Integer("look_ahead_points",
            OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.direction.look_ahead_points), 1,
            kBig, "rows of the reference to look ahead for the direction");
  c.Integer(
      "number_of_user_points_ahead",
      OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.direction.number_of_user_points_ahead),
      1, kBig, "at most this many user points ahead");
  c.Bool("smooth_user_point_cap",
         OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.direction.smooth_user_point_cap),
         "the remedy of §4.3.4.2 for the user-point cap's jumps");
  c.Custom("p_table", "table", "m → -", "",
           TableReader(OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.direction.p_table)),
           TableShower(OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.direction.p_table)),
           "p over |S_e| {breakpoints, values}, extrapolated linearly");
  c.Custom("ratio_table", "table", "- → -", "",
           TableReader(OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.direction.ratio_table)),
           TableShower(OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.direction.ratio_table)),
           "ratio over omega_ratio {breakpoints, values}, clamped");
  c.Number("max_direction_correction_rad", "rad",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.direction.max_direction_correction),
           NumberRule{.min_exclusive = 0.0, .max_inclusive = kPi},
           "bound on the direction correction")
      .Alias("max_direction_correction");
  c.Choice(
      "body_angle_target", OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.body_angle.target),
      {{"geometric", BodyAngleTarget::kGeometric}, {"integrated", BodyAngleTarget::kIntegrated}},
      "the body-angle target: the path's, or the integrated yaw rate");
  c.Number("max_phi_error_rad", "rad",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.body_angle.max_phi_error),
           kPositive, "bound on the body-angle error")
      .Alias("max_phi_error");
  c.Bool("body_angle_feed_forward",
         OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.body_angle.feed_forward),
         "add the target's rate to the body-angle sliding mode");
  c.Number("epsilon", "rad",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.body_angle.epsilon), kPositive,
           "ε, boundary layer of the body-angle sliding mode");
  c.Number("u", "rad/s", OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.body_angle.u),
           kPositive, "U, gain of the body-angle sliding mode");
  c.Number("t_csim_s", "s", OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.body_angle.t_csim),
           kPositive, "PT1 time constant on both body angles")
      .Alias("t_csim");
  c.Integer("backward_window_rows",
            OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.locator.backward_window_rows), 1,
            kBig, "segments a step may search backward before it rescans the whole table");
  c.Choice("tracker", OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.tracker),
           {{"thesis", TrackerLaw::kThesis}, {"improved", TrackerLaw::kImproved}},
           "which law gives the direction and the body rate");
  c.Number("look_ahead_time_s", "s",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.path.look_ahead_time), kNonNegative,
           "improved: T_la, look-ahead time");
  c.Number("look_ahead_min_m", "m",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.path.look_ahead_min), kNonNegative,
           "improved: L_min, shortest look-ahead");
  c.Number("cross_track_gain_per_m", "1/m",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.path.cross_track_gain),
           kNonNegative, "improved: k_y, cross-track gain");
  c.Number("cross_track_damping_s", "s",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.path.cross_track_damping),
           kNonNegative, "improved: T_d, cross-track damping");
  c.Number("heading_gain_per_s", "1/s",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.path.heading_gain), kNonNegative,
           "improved: k_φ, heading gain");
  c.Number("heading_look_ahead_time_s", "s",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.path.heading_look_ahead_time),
           kNonNegative, "improved: T_h, the body yaw's preview time");
  c.Number("slip_gain_rad_per_mps2", "rad/(m/s^2)",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.path.slip_gain), kNonNegative,
           "improved: K_s, the tyres' slip fed forward");
  c.Number("path_window_m", "m",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.path.path_window), kNonNegative,
           "improved: W, the path's direction is taken over ±max(L, W, 5 cm)");
  c.NumberOrOff("max_direction_rate_rad_s", "rad/s",
                OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.path.max_direction_rate),
                kPositive, "improved: fastest change of the direction in B (off: no limit)");
  c.Bool("hold_compensation",
         OMNISTEER_SCHEMA_FIELD(MotionControllerParams, twist.path.hold_compensation),
         "improved: add the hold term ½·(v·κ_p − ω)·Δt");
  c.Number("t_steering_angle_s", "s",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, steering_target_filter.time_constant),
           kPositive, "PT1 time constant on the steering-angle targets");
  c.Number("hold_speed_mps", "m/s",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, layout.hold_speed), kUnbounded,
           "the inverse kinematics hold a wheel's angle below this wheel speed")
      .Range(">= 0");
  c.Number("t_current_angle_s", "s",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, current_angle_filter.time_constant),
           kPositive, "PT1 time constant on the steering angles for the monitors");
  c.Number("t_current_rotation_s", "s",
           OMNISTEER_SCHEMA_FIELD(MotionControllerParams, current_rotation_filter.time_constant),
           kPositive, "PT1 time constant on the wheel speeds for the monitors");
  c.Section(SteeringSchema());
  c.Section(WheelSchema());
  c.Section(MonitorsSchema());
  c.Section(DriveSchema());
  c.Section(FlipsSchema());
  return c;
}

// one measured channel {noise_<unit>, quantum_<unit>}, checked in the file's unit
Sensors ChannelSchema(const char* name, SensorChannel& (*field)(SensorParams&),
                      const std::string& unit, const std::string& unit_text, double scale,
                      const char* doc) {
  Sensors s(name, doc);
  s.Custom(
      "noise_" + unit, "number", unit_text, ">= 0",
      [field, scale](YamlReader& r, const YAML::Node& map, const std::string& key,
                     const std::string& path, SensorParams& p) {
        if (auto v = r.Number(map, key, path, kNonNegative)) field(p).noise = *v * scale;
      },
      [field, scale](const SensorParams& p) {
        return FormatReferenceNumber(field(const_cast<SensorParams&>(p)).noise / scale);
      },
      "standard deviation of the white noise added");
  s.Custom(
      "quantum_" + unit, "number", unit_text, ">= 0",
      [field, scale](YamlReader& r, const YAML::Node& map, const std::string& key,
                     const std::string& path, SensorParams& p) {
        if (auto v = r.Number(map, key, path, kNonNegative)) field(p).quantum = *v * scale;
      },
      [field, scale](const SensorParams& p) {
        return FormatReferenceNumber(field(const_cast<SensorParams&>(p)).quantum / scale);
      },
      "resolution the value is rounded to (0: none)");
  return s;
}

Sensors MakeSensorsSchema() {
  Sensors s("sensors", "what the controller measures (sensors.h); all exact by default");
  s.Section(ChannelSchema("position", OMNISTEER_SCHEMA_FIELD(SensorParams, position), "m", "m", 1.0,
                          "the CoG position"));
  s.Section(ChannelSchema("yaw", OMNISTEER_SCHEMA_FIELD(SensorParams, yaw), "deg", "deg", kDeg,
                          "the body's yaw angle"));
  s.Section(ChannelSchema("velocity", OMNISTEER_SCHEMA_FIELD(SensorParams, velocity), "mps", "m/s",
                          1.0, "the CoG velocity"));
  s.Section(ChannelSchema("steer_angle", OMNISTEER_SCHEMA_FIELD(SensorParams, steer_angle), "deg",
                          "deg", kDeg, "each wheel's steering angle"));
  s.Section(ChannelSchema("wheel_speed", OMNISTEER_SCHEMA_FIELD(SensorParams, wheel_speed), "rad_s",
                          "rad/s", 1.0, "each wheel's spin speed"));
  s.Integer("delay_periods", OMNISTEER_SCHEMA_FIELD(SensorParams, delay_periods), -1000, 1000,
            "the controller sees the measurement taken this many periods earlier")
      .Range("[0, " + std::to_string(kMaxSensorDelay) + "]");
  s.Integer("seed", OMNISTEER_SCHEMA_FIELD(SensorParams, seed), 0, 1LL << 53,
            "seed of the sensor noise");
  return s;
}

// the blocks' Validate messages name a key of controller: as the file spells it
std::vector<std::string> InFileSpelling(const YAML::Node& root, std::vector<std::string> messages) {
  const std::string prefix = "controller.";
  for (std::string& m : messages) {
    const std::size_t colon = m.find(':');
    if (m.rfind(prefix, 0) != 0 || colon == std::string::npos) continue;
    const std::string path = m.substr(prefix.size(), colon - prefix.size());
    const YAML::Node controller =
        YamlReader::Has(root, "controller") ? root["controller"] : YAML::Node();
    m = prefix + ControllerSchema().AsSpelledIn(controller, path) + m.substr(colon);
  }
  return messages;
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

const SectionSchema<motion_control::MotionControllerParams>& ControllerSchema() {
  static const Controller schema = MakeControllerSchema();
  return schema;
}

const SectionSchema<SensorParams>& SensorsSchema() {
  static const Sensors schema = MakeSensorsSchema();
  return schema;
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
    ControllerSchema().Read(r, c, "controller", &spec.controller);
  }
  if (const YAML::Node s = root["sensors"]; s.IsDefined()) {
    SensorsSchema().Read(r, s, "sensors", &spec.sensors);
  }
  if (auto v =
          r.Number(root, "goal_tolerance", "", {.min_exclusive = 0.0, .max_inclusive = 100.0})) {
    spec.goal_tolerance = *v;
  }
  // every parameter through the blocks' Validate functions (layout: checked with the vehicle)
  motion_control::MotionControllerParams check = spec.controller;
  check.layout = ThesisRobotLayout();
  AddValidationProblems(r, InFileSpelling(root, motion_control::Validate(check)));
  AddValidationProblems(r, Validate(spec.sensors));
  return spec;
}

}  // namespace omnisteer::sim
