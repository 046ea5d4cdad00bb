#pragma once
/// @file
/// The time series of a run as CSV: one header row of channel names with units
/// (`t[s],x[m],…,fz_fl[N],…`), then one row per recorded sample.
///
/// Channels (SI, radians; body channels in B = ISO 8855 at the CoG, wheel channels per wheel
/// with the wheel's name as suffix, in the order of the vehicle's wheels):
///   t[s], x[m], y[m], z[m], roll[rad], pitch[rad], yaw[rad], vx[m/s], vy[m/s], yaw_rate[rad/s],
///   ax[m/s^2], ay[m/s^2], az[m/s^2], speed[m/s], wheels_lifted[-], then per wheel <w>:
///   delta_<w>[rad], delta_target_<w>[rad], delta_rate_<w>[rad/s], omega_<w>[rad/s],
///   omega_target_<w>[rad/s], fz_<w>[N], fx_<w>[N], fy_<w>[N], mz_<w>[Nm], bore_<w>[Nm],
///   kappa_<w>[-], alpha_<w>[rad], motor_torque_<w>[Nm], drive_torque_<w>[Nm],
///   brake_torque_<w>[Nm], steer_torque_<w>[Nm], steer_demand_<w>[Nm], mu_<w>[-]
/// (`fx` etc. are the tyre forces in the wheel's ISO/TYDEX axes; `motor_torque` is motor side,
/// `drive_torque` at the wheel; `steer_demand` the servo torque before its limit).
///
/// Writing goes through csv_file.h (buffered, into `DIR/timeseries.csv.tmp`); `End()` (or the
/// destructor) renames it to `DIR/timeseries.csv`, so a reader never sees a half file under the
/// final name — also when the run ended on a non-finite state (what was written so far is kept).

#include <filesystem>
#include <string>
#include <vector>

#include "omnisteer/io/csv_file.h"
#include "omnisteer/sim/scenario_run.h"

namespace omnisteer::io {

/// One column: name with unit, e.g. `fz_fl[N]`.
[[nodiscard]] std::vector<std::string> TimeSeriesChannels(const plant::VehicleParams& vehicle);

/// Calls `put(value)` for every cell of one row of the time series, in the order of
/// TimeSeriesChannels: the row CsvWriter writes (and the Python module records in memory).
template <class Put>
void ForEachTimeSeriesCell(double t, const plant::VehicleOutput& o, const sim::OpenLoopOutput& rig,
                           int wheel_count, Put&& put) {
  put(t);
  put(o.pose.x);
  put(o.pose.y);
  put(o.z);
  put(o.roll);
  put(o.pitch);
  put(o.pose.theta);
  put(o.twist_B.vx);
  put(o.twist_B.vy);
  put(o.twist_B.omega);
  put(o.acceleration_B.x());
  put(o.acceleration_B.y());
  put(o.acceleration_B.z());
  put(o.speed);
  put(o.wheels_lifted);
  for (int i = 0; i < wheel_count; ++i) {
    const plant::WheelOutput& w = o.wheels[i];
    const sim::OpenLoopWheelOutput& r = rig.wheels[i];
    put(w.steer_angle);
    put(r.steer_target);
    put(w.steer_rate);
    put(w.spin_rate);
    put(r.wheel_rate_target);
    put(w.fz);
    put(w.fx);
    put(w.fy);
    put(w.mz);
    put(w.bore_torque);
    put(w.slip_ratio);
    put(w.slip_angle);
    put(w.motor_torque);
    put(w.drive_torque);
    put(w.brake_torque);
    put(w.steer_torque);
    put(r.steer_torque_demand);
    put(w.mu);
  }
}

/// Writes `DIR/timeseries.csv`. Throws std::runtime_error when the file cannot be created
/// (at `Begin`) or written.
class CsvWriter final : public sim::Recorder {
 public:
  /// `path` is the final file name (e.g. DIR/timeseries.csv); the temporary is path + ".tmp".
  /// `formatting`: who turns the rows into text (csv_file.h).
  explicit CsvWriter(std::filesystem::path path,
                     CsvFile::Formatting formatting = CsvFile::Formatting::kAuto);
  ~CsvWriter() override;
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  void Begin(const plant::VehicleParams& vehicle, sim::RunKind kind) override;
  void Record(const sim::RunSample& sample) override;
  void End() override;

  /// Rows written so far (without the header).
  [[nodiscard]] long long rows() const { return file_.rows(); }
  [[nodiscard]] const std::filesystem::path& path() const { return file_.path(); }

 private:
  CsvFile file_;
  int wheel_count_ = 0;
};

}  // namespace omnisteer::io
