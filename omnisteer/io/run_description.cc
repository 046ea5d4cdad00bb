#include "omnisteer/io/run_description.h"

#include <fmt/format.h>

#include <cstdio>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <system_error>

#include "omnisteer/core/atomic_file.h"
#include "omnisteer/io/json_summary.h"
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
       {{"front_m", f.front}, {"rear_m", f.rear}, {"left_m", f.left}, {"right_m", f.right}}}};
  j["reference_file"] = d.reference != nullptr ? nlohmann::json("reference.csv") : nlohmann::json();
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

std::string ReferenceTableCsv(const ReferenceTable& table) {
  std::string out = "x,y,s,beta,v,t,tx,ty,curvature,cx,cy,a,user_point\n";
  for (const ReferenceRow& r : table.rows()) {
    fmt::format_to(std::back_inserter(out), "{},{},{},{},{},{},{},{},{},{},{},{},{}\n", r.x, r.y,
                   r.s, r.beta, r.v, r.t, r.tx, r.ty, r.curvature, r.cx, r.cy, r.a,
                   r.user_point ? 1 : 0);
  }
  return out;
}

void WriteRunDescription(const RunDescription& d, const std::filesystem::path& dir) {
  if (d.reference != nullptr)
    WriteTextAtomically(ReferenceTableCsv(*d.reference), dir / "reference.csv");
  WriteJsonAtomically(RunDescriptionToJson(d), dir / "run.json");
}

}  // namespace omnisteer::io
