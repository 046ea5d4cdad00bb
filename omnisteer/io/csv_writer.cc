#include "omnisteer/io/csv_writer.h"

#include <fmt/format.h>

#include <stdexcept>

namespace omnisteer::io {

namespace {

std::vector<std::string> OpenLoopChannels(const plant::VehicleParams& vehicle) {
  std::vector<std::string> c = {
      "t[s]",       "x[m]",      "y[m]",      "z[m]",       "roll[rad]",
      "pitch[rad]", "yaw[rad]",  "vx[m/s]",   "vy[m/s]",    "yaw_rate[rad/s]",
      "ax[m/s^2]",  "ay[m/s^2]", "az[m/s^2]", "speed[m/s]", "wheels_lifted[-]"};
  const char* per_wheel[][2] = {{"delta", "rad"},
                                {"delta_target", "rad"},
                                {"delta_rate", "rad/s"},
                                {"omega", "rad/s"},
                                {"omega_target", "rad/s"},
                                {"fz", "N"},
                                {"fx", "N"},
                                {"fy", "N"},
                                {"mz", "Nm"},
                                {"bore", "Nm"},
                                {"kappa", "-"},
                                {"alpha", "rad"},
                                {"motor_torque", "Nm"},
                                {"drive_torque", "Nm"},
                                {"brake_torque", "Nm"},
                                {"steer_torque", "Nm"},
                                {"steer_demand", "Nm"},
                                {"mu", "-"}};
  for (const plant::WheelParams& w : vehicle.wheels) {
    for (const auto& [name, unit] : per_wheel) {
      c.push_back(std::string(name) + "_" + w.name + "[" + unit + "]");
    }
  }
  return c;
}

std::vector<std::string> ClosedLoopChannels(const plant::VehicleParams& vehicle) {
  std::vector<std::string> c = {"t[s]",
                                "x_ref[m]",
                                "y_ref[m]",
                                "yaw_ref[rad]",
                                "v_ref[m/s]",
                                "x[m]",
                                "y[m]",
                                "yaw[rad]",
                                "vx[m/s]",
                                "vy[m/s]",
                                "yaw_rate[rad/s]",
                                "speed[m/s]",
                                "ax[m/s^2]",
                                "ay[m/s^2]",
                                "az[m/s^2]",
                                "roll[rad]",
                                "pitch[rad]",
                                "cross_track[m]",
                                "cross_track_ctrl[m]",
                                "look_ahead[m]",
                                "v_target[m/s]",
                                "phi_target[rad]",
                                "phi[rad]",
                                "phi_error[rad]",
                                "omega_b[rad/s]",
                                "twist_vx[m/s]",
                                "twist_vy[m/s]",
                                "twist_omega[rad/s]",
                                "mode[-]",
                                "wheels_lifted[-]"};
  for (const plant::WheelParams& w : vehicle.wheels) {
    for (const char* f :
         {"delta_target_{}[rad]", "delta_{}[rad]", "omega_target_{}[rad/s]", "omega_{}[rad/s]",
          "steer_torque_{}[Nm]", "drive_torque_{}[Nm]", "steer_restoring_{}[Nm]",
          "drive_restoring_{}[Nm]", "fz_{}[N]", "kappa_{}[-]", "alpha_{}[rad]"}) {
      c.push_back(fmt::format(fmt::runtime(f), w.name));
    }
  }
  return c;
}

}  // namespace

std::vector<std::string> TimeSeriesChannels(const plant::VehicleParams& vehicle,
                                            sim::RunKind kind) {
  return kind == sim::RunKind::kOpenLoop ? OpenLoopChannels(vehicle) : ClosedLoopChannels(vehicle);
}

CsvWriter::CsvWriter(std::filesystem::path path, CsvFile::Formatting formatting)
    : file_(std::move(path), formatting) {}

CsvWriter::~CsvWriter() = default;

void CsvWriter::Begin(const plant::VehicleParams& vehicle, sim::RunKind kind) {
  kind_ = kind;
  wheel_count_ = static_cast<int>(vehicle.wheels.size());
  file_.Open(TimeSeriesChannels(vehicle, kind));
}

void CsvWriter::Record(const sim::RunSample& s) {
  if (!file_.is_open()) return;
  ForEachTimeSeriesCell(kind_, s, wheel_count_, [this](double v) { file_.Put(v); });
  file_.EndRow();
}

void CsvWriter::End() { file_.Close(); }

}  // namespace omnisteer::io
