#include "omnisteer/motion_control/drive_allocation.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "omnisteer/core/param_check.h"

namespace omnisteer::motion_control {

namespace {

// (A)⁺ of a symmetric positive semi-definite 3 × 3 matrix on its eigen-directions: an
// eigenvalue above `keep` of the largest is inverted, one below `drop` of it is dropped, and one
// in between is inverted with a smooth weight (see the header)
Eigen::Matrix3d SmoothPseudoInverse(const Eigen::Matrix3d& a, double drop, double keep) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
  eigen.computeDirect(a);
  const Eigen::Vector3d values = eigen.eigenvalues();
  const double largest = values.cwiseAbs().maxCoeff();
  Eigen::Vector3d inverse = Eigen::Vector3d::Zero();
  if (!(largest > 0.0) || !std::isfinite(largest)) return Eigen::Matrix3d::Zero();
  for (int k = 0; k < 3; ++k) {
    const double ratio = values[k] / largest;
    if (ratio <= drop) continue;
    double weight = 1.0;
    if (ratio < keep) {
      const double s = (ratio - drop) / (keep - drop);
      weight = s * s * (3.0 - 2.0 * s);
    }
    inverse[k] = weight / values[k];
  }
  return eigen.eigenvectors() * inverse.asDiagonal() * eigen.eigenvectors().transpose();
}

constexpr double kDropRatio = 0.05;
constexpr double kKeepRatio = 0.2;

}  // namespace

double SlipBeyondBand(const SlipBand& band, double speed, double ground_rate) noexcept {
  const double slip = speed - ground_rate;
  const double width = band.band * std::fabs(ground_rate) + band.band_min;
  if (slip > width) return width - slip;    // spinning
  if (slip < -width) return -width - slip;  // locking
  return 0.0;                               // inside, or not judged (NaN ground rate)
}

bool BeyondSlipBand(const SlipBand& band, double speed, double ground_rate) noexcept {
  return SlipBeyondBand(band, speed, ground_rate) != 0.0;
}

WheelLoadModel MakeWheelLoadModel(std::span<const Vector2> positions_B) noexcept {
  Eigen::Matrix3d aat = Eigen::Matrix3d::Zero();
  for (const Vector2& r : positions_B) {
    const Eigen::Vector3d col(1.0, r.x(), r.y());
    aat += col * col.transpose();
  }
  return {SmoothPseudoInverse(aat, 1e-9, 1e-8)};
}

void EstimateWheelLoads(const DriveAllocationParams& params, const WheelLoadModel& model,
                        std::span<const Vector2> positions_B, const Vector2& acceleration_B,
                        std::span<double> loads) noexcept {
  const std::size_t n = positions_B.size();
  if (n == 0) return;
  const double weight = params.mass * params.gravity;
  // least-norm F_z of [1; x; y]·F_z = b: F_z = Aᵀ·(A·Aᵀ)⁺·b
  const Eigen::Vector3d b(weight, -params.mass * params.cog_height * acceleration_B.x(),
                          -params.mass * params.cog_height * acceleration_B.y());
  const Eigen::Vector3d c = model.pinv * b;
  const double floor = params.min_load_share * weight / static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vector2& r = positions_B[i];
    loads[i] = std::max(c[0] + c[1] * r.x() + c[2] * r.y(), floor);
  }
}

double DriveLength(std::span<const Vector2> positions_B) noexcept {
  double length_squared = 0.0;
  for (const Vector2& r : positions_B) length_squared += r.squaredNorm();
  return !positions_B.empty() && length_squared > 0.0
             ? std::sqrt(length_squared / static_cast<double>(positions_B.size()))
             : 1.0;
}

DriveProjection::DriveProjection(std::span<const Vector2> positions_B,
                                 std::span<const double> headings, std::span<const double> weights,
                                 const Eigen::Vector3d& direction) noexcept
    : n_(std::min(positions_B.size(), kMax)) {
  const double length = DriveLength(positions_B.first(n_));
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < n_; ++i) {
    const double c = std::cos(headings[i]);
    const double s = std::sin(headings[i]);
    const Vector2& r = positions_B[i];
    g_[0][i] = c;
    g_[1][i] = s;
    g_[2][i] = (r.x() * s - r.y() * c) / length;
    w_[i] = weights[i];
    const Eigen::Vector3d col(g_[0][i], g_[1][i], g_[2][i]);
    a += w_[i] * col * col.transpose();
  }
  const double dad = direction.dot(a * direction);
  if (direction.squaredNorm() > 0.0 && dad > 0.0) {
    pinv_ = direction * direction.transpose() / dad;  // the one wrench along the motion
  } else {
    pinv_ = SmoothPseudoInverse(a, kDropRatio, kKeepRatio);
  }
}

Eigen::Vector3d DriveProjection::Wrench(std::span<const double> x) const noexcept {
  Eigen::Vector3d wrench = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n_; ++i) {
    wrench += x[i] * Eigen::Vector3d(g_[0][i], g_[1][i], g_[2][i]);
  }
  return wrench;
}

void DriveProjection::Apply(std::span<double> x) const noexcept {
  const Eigen::Vector3d m = pinv_ * Wrench(x);
  for (std::size_t i = 0; i < n_; ++i) {
    x[i] = w_[i] * (g_[0][i] * m[0] + g_[1][i] * m[1] + g_[2][i] * m[2]);
  }
}

void StepAllocatedWheels(const WheelSpeedControllerParams& params,
                         std::span<const Vector2> positions_B, std::span<const double> headings,
                         std::span<const double> loads, const Eigen::Vector3d& direction,
                         const SlipBand& slip, std::span<const double> ground_rates,
                         std::span<const bool> rolling_free,
                         std::span<const WheelSpeedControllerInput> inputs, double dt,
                         std::span<WheelSpeedControllerState> states,
                         std::span<WheelSpeedControllerOutput> outputs) noexcept {
  constexpr std::size_t kMax = 16;
  const std::size_t n = std::min(inputs.size(), kMax);
  const double max_torque = params.gear_ratio * params.motor_max_torque;
  const double min_torque = params.gear_ratio * params.motor_min_torque;
  const double j = params.inertia;
  // a wheel on its own loop takes no part in the allocation
  double weights[kMax] = {};
  for (std::size_t i = 0; i < n; ++i) {
    weights[i] = rolling_free[i] ? 0.0 : loads[i];
  }
  const DriveProjection projection(positions_B.first(n), headings.first(n),
                                   std::span<const double>(weights, n), direction);

  // the loops' demand J·(P·e + u) + M̂_r, split by load; per wheel only the part of its speed
  // beyond the slip band about its ground speed (a wheel spinning or locking)
  double demand[kMax] = {};
  double error[kMax] = {};
  double unsaturated[kMax] = {};
  double torque[kMax] = {};
  for (std::size_t i = 0; i < n; ++i) {
    if (rolling_free[i]) continue;
    error[i] = inputs[i].target_speed - inputs[i].speed;
    demand[i] = j * (params.P_motion * error[i] + states[i].integral) + inputs[i].restoring_torque;
  }
  projection.Apply(std::span<double>(demand, n));
  bool any_clipped = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (rolling_free[i]) continue;
    WheelSpeedControllerOutput& o = outputs[i];
    o.speed_error = error[i];
    // spinning: torque taken away; locking: given back
    const double beyond = SlipBeyondBand(slip, inputs[i].speed, ground_rates[i]);
    unsaturated[i] = demand[i] + j * params.P_motion * beyond;
    o.unsaturated_torque = unsaturated[i];
    o.resultant_torque = unsaturated[i] - inputs[i].restoring_torque;
    torque[i] = std::clamp(unsaturated[i], min_torque, max_torque);
    any_clipped = any_clipped || torque[i] != unsaturated[i];
  }
  // what a motor at its limit cannot give goes to the wheels below theirs, by load
  if (any_clipped) {
    double excess[kMax] = {};
    double free_weights[kMax] = {};
    bool any_free = false;
    for (std::size_t i = 0; i < n; ++i) {
      excess[i] = unsaturated[i] - torque[i];
      // a wheel at its motor limit, re-orienting, or slipping (at its friction limit) takes no
      // more
      const bool at_limit = excess[i] != 0.0 || rolling_free[i] ||
                            BeyondSlipBand(slip, inputs[i].speed, ground_rates[i]);
      free_weights[i] = at_limit ? 0.0 : loads[i];
      any_free = any_free || !at_limit;
    }
    if (any_free) {
      const DriveProjection free(positions_B.first(n), headings.first(n),
                                 std::span<const double>(free_weights, n), direction);
      free.Apply(std::span<double>(excess, n));
      for (std::size_t i = 0; i < n; ++i) {
        if (free_weights[i] > 0.0)
          torque[i] = std::clamp(torque[i] + excess[i], min_torque, max_torque);
      }
    }
  }

  // the integral parts, with the back-calculation of the wrench not delivered (eq. 4.45), keep
  // no pattern that makes no wrench
  double shortfall[kMax] = {};
  for (std::size_t i = 0; i < n; ++i)
    shortfall[i] = rolling_free[i] ? 0.0 : torque[i] - unsaturated[i];
  projection.Apply(std::span<double>(shortfall, n));
  double integral[kMax] = {};
  for (std::size_t i = 0; i < n; ++i) {
    if (rolling_free[i]) continue;
    integral[i] = states[i].integral;
    // conditional integration: a wheel at its limit does not integrate further into it
    const bool into_limit =
        (torque[i] == max_torque && error[i] > 0.0) || (torque[i] == min_torque && error[i] < 0.0);
    if (dt > 0.0) {
      integral[i] +=
          dt * ((into_limit ? 0.0 : params.I_motion * error[i]) + params.a_w_motion * shortfall[i]);
    }
  }
  if (dt > 0.0) projection.Apply(std::span<double>(integral, n));

  for (std::size_t i = 0; i < n; ++i) {
    if (rolling_free[i]) {  // rolls freely: no torque, the integral part cleared
      outputs[i] = WheelSpeedControllerOutput{};
      outputs[i].speed_error = inputs[i].target_speed - inputs[i].speed;
      states[i] = WheelSpeedControllerState{};
      continue;
    }
    WheelSpeedControllerOutput& o = outputs[i];
    WheelSpeedControllerState& s = states[i];
    o.torque = torque[i];
    o.saturated = torque[i] == max_torque || torque[i] == min_torque;
    o.speed_error_exceeded = std::fabs(o.speed_error) > params.max_speed_error;
    if (dt > 0.0) {
      s.integral = integral[i];
      s.saturation_time = o.saturated ? s.saturation_time + dt : 0.0;
      s.speed_error_time = o.speed_error_exceeded ? s.speed_error_time + dt : 0.0;
    }
    o.saturation_warning = o.saturated && s.saturation_time >= params.warning_delay;
    o.speed_error_warning = o.speed_error_exceeded && s.speed_error_time >= params.warning_delay;
  }
}

double FrictionRecoveryGain(const DriveAllocationParams& params, double dt) noexcept {
  if (!(dt > 0.0)) return 0.0;
  return params.friction_recovery > 0.0 ? -std::expm1(-dt / params.friction_recovery) : 1.0;
}

double UpdateFrictionEstimate(const DriveAllocationParams& params, double estimate, bool slipping,
                              double restoring_torque, double wheel_radius, double load,
                              double recovery_gain) noexcept {
  if (slipping && load > 0.0 && wheel_radius > 0.0) {
    const double seen = std::fabs(restoring_torque) / (wheel_radius * load);
    estimate = std::min(estimate, std::max(seen, params.min_friction));
  } else {
    estimate += (params.nominal_friction - estimate) * recovery_gain;
  }
  return std::clamp(estimate, params.min_friction, params.nominal_friction);
}

std::vector<std::string> Validate(const DriveAllocationParams& params) {
  using namespace param_check;
  std::vector<std::string> problems;
  RequirePositive(&problems, "vehicle", "mass", params.mass, "kg");
  RequireNonNegative(&problems, "vehicle", "cog_height", params.cog_height, "m");
  RequireNonNegative(&problems, "controller.drive", "acceleration_filter_s",
                     params.acceleration_filter, "s");
  RequireNonNegative(&problems, "controller.drive", "slip_band", params.slip.band, "");
  RequireNonNegative(&problems, "controller.drive", "slip_band_min_rad_s", params.slip.band_min,
                     "rad/s");
  RequirePositive(&problems, "controller.drive", "nominal_friction", params.nominal_friction, "");
  if (!(params.min_friction > 0.0 && params.min_friction <= params.nominal_friction)) {
    problems.push_back("controller.drive.min_friction: found " +
                       FormatSixDigits(params.min_friction) +
                       ", expected a value in (0, nominal_friction]");
  }
  RequireNonNegative(&problems, "controller.drive", "friction_recovery_s", params.friction_recovery,
                     "s");
  if (!(params.min_load_share > 0.0 && params.min_load_share <= 1.0)) {
    problems.push_back("controller.drive.min_load_share: found " +
                       FormatSixDigits(params.min_load_share) + ", expected a share in (0, 1]");
  }
  return problems;
}

}  // namespace omnisteer::motion_control
