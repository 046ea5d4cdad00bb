#pragma once
/// @file
/// The time series of a run as CSV, open or closed loop (sim::RunKind): one header row of
/// channel names with units (`t[s],x[m],…,fz_fl[N],…`), then one row per recorded sample. One
/// writer (`CsvWriter`, a sim::Recorder) for both; the kind of the run, given at Begin, picks
/// the columns. SI units, radians; body channels in B = ISO 8855 at the CoG, positions and yaw
/// in W; wheel channels per wheel with the wheel's name as suffix, in the order of the vehicle's
/// wheels.
///
/// Open-loop channels (RunKind::kOpenLoop):
///   t[s], x[m], y[m], z[m], roll[rad], pitch[rad], yaw[rad], vx[m/s], vy[m/s], yaw_rate[rad/s],
///   ax[m/s^2], ay[m/s^2], az[m/s^2], speed[m/s], wheels_lifted[-], then per wheel <w>:
///   delta_<w>[rad], delta_target_<w>[rad], delta_rate_<w>[rad/s], omega_<w>[rad/s],
///   omega_target_<w>[rad/s], fz_<w>[N], fx_<w>[N], fy_<w>[N], mz_<w>[Nm], bore_<w>[Nm],
///   kappa_<w>[-], alpha_<w>[rad], motor_torque_<w>[Nm], drive_torque_<w>[Nm],
///   brake_torque_<w>[Nm], steer_torque_<w>[Nm], steer_demand_<w>[Nm], mu_<w>[-]
/// (`fx` etc. are the tyre forces in the wheel's ISO/TYDEX axes; `motor_torque` is motor side,
/// `drive_torque` at the wheel; `steer_demand` the servo torque before its limit).
///
/// Closed-loop channels (RunKind::kClosedLoop):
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
///
/// Writing goes through csv_file.h (buffered, into `DIR/timeseries.csv.tmp`); `End()` (or the
/// destructor) renames it to `DIR/timeseries.csv`, so a reader never sees a half file under the
/// final name — also when the run ended on a non-finite state (what was written so far is kept).

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "omnisteer/io/csv_file.h"
#include "omnisteer/sim/closed_loop.h"
#include "omnisteer/sim/run_loop.h"
#include "omnisteer/sim/scenario_run.h"

namespace omnisteer::io {

/// The columns of a run of kind `kind`: name with unit, e.g. `fz_fl[N]`.
[[nodiscard]] std::vector<std::string> TimeSeriesChannels(const plant::VehicleParams& vehicle,
                                                          sim::RunKind kind);

/// Calls `put(value)` for every cell of one open-loop row, in the order of the open-loop
/// TimeSeriesChannels.
template <class Put>
void ForEachOpenLoopCell(double t, const plant::VehicleOutput& o, const sim::OpenLoopOutput& rig,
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

/// Calls `put(value)` for every cell of one closed-loop row (RunSample::controller set), in the
/// order of the closed-loop TimeSeriesChannels.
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

/// Calls `put(value)` for every cell of one row of a run of kind `kind`, in the order of
/// TimeSeriesChannels(vehicle, kind): the row CsvWriter writes (and the Python module records in
/// memory). The open loop reads `sample.rig`, the closed loop `sample.controller`, `reference`
/// and `cross_track_error`.
template <class Put>
void ForEachTimeSeriesCell(sim::RunKind kind, const sim::RunSample& sample, int wheel_count,
                           Put&& put) {
  if (kind == sim::RunKind::kOpenLoop) {
    ForEachOpenLoopCell(sample.t, *sample.plant, *sample.rig, wheel_count, put);
  } else {
    ForEachClosedLoopCell(sample, wheel_count, put);
  }
}

/// Writes `DIR/timeseries.csv` of a run of either kind. Throws std::runtime_error when the file
/// cannot be created (at `Begin`) or written.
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
  sim::RunKind kind_ = sim::RunKind::kOpenLoop;
  int wheel_count_ = 0;
};

}  // namespace omnisteer::io
