#include "omnisteer/trajectory/speed_profile.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/kinematics/inverse_kinematics.h"
#include "omnisteer/trajectory/internal/load_plane.h"
#include "omnisteer/trajectory/reference_builder.h"

namespace omnisteer {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// the path, the body and the wheels on one side of a grid point (the end of the interval before
// it, or the start of the interval after it: they differ at a user point where the path kinks)
struct Side {
  double kappa = 0.0;                  // κ [1/m]
  double beta = 0.0;                   // β [rad]
  Twist2 u{1.0, 0.0, 0.0};             // body twist per unit path speed
  std::vector<Vector2> rolling;        // each wheel's rolling direction in B (unit)
  std::vector<double> speed_factor;    // |u_i|: the wheel centre's speed per unit path speed
  std::vector<double> mu;              // road friction at each wheel's contact point
};

struct GridPoint {
  double s = 0.0;   // arc length from the start [m]
  int segment = 0;  // segment of the interval after it (the goal: the last)
  bool user_point = false;
  Side before;      // the end of the interval before (the start point: = after)
  Side after;       // the start of the interval after (the goal: = before)
};

// an acceleration range and what bounds it
struct Range {
  double lo = -kInfinity;
  double hi = kInfinity;
  SpeedLimit lo_limit = SpeedLimit::kBrake;
  SpeedLimit hi_limit = SpeedLimit::kMotor;
  [[nodiscard]] bool empty() const { return !(lo <= hi); }
  void Below(double a, SpeedLimit why) {
    if (a < hi) {
      hi = a;
      hi_limit = why;
    }
  }
  void Above(double a, SpeedLimit why) {
    if (a > lo) {
      lo = a;
      lo_limit = why;
    }
  }
};

std::string Message(const char* format, auto... args) {
  char buf[512];
  std::snprintf(buf, sizeof buf, format, args...);
  return buf;
}

// the constants of the force limits
class Dynamics {
 public:
  Dynamics(const SpeedProfileOptions& options)
      : vehicle_(options.limits.vehicle),
        positions_(options.limits.layout.positions_B),
        plane_(positions_),
        reserve_(options.reserve) {
    const double r = vehicle_.wheel_radius;
    weight_ = vehicle_.mass * vehicle_.gravity;
    effective_mass_ = vehicle_.mass + vehicle_.spin_inertia / (r * r);
    rolling_force_ = vehicle_.rolling_resistance_arm * weight_ / r;
    motor_gain_ = vehicle_.gear_ratio * vehicle_.gear_efficiency / r;
    regen_gain_ = vehicle_.regenerative ? vehicle_.gear_ratio / vehicle_.gear_efficiency / r : 0.0;
    min_load_ = reserve_ * weight_ / static_cast<double>(positions_.size());
  }

  // the accelerations along the path the limits allow at speed v on `side`
  [[nodiscard]] Range At(const Side& side, double v) const {
    Range range;
    const double r = vehicle_.wheel_radius;
    const double use = 1.0 - reserve_;
    const double drag = 0.5 * vehicle_.air_density * vehicle_.air_drag_area * v * v;
    const double resistance = rolling_force_ + drag;
    // the motors and the brakes at each wheel's rate
    double drive = 0.0;
    double brake = 0.0;
    for (double f : side.speed_factor) {
      const double torque = MotorTorqueAt(vehicle_, v * f / r);
      drive += torque * motor_gain_;
      brake += vehicle_.brake_torque / r + torque * regen_gain_;
    }
    range.Below((use * drive - resistance) / effective_mass_, SpeedLimit::kMotor);
    range.Above((-use * brake - resistance) / effective_mass_, SpeedLimit::kBrake);
    // the body force F_B = P + a·Q in B
    const Vector2 t(std::cos(side.beta), std::sin(side.beta));
    const Vector2 n(-t.y(), t.x());
    const Vector2 p = vehicle_.mass * v * v * side.kappa * n + drag * t;
    const Vector2 q = vehicle_.mass * t;
    // the wheel loads, affine in a
    const Eigen::Vector3d c0 = plane_.Coefficients(weight_, vehicle_.cog_height, p);
    const Eigen::Vector3d c1 = plane_.Coefficients(weight_, vehicle_.cog_height, p + q);
    for (std::size_t i = 0; i < positions_.size(); ++i) {
      const double z0 = internal::LoadPlane::LoadAt(c0, positions_[i]);
      const double slope = internal::LoadPlane::LoadAt(c1, positions_[i]) - z0;
      const double margin = z0 - min_load_;
      if (slope > 0.0) {
        range.Above(-margin / slope, SpeedLimit::kWheelLoad);
      } else if (slope < 0.0) {
        range.Below(-margin / slope, SpeedLimit::kWheelLoad);
      } else if (margin < 0.0) {
        range.Below(-kInfinity, SpeedLimit::kWheelLoad);
      }
      // the friction ellipse: ‖g(P) + a·g(Q)‖ ≤ (1 − reserve)·μ·m·g, g(F) = (F·e/μx, e×F/μy)
      const Vector2& e = side.rolling[i];
      auto g = [&](const Vector2& f) {
        return Vector2(f.dot(e) / vehicle_.tyre_friction_x,
                       (e.x() * f.y() - e.y() * f.x()) / vehicle_.tyre_friction_y);
      };
      const Vector2 gp = g(p);
      const Vector2 gq = g(q);
      const double radius = use * side.mu[i] * weight_;
      const double qq = gq.squaredNorm();
      const double pq = gp.dot(gq);
      const double disc = pq * pq - qq * (gp.squaredNorm() - radius * radius);
      if (disc < 0.0) {
        range.Below(-kInfinity, SpeedLimit::kFriction);
        continue;
      }
      const double root = std::sqrt(disc);
      range.Below((-pq + root) / qq, SpeedLimit::kFriction);
      range.Above((-pq - root) / qq, SpeedLimit::kFriction);
    }
    return range;
  }

 private:
  const VehicleLimits& vehicle_;
  const std::vector<Vector2>& positions_;
  internal::LoadPlane plane_;
  double reserve_ = 0.0;
  double weight_ = 0.0;
  double effective_mass_ = 0.0;
  double rolling_force_ = 0.0;
  double motor_gain_ = 0.0;
  double regen_gain_ = 0.0;
  double min_load_ = 0.0;
};

// the body and wheel directions of a side with κ, β and dβ/ds set
void CompleteSide(const WheelLayout& layout, double dbeta_ds, Side* side) {
  side->u = Twist2{std::cos(side->beta), std::sin(side->beta), side->kappa - dbeta_ds};
  const std::size_t n = layout.positions_B.size();
  side->rolling.resize(n);
  side->speed_factor.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vector2& r = layout.positions_B[i];
    const Vector2 w(side->u.vx - side->u.omega * r.y(), side->u.vy + side->u.omega * r.x());
    const double norm = w.norm();
    side->speed_factor[i] = norm;
    // a wheel on the instantaneous centre does not roll: take the path direction
    side->rolling[i] =
        norm > 1e-9 ? Vector2(w / norm) : Vector2(std::cos(side->beta), std::sin(side->beta));
  }
}

double RoadMu(const VehicleLimits& vehicle, const Vector2& position_W, double yaw,
              const Vector2& r_B) {
  if (!vehicle.road_mu_at) return vehicle.road_mu;
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  return vehicle.road_mu_at(position_W.x() + c * r_B.x() - s * r_B.y(),
                            position_W.y() + s * r_B.x() + c * r_B.y());
}

// the grid over the segments of `given` (the table of the given speeds: its pieces and β)
std::vector<GridPoint> MakeGrid(const TrajectorySpec& spec, const ReferenceTable& given,
                                const SpeedProfileOptions& options) {
  const WheelLayout& layout = options.limits.layout;
  const VehicleLimits& vehicle = options.limits.vehicle;
  const std::vector<ReferenceSegment>& segments = given.segments();
  std::vector<GridPoint> grid;
  const double psi0 = segments.front().piece.start_heading;
  const double phi0 = psi0 - segments.front().beta_start;  // robot mode: the body yaw
  double psi = psi0;                                        // unwrapped path direction
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const ReferenceSegment& seg = segments[i];
    const double length = seg.piece.length;
    const int steps = std::max(1, static_cast<int>(std::ceil(length / options.grid_step - 1e-9)));
    const double dbeta_ds = (seg.beta_end - seg.beta_start) / length;
    for (int j = 0; j <= steps; ++j) {
      const double ds = j == steps ? length : length * j / steps;
      const PathSample sample = Evaluate(seg.piece, ds);
      psi += AngleDifference(sample.heading, psi);
      Side side;
      side.kappa = sample.curvature;
      double rate = 0.0;
      switch (spec.body_mode) {
        case BodyMode::kCar:
          side.beta = 0.0;
          break;
        case BodyMode::kRobot:
          side.beta = psi - phi0;
          rate = side.kappa;
          break;
        case BodyMode::kWaypoints:
          side.beta = seg.beta_start + dbeta_ds * ds;
          rate = dbeta_ds;
          break;
      }
      CompleteSide(layout, rate, &side);
      const double yaw = psi - side.beta;
      side.mu.resize(layout.positions_B.size());
      for (std::size_t w = 0; w < layout.positions_B.size(); ++w) {
        side.mu[w] = RoadMu(vehicle, sample.position_W, yaw, layout.positions_B[w]);
      }
      if (j == 0 && i > 0) {
        // the user point between two segments: this is the side after it
        GridPoint& point = grid.back();
        point.after = std::move(side);
        point.segment = static_cast<int>(i);
        continue;
      }
      GridPoint point;
      point.s = seg.s_start + ds;
      point.segment = static_cast<int>(i);
      point.user_point = j == 0 || j == steps;
      point.before = side;
      point.after = std::move(side);
      grid.push_back(std::move(point));
    }
  }
  // the road's friction: the lowest of each point and its neighbours (a change of μ between
  // two grid points holds at both)
  std::vector<std::vector<double>> mu(grid.size());
  for (std::size_t k = 0; k < grid.size(); ++k) {
    mu[k] = grid[k].before.mu;
    for (std::size_t w = 0; w < mu[k].size(); ++w) mu[k][w] = std::min(mu[k][w], grid[k].after.mu[w]);
  }
  for (std::size_t k = 0; k < grid.size(); ++k) {
    for (std::size_t w = 0; w < mu[k].size(); ++w) {
      double m = mu[k][w];
      if (k > 0) m = std::min(m, mu[k - 1][w]);
      if (k + 1 < grid.size()) m = std::min(m, mu[k + 1][w]);
      grid[k].before.mu[w] = m;
      grid[k].after.mu[w] = m;
    }
  }
  return grid;
}

// per interval k → k+1 (inside a segment): the largest steering travel of a wheel per metre,
// flips aside (InverseKinematics along the grid, the angles carried over as in the report)
std::vector<double> SteeringPerMetre(const std::vector<GridPoint>& grid, const WheelLayout& layout) {
  const std::size_t wheels = layout.positions_B.size();
  std::vector<double> previous(wheels, 0.0);
  std::vector<WheelCommand> commands(wheels);
  std::vector<double> per_metre(grid.size(), 0.0);
  (void)InverseKinematics(layout, grid.front().after.u, previous, commands);
  for (std::size_t w = 0; w < wheels; ++w) previous[w] = commands[w].steer_angle;
  for (std::size_t k = 0; k + 1 < grid.size(); ++k) {
    (void)InverseKinematics(layout, grid[k + 1].before.u, previous, commands);
    double travel = 0.0;
    for (std::size_t w = 0; w < wheels; ++w) {
      if (!IsFlip(commands[w])) travel = std::max(travel, std::abs(commands[w].travel));
      previous[w] = commands[w].steer_angle;
    }
    per_metre[k] = travel / (grid[k + 1].s - grid[k].s);
    // the re-steer at a kink (a user point) is not a rate: carry the angles over it
    if (grid[k + 1].user_point) {
      (void)InverseKinematics(layout, grid[k + 1].after.u, previous, commands);
      for (std::size_t w = 0; w < wheels; ++w) previous[w] = commands[w].steer_angle;
    }
  }
  return per_metre;
}

// the highest speed in [0, cap] at which `side` leaves some acceleration (bisection; the ranges
// shrink as the speed grows)
double HighestSpeed(const Dynamics& dynamics, const Side& side, double cap, SpeedLimit* why) {
  const Range at_cap = dynamics.At(side, cap);
  if (!at_cap.empty()) return cap;
  // what empties the range: the tyres or a lifting wheel, else the motors against the resistance
  auto tyre = [](SpeedLimit l) { return l == SpeedLimit::kFriction || l == SpeedLimit::kWheelLoad; };
  *why = tyre(at_cap.hi_limit)   ? at_cap.hi_limit
         : tyre(at_cap.lo_limit) ? at_cap.lo_limit
                                 : SpeedLimit::kMotor;
  if (dynamics.At(side, 0.0).empty()) return 0.0;
  double lo = 0.0;
  double hi = cap;
  for (int k = 0; k < 60 && hi - lo > 1e-9 * (1.0 + hi); ++k) {
    const double mid = 0.5 * (lo + hi);
    (dynamics.At(side, mid).empty() ? hi : lo) = mid;
  }
  return lo;
}

}  // namespace

const char* SpeedLimitName(SpeedLimit limit) noexcept {
  switch (limit) {
    case SpeedLimit::kUserPoint: return "user_point";
    case SpeedLimit::kLateral: return "lateral";
    case SpeedLimit::kTopSpeed: return "top_speed";
    case SpeedLimit::kSteeringRate: return "steering_rate";
    case SpeedLimit::kMotor: return "motor";
    case SpeedLimit::kBrake: return "brake";
    case SpeedLimit::kFriction: return "friction";
    case SpeedLimit::kWheelLoad: return "wheel_load";
  }
  return "?";
}

std::vector<std::string> ValidateSpeedProfileOptions(const SpeedProfileOptions& options) {
  std::vector<std::string> problems;
  auto expect = [&problems](bool ok, const char* key, double found, const char* expected) {
    if (!ok) {
      problems.push_back(Message("speed_profile.%s: found %g, expected %s", key, found, expected));
    }
  };
  expect(std::isfinite(options.grid_step) && options.grid_step > 0.0, "grid_step",
         options.grid_step, "> 0 [m]");
  expect(options.reserve >= 0.0 && options.reserve < 1.0, "reserve", options.reserve,
         "in [0, 1)");
  expect(options.steering_rate_use > 0.0 && options.steering_rate_use <= 1.0,
         "steering_rate_use", options.steering_rate_use, "in (0, 1]");
  expect(std::isfinite(options.min_speed) && options.min_speed > 0.0, "min_speed",
         options.min_speed, "> 0 [m/s]");
  const FeasibilityOptions& l = options.limits;
  expect(l.lateral_acceleration_limit > 0.0 && !std::isnan(l.lateral_acceleration_limit),
         "lateral_acceleration_limit", l.lateral_acceleration_limit, "> 0 [m/s^2]");
  expect(l.max_steering_rate > 0.0 && !std::isnan(l.max_steering_rate), "max_steering_rate",
         l.max_steering_rate, "> 0 [rad/s]");
  return problems;
}

SpeedProfile FastestSpeedProfile(const TrajectorySpec& spec, const SpeedProfileOptions& options) {
  std::vector<Problem> problems;
  for (const std::string& p : ValidateSpeedProfileOptions(options)) {
    problems.push_back(Problem{spec.file, 0, 0, "speed_profile", p});
  }
  for (const std::string& p : ValidateLayout(options.limits.layout)) {
    problems.push_back(Problem{spec.file, 0, 0, "layout", p});
  }
  for (const std::string& p : ValidateVehicleLimits(options.limits.vehicle)) {
    problems.push_back(Problem{spec.file, 0, 0, "vehicle", p});
  }
  if (!problems.empty()) throw InputError(std::move(problems));
  // the path, its user points and β: the table of the given speeds (it checks the spec)
  const ReferenceTable given = BuildReference(spec);
  const std::vector<ReferenceSegment>& segments = given.segments();
  const std::vector<GridPoint> grid = MakeGrid(spec, given, options);
  const std::size_t n = grid.size();
  const Dynamics dynamics(options);
  const VehicleLimits& vehicle = options.limits.vehicle;

  // 1. the max-velocity curve
  std::vector<double> v_max(n, kInfinity);
  std::vector<SpeedLimit> why(n, SpeedLimit::kUserPoint);
  auto cap = [&](std::size_t k, double v, SpeedLimit limit) {
    if (v < v_max[k]) {
      v_max[k] = v;
      why[k] = limit;
    }
  };
  const double top = vehicle.max_wheel_speed * vehicle.wheel_radius;
  const std::vector<double> per_metre = SteeringPerMetre(grid, options.limits.layout);
  const double rate = options.steering_rate_use * options.limits.max_steering_rate;
  const double lateral = options.limits.lateral_acceleration_limit;
  for (std::size_t k = 0; k < n; ++k) {
    cap(k, top, SpeedLimit::kTopSpeed);
    // the user's speeds: each segment's larger end, each user point its own
    const ReferenceSegment& seg = segments[static_cast<std::size_t>(grid[k].segment)];
    cap(k, std::max(seg.v_start, seg.v_end), SpeedLimit::kUserPoint);
    if (grid[k].user_point && k > 0) {
      const ReferenceSegment& before =
          segments[static_cast<std::size_t>(grid[k].segment) - (k + 1 == n ? 0 : 1)];
      cap(k, std::max(before.v_start, before.v_end), SpeedLimit::kUserPoint);
      cap(k, k + 1 == n ? before.v_end : seg.v_start, SpeedLimit::kUserPoint);
    }
    if (k + 1 < n) {
      // v² is linear over the interval: its ends within the limits keep all of it within
      const double kappa =
          std::max(std::abs(grid[k].after.kappa), std::abs(grid[k + 1].before.kappa));
      if (kappa > 0.0) {
        // (a hair below the limit, so that v²·|κ| does not round above it)
        const double v = std::sqrt(lateral / kappa) * (1.0 - 1e-12);
        cap(k, v, SpeedLimit::kLateral);
        cap(k + 1, v, SpeedLimit::kLateral);
      }
      if (per_metre[k] > 0.0) {
        cap(k, rate / per_metre[k], SpeedLimit::kSteeringRate);
        cap(k + 1, rate / per_metre[k], SpeedLimit::kSteeringRate);
      }
    }
  }
  const std::vector<double> user_cap = v_max;  // the caps so far: top speed and user points
  for (std::size_t k = 0; k < n; ++k) {
    SpeedLimit limit = why[k];
    double v = HighestSpeed(dynamics, grid[k].before, v_max[k], &limit);
    if (v < v_max[k]) {
      v_max[k] = v;
      why[k] = limit;
    }
    limit = why[k];
    v = HighestSpeed(dynamics, grid[k].after, v_max[k], &limit);
    if (v < v_max[k]) {
      v_max[k] = v;
      why[k] = limit;
    }
    v_max[k] = std::max(v_max[k], std::min(options.min_speed, user_cap[k]));
  }
  // the start speed is kept (the vehicle starts at it), the goal's is a cap as the others
  v_max.front() = segments.front().v_start;
  why.front() = SpeedLimit::kUserPoint;
  if (segments.back().v_end < v_max.back()) {
    v_max.back() = segments.back().v_end;
    why.back() = SpeedLimit::kUserPoint;
  }

  // 2. forward with the largest acceleration, 3. backward with the largest deceleration; the
  // limits hold at both ends of each interval
  std::vector<double> forward(n), backward(n);
  std::vector<SpeedLimit> forward_why(n, SpeedLimit::kUserPoint),
      backward_why(n, SpeedLimit::kUserPoint);
  forward[0] = v_max[0];
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double ds = grid[k + 1].s - grid[k].s;
    const Range here = dynamics.At(grid[k].after, forward[k]);
    double a = here.hi;
    SpeedLimit limit = here.hi_limit;
    double v = 0.0;
    for (int iteration = 0; iteration < 4; ++iteration) {
      v = std::min(std::sqrt(std::max(0.0, forward[k] * forward[k] + 2.0 * a * ds)), v_max[k + 1]);
      const Range there = dynamics.At(grid[k + 1].before, v);
      if (!(there.hi < a)) break;
      a = there.hi;
      limit = there.hi_limit;
    }
    forward[k + 1] = v;
    forward_why[k + 1] = v >= v_max[k + 1] ? why[k + 1] : limit;
  }
  backward[n - 1] = v_max[n - 1];
  for (std::size_t k = n - 1; k > 0; --k) {
    const double ds = grid[k].s - grid[k - 1].s;
    const Range here = dynamics.At(grid[k].before, backward[k]);
    double a = here.lo;
    SpeedLimit limit = here.lo_limit;
    double v = 0.0;
    for (int iteration = 0; iteration < 4; ++iteration) {
      v = std::min(std::sqrt(std::max(0.0, backward[k] * backward[k] - 2.0 * a * ds)),
                   v_max[k - 1]);
      const Range there = dynamics.At(grid[k - 1].after, v);
      if (!(there.lo > a)) break;
      a = there.lo;
      limit = there.lo_limit;
    }
    backward[k - 1] = v;
    backward_why[k - 1] = v >= v_max[k - 1] ? why[k - 1] : limit;
  }

  // 4. the lower of the two, the time
  SpeedProfile profile;
  profile.samples.resize(n);
  double t = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    SpeedProfileSample& q = profile.samples[k];
    q.s = grid[k].s;
    q.v_max = v_max[k];
    q.v_given = given.AtArcLength(q.s).v;
    q.segment = grid[k].segment;
    if (forward[k] <= backward[k]) {
      q.v = forward[k];
      q.limit = forward_why[k];
    } else {
      q.v = backward[k];
      q.limit = backward_why[k];
    }
    if (grid[k].user_point) profile.user_samples.push_back(k);
  }
  for (std::size_t k = 0; k + 1 < n; ++k) {
    SpeedProfileSample& q = profile.samples[k];
    const SpeedProfileSample& next = profile.samples[k + 1];
    const double ds = next.s - q.s;
    const double sum = q.v + next.v;
    if (!(sum > 0.0)) {
      throw InputError(
          {Problem{spec.file, 0, 0, "speed_profile",
                   Message("the vehicle cannot move at s = %.3f m (no speed satisfies its limits "
                          "there and the speed is 0 on both sides)",
                          q.s)}});
    }
    q.t = t;
    q.a = (next.v - q.v) * sum / (2.0 * ds);  // (v1² − v0²)/(2Δs), 0 when v1 = v0
    t += 2.0 * ds / sum;
  }
  profile.samples.back().t = t;
  profile.samples.back().segment = static_cast<int>(segments.size()) - 1;
  return profile;
}

}  // namespace omnisteer
