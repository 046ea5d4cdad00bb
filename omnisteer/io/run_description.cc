#include "omnisteer/io/run_description.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "omnisteer/files/atomic_file.h"
#include "omnisteer/io/json_summary.h"
#include "omnisteer/io/csv_file.h"
#include "omnisteer/sim/closed_loop.h"

namespace omnisteer::io {

nlohmann::json RunDescriptionToJson(const RunDescription& d) {
  if (d.vehicle == nullptr) throw std::invalid_argument("RunDescriptionToJson: no vehicle");
  const plant::VehicleParams& v = *d.vehicle;
  nlohmann::json j;
  j["format"] = "omnisteer-run";
  j["format_version"] = 1;
  j["kind"] = d.kind;
  j["scenario"] = d.scenario;
  if (!d.run_id.empty()) j["run_id"] = d.run_id;
  if (!d.overrides.empty()) j["overrides"] = d.overrides;
  nlohmann::json wheels = nlohmann::json::array();
  for (const plant::WheelParams& w : v.wheels) {
    wheels.push_back({{"name", w.name},
                      {"x_m", w.position_B.x()},
                      {"y_m", w.position_B.y()},
                      {"min_steer_rad", w.min_steer_angle},
                      {"max_steer_rad", w.max_steer_angle}});
  }
  const sim::Footprint f = sim::VehicleFootprint(v);
  j["vehicle"] = {
      {"wheels", wheels},
      {"tyre_radius_m", v.tyre.dimension.unloaded_radius},
      {"tyre_width_m", v.tyre.dimension.width},
      {"footprint",
       {{"front_m", f.front}, {"rear_m", f.rear}, {"left_m", f.left}, {"right_m", f.right}}},
      {"motor",
       {{"peak_torque_nm", v.motor.peak_torque},
        {"gear_ratio", v.motor.gear_ratio},
        {"gear_efficiency", v.motor.gear_efficiency},
        {"base_wheel_speed_rads", v.motor.base_wheel_speed},
        {"max_wheel_speed_rads", v.motor.max_wheel_speed},
        {"regenerative", v.motor.regenerative}}},
      {"brake_max_torque_nm", v.brake.max_torque},
      {"gravity_mps2", v.gravity}};
  const auto number = [](double x) {
    return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json();
  };
  nlohmann::json steering_torque;
  if (std::isfinite(d.steering_torque_min) && std::isfinite(d.steering_torque_max)) {
    steering_torque = {{"min", d.steering_torque_min}, {"max", d.steering_torque_max}};
  }
  j["limits"] = {{"steering_torque_nm", steering_torque},
                 {"lateral_acceleration_g", number(d.lateral_acceleration_limit_g)},
                 {"goal_tolerance_m", number(d.goal_tolerance_m)}};
  j["reference_file"] = d.reference != nullptr ? nlohmann::json("reference.csv") : nlohmann::json();
  const bool profile = d.speed_profile != nullptr && !d.speed_profile->samples.empty();
  if (profile) j["speed_profile_file"] = "speed_profile.csv";
  if (d.track != nullptr) {
    nlohmann::json cones = nlohmann::json::array();
    for (const Cone& c : d.track->cones) cones.push_back({{"x_m", c.x}, {"y_m", c.y}});
    nlohmann::json lanes = nlohmann::json::array();
    for (const LaneBoundary& l : d.track->lanes) {
      lanes.push_back({{"x_start_m", l.x_start},
                       {"x_end_m", l.x_end},
                       {"y_left_m", l.y_left},
                       {"y_right_m", l.y_right}});
    }
    j["track"] = {{"cones", cones}, {"lanes", lanes}};
  } else {
    j["track"] = nullptr;
  }
  return j;
}

namespace {

// the columns of reference.csv: twelve numbers, then the user-point flag
const std::vector<std::string> kReferenceColumns = {
    "x", "y", "s", "beta", "v", "t", "tx", "ty", "curvature", "cx", "cy", "a", "user_point"};
constexpr std::size_t kReferenceNumbers = 12;

std::array<double, kReferenceNumbers> ReferenceNumbers(const ReferenceRow& r) {
  return {r.x, r.y, r.s, r.beta, r.v, r.t, r.tx, r.ty, r.curvature, r.cx, r.cy, r.a};
}

}  // namespace

std::string ReferenceTableCsv(const ReferenceTable& table) {
  std::string out;
  for (const std::string& c : kReferenceColumns) out += (out.empty() ? "" : ",") + c;
  out += '\n';
  // room for typical rows (reserving touches no memory; the text grows past it if need be)
  out.reserve(out.size() + table.rows().size() * 200);
  char row[kReferenceNumbers * 32 + 4];
  for (const ReferenceRow& r : table.rows()) {
    char* p = row;
    for (const double v : ReferenceNumbers(r)) {
      p = std::to_chars(p, p + 32, v).ptr;
      *p++ = ',';
    }
    *p++ = r.user_point ? '1' : '0';
    *p++ = '\n';
    out.append(row, static_cast<std::size_t>(p - row));
  }
  return out;
}

void WriteReferenceCsv(const ReferenceTable& table, const std::filesystem::path& path) {
  // one table at once: nothing to overlap the formatting with here
  CsvFile file(path, CsvFile::Formatting::kInline);
  file.Open(kReferenceColumns);
  for (const ReferenceRow& r : table.rows()) {
    for (const double v : ReferenceNumbers(r)) file.Put(v);
    file.Put(r.user_point ? 1.0 : 0.0);
    file.EndRow();
  }
  file.Close();
}

RunDescription ClosedLoopRunDescription(const std::string& scenario,
                                        const sim::ClosedLoopSetup& setup) {
  RunDescription d;
  d.kind = "closed_loop";
  d.scenario = scenario;
  d.vehicle = &setup.vehicle.params();
  d.reference = &setup.spec.table;
  d.speed_profile = &setup.spec.speed_profile;
  d.track = setup.spec.track ? &*setup.spec.track : nullptr;
  d.steering_torque_min = setup.spec.controller.steering.min_torque;
  d.steering_torque_max = setup.spec.controller.steering.max_torque;
  if (!setup.spec.command) d.goal_tolerance_m = setup.spec.goal_tolerance;
  return d;
}

std::string SpeedProfileCsv(const SpeedProfile& profile) {
  std::string out = "s,v,v_given,v_max,a,t,limit\n";
  out.reserve(out.size() + profile.samples.size() * 120);
  char row[6 * 32 + 32];
  for (const SpeedProfileSample& q : profile.samples) {
    char* p = row;
    for (const double v : {q.s, q.v, q.v_given, q.v_max, q.a, q.t}) {
      p = std::to_chars(p, p + 32, v).ptr;
      *p++ = ',';
    }
    out.append(row, static_cast<std::size_t>(p - row));
    out += SpeedLimitName(q.limit);
    out += '\n';
  }
  return out;
}

void WriteRunDescription(const RunDescription& d, const std::filesystem::path& dir) {
  if (d.reference != nullptr)
    WriteReferenceCsv(*d.reference, dir / "reference.csv");
  if (d.speed_profile != nullptr && !d.speed_profile->samples.empty()) {
    WriteTextAtomically(SpeedProfileCsv(*d.speed_profile), dir / "speed_profile.csv");
  }
  WriteJsonAtomically(RunDescriptionToJson(d), dir / "run.json");
}

}  // namespace omnisteer::io
