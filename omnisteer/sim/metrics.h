#pragma once
/// @file
/// The metrics of a run (the figures of `RunSummary`), accumulated every plant step — never
/// from the decimated time series — without allocation, the same for every driver of the run
/// loop (run_loop.h): the open-loop rig and the motion controller.
///
/// Block `RunMetrics` (one `Accumulate` per plant step):
///   params — `MetricsParams` and the vehicle (wheel positions and names), fixed for the run;
///   input  — the plant's `plant::VehicleOutput` at the end of the step, the driver's
///            `WheelDemand` per wheel (what it asked of the steering during the step) and the
///            time t at the end of the step [s];
///   state  — the running extremes, integrals and the PT1 states, in SI units: accelerations in
///            m/s² (CoG acceleration in body axes B, `VehicleOutput::acceleration_B`), angles in
///            rad, angular rates in rad/s;
///   output — `Report()`: the `RunSummary` figures, accelerations over standard gravity [g] and
///            angles in degrees, converted only there. Dividing by g > 0 and multiplying by
///            180/π round monotonically, so the extreme of the converted values is the converted
///            extreme, to the bit.
///
/// Conventions: "filtered" peaks are those of the acceleration through a first-order lag (PT1,
/// `acceleration_filter_time`, default 20 ms), which is what a plotted curve or an
/// accelerometer with a 8 Hz low-pass shows; the raw peaks include the 1 ms contact transients
/// of a stiff tyre on a rough road. Slip ratio and slip angle peaks are taken only while the
/// vehicle moves faster than `slip_min_speed` (default 1 m/s): below it the slips of a tyre that
/// is starting from rest are ill-conditioned and say nothing about grip. A wheel counts as lifted
/// when its Fz is 0 (`WheelOutput::in_contact` false). Front wheels are those ahead of the CoG
/// (x > 0 in B), rear the others. The steering demand, target error and saturation count only
/// at the wheels the driver steers (`WheelDemand::steered`).

#include <array>
#include <span>
#include <string>

#include "omnisteer/plant/vehicle_model.h"
#include "omnisteer/sim/summary.h"

namespace omnisteer::sim {

/// Settings of the metrics.
struct MetricsParams {
  double slip_min_speed = 1.0;             ///< [m/s], see the file comment
  double acceleration_filter_time = 0.02;  ///< PT1 time constant of the filtered peaks [s] (> 0)
  double plant_step = 0.001;               ///< [s] (the run loop sets the run's)
};

/// What a driver asked of one wheel's steering over a plant step (input of the metrics).
struct WheelDemand {
  bool steered = false;              ///< the driver steers this wheel (false: no demand)
  double steer_target = 0.0;         ///< δ* [rad], wheel steering angle about the kingpin
  double steer_torque_demand = 0.0;  ///< steering torque demand before the servo limit [N m]
  bool steer_saturated = false;      ///< the steering servo is at its torque limit
};

/// The metrics of one run (see the file comment).
class RunMetrics {
 public:
  /// `vehicle` must outlive the metrics.
  RunMetrics(const MetricsParams& params, const plant::VehicleParams& vehicle) noexcept;

  /// Folds one plant step into the metrics: `output` at the end of the step, `t` its time [s],
  /// `demands` one per wheel (the wheels beyond min(output.wheel_count, demands.size()) are
  /// not counted). Allocation-free.
  void Accumulate(const plant::VehicleOutput& output, std::span<const WheelDemand> demands,
                  double t) noexcept;

  /// The figures so far in the units of `RunSummary` (g, degrees), with the wheel names; the
  /// run's name, termination, step count and times are the caller's to set.
  [[nodiscard]] RunSummary Report() const;

 private:
  MetricsParams params_;
  const plant::VehicleParams* vehicle_;
  double acceleration_gain_ = 0.0;  ///< 1 − exp(−dt/T) of the acceleration filter [-]
  double ax_filtered_ = 0.0;        ///< PT1(a_x) [m/s²]
  double ay_filtered_ = 0.0;        ///< PT1(a_y) [m/s²]
  bool first_ = true;               ///< no step folded in yet
  unsigned lifted_previous_ = 0;    ///< bit mask of the wheels lifted in the previous step
  int min_load_wheel_ = -1;         ///< index of the wheel of min_wheel_load
  int first_lift_wheel_ = -1;       ///< index of the first wheel to lift

  // accelerations of the CoG in B [m/s²]
  double max_longitudinal_acceleration_ = 0.0;           ///< max a_x
  double min_longitudinal_acceleration_ = 0.0;           ///< min a_x
  double max_longitudinal_acceleration_filtered_ = 0.0;  ///< max PT1(a_x)
  double max_lateral_acceleration_ = 0.0;                ///< max |a_y|
  double max_lateral_acceleration_filtered_ = 0.0;       ///< max |PT1(a_y)|
  double max_vertical_acceleration_ = 0.0;               ///< max |a_z|
  // wheel loads Fz [N] and lift
  double min_wheel_load_ = 0.0;         ///< [N]
  double min_wheel_load_time_ = 0.0;    ///< [s]
  double max_wheel_load_ = 0.0;         ///< [N]
  double wheel_lift_time_ = 0.0;        ///< [s]
  int wheel_lift_events_ = 0;           ///< lift-offs
  double first_lift_time_ = 0.0;        ///< [s], valid when first_lift_wheel_ ≥ 0
  // slips (moving only)
  double max_abs_slip_ratio_ = 0.0;        ///< [-]
  double max_abs_slip_ratio_front_ = 0.0;  ///< [-]
  double max_abs_slip_ratio_rear_ = 0.0;   ///< [-]
  double max_abs_slip_angle_ = 0.0;        ///< [rad]
  // actuators
  double max_abs_steering_torque_ = 0.0;         ///< applied [N m]
  double max_abs_steering_torque_demand_ = 0.0;  ///< before the limit [N m]
  double max_abs_tyre_steering_moment_ = 0.0;    ///< |Mz + bore torque| [N m]
  double steering_saturation_time_ = 0.0;        ///< [s]
  double max_abs_steering_error_ = 0.0;          ///< |δ* − δ| [rad]
  double max_abs_drive_torque_ = 0.0;            ///< at the wheel [N m]
  double motor_saturation_time_ = 0.0;           ///< [s]
  // motion of the CoG
  double max_speed_ = 0.0;            ///< [m/s]
  double final_speed_ = 0.0;          ///< [m/s]
  double distance_ = 0.0;             ///< path length [m]
  double final_x_ = 0.0;              ///< [m], in W
  double final_y_ = 0.0;              ///< [m], in W
  double final_yaw_ = 0.0;            ///< [rad], about z of W
  double max_abs_yaw_rate_ = 0.0;     ///< [rad/s]
  double max_abs_roll_ = 0.0;         ///< [rad]
  double max_abs_pitch_ = 0.0;        ///< [rad]
  double simulated_time_ = 0.0;       ///< t of the last step folded in [s]
  long long step_count_ = 0;          ///< steps folded in
  // motor energy at the wheels [Wh] (RunSummary)
  double drive_energy_ = 0.0;
  double regenerated_energy_ = 0.0;
  double circulating_energy_ = 0.0;
};

}  // namespace omnisteer::sim
