#pragma once
/// @file
/// Result files of a closed-loop run: `DIR/timeseries.csv` and `DIR/summary.json`.
///
/// Time-series channels (SI, radians; same number format and atomic write as csv_writer.h):
///   t[s], x_ref[m], y_ref[m], yaw_ref[rad] (φ_ref = ψ − β of the table at t), v_ref[m/s],
///   x[m], y[m], yaw[rad], vx[m/s], vy[m/s], yaw_rate[rad/s], speed[m/s], ax[m/s^2], ay[m/s^2],
///   az[m/s^2], roll[rad], pitch[rad], cross_track[m] (S_e of the true position),
///   cross_track_ctrl[m] (S_e the controller saw), look_ahead[m], v_target[m/s],
///   phi_target[rad], phi[rad] (filtered, unwrapped), phi_error[rad], omega_b[rad/s],
///   twist_vx[m/s], twist_vy[m/s], twist_omega[rad/s], mode[-] (0 tracking, 1 stopping,
///   2 stopped), wheels_lifted[-], then per wheel <w>:
///   delta_target_<w>[rad], delta_<w>[rad], omega_target_<w>[rad/s], omega_<w>[rad/s],
///   steer_torque_<w>[Nm], drive_torque_<w>[Nm], steer_restoring_<w>[Nm],
///   drive_restoring_<w>[Nm], fz_<w>[N], kappa_<w>[-], alpha_<w>[rad].

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "omnisteer/io/csv_file.h"
#include "omnisteer/sim/closed_loop.h"
#include "omnisteer/sim/scenario_file.h"

namespace omnisteer::io {

/// Channel names with units, in column order.
[[nodiscard]] std::vector<std::string> ClosedLoopChannels(const plant::VehicleParams& vehicle);

/// Calls `put(value)` for every cell of one row of a closed-loop time series, in the order of
/// ClosedLoopChannels: the row ClosedLoopCsvWriter writes (and the Python module records in
/// memory).
template <class Put>
void ForEachClosedLoopCell(const sim::RunSample& s, int wheel_count, Put&& put) {
  const plant::VehicleOutput& o = *s.plant;
  const motion_control::MotionControllerOutput& c = *s.controller;
  const ReferenceSample& r = s.reference;
  put(s.t);
  put(r.x);
  put(r.y);
  put(std::atan2(r.ty, r.tx) - r.beta);
  put(r.v);
  put(o.pose.x);
  put(o.pose.y);
  put(o.pose.theta);
  put(o.twist_B.vx);
  put(o.twist_B.vy);
  put(o.twist_B.omega);
  put(o.speed);
  put(o.acceleration_B.x());
  put(o.acceleration_B.y());
  put(o.acceleration_B.z());
  put(o.roll);
  put(o.pitch);
  put(s.cross_track_error);
  put(c.twist.location.cross_track_error);
  put(c.twist.direction.look_ahead_distance);
  put(c.twist.speed.target_speed);
  put(c.twist.body_angle.phi_target_filtered);
  put(c.twist.body_angle.phi_current_filtered);
  put(c.twist.body_angle.error);
  put(c.twist.body_angle.omega_b);
  put(c.twist_B.vx);
  put(c.twist_B.vy);
  put(c.twist_B.omega);
  put(static_cast<double>(static_cast<int>(c.mode)));
  put(o.wheels_lifted);
  for (int i = 0; i < wheel_count; ++i) {
    const plant::WheelOutput& w = o.wheels[i];
    const motion_control::WheelDiagnostics& d = c.wheels[i];
    put(d.steer_target);
    put(w.steer_angle);
    put(d.speed_target);
    put(w.spin_rate);
    put(w.steer_torque);
    put(w.drive_torque);
    put(d.steer_restoring_torque);
    put(d.drive_restoring_torque);
    put(w.fz);
    put(w.slip_ratio);
    put(w.slip_angle);
  }
}

/// Writes `DIR/timeseries.csv` of a closed-loop run (via a .tmp file and a rename at End).
class ClosedLoopCsvWriter final : public sim::Recorder {
 public:
  /// `formatting`: who turns the rows into text (csv_file.h).
  explicit ClosedLoopCsvWriter(std::filesystem::path path,
                               CsvFile::Formatting formatting = CsvFile::Formatting::kAuto);
  ~ClosedLoopCsvWriter() override;
  ClosedLoopCsvWriter(const ClosedLoopCsvWriter&) = delete;
  ClosedLoopCsvWriter& operator=(const ClosedLoopCsvWriter&) = delete;

  void Begin(const plant::VehicleParams& vehicle, sim::RunKind kind) override;
  void Record(const sim::RunSample& sample) override;
  void End() override;
  [[nodiscard]] long long rows() const { return file_.rows(); }

 private:
  CsvFile file_;
  int wheel_count_ = 0;
};

/// The summary as JSON: the open-loop fields of json_summary.h plus `termination` (closed-loop
/// names), the tracking metrics, `cones_hit` (null without a cone track) and `monitor_events`
/// (a list of {time_s, monitor, wheel, value, severity}).
[[nodiscard]] nlohmann::json ClosedLoopSummaryToJson(const sim::ClosedLoopSummary& summary,
                                                     const sim::ScenarioSpec& spec,
                                                     const plant::VehicleParams& vehicle);

/// Where a monitor event happened, for a message: "wheel fl" (its index when the wheel has no
/// name or is not one of `vehicle`'s), "vehicle" for a vehicle-level monitor (wheel −1).
[[nodiscard]] std::string MonitorEventPlace(const motion_control::MonitorEvent& event,
                                            const plant::VehicleParams& vehicle);

/// A short table for the terminal; each monitor event with its place (MonitorEventPlace).
[[nodiscard]] std::string FormatClosedLoopSummary(const sim::ClosedLoopSummary& summary,
                                                  const plant::VehicleParams& vehicle);

}  // namespace omnisteer::io
