#include "omnisteer/io/run_description.h"

#include <charconv>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <system_error>

#include "omnisteer/core/atomic_file.h"
#include "omnisteer/io/json_summary.h"
#include "omnisteer/io/number_text.h"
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

std::string ReferenceTableCsv(const ReferenceTable& table, NumberDigits digits) {
  static constexpr char kHeader[] = "x,y,s,beta,v,t,tx,ty,curvature,cx,cy,a,user_point\n";
  constexpr std::size_t kColumns = 12;  // numbers before the user-point flag
  std::string out(kHeader);
  const std::size_t row_room = kColumns * (kGeneral9MaxChars + 1) + 4;
  out.resize(out.size() + table.rows().size() * row_room);
  char* p = out.data() + (sizeof kHeader - 1);
  for (const ReferenceRow& r : table.rows()) {
    const double values[kColumns] = {r.x,  r.y,  r.s,         r.beta, r.v,  r.t,
                                     r.tx, r.ty, r.curvature, r.cx,   r.cy, r.a};
    for (const double v : values) {
      p = digits == NumberDigits::kNine ? FormatGeneral9(p, v)
                                        : std::to_chars(p, p + kGeneral9MaxChars, v).ptr;
      *p++ = ',';
    }
    *p++ = r.user_point ? '1' : '0';
    *p++ = '\n';
  }
  out.resize(static_cast<std::size_t>(p - out.data()));
  return out;
}

void WriteRunDescription(const RunDescription& d, const std::filesystem::path& dir) {
  if (d.reference != nullptr)
    WriteTextAtomically(ReferenceTableCsv(*d.reference, NumberDigits::kNine), dir / "reference.csv");
  WriteJsonAtomically(RunDescriptionToJson(d), dir / "run.json");
}

}  // namespace omnisteer::io
