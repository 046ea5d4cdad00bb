#include "omnisteer/io/csv_writer.h"

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <system_error>

namespace omnisteer::io {

namespace {

constexpr std::size_t kBufferSize = 1 << 20;
// room for one row: at most ~170 channels of ≤ 24 characters
constexpr std::size_t kRowReserve = 8192;

}  // namespace

std::vector<std::string> TimeSeriesChannels(const plant::VehicleParams& vehicle) {
  std::vector<std::string> c = {"t[s]",        "x[m]",         "y[m]",     "z[m]",
                                "roll[rad]",   "pitch[rad]",   "yaw[rad]", "vx[m/s]",
                                "vy[m/s]",     "yaw_rate[rad/s]", "ax[m/s^2]", "ay[m/s^2]",
                                "az[m/s^2]",   "speed[m/s]",   "wheels_lifted[-]"};
  const char* per_wheel[][2] = {
      {"delta", "rad"},        {"delta_target", "rad"}, {"delta_rate", "rad/s"},
      {"omega", "rad/s"},      {"omega_target", "rad/s"}, {"fz", "N"},
      {"fx", "N"},             {"fy", "N"},             {"mz", "Nm"},
      {"bore", "Nm"},          {"kappa", "-"},          {"alpha", "rad"},
      {"motor_torque", "Nm"},  {"drive_torque", "Nm"},  {"brake_torque", "Nm"},
      {"steer_torque", "Nm"},  {"steer_demand", "Nm"},  {"mu", "-"}};
  for (const plant::WheelParams& w : vehicle.wheels) {
    for (const auto& [name, unit] : per_wheel) {
      c.push_back(std::string(name) + "_" + w.name + "[" + unit + "]");
    }
  }
  return c;
}

CsvWriter::CsvWriter(std::filesystem::path path)
    : path_(std::move(path)), tmp_path_(path_.string() + ".tmp") {}

CsvWriter::~CsvWriter() {
  try {
    End();
  } catch (...) {
    // a destructor must not throw; the temporary file stays behind
  }
}

void CsvWriter::Begin(const plant::VehicleParams& vehicle) {
  file_ = std::fopen(tmp_path_.c_str(), "wb");
  if (file_ == nullptr) {
    throw std::runtime_error("cannot create " + tmp_path_.string() + ": " +
                             std::error_code(errno, std::generic_category()).message());
  }
  buffer_.assign(kBufferSize + kRowReserve, '\0');
  used_ = 0;
  wheel_count_ = static_cast<int>(vehicle.wheels.size());
  std::string header;
  for (const std::string& c : TimeSeriesChannels(vehicle)) {
    header += header.empty() ? "" : ",";
    header += c;
  }
  header += '\n';
  std::fwrite(header.data(), 1, header.size(), file_);
}

void CsvWriter::Put(double value) {
  char* begin = buffer_.data() + used_;
  char* end = buffer_.data() + buffer_.size();
  if (std::isfinite(value)) {
    const auto r = std::to_chars(begin, end, value, std::chars_format::general, 9);
    used_ = static_cast<std::size_t>(r.ptr - buffer_.data());
  } else {
    // spelled as NumPy and pandas read them
    const char* text = std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf");
    for (const char* p = text; *p != '\0'; ++p) buffer_[used_++] = *p;
  }
  buffer_[used_++] = ',';
}

void CsvWriter::Flush() {
  if (file_ == nullptr || used_ == 0) return;
  if (std::fwrite(buffer_.data(), 1, used_, file_) != used_) {
    throw std::runtime_error("cannot write " + tmp_path_.string());
  }
  used_ = 0;
}

void CsvWriter::Record(double t, const plant::VehicleOutput& o, const sim::OpenLoopOutput& rig) {
  if (file_ == nullptr) return;
  Put(t);
  Put(o.pose.x);
  Put(o.pose.y);
  Put(o.z);
  Put(o.roll);
  Put(o.pitch);
  Put(o.pose.theta);
  Put(o.twist_B.vx);
  Put(o.twist_B.vy);
  Put(o.twist_B.omega);
  Put(o.acceleration_B.x());
  Put(o.acceleration_B.y());
  Put(o.acceleration_B.z());
  Put(o.speed);
  Put(o.wheels_lifted);
  for (int i = 0; i < wheel_count_; ++i) {
    const plant::WheelOutput& w = o.wheels[i];
    const sim::OpenLoopWheelOutput& r = rig.wheels[i];
    Put(w.steer_angle);
    Put(r.steer_target);
    Put(w.steer_rate);
    Put(w.spin_rate);
    Put(r.wheel_rate_target);
    Put(w.fz);
    Put(w.fx);
    Put(w.fy);
    Put(w.mz);
    Put(w.bore_torque);
    Put(w.slip_ratio);
    Put(w.slip_angle);
    Put(w.motor_torque);
    Put(w.drive_torque);
    Put(w.brake_torque);
    Put(w.steer_torque);
    Put(r.steer_torque_demand);
    Put(w.mu);
  }
  buffer_[used_ - 1] = '\n';
  ++rows_;
  if (used_ >= kBufferSize) Flush();
}

void CsvWriter::End() {
  if (file_ == nullptr) return;
  Flush();
  const bool ok = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok) throw std::runtime_error("cannot write " + tmp_path_.string());
  std::error_code ec;
  std::filesystem::rename(tmp_path_, path_, ec);
  if (ec) {
    throw std::runtime_error("cannot rename " + tmp_path_.string() + " to " + path_.string() +
                             ": " + ec.message());
  }
}

}  // namespace omnisteer::io
