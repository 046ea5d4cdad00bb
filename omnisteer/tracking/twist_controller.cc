#include "omnisteer/tracking/twist_controller.h"

#include <cmath>
#include <sstream>

#include "omnisteer/core/param_check.h"

namespace omnisteer {

TwistControllerOutput Step(const TwistControllerParams& params, const ReferenceTable& table,
                           const TwistControllerInput& input, double dt,
                           TwistControllerState* state) noexcept {
  TwistControllerOutput out;
  const Vector2 p_W{input.pose_W.x, input.pose_W.y};
  out.location = Step(params.locator, table, p_W, &state->locator);
  if (!out.location.valid) {
    out.table_invalid = true;
    return out;
  }

  out.body_angle =
      Step(params.body_angle, table, BodyAngleControllerInput{input.pose_W.theta, out.location}, dt,
           &state->body_angle);
  out.direction = Step(params.direction, table,
                       DirectionControllerInput{input.pose_W, out.location}, &state->direction);

  // v(t) at the located position, or at the clock time
  double v_reference = 0.0;
  if (params.speed.reference == SpeedReference::kLocatedRow) {
    const ReferenceRow& a = table.rows()[out.location.index];
    const ReferenceRow& b = table.rows()[out.location.index + 1];
    if (params.speed.reference_lead > 0.0) {
      const double t_row = a.t + out.location.fraction * (b.t - a.t);
      v_reference = table.AtTime(t_row + params.speed.reference_lead).v;
    } else {
      v_reference = a.v + out.location.fraction * (b.v - a.v);
    }
  } else {
    v_reference = table.AtTime(input.time).v;
  }
  out.speed = Step(
      params.speed,
      SpeedControllerInput{v_reference, input.velocity_W.norm(), out.location.distance_to_goal}, dt,
      &state->speed);

  // the body twist
  double alpha = out.direction.direction;
  double omega = out.body_angle.omega_b;
  if (params.tracker == TrackerLaw::kImproved) {
    out.path = Step(params.path, table,
                    PathTrackerInput{input.pose_W, input.velocity_W, out.location,
                                     out.speed.target_speed},
                    dt, &state->path);
    alpha = out.path.direction;
    omega = out.path.omega;
    out.direction.look_ahead_distance = out.path.look_ahead_distance;
    out.direction.look_ahead_point_W = out.path.look_ahead_point_W;
    out.direction.correction = out.path.correction;
    out.direction.direction = alpha;
    out.body_angle.omega_b = omega;
  }
  if (out.speed.stopping && std::isfinite(params.stop_turn_rate)) {
    const double limit = params.stop_turn_rate * out.speed.target_speed;
    omega = std::fmax(-limit, std::fmin(omega, limit));
  }
  out.twist_B = {out.speed.target_speed * std::cos(alpha), out.speed.target_speed * std::sin(alpha),
                 omega};
  return out;
}

namespace {

class Checker {
 public:
  explicit Checker(std::vector<std::string>* problems) : problems_(problems) {}

  void Positive(const char* key, double value, const char* unit) {
    param_check::RequirePositive(problems_, "", key, value, unit);
  }
  void Finite(const char* key, double value) {
    if (!std::isfinite(value)) Add(key, value, "a finite number");
  }
  void NonNegative(const char* key, double value, const char* unit) {
    param_check::RequireNonNegative(problems_, "", key, value, unit);
  }
  void AtLeastOne(const char* key, int value) {
    if (value < 1) Add(key, value, "an integer ≥ 1");
  }
  template <typename T>
  void Add(const char* key, T found, const std::string& expected) {
    std::ostringstream m;
    m << key << ": found " << found << ", expected " << expected;
    problems_->push_back(m.str());
  }
  void Table(const InterpolationTable& table, const char* key, const char* value_name) {
    for (std::string& p : Validate(table, key)) problems_->push_back(std::move(p));
    for (std::size_t i = 0; i < table.values.size(); ++i) {
      if (table.values[i] < 0.0) {
        std::ostringstream m;
        m << key << ".values[" << i << "]: found " << table.values[i] << ", expected " << value_name
          << " ≥ 0";
        problems_->push_back(m.str());
      }
    }
  }

 private:
  std::vector<std::string>* problems_;
};

}  // namespace

std::vector<std::string> Validate(const TwistControllerParams& params) {
  std::vector<std::string> problems;
  Checker c(&problems);
  const SpeedControllerParams& s = params.speed;
  c.Positive("controller.max_velocity_deviation_error", s.max_velocity_deviation_error, "m/s");
  c.Finite("controller.p_v", s.p_v);
  c.Positive("controller.k_v", s.k_v, "1/s");
  c.Positive("controller.t_pt1_v", s.t_pt1_v, "s");
  c.Positive("controller.t_pt2_v", s.t_pt2_v, "s");
  c.NonNegative("controller.stop_distance", s.stop_distance, "m");
  c.NonNegative("controller.speed_reference_lead_s", s.reference_lead, "s");
  c.Positive("controller.stop_deceleration_mps2", s.stop_deceleration, "m/s²");
  c.NonNegative("controller.braking_lag_s", s.braking_lag, "s");
  if (!(params.stop_turn_rate >= 0.0)) {  // ∞ is allowed: no limit
    c.NonNegative("controller.stop_turn_rate_per_m", params.stop_turn_rate, "1/m");
  }
  if (std::isfinite(s.braking_deceleration)) {
    c.Positive("controller.braking_deceleration_mps2", s.braking_deceleration, "m/s²");
  } else if (s.braking_deceleration < 0.0) {
    c.Positive("controller.braking_deceleration_mps2", s.braking_deceleration, "m/s²");
  }

  const DirectionControllerParams& d = params.direction;
  c.AtLeastOne("controller.look_ahead_points", d.look_ahead_points);
  c.AtLeastOne("controller.number_of_user_points_ahead", d.number_of_user_points_ahead);
  c.Table(d.p_table, "controller.p_table", "p");
  if (!d.p_table.breakpoints.empty() && d.p_table.breakpoints.front() < 0.0) {
    c.Add("controller.p_table.breakpoints[0]", d.p_table.breakpoints.front(),
          "|S_e| ≥ 0 m (the table is over the magnitude of S_e)");
  }
  c.Table(d.ratio_table, "controller.ratio_table", "ratio");
  if (!(std::isfinite(d.max_direction_correction) && d.max_direction_correction > 0.0 &&
        d.max_direction_correction <= kPi)) {
    c.Add("controller.max_direction_correction", d.max_direction_correction,
          "a value in (0, π] rad");
  }

  const BodyAngleControllerParams& b = params.body_angle;
  c.Positive("controller.u", b.u, "rad/s");
  c.Positive("controller.epsilon", b.epsilon, "rad");
  c.Positive("controller.max_phi_error", b.max_phi_error, "rad");
  c.Positive("controller.t_csim", b.t_csim, "s");

  c.AtLeastOne("controller.backward_window_rows", params.locator.backward_window_rows);

  const PathTrackerParams& t = params.path;
  c.NonNegative("controller.look_ahead_time_s", t.look_ahead_time, "s");
  c.NonNegative("controller.look_ahead_min_m", t.look_ahead_min, "m");
  c.NonNegative("controller.cross_track_gain_per_m", t.cross_track_gain, "1/m");
  c.NonNegative("controller.cross_track_damping_s", t.cross_track_damping, "s");
  c.NonNegative("controller.heading_gain_per_s", t.heading_gain, "1/s");
  c.NonNegative("controller.heading_look_ahead_time_s", t.heading_look_ahead_time, "s");
  c.NonNegative("controller.slip_gain_rad_per_mps2", t.slip_gain, "rad/(m/s²)");
  c.NonNegative("controller.path_window_m", t.path_window, "m");
  if (!(t.max_direction_rate > 0.0)) {  // ∞ is allowed: no limit
    c.Positive("controller.max_direction_rate_rad_s", t.max_direction_rate, "rad/s");
  }
  return problems;
}

}  // namespace omnisteer
