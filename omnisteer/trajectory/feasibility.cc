#include "omnisteer/trajectory/feasibility.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "omnisteer/kinematics/forward_kinematics.h"
#include "omnisteer/kinematics/inverse_kinematics.h"

namespace omnisteer {

namespace {

std::string Format(const char* format, auto... args) {
  char buf[512];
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

// β̇ of the segment holding a row [rad/s]
double BetaRate(const ReferenceSegment& seg) {
  return (seg.beta_end - seg.beta_start) / seg.duration;
}

const ReferenceSegment& SegmentOf(const ReferenceTable& table, const ReferenceRow& row) {
  const int n = static_cast<int>(table.segments().size());
  return table.segments()[static_cast<std::size_t>(std::clamp(row.segment, 0, n - 1))];
}

// body twist of a row: v_B = v·(cos β, sin β), ω = v·κ − β̇
Twist2 BodyTwist(const ReferenceTable& table, const ReferenceRow& row) {
  const ReferenceSegment& seg = SegmentOf(table, row);
  return {row.v * std::cos(row.beta), row.v * std::sin(row.beta),
          row.v * row.curvature - BetaRate(seg)};
}

// d/dt of the body twist within a segment (β̈ = 0, dκ/dt = v·dκ/ds)
Twist2 BodyTwistRate(const ReferenceTable& table, const ReferenceRow& row) {
  const ReferenceSegment& seg = SegmentOf(table, row);
  const double beta_rate = BetaRate(seg);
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

}  // namespace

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
  out += feasible() ? "verdict: feasible\n" : "verdict: infeasible (a limit is exceeded)\n";
  return out;
}

FeasibilityReport CheckFeasibility(const ReferenceTable& table, const FeasibilityOptions& options) {
  FeasibilityReport report;
  if (table.segments().empty()) return report;
  if (options.check_kinematics) {
    const std::vector<std::string> problems = ValidateLayout(options.layout);
    if (!problems.empty()) {
      std::vector<Problem> list;
      for (const std::string& p : problems) list.push_back(Problem{"", 0, 0, "layout", p});
      throw InputError(std::move(list));
    }
  }
  CheckLateral(table, options, report);
  CheckBodyYaw(table, report);
  if (options.check_kinematics) CheckKinematics(table, options, report);
  // order by segment, then by severity
  std::stable_sort(report.findings.begin(), report.findings.end(),
                   [](const Finding& a, const Finding& b) { return a.waypoint < b.waypoint; });
  return report;
}

}  // namespace omnisteer
