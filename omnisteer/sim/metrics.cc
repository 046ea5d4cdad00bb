#include "omnisteer/sim/metrics.h"

#include <algorithm>
#include <cmath>

#include "omnisteer/core/units.h"

namespace omnisteer::sim {

RunMetrics::RunMetrics(const MetricsParams& params, const plant::VehicleParams& vehicle) noexcept
    : params_(params),
      vehicle_(&vehicle),
      acceleration_gain_(-std::expm1(-params.plant_step / params.acceleration_filter_time)) {}

void RunMetrics::Accumulate(const plant::VehicleOutput& out, std::span<const WheelDemand> demands,
                            double t) noexcept {
  const double dt = params_.plant_step;
  const double ax = out.acceleration_B.x(), ay = out.acceleration_B.y(),
               az = out.acceleration_B.z();

  // accelerations: raw and through a PT1
  const double k = acceleration_gain_;
  if (first_) {
    ax_filtered_ = ax;
    ay_filtered_ = ay;
  } else {
    ax_filtered_ += k * (ax - ax_filtered_);
    ay_filtered_ += k * (ay - ay_filtered_);
  }
  max_longitudinal_acceleration_ = std::max(max_longitudinal_acceleration_, ax);
  min_longitudinal_acceleration_ = std::min(min_longitudinal_acceleration_, ax);
  max_longitudinal_acceleration_filtered_ =
      std::max(max_longitudinal_acceleration_filtered_, ax_filtered_);
  max_lateral_acceleration_ = std::max(max_lateral_acceleration_, std::abs(ay));
  max_lateral_acceleration_filtered_ =
      std::max(max_lateral_acceleration_filtered_, std::abs(ay_filtered_));
  max_vertical_acceleration_ = std::max(max_vertical_acceleration_, std::abs(az));

  // wheels
  const bool moving = out.speed >= params_.slip_min_speed;
  unsigned lifted = 0;
  bool steer_saturated = false, motor_saturated = false;
  const int n = std::min(out.wheel_count, static_cast<int>(demands.size()));
  for (int i = 0; i < n; ++i) {
    const plant::WheelOutput& w = out.wheels[i];
    if (first_ || w.fz < min_wheel_load_) {
      min_wheel_load_ = w.fz;
      min_wheel_load_time_ = t;
      min_load_wheel_ = i;
    }
    max_wheel_load_ = std::max(max_wheel_load_, w.fz);
    if (!w.in_contact || w.fz <= 0.0) {
      lifted |= 1u << i;
      if ((lifted_previous_ & (1u << i)) == 0) {
        ++wheel_lift_events_;
        if (first_lift_wheel_ < 0) {
          first_lift_wheel_ = i;
          first_lift_time_ = t;
        }
      }
    }
    if (moving) {
      const double kappa = std::abs(w.slip_ratio);
      max_abs_slip_ratio_ = std::max(max_abs_slip_ratio_, kappa);
      if (vehicle_->wheels[i].position_B.x() > 0.0) {
        max_abs_slip_ratio_front_ = std::max(max_abs_slip_ratio_front_, kappa);
      } else {
        max_abs_slip_ratio_rear_ = std::max(max_abs_slip_ratio_rear_, kappa);
      }
      max_abs_slip_angle_ = std::max(max_abs_slip_angle_, std::abs(w.slip_angle));
    }
    max_abs_steering_torque_ = std::max(max_abs_steering_torque_, std::abs(w.steer_torque));
    max_abs_drive_torque_ = std::max(max_abs_drive_torque_, std::abs(w.drive_torque));
    motor_saturated = motor_saturated || w.motor_saturated;
    const WheelDemand& d = demands[static_cast<std::size_t>(i)];
    if (d.steered) {
      max_abs_steering_torque_demand_ =
          std::max(max_abs_steering_torque_demand_, std::abs(d.steer_torque_demand));
      max_abs_tyre_steering_moment_ =
          std::max(max_abs_tyre_steering_moment_, std::abs(w.mz + w.bore_torque));
      max_abs_steering_error_ =
          std::max(max_abs_steering_error_, std::abs(d.steer_target - w.steer_angle));
      steer_saturated = steer_saturated || d.steer_saturated;
    }
  }
  // motor energy at the wheels: in, back, and what flows from wheel to wheel
  double power_in = 0.0;
  double power_back = 0.0;
  for (int i = 0; i < n; ++i) {
    const double p = out.wheels[i].drive_torque * out.wheels[i].spin_rate;
    if (p > 0.0) {
      power_in += p;
    } else {
      power_back -= p;
    }
  }
  constexpr double kJoulePerWh = 3600.0;
  drive_energy_ += power_in * dt / kJoulePerWh;
  regenerated_energy_ += power_back * dt / kJoulePerWh;
  circulating_energy_ += std::min(power_in, power_back) * dt / kJoulePerWh;
  if (lifted != 0) wheel_lift_time_ += dt;
  if (steer_saturated) steering_saturation_time_ += dt;
  if (motor_saturated) motor_saturation_time_ += dt;
  lifted_previous_ = lifted;

  // motion
  max_speed_ = std::max(max_speed_, out.speed);
  distance_ += out.speed * dt;
  max_abs_yaw_rate_ = std::max(max_abs_yaw_rate_, std::abs(out.twist_B.omega));
  max_abs_roll_ = std::max(max_abs_roll_, std::abs(out.roll));
  max_abs_pitch_ = std::max(max_abs_pitch_, std::abs(out.pitch));
  final_speed_ = out.speed;
  final_x_ = out.pose.x;
  final_y_ = out.pose.y;
  final_yaw_ = out.pose.theta;
  simulated_time_ = t;
  ++step_count_;
  first_ = false;
}

RunSummary RunMetrics::Report() const {
  RunSummary s;
  s.simulated_time_s = simulated_time_;
  s.step_count = step_count_;
  // the extremes were taken in m/s² and rad; converted here (see the file comment)
  const double g = kGravity;
  s.max_longitudinal_acceleration_g = max_longitudinal_acceleration_ / g;
  s.min_longitudinal_acceleration_g = min_longitudinal_acceleration_ / g;
  s.max_longitudinal_acceleration_filtered_g = max_longitudinal_acceleration_filtered_ / g;
  s.max_lateral_acceleration_g = max_lateral_acceleration_ / g;
  s.max_lateral_acceleration_filtered_g = max_lateral_acceleration_filtered_ / g;
  s.max_vertical_acceleration_g = max_vertical_acceleration_ / g;

  s.min_wheel_load_n = min_wheel_load_;
  s.min_wheel_load_time_s = min_wheel_load_time_;
  s.max_wheel_load_n = max_wheel_load_;
  s.wheel_lift_time_s = wheel_lift_time_;
  s.wheel_lift_events = wheel_lift_events_;
  if (first_lift_wheel_ >= 0) s.first_lift_time_s = first_lift_time_;

  s.max_abs_slip_ratio = max_abs_slip_ratio_;
  s.max_abs_slip_ratio_front = max_abs_slip_ratio_front_;
  s.max_abs_slip_ratio_rear = max_abs_slip_ratio_rear_;
  s.max_abs_slip_angle_deg = RadToDeg(max_abs_slip_angle_);

  s.max_abs_steering_torque_nm = max_abs_steering_torque_;
  s.max_abs_steering_torque_demand_nm = max_abs_steering_torque_demand_;
  s.max_abs_tyre_steering_moment_nm = max_abs_tyre_steering_moment_;
  s.steering_saturation_time_s = steering_saturation_time_;
  s.max_abs_steering_error_deg = RadToDeg(max_abs_steering_error_);
  s.max_abs_drive_torque_nm = max_abs_drive_torque_;
  s.motor_saturation_time_s = motor_saturation_time_;

  s.max_speed_mps = max_speed_;
  s.final_speed_mps = final_speed_;
  s.distance_m = distance_;
  s.final_x_m = final_x_;
  s.final_y_m = final_y_;
  s.final_yaw_deg = RadToDeg(final_yaw_);
  s.max_abs_yaw_rate_deg_s = RadToDeg(max_abs_yaw_rate_);
  s.max_abs_roll_deg = RadToDeg(max_abs_roll_);
  s.max_abs_pitch_deg = RadToDeg(max_abs_pitch_);

  s.drive_energy_wh = drive_energy_;
  s.regenerated_energy_wh = regenerated_energy_;
  s.circulating_energy_wh = circulating_energy_;
  if (drive_energy_ > 0.0) s.circulating_energy_share = circulating_energy_ / drive_energy_;

  auto name = [&](int i) {
    return i >= 0 && i < static_cast<int>(vehicle_->wheels.size()) ? vehicle_->wheels[i].name
                                                                   : std::string();
  };
  s.min_wheel_load_wheel = name(min_load_wheel_);
  s.first_lift_wheel = name(first_lift_wheel_);
  return s;
}

}  // namespace omnisteer::sim
