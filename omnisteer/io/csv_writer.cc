#include "omnisteer/io/csv_writer.h"

#include <stdexcept>

namespace omnisteer::io {

std::vector<std::string> TimeSeriesChannels(const plant::VehicleParams& vehicle) {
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

CsvWriter::CsvWriter(std::filesystem::path path, CsvFile::Formatting formatting)
    : file_(std::move(path), formatting) {}

CsvWriter::~CsvWriter() = default;

void CsvWriter::Begin(const plant::VehicleParams& vehicle, sim::RunKind /*kind*/) {
  wheel_count_ = static_cast<int>(vehicle.wheels.size());
  file_.Open(TimeSeriesChannels(vehicle));
}

void CsvWriter::Record(const sim::RunSample& s) {
  if (!file_.is_open()) return;
  ForEachTimeSeriesCell(s.t, *s.plant, *s.rig, wheel_count_, [this](double v) { file_.Put(v); });
  file_.EndRow();
}

void CsvWriter::End() { file_.Close(); }

}  // namespace omnisteer::io
