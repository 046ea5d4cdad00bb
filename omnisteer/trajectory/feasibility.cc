#include "omnisteer/trajectory/feasibility.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "omnisteer/kinematics/forward_kinematics.h"
#include "omnisteer/kinematics/inverse_kinematics.h"
#include "omnisteer/trajectory/internal/load_plane.h"

namespace omnisteer {

namespace {

std::string Format(const char* format, auto... args) {
  char buf[1024];
  std::snprintf(buf, sizeof buf, format, args...);
  return buf;
}

std::string SegmentName(int i) {
  return "waypoint " + std::to_string(i) + " -> " + std::to_string(i + 1);
}

// worst finding of one check in one segment
struct Worst {
  bool set = false;
  double value = 0.0;
  double time = 0.0;
  int wheel = -1;
  double extra = 0.0;  // check-specific: speed, implied rate, …

  void Offer(double v, double t, int w = -1, double e = 0.0) {
    if (!set || v > value) *this = {true, v, t, w, e};
  }
};

// β̇ at a row [rad/s]: the difference to the next row of its segment (to the previous one at
// the segment's end). β is linear in time between user points with the given speeds, linear in
// arc length with a speed profile, and follows the path in car and robot mode (robot mode:
// β̇ = v·κ, so the body does not turn); the rows carry it in every case.
double BetaRate(const ReferenceTable& table, const ReferenceRow& row) {
  const std::vector<ReferenceRow>& rows = table.rows();
  const std::size_t k = static_cast<std::size_t>(&row - rows.data());
  // the goal row belongs to the last segment
  const int last = static_cast<int>(table.segments().size()) - 1;
  auto segment = [last](const ReferenceRow& r) { return std::clamp(r.segment, 0, last); };
  auto rate = [&rows](std::size_t i, std::size_t j) {
    const double dt = rows[j].t - rows[i].t;
    return dt > 0.0 ? (rows[j].beta - rows[i].beta) / dt : 0.0;
  };
  if (k + 1 < rows.size() && !rows[k + 1].padding && segment(rows[k + 1]) == segment(row)) {
    return rate(k, k + 1);
  }
  if (k > 0 && !rows[k - 1].padding && segment(rows[k - 1]) == segment(row)) {
    return rate(k - 1, k);
  }
  return 0.0;
}

const ReferenceSegment& SegmentOf(const ReferenceTable& table, const ReferenceRow& row) {
  const int n = static_cast<int>(table.segments().size());
  return table.segments()[static_cast<std::size_t>(std::clamp(row.segment, 0, n - 1))];
}

// body twist of a row: v_B = v·(cos β, sin β), ω = v·κ − β̇
Twist2 BodyTwist(const ReferenceTable& table, const ReferenceRow& row) {
  return {row.v * std::cos(row.beta), row.v * std::sin(row.beta),
          row.v * row.curvature - BetaRate(table, row)};
}

// d/dt of the body twist within a segment (β̈ = 0, dκ/dt = v·dκ/ds)
Twist2 BodyTwistRate(const ReferenceTable& table, const ReferenceRow& row) {
  const ReferenceSegment& seg = SegmentOf(table, row);
  const double beta_rate = BetaRate(table, row);
  const double dkappa_ds = (seg.piece.curvature_end - seg.piece.curvature_start) / seg.piece.length;
  const double a = row.a;
  return {a * std::cos(row.beta) - row.v * std::sin(row.beta) * beta_rate,
          a * std::sin(row.beta) + row.v * std::cos(row.beta) * beta_rate,
          a * row.curvature + row.v * row.v * dkappa_ds};
}

void CheckLateral(const ReferenceTable& table, const FeasibilityOptions& options,
                  FeasibilityReport& report) {
  const std::size_t n = table.segments().size();
  std::vector<Worst> worst(n);
  for (const ReferenceRow& row : table.rows()) {
    if (row.padding || row.segment < 0) continue;
    const std::size_t i = std::min(static_cast<std::size_t>(row.segment), n - 1);
    worst[i].Offer(row.v * row.v * std::abs(row.curvature), row.t, -1, row.v);
  }
  // segment ends: the goal row of each segment carries the next segment's curvature
  for (std::size_t i = 0; i < n; ++i) {
    const ReferenceSegment& seg = table.segments()[i];
    worst[i].Offer(seg.v_end * seg.v_end * std::abs(seg.piece.curvature_end),
                   seg.t_start + seg.duration, -1, seg.v_end);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Worst& w = worst[i];
    if (w.value > report.peak_lateral_acceleration || report.peak_lateral_waypoint < 0) {
      report.peak_lateral_acceleration = w.value;
      report.peak_lateral_waypoint = static_cast<int>(i);
    }
    if (w.value <= options.lateral_acceleration_limit) continue;
    Finding f;
    f.severity = Severity::kInfeasible;
    f.kind = FindingKind::kLateralAcceleration;
    f.waypoint = static_cast<int>(i);
    f.value = w.value;
    f.limit = options.lateral_acceleration_limit;
    f.time = w.time;
    const double radius = w.extra > 0.0 ? w.extra * w.extra / w.value : 0.0;
    f.message = Format(
        "%s: lateral acceleration v^2/R = %.3f m/s^2 (%.3f g) at t = %.3f s (v = %.3f m/s, "
        "R = %.3f m) exceeds the limit %.3f m/s^2 (%.3f g)",
        SegmentName(f.waypoint).c_str(), w.value, w.value / kGravity, w.time, w.extra, radius,
        f.limit, f.limit / kGravity);
    report.findings.push_back(f);
  }
}

void CheckKinematics(const ReferenceTable& table, const FeasibilityOptions& options,
                     FeasibilityReport& report) {
  const WheelLayout& layout = options.layout;
  const std::size_t wheels = layout.positions_B.size();
  const std::size_t segments = table.segments().size();
  const std::vector<ReferenceRow>& rows = table.rows();
  const std::size_t first = table.user_rows().front();
  const std::size_t last = table.user_rows().back();
  std::vector<double> previous(wheels, 0.0);
  std::vector<WheelCommand> commands(wheels);
  std::vector<double> rates(wheels, 0.0);
  std::vector<Worst> range(segments), rate(segments), jump(segments), icr(segments),
      flip(segments);
  std::vector<int> flips(segments, 0);
  auto index_of = [&](const ReferenceRow& row) {
    return std::min(static_cast<std::size_t>(std::max(row.segment, 0)), segments - 1);
  };

  // initial angles: those of the first row that moves, reached before the start
  bool started = false;
  for (std::size_t k = first; k <= last; ++k) {
    const ReferenceRow& row = rows[k];
    const Twist2 twist = BodyTwist(table, row);
    const InverseKinematicsStatus status = InverseKinematics(layout, twist, previous, commands);
    const std::size_t seg = index_of(row);
    if (!started) {
      if (status.held_wheels == static_cast<int>(wheels)) continue;
      started = true;
    } else {
      // a flip (the other setting, after a stop) is a re-orientation, not a steering rate
      double travel = 0.0;
      for (std::size_t w = 0; w < wheels; ++w) {
        const double t_w = std::abs(commands[w].travel);
        if (IsFlip(commands[w])) {
          flip[seg].Offer(t_w, row.t, static_cast<int>(w));
          ++flips[seg];
          ++report.wheel_flips;
        } else {
          travel = std::max(travel, t_w);
        }
      }
      const double dt_row = row.t - rows[k - 1].t;
      // at a user point the path may kink or its curvature jump: a warning, measured over at
      // least one time step
      if (row.user_point) {
        const double r = travel / std::max(dt_row, table.time_step());
        if (r > options.max_steering_rate) jump[seg].Offer(travel, row.t);
      } else {
        const double r = travel / dt_row;
        report.max_steering_rate = std::max(report.max_steering_rate, r);
        if (r > options.max_steering_rate) rate[seg].Offer(r, row.t);
      }
    }
    for (std::size_t w = 0; w < wheels; ++w) {
      report.max_abs_steer_angle =
          std::max(report.max_abs_steer_angle, std::abs(commands[w].steer_angle));
      if (commands[w].unreachable) range[seg].Offer(1.0, row.t, static_cast<int>(w));
      previous[w] = commands[w].steer_angle;
    }
    // the ICR and the steering rates it implies
    Vector2 icr_B;
    if (TwistIcr(twist, &icr_B)) {
      double nearest = 0.0;
      int nearest_wheel = -1;
      for (std::size_t w = 0; w < wheels; ++w) {
        const double d = (icr_B - layout.positions_B[w]).norm();
        if (nearest_wheel < 0 || d < nearest) {
          nearest = d;
          nearest_wheel = static_cast<int>(w);
        }
      }
      if (report.min_icr_distance < 0.0 || nearest < report.min_icr_distance) {
        report.min_icr_distance = nearest;
      }
      if (nearest < options.min_icr_distance) {
        const int held = SteeringRates(layout, twist, BodyTwistRate(table, row), rates);
        double peak = 0.0;
        for (double r : rates) peak = std::max(peak, std::abs(r));
        if (held > 0) peak = HUGE_VAL;
        // the worst is the closest approach: offer −distance
        Worst& w = icr[seg];
        if (!w.set || -nearest > w.value) w = {true, -nearest, row.t, nearest_wheel, peak};
      }
    }
  }

  for (std::size_t i = 0; i < segments; ++i) {
    const int wp = static_cast<int>(i);
    if (range[i].set) {
      Finding f{Severity::kInfeasible,
                FindingKind::kSteeringRange,
                wp,
                1.0,
                0.0,
                range[i].time,
                range[i].wheel,
                ""};
      f.message = Format(
          "%s: wheel %s cannot reach its heading within the steering range [%.1f, %.1f] deg "
          "(first at t = %.3f s)",
          SegmentName(wp).c_str(),
          layout.names.size() > static_cast<std::size_t>(f.wheel)
              ? layout.names[static_cast<std::size_t>(f.wheel)].c_str()
              : std::to_string(f.wheel).c_str(),
          RadToDeg(layout.min_steer_angle), RadToDeg(layout.max_steer_angle), f.time);
      report.findings.push_back(f);
    }
    if (rate[i].set) {
      Finding f{Severity::kInfeasible,
                FindingKind::kSteeringRate,
                wp,
                rate[i].value,
                options.max_steering_rate,
                rate[i].time,
                -1,
                ""};
      f.message = Format("%s: steering rate %.3f rad/s at t = %.3f s exceeds the limit %.3f rad/s",
                         SegmentName(wp).c_str(), f.value, f.time, f.limit);
      report.findings.push_back(f);
    }
    if (flip[i].set) {
      Finding f{Severity::kWarning,
                FindingKind::kWheelFlip,
                wp,
                flip[i].value,
                0.5 * kPi,
                flip[i].time,
                flip[i].wheel,
                ""};
      const std::string name = layout.names.size() > static_cast<std::size_t>(f.wheel)
                                   ? layout.names[static_cast<std::size_t>(f.wheel)]
                                   : std::to_string(f.wheel);
      f.message = Format(
          "%s: %d wheel flip(s) at the steering stops, e.g. wheel %s at t = %.3f s: the heading "
          "runs into a stop and the wheel turns by %.1f deg to drive the other way (a "
          "re-orientation, not counted as a steering rate)",
          SegmentName(wp).c_str(), flips[i], name.c_str(), f.time, RadToDeg(f.value));
      report.findings.push_back(f);
    }
    if (jump[i].set) {
      Finding f{Severity::kWarning,
                FindingKind::kSteeringJump,
                wp,
                jump[i].value,
                options.max_steering_rate * table.time_step(),
                jump[i].time,
                -1,
                ""};
      f.message = Format(
          "waypoint %d: the path kinks or its curvature jumps here; the wheels re-steer by "
          "%.1f deg at once (t = %.3f s), more than the %.3f rad/s limit allows in one step",
          wp, RadToDeg(f.value), f.time, options.max_steering_rate);
      report.findings.push_back(f);
    }
    if (icr[i].set) {
      const double distance = -icr[i].value;
      Finding f{Severity::kWarning,
                FindingKind::kIcrNearWheel,
                wp,
                distance,
                options.min_icr_distance,
                icr[i].time,
                icr[i].wheel,
                ""};
      const std::string name = layout.names.size() > static_cast<std::size_t>(f.wheel)
                                   ? layout.names[static_cast<std::size_t>(f.wheel)]
                                   : std::to_string(f.wheel);
      f.message = Format(
          "%s: the instantaneous centre of rotation comes within %.4f m of wheel %s at t = %.3f s "
          "(warning below %.3f m); implied steering rate up to %.3g rad/s (eq. 2.36)",
          SegmentName(wp).c_str(), distance, name.c_str(), f.time, f.limit, icr[i].extra);
      report.findings.push_back(f);
    }
  }
}

void CheckBodyYaw(const ReferenceTable& table, FeasibilityReport& report) {
  const std::vector<ReferenceSegment>& seg = table.segments();
  for (std::size_t i = 1; i < seg.size(); ++i) {
    const double psi_in = EndOf(seg[i - 1].piece).heading;
    const double psi_out = seg[i].piece.start_heading;
    const double jump = AngleDifference(psi_out - seg[i].beta_start, psi_in - seg[i - 1].beta_end);
    if (std::abs(jump) <= 1e-6) continue;
    Finding f{Severity::kWarning,
              FindingKind::kBodyYawJump,
              static_cast<int>(i),
              std::abs(jump),
              0.0,
              seg[i].t_start,
              -1,
              ""};
    f.message = Format(
        "waypoint %zu: the path kinks by %.2f deg while beta is continuous, so the body yaw jumps "
        "by %.2f deg (give the next segment shape: line to keep the body yaw, or smooth the path)",
        i, RadToDeg(AngleDifference(psi_out, psi_in)), RadToDeg(jump));
    report.findings.push_back(f);
  }
}


// --- the vehicle checks ----------------------------------------------------------------------

// one wheel of one row
struct WheelLoad {
  double fz = 0.0;      // load [N]
  double f_long = 0.0;  // its share of the body force along its rolling direction [N]
  double f_lat = 0.0;   // … across it [N]
  double rate = 0.0;    // |v_i|/Re [rad/s]
  double mu = 0.0;      // road friction at its contact point
  double use = 0.0;     // share of its friction ellipse used
};

// what the vehicle checks see of one row
struct VehicleRow {
  double v = 0.0;             // speed along the path [m/s]
  double a = 0.0;             // acceleration along the path [m/s²]
  Vector2 a_B{0.0, 0.0};      // CoG acceleration in B [m/s²]
  double resistance = 0.0;    // rolling resistance + drag along the path [N]
  double tractive = 0.0;      // force the wheels must drive (> 0) or brake (< 0) [N]
  double drive_limit = 0.0;   // the motors' Σ drive force at the wheel rates [N]
  double brake_limit = 0.0;   // the brakes' and regenerating motors' Σ braking force [N]
  double mean_motor = 0.0;    // mean motor-side torque limit over the wheels [N m]
  int fastest = 0;            // wheel with the highest rate
  int lightest = 0;           // wheel with the lowest load
  int most_used = -1;         // wheel using the most of its ellipse (−1: a wheel lifts)
  std::vector<WheelLoad> wheels;
};

// per-vehicle constants of the checks
struct VehicleContext {
  const VehicleLimits* vehicle = nullptr;
  const WheelLayout* layout = nullptr;
  internal::LoadPlane statics;  // the loads' plane (internal/load_plane.h)
  std::vector<double> static_load;                                // Fz_i at rest [N]
  double effective_mass = 0.0;  // m + ΣJ/Re² [kg]
  double rolling_force = 0.0;   // Σ arm·Fz_i/Re = arm·m·g/Re [N]
};

// the rigid-plane statics of the plant (internal/load_plane.h)
Eigen::Vector3d LoadPlane(const VehicleContext& c, const Vector2& force_B) {
  const VehicleLimits& veh = *c.vehicle;
  return c.statics.Coefficients(veh.mass * veh.gravity, veh.cog_height, force_B);
}

VehicleContext MakeVehicleContext(const VehicleLimits& vehicle, const WheelLayout& layout) {
  VehicleContext c;
  c.vehicle = &vehicle;
  c.layout = &layout;
  c.statics = internal::LoadPlane(layout.positions_B);
  const Eigen::Vector3d plane = LoadPlane(c, Vector2(0.0, 0.0));
  for (const Vector2& p : layout.positions_B) {
    c.static_load.push_back(plane(0) + plane(1) * p.x() + plane(2) * p.y());
  }
  const double r = vehicle.wheel_radius;
  c.effective_mass = vehicle.mass + vehicle.spin_inertia / (r * r);
  c.rolling_force = vehicle.rolling_resistance_arm * vehicle.mass * vehicle.gravity / r;
  return c;
}

void EvaluateVehicleRow(const VehicleContext& c, const ReferenceTable& table,
                        const ReferenceRow& row, VehicleRow* out) {
  const VehicleLimits& veh = *c.vehicle;
  const WheelLayout& layout = *c.layout;
  const std::size_t n = layout.positions_B.size();
  const double r = veh.wheel_radius;
  out->wheels.resize(n);
  out->v = row.v;
  out->a = row.a;
  // a along the path, v²κ across it; the path tangent is at β from body x
  const double cb = std::cos(row.beta);
  const double sb = std::sin(row.beta);
  const double a_n = row.v * row.v * row.curvature;
  out->a_B = Vector2(row.a * cb - a_n * sb, row.a * sb + a_n * cb);
  const double drag = 0.5 * veh.air_density * veh.air_drag_area * row.v * row.v;
  out->resistance = c.rolling_force + drag;
  out->tractive = c.effective_mass * row.a + out->resistance;
  // the tyres carry the body's inertia force and the drag (the rolling resistance is a moment)
  const Vector2 force_B = veh.mass * out->a_B + drag * Vector2(cb, sb);
  const Eigen::Vector3d plane = LoadPlane(c, force_B);
  const double weight = veh.mass * veh.gravity;
  const Twist2 twist = BodyTwist(table, row);
  const double yaw = std::atan2(row.ty, row.tx) - row.beta;
  const double cy = std::cos(yaw);
  const double sy = std::sin(yaw);
  const double motor_gain = veh.gear_ratio * veh.gear_efficiency / r;
  const double regen_gain = veh.regenerative ? veh.gear_ratio / veh.gear_efficiency / r : 0.0;
  out->drive_limit = 0.0;
  out->brake_limit = 0.0;
  out->mean_motor = 0.0;
  out->fastest = 0;
  out->lightest = 0;
  out->most_used = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vector2& p = layout.positions_B[i];
    WheelLoad& w = out->wheels[i];
    w.fz = plane(0) + plane(1) * p.x() + plane(2) * p.y();
    // the wheel centre's velocity in B: v_B + ω × r_i
    const Vector2 v_i(twist.vx - twist.omega * p.y(), twist.vy + twist.omega * p.x());
    const double speed = v_i.norm();
    w.rate = speed / r;
    const double torque = MotorTorqueAt(veh, w.rate);
    out->mean_motor += torque / static_cast<double>(n);
    out->drive_limit += torque * motor_gain;
    out->brake_limit += veh.brake_torque / r + torque * regen_gain;
    // the share of the body force in proportion to the load, in the wheel's rolling direction
    // (at a standstill: along the force, the wheel steers into it)
    const Vector2 share = w.fz > 0.0 ? Vector2(force_B * (w.fz / weight)) : Vector2(0.0, 0.0);
    Vector2 e(1.0, 0.0);
    if (speed > 1e-9) {
      e = v_i / speed;
    } else if (share.norm() > 0.0) {
      e = share / share.norm();
    }
    w.f_long = share.dot(e);
    w.f_lat = e.x() * share.y() - e.y() * share.x();
    w.mu = veh.road_mu_at ? veh.road_mu_at(row.x + cy * p.x() - sy * p.y(),
                                           row.y + sy * p.x() + cy * p.y())
                          : veh.road_mu;
    const double demand =
        std::hypot(w.f_long / veh.tyre_friction_x, w.f_lat / veh.tyre_friction_y);
    const double capacity = w.mu * w.fz;
    w.use = demand == 0.0 ? 0.0 : (capacity > 0.0 ? demand / capacity : HUGE_VAL);
    const WheelLoad& fastest = out->wheels[static_cast<std::size_t>(out->fastest)];
    if (w.rate > fastest.rate) out->fastest = static_cast<int>(i);
    if (w.fz < out->wheels[static_cast<std::size_t>(out->lightest)].fz) {
      out->lightest = static_cast<int>(i);
    }
    if (w.use > out->wheels[static_cast<std::size_t>(out->most_used)].use) {
      out->most_used = static_cast<int>(i);
    }
  }
  if (out->wheels[static_cast<std::size_t>(out->lightest)].fz <= 0.0) out->most_used = -1;
}

// the statics Σ (1, x, y)ᵀ(1, x, y) are regular: three wheels not on one line
bool WheelsCarryTheBody(const WheelLayout& layout) {
  const std::vector<Vector2>& p = layout.positions_B;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      for (std::size_t k = j + 1; k < p.size(); ++k) {
        const Vector2 a = p[j] - p[i];
        const Vector2 b = p[k] - p[i];
        if (std::abs(a.x() * b.y() - a.y() * b.x()) > 1e-6) return true;  // area [m²]
      }
    }
  }
  return false;
}

std::string WheelName(const WheelLayout& layout, int wheel) {
  return layout.names.size() > static_cast<std::size_t>(wheel)
             ? layout.names[static_cast<std::size_t>(wheel)]
             : std::to_string(wheel);
}

// "waypoint 0 -> 1 (s = 1.800 m, t = 0.400 s)"
std::string RowName(const ReferenceRow& row, int segment) {
  return Format("%s (s = %.3f m, t = %.3f s)", SegmentName(segment).c_str(), row.s, row.t);
}

void CheckVehicle(const ReferenceTable& table, const FeasibilityOptions& options,
                  FeasibilityReport& report) {
  const VehicleLimits& veh = options.vehicle;
  const WheelLayout& layout = options.layout;
  const VehicleContext context = MakeVehicleContext(veh, layout);
  const std::size_t segments = table.segments().size();
  const std::vector<ReferenceRow>& rows = table.rows();
  // the worst row of each check in each segment, as a row index and its ranking value
  struct WorstRow {
    bool set = false;
    double rank = 0.0;
    std::size_t row = 0;
    void Offer(double value, std::size_t k) {
      if (!set || value > rank) *this = {true, value, k};
    }
  };
  std::vector<WorstRow> top(segments), wheel_top(segments), drive(segments), brake(segments),
      lift(segments), friction(segments);
  VehicleRow v;
  bool first = true;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const ReferenceRow& row = rows[k];
    if (row.padding || row.segment < 0) continue;
    const std::size_t seg = std::min(static_cast<std::size_t>(row.segment), segments - 1);
    EvaluateVehicleRow(context, table, row, &v);
    const WheelLoad& fastest = v.wheels[static_cast<std::size_t>(v.fastest)];
    const WheelLoad& lightest = v.wheels[static_cast<std::size_t>(v.lightest)];
    report.peak_wheel_speed = std::max(report.peak_wheel_speed, fastest.rate);
    report.min_wheel_load = first ? lightest.fz : std::min(report.min_wheel_load, lightest.fz);
    first = false;
    const double body_rate = std::abs(v.v) / veh.wheel_radius;
    if (body_rate > veh.max_wheel_speed) {
      top[seg].Offer(body_rate, k);
    } else if (fastest.rate > veh.max_wheel_speed) {
      wheel_top[seg].Offer(fastest.rate, k);
    }
    if (body_rate <= veh.max_wheel_speed && v.tractive > 0.0) {
      // above the top speed the motors give nothing: the top-speed finding says it
      const double use = v.drive_limit > 0.0 ? v.tractive / v.drive_limit : HUGE_VAL;
      report.peak_drive_use = std::max(report.peak_drive_use, use);
      if (use > 1.0) drive[seg].Offer(use, k);
    }
    if (v.tractive < 0.0) {
      const double use = v.brake_limit > 0.0 ? -v.tractive / v.brake_limit : HUGE_VAL;
      report.peak_brake_use = std::max(report.peak_brake_use, use);
      if (use > 1.0) brake[seg].Offer(use, k);
    }
    if (v.most_used < 0) {
      lift[seg].Offer(-lightest.fz, k);
      continue;
    }
    const double use = v.wheels[static_cast<std::size_t>(v.most_used)].use;
    report.peak_friction_use = std::max(report.peak_friction_use, use);
    if (use > 1.0) friction[seg].Offer(use, k);
  }
  report.vehicle_checked = !first;

  const double r = veh.wheel_radius;
  const int n = static_cast<int>(layout.positions_B.size());
  for (std::size_t i = 0; i < segments; ++i) {
    const int wp = static_cast<int>(i);
    auto add = [&](FindingKind kind, const WorstRow& w, double value, double limit, int wheel,
                   std::string message) {
      Finding f{Severity::kInfeasible, kind, wp, value, limit, rows[w.row].t, wheel,
                std::move(message), rows[w.row].s};
      report.findings.push_back(std::move(f));
    };
    if (top[i].set) {
      const ReferenceRow& row = rows[top[i].row];
      add(FindingKind::kTopSpeed, top[i], top[i].rank, veh.max_wheel_speed, -1,
          Format("%s: speed %.3f m/s needs a wheel speed of %.2f rad/s; the motors reach at most "
                 "%.3f m/s (wheel speed limit %.2f rad/s x %.4f m)",
                 RowName(row, wp).c_str(), row.v, top[i].rank, veh.max_wheel_speed * r,
                 veh.max_wheel_speed, r));
    }
    if (wheel_top[i].set) {
      const ReferenceRow& row = rows[wheel_top[i].row];
      EvaluateVehicleRow(context, table, row, &v);
      const WheelLoad& w = v.wheels[static_cast<std::size_t>(v.fastest)];
      add(FindingKind::kWheelTopSpeed, wheel_top[i], w.rate, veh.max_wheel_speed, v.fastest,
          Format("%s: at %.3f m/s wheel %s rolls at %.3f m/s (%.2f rad/s), beyond the motors' "
                 "top wheel speed %.2f rad/s: its motor gives no torque there, the others drive",
                 RowName(row, wp).c_str(), row.v, WheelName(layout, v.fastest).c_str(),
                 w.rate * r, w.rate, veh.max_wheel_speed));
      report.findings.back().severity = Severity::kWarning;
    }
    if (drive[i].set) {
      const ReferenceRow& row = rows[drive[i].row];
      EvaluateVehicleRow(context, table, row, &v);
      add(FindingKind::kDriveForce, drive[i], v.tractive, v.drive_limit, -1,
          Format("%s: longitudinal acceleration %.3f m/s^2 at %.3f m/s needs %.4g N of drive "
                 "force (%.1f kg with the wheels' spin inertia x %.3f m/s^2 + %.1f N rolling "
                 "and air resistance); the motors give at most %.4g N at %.3f m/s (%d x %.2f N m "
                 "x gear %.2f x efficiency %.2f / %.4f m)",
                 RowName(row, wp).c_str(), row.a, row.v, v.tractive, context.effective_mass,
                 row.a, v.resistance, v.drive_limit, row.v, n, v.mean_motor, veh.gear_ratio,
                 veh.gear_efficiency, r));
    }
    if (brake[i].set) {
      const ReferenceRow& row = rows[brake[i].row];
      EvaluateVehicleRow(context, table, row, &v);
      const std::string parts =
          veh.regenerative
              ? Format("%d x (%.1f N m brake + %.2f N m x gear %.2f / efficiency %.2f "
                       "regenerating) / %.4f m",
                       n, veh.brake_torque, v.mean_motor, veh.gear_ratio, veh.gear_efficiency, r)
              : Format("%d x %.1f N m brake / %.4f m; the motors do not regenerate", n,
                       veh.brake_torque, r);
      add(FindingKind::kBrakeForce, brake[i], -v.tractive, v.brake_limit, -1,
          Format("%s: deceleration %.3f m/s^2 at %.3f m/s needs %.4g N of braking force "
                 "(%.1f kg with the wheels' spin inertia x %.3f m/s^2 - %.1f N rolling and air "
                 "resistance); the brakes and motors give at most %.4g N (%s)",
                 RowName(row, wp).c_str(), -row.a, row.v, -v.tractive, context.effective_mass,
                 -row.a, v.resistance, v.brake_limit, parts.c_str()));
    }
    if (lift[i].set) {
      const ReferenceRow& row = rows[lift[i].row];
      EvaluateVehicleRow(context, table, row, &v);
      const WheelLoad& w = v.wheels[static_cast<std::size_t>(v.lightest)];
      add(FindingKind::kWheelLift, lift[i], w.fz, 0.0, v.lightest,
          Format("%s: wheel %s lifts off: its load would be %.4g N (%.1f N at rest) under the "
                 "load transfer of %.3f m/s^2 along and %.3f m/s^2 across the body at a CoG "
                 "height of %.4f m",
                 RowName(row, wp).c_str(), WheelName(layout, v.lightest).c_str(), w.fz,
                 context.static_load[static_cast<std::size_t>(v.lightest)], v.a_B.x(),
                 v.a_B.y(), veh.cog_height));
    }
    if (friction[i].set) {
      const ReferenceRow& row = rows[friction[i].row];
      EvaluateVehicleRow(context, table, row, &v);
      const WheelLoad& w = v.wheels[static_cast<std::size_t>(v.most_used)];
      add(FindingKind::kFriction, friction[i], w.use, 1.0, v.most_used,
          Format("%s: wheel %s needs %.1f N of tyre force (%.1f N along, %.1f N across its "
                 "rolling direction) at a load of %.1f N: %.0f %% of its friction (road mu "
                 "%.3f x tyre %.3f along / %.3f across); body acceleration %.3f m/s^2 along and "
                 "%.3f m/s^2 across the path at %.3f m/s",
                 RowName(row, wp).c_str(), WheelName(layout, v.most_used).c_str(),
                 std::hypot(w.f_long, w.f_lat), w.f_long, w.f_lat, w.fz, 100.0 * w.use, w.mu,
                 veh.tyre_friction_x, veh.tyre_friction_y, row.a,
                 row.v * row.v * row.curvature, row.v));
    }
  }
}

}  // namespace

double MotorTorqueAt(const VehicleLimits& vehicle, double wheel_rate) noexcept {
  const double w = std::abs(wheel_rate);
  // beyond the top speed (and NaN) no torque; constant power above the base speed
  if (!(w <= vehicle.max_wheel_speed)) return 0.0;
  if (w <= vehicle.base_wheel_speed) return vehicle.motor_peak_torque;
  return vehicle.motor_peak_torque * vehicle.base_wheel_speed / w;
}

std::vector<std::string> ValidateVehicleLimits(const VehicleLimits& vehicle) {
  std::vector<std::string> problems;
  auto expect = [&problems](bool ok, const char* key, double found, const char* expected) {
    if (!ok) problems.push_back(Format("vehicle.%s: found %g, expected %s", key, found, expected));
  };
  auto finite = [](double x) { return std::isfinite(x); };
  const VehicleLimits& v = vehicle;
  expect(finite(v.mass) && v.mass > 0.0, "mass", v.mass, "> 0 [kg]");
  expect(finite(v.cog_height) && v.cog_height >= 0.0, "cog_height", v.cog_height, ">= 0 [m]");
  expect(finite(v.gravity) && v.gravity > 0.0, "gravity", v.gravity, "> 0 [m/s^2]");
  expect(finite(v.wheel_radius) && v.wheel_radius > 0.0, "wheel_radius", v.wheel_radius,
         "> 0 [m]");
  expect(finite(v.spin_inertia) && v.spin_inertia >= 0.0, "spin_inertia", v.spin_inertia,
         ">= 0 [kg m^2]");
  expect(finite(v.motor_peak_torque) && v.motor_peak_torque >= 0.0, "motor_peak_torque",
         v.motor_peak_torque, ">= 0 [N m]");
  expect(finite(v.gear_ratio) && v.gear_ratio > 0.0, "gear_ratio", v.gear_ratio, "> 0");
  expect(finite(v.gear_efficiency) && v.gear_efficiency > 0.0 && v.gear_efficiency <= 1.0,
         "gear_efficiency", v.gear_efficiency, "in (0, 1]");
  expect(finite(v.base_wheel_speed) && v.base_wheel_speed > 0.0, "base_wheel_speed",
         v.base_wheel_speed, "> 0 [rad/s]");
  expect(finite(v.max_wheel_speed) && v.max_wheel_speed >= v.base_wheel_speed, "max_wheel_speed",
         v.max_wheel_speed, ">= base_wheel_speed [rad/s]");
  expect(finite(v.brake_torque) && v.brake_torque >= 0.0, "brake_torque", v.brake_torque,
         ">= 0 [N m]");
  expect(finite(v.rolling_resistance_arm) && v.rolling_resistance_arm >= 0.0,
         "rolling_resistance_arm", v.rolling_resistance_arm, ">= 0 [m]");
  expect(finite(v.air_drag_area) && v.air_drag_area >= 0.0, "air_drag_area", v.air_drag_area,
         ">= 0 [m^2]");
  expect(finite(v.air_density) && v.air_density >= 0.0, "air_density", v.air_density,
         ">= 0 [kg/m^3]");
  expect(finite(v.tyre_friction_x) && v.tyre_friction_x > 0.0, "tyre_friction_x",
         v.tyre_friction_x, "> 0");
  expect(finite(v.tyre_friction_y) && v.tyre_friction_y > 0.0, "tyre_friction_y",
         v.tyre_friction_y, "> 0");
  expect(finite(v.road_mu) && v.road_mu >= 0.0, "road_mu", v.road_mu, ">= 0");
  return problems;
}

bool FeasibilityReport::feasible() const {
  return std::none_of(findings.begin(), findings.end(),
                      [](const Finding& f) { return f.severity == Severity::kInfeasible; });
}

std::string FeasibilityReport::ToString() const {
  std::string out;
  for (const Finding& f : findings) {
    out += f.severity == Severity::kInfeasible ? "infeasible: " : "warning: ";
    out += f.message;
    out += '\n';
  }
  out += Format(
      "peaks: lateral acceleration %.3f m/s^2 (%.3f g, %s), steering angle %.1f deg, "
      "steering rate %.3f rad/s, ICR to nearest wheel %s\n",
      peak_lateral_acceleration, peak_lateral_acceleration / kGravity,
      peak_lateral_waypoint >= 0 ? SegmentName(peak_lateral_waypoint).c_str() : "-",
      RadToDeg(max_abs_steer_angle), max_steering_rate,
      min_icr_distance < 0.0 ? "- (no rotation)" : Format("%.3f m", min_icr_distance).c_str());
  if (vehicle_checked) {
    out += Format(
        "vehicle: wheel speed up to %.2f rad/s, drive force up to %.0f %% of the motors', "
        "braking up to %.0f %% of the brakes' and motors', friction up to %.0f %%, lowest wheel "
        "load %.1f N\n",
        peak_wheel_speed, 100.0 * peak_drive_use, 100.0 * peak_brake_use,
        100.0 * peak_friction_use, min_wheel_load);
  }
  out += feasible() ? "verdict: feasible\n" : "verdict: infeasible (a limit is exceeded)\n";
  return out;
}

FeasibilityReport CheckFeasibility(const ReferenceTable& table, const FeasibilityOptions& options) {
  FeasibilityReport report;
  if (table.segments().empty()) return report;
  std::vector<Problem> list;
  if (options.check_kinematics || options.check_vehicle) {
    for (const std::string& p : ValidateLayout(options.layout)) {
      list.push_back(Problem{"", 0, 0, "layout", p});
    }
  }
  if (options.check_vehicle) {
    for (const std::string& p : ValidateVehicleLimits(options.vehicle)) {
      list.push_back(Problem{"", 0, 0, "vehicle", p});
    }
    if (list.empty() && !WheelsCarryTheBody(options.layout)) {
      list.push_back(Problem{"", 0, 0, "layout",
                             "positions: found every wheel on one line, expected 3 or more "
                             "wheels around the CoG to carry the body"});
    }
  }
  if (!list.empty()) throw InputError(std::move(list));
  CheckLateral(table, options, report);
  CheckBodyYaw(table, report);
  if (options.check_kinematics) CheckKinematics(table, options, report);
  if (options.check_vehicle) CheckVehicle(table, options, report);
  // order by segment, then by severity
  std::stable_sort(report.findings.begin(), report.findings.end(),
                   [](const Finding& a, const Finding& b) { return a.waypoint < b.waypoint; });
  return report;
}

}  // namespace omnisteer
