// Vehicle parameters: validation, derived constants, the thesis robot and the initial state.

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <utility>
#include <cstdio>
#include <sstream>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/core/internal/lanes.h"
#include "omnisteer/plant/internal/vehicle_lanes.h"
#include "omnisteer/plant/tyre/magic_formula.h"
#include "omnisteer/plant/vehicle_model.h"

namespace omnisteer::plant {

namespace {

std::string Num(double x) {
  std::ostringstream out;
  out.precision(6);
  out << x;
  return out.str();
}

std::string WheelKey(std::size_t i, const char* field) {
  return "vehicle.wheels[" + std::to_string(i) + "]." + field;
}

void Expect(std::vector<std::string>* problems, bool ok, const std::string& key, double found,
            const char* expected) {
  if (!ok) problems->push_back(key + ": found " + Num(found) + ", expected " + expected);
}

/// Whether the origin lies strictly inside the convex hull of `points` (2-D).
bool OriginStrictlyInsideHull(const std::vector<Vector2>& points) {
  // the origin is strictly inside iff no closed half-plane through it contains all points,
  // i.e. every direction sees a point strictly on both sides: check the candidate separating
  // directions (normals of the directions to each point)
  const std::size_t n = points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vector2 d = points[i];
    if (d.norm() < 1e-12) return false;  // a wheel at the CoG: on the boundary at best
    const Vector2 normals[2] = {Vector2(-d.y(), d.x()), Vector2(d.y(), -d.x())};
    for (const Vector2& normal : normals) {
      bool all_on_one_side = true;
      for (std::size_t j = 0; j < n; ++j) {
        if (normal.dot(points[j]) > 1e-12 * normal.norm() * points[j].norm()) {
          all_on_one_side = false;
          break;
        }
      }
      if (all_on_one_side) return false;
    }
  }
  return n >= 3;
}

/// Rigid-plane statics: ρ_i = a + b·x_i + c·y_i with kz·Σρ = m·g, Σρ·x = Σρ·y = 0.
Eigen::Vector3d StaticPlane(const VehicleParams& p) {
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  for (const WheelParams& w : p.wheels) {
    const Eigen::Vector3d row(1.0, w.position_B.x(), w.position_B.y());
    normal += row * row.transpose();
  }
  const Eigen::Vector3d rhs(p.mass * p.gravity / p.tyre.vertical.vertical_stiffness, 0.0, 0.0);
  return normal.fullPivLu().solve(rhs);
}

// `x` with `decimals` digits after the point ("85.8")
std::string Fixed(double x, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  return buf;
}

// " (fl)" for a named wheel
std::string WheelName(const WheelParams& w) { return w.name.empty() ? "" : " (" + w.name + ")"; }

/// The static deflections ρ_i of the rigid plane must lie in (0, R0/2): every wheel loaded, no
/// tyre compressed by more than half its radius. Mass, wheel positions (relative to the CoG) and
/// the tyre's VERTICAL_STIFFNESS combine in ρ_i; each problem names the key most likely wrong and
/// the others: the mass when the mean deflection m·g/(N·kz) alone is too large, else the wheel.
void AddStaticLoadProblems(const VehicleParams& p, std::vector<std::string>* problems) {
  const std::size_t n = p.wheels.size();
  const double count = static_cast<double>(n);
  const double kz = p.tyre.vertical.vertical_stiffness;
  const double limit = 0.5 * p.tyre.dimension.unloaded_radius;
  const double weight = p.mass * p.gravity;
  // kz·Σρ_i = m·g: the mean deflection depends on the mass and the tyre only
  const double mean_rho = weight / (count * kz);
  const std::string tyre_limit =
      "R0/2 = " + Fixed(1e3 * limit, 1) + " mm at VERTICAL_STIFFNESS " + Num(kz * 1e-3) + " kN/m";
  const std::string stiffer_tyre = "a stiffer tyre (vehicle.tyre_file, vehicle.tyre_pressure_bar)";
  const Eigen::Vector3d plane = StaticPlane(p);
  std::vector<double> rho(n);
  for (std::size_t i = 0; i < n; ++i) {
    rho[i] =
        plane(0) + plane(1) * p.wheels[i].position_B.x() + plane(2) * p.wheels[i].position_B.y();
  }
  const auto most =
      static_cast<std::size_t>(std::max_element(rho.begin(), rho.end()) - rho.begin());
  if (!(mean_rho < limit)) {
    // the mass: m·g/N on each tyre even when the wheels share it evenly
    const double max_mass = limit * count * kz / p.gravity;
    const bool even = rho[most] - *std::min_element(rho.begin(), rho.end()) <= 0.01 * mean_rho;
    std::string text = "vehicle.mass: " + Num(p.mass) + " kg puts " +
                       Fixed(weight / count * 1e-3, 1) + " kN on each of the " + std::to_string(n) +
                       " tyres" + (even ? "" : " on average") + ", a static deflection of " +
                       Fixed(1e3 * mean_rho, 1) + " mm";
    if (!even) {
      text += " (" + Fixed(1e3 * rho[most], 1) + " mm at vehicle.wheels[" + std::to_string(most) +
              "]" + WheelName(p.wheels[most]) + ")";
    }
    text += ", more than the tyre allows; expected a mass below " + Fixed(max_mass, 1) +
            " kg (a deflection below " + tyre_limit + "), or " + stiffer_tyre;
    problems->push_back(text);
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const WheelParams& w = p.wheels[i];
    const std::string key = "vehicle.wheels[" + std::to_string(i) + "]";
    const std::string at = "x " + Num(w.position_B.x()) + " m, y " + Num(w.position_B.y()) + " m";
    if (!(rho[i] < limit)) {
      // the mass is fine on average: the wheels share it unevenly, the CoG is near this one
      problems->push_back(
          key + ": found " + Fixed(kz * rho[i] * 1e-3, 2) + " kN at rest on this wheel" +
          WheelName(w) + ", a static deflection of " + Fixed(1e3 * rho[i], 1) +
          " mm, more than the tyre allows; expected below " + tyre_limit +
          ": the CoG is too close to this wheel (at " + at + " from the CoG), or vehicle.mass (" +
          Num(p.mass) + " kg, " + Fixed(1e3 * mean_rho, 1) +
          " mm on each tyre when shared evenly) is too large for " + "the tyre, or " +
          stiffer_tyre);
    } else if (!(rho[i] > 0.0)) {
      // a wheel that would have to pull the body down: the CoG is near the opposite edge
      problems->push_back(key + ": found " + Fixed(kz * rho[i], 1) + " N at rest on this wheel" +
                          WheelName(w) + ", at " + at +
                          " from the CoG: it would lift off; expected every wheel loaded: the "
                          "CoG is too close to the edge of the wheel base away from this wheel "
                          "(x, y of every wheel are relative to the CoG)");
    }
  }
}

}  // namespace

double EffectiveRollingRadius(const VehicleParams& p, double deflection) noexcept {
  return EffectiveRollingRadius(p, lanes::Splat(deflection))[0];
}

double MotorTorqueLimit(const MotorParams& motor, double wheel_rate) noexcept {
  return MotorTorqueLimit(motor, lanes::Splat(wheel_rate))[0];
}

std::vector<std::string> ValidateVehicleParams(const VehicleParams& p, VehicleChecks checks) {
  std::vector<std::string> problems;
  auto finite = [](double x) { return std::isfinite(x); };
  Expect(&problems, finite(p.mass) && p.mass > 0.0, "vehicle.mass", p.mass, "> 0 [kg]");
  Expect(&problems, finite(p.cog_height) && p.cog_height > 0.0, "vehicle.cog_height", p.cog_height,
         "> 0 [m]");
  Expect(&problems, finite(p.gravity) && p.gravity > 0.0, "vehicle.gravity", p.gravity,
         "> 0 [m/s^2]");
  Expect(&problems, finite(p.air_drag_area) && p.air_drag_area >= 0.0, "vehicle.air_drag_area",
         p.air_drag_area, ">= 0 [m^2]");
  Expect(&problems, finite(p.air_density) && p.air_density >= 0.0, "vehicle.air_density",
         p.air_density, ">= 0 [kg/m^3]");
  Expect(&problems, p.contact_samples >= 1 && p.contact_samples <= 64, "vehicle.contact_samples",
         p.contact_samples, "1 ... 64");
  Expect(&problems, finite(p.patch_damping_ratio) && p.patch_damping_ratio >= 0.0,
         "vehicle.patch_damping_ratio", p.patch_damping_ratio, ">= 0");
  Expect(&problems, finite(p.bore_damping_ratio) && p.bore_damping_ratio >= 0.0,
         "vehicle.bore_damping_ratio", p.bore_damping_ratio, ">= 0");
  Expect(&problems, finite(p.bore_stiffness) && p.bore_stiffness >= 0.0, "vehicle.bore_stiffness",
         p.bore_stiffness, ">= 0 [N m/rad] (0: derived)");

  // inertia tensor: finite, symmetric, positive definite, triangle inequality
  const Eigen::Matrix3d& inertia = p.inertia_B;
  if (!inertia.allFinite()) {
    problems.push_back("vehicle.inertia: found a non-finite entry, expected finite [kg m^2]");
  } else {
    const double scale = std::max(inertia.cwiseAbs().maxCoeff(), 1e-300);
    if ((inertia - inertia.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) {
      problems.push_back("vehicle.inertia: found a non-symmetric tensor, expected symmetric");
    } else {
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia);
      const Eigen::Vector3d l = eig.eigenvalues();  // ascending
      if (!(l(0) > 0.0)) {
        problems.push_back("vehicle.inertia: found smallest principal moment " + Num(l(0)) +
                           ", expected a positive definite tensor");
      } else if (l(0) + l(1) < l(2) * (1.0 - 1e-12)) {
        problems.push_back("vehicle.inertia: found principal moments " + Num(l(0)) + ", " +
                           Num(l(1)) + ", " + Num(l(2)) +
                           ", expected the triangle inequality I1 + I2 >= I3");
      }
    }
  }

  // wheels
  const std::size_t n = p.wheels.size();
  if (n < 3 || n > kMaxVehicleWheels) {
    problems.push_back("vehicle.wheels: found " + std::to_string(n) + " wheels, expected 3 ... " +
                       std::to_string(kMaxVehicleWheels));
  }
  bool positions_ok = true;
  for (std::size_t i = 0; i < n; ++i) {
    const WheelParams& w = p.wheels[i];
    const bool x_ok = finite(w.position_B.x());
    const bool y_ok = finite(w.position_B.y());
    positions_ok = positions_ok && x_ok && y_ok;
    Expect(&problems, x_ok, WheelKey(i, "x"), w.position_B.x(), "finite [m]");
    Expect(&problems, y_ok, WheelKey(i, "y"), w.position_B.y(), "finite [m]");
    Expect(&problems, finite(w.steer_inertia) && w.steer_inertia > 0.0,
           WheelKey(i, "steer_inertia"), w.steer_inertia, "> 0 [kg m^2]");
    Expect(&problems, finite(w.spin_inertia) && w.spin_inertia > 0.0, WheelKey(i, "spin_inertia"),
           w.spin_inertia, "> 0 [kg m^2]");
    Expect(&problems, finite(w.steer_damping) && w.steer_damping >= 0.0,
           WheelKey(i, "steer_damping"), w.steer_damping, ">= 0 [N m s/rad]");
    Expect(&problems, finite(w.steer_friction) && w.steer_friction >= 0.0,
           WheelKey(i, "steer_friction"), w.steer_friction, ">= 0 [N m]");
    if (!(finite(w.min_steer_angle) && finite(w.max_steer_angle) &&
          w.min_steer_angle < w.max_steer_angle)) {
      problems.push_back(WheelKey(i, "min_steer_angle") + ": found " +
                         Num(RadToDeg(w.min_steer_angle)) + " deg with max_steer_angle " +
                         Num(RadToDeg(w.max_steer_angle)) + " deg, expected min < max");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (x_ok && y_ok && (p.wheels[j].position_B - w.position_B).norm() < 1e-3) {
        problems.push_back(WheelKey(i, "x") + ": found wheel " + std::to_string(i) +
                           " within 1 mm of wheel " + std::to_string(j) +
                           ", expected distinct wheel positions");
      }
    }
  }
  if (n >= 3 && positions_ok) {
    std::vector<Vector2> points;
    for (const WheelParams& w : p.wheels) points.push_back(w.position_B);
    if (!OriginStrictlyInsideHull(points)) {
      problems.push_back(
          "vehicle.wheels: found the CoG outside the convex hull of the wheel centres, expected "
          "wheels around the CoG (positions are relative to the CoG)");
    }
  }

  // motor and brake
  const MotorParams& m = p.motor;
  Expect(&problems, finite(m.peak_torque) && m.peak_torque >= 0.0, "vehicle.motor.peak_torque",
         m.peak_torque, ">= 0 [N m]");
  Expect(&problems, finite(m.gear_ratio) && m.gear_ratio > 0.0, "vehicle.motor.gear_ratio",
         m.gear_ratio, "> 0");
  Expect(&problems,
         finite(m.gear_efficiency) && m.gear_efficiency > 0.0 && m.gear_efficiency <= 1.0,
         "vehicle.motor.gear_efficiency", m.gear_efficiency, "in (0, 1]");
  Expect(&problems, finite(m.base_wheel_speed) && m.base_wheel_speed > 0.0,
         "vehicle.motor.base_wheel_speed", m.base_wheel_speed, "> 0 [rad/s]");
  Expect(&problems, finite(m.max_wheel_speed) && m.max_wheel_speed >= m.base_wheel_speed,
         "vehicle.motor.max_wheel_speed", m.max_wheel_speed, ">= base_wheel_speed [rad/s]");
  Expect(&problems, finite(m.rotor_inertia) && m.rotor_inertia >= 0.0,
         "vehicle.motor.rotor_inertia", m.rotor_inertia, ">= 0 [kg m^2]");
  Expect(&problems, finite(p.brake.max_torque) && p.brake.max_torque >= 0.0,
         "vehicle.brake.max_torque", p.brake.max_torque, ">= 0 [N m]");

  if (checks == VehicleChecks::kWithoutTyre) return problems;

  // the tyre data the vehicle needs (the reader checks the rest)
  const double r0 = p.tyre.dimension.unloaded_radius;
  const double kz = p.tyre.vertical.vertical_stiffness;
  Expect(&problems, finite(r0) && r0 > 0.0, "vehicle.tyre.UNLOADED_RADIUS", r0, "> 0 [m]");
  Expect(&problems, finite(kz) && kz > 0.0, "vehicle.tyre.VERTICAL_STIFFNESS", kz, "> 0 [N/m]");
  Expect(&problems,
         finite(p.tyre.vertical.vertical_damping) && p.tyre.vertical.vertical_damping >= 0.0,
         "vehicle.tyre.VERTICAL_DAMPING", p.tyre.vertical.vertical_damping, ">= 0 [N s/m]");
  Expect(&problems, finite(p.tyre.vertical.fnomin) && p.tyre.vertical.fnomin > 0.0,
         "vehicle.tyre.FNOMIN", p.tyre.vertical.fnomin, "> 0 [N]");

  // the statics must leave every wheel loaded and the tyres not bottomed out
  if (problems.empty()) AddStaticLoadProblems(p, &problems);
  return problems;
}

VehicleModel::VehicleModel(VehicleParams params) {
  ThrowIfAnyText(ValidateVehicleParams(params));
  params_ = std::move(params);
  const VehicleParams& p = params_;
  VehicleDerived& d = derived_;
  const std::size_t n = p.wheels.size();
  const MagicFormulaParams& tyre = p.tyre;
  d.tyre = TyreModel(tyre);
  d.unloaded_radius = tyre.dimension.unloaded_radius;
  d.vertical_stiffness = tyre.vertical.vertical_stiffness;
  d.vertical_damping = tyre.vertical.vertical_damping;
  d.inertia_inverse_B = p.inertia_B.inverse();

  // statics: rigid plane of deflections; the body tilts by the plane's slopes
  const Eigen::Vector3d plane = StaticPlane(p);
  double mean_rho = 0.0;
  d.static_load.fill(0.0);
  d.static_deflection.fill(0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double rho =
        plane(0) + plane(1) * p.wheels[i].position_B.x() + plane(2) * p.wheels[i].position_B.y();
    d.static_deflection[i] = rho;
    d.static_load[i] = d.vertical_stiffness * rho;
    mean_rho += rho / static_cast<double>(n);
    d.spin_inertia[i] =
        p.wheels[i].spin_inertia + Square(p.motor.gear_ratio) * p.motor.rotor_inertia;
    WheelLanes& wl = d.wheel_lanes[i / kLaneWidth];
    const std::size_t k = i % kLaneWidth;
    const WheelParams& wp = p.wheels[i];
    wl.active[k] = -1;
    wl.x[k] = wp.position_B.x();
    wl.y[k] = wp.position_B.y();
    wl.mirror[k] = wp.mirror_tyre ? -1.0 : 1.0;
    wl.steer_inertia[k] = wp.steer_inertia;
    wl.inv_steer_inertia[k] = 1.0 / wp.steer_inertia;
    wl.steer_damping[k] = wp.steer_damping;
    wl.steer_friction[k] = wp.steer_friction;
    wl.min_steer_angle[k] = wp.min_steer_angle;
    wl.max_steer_angle[k] = wp.max_steer_angle;
    wl.steer_free[k] = wp.steer_locked ? 0 : -1;
    wl.spin_inertia[k] = d.spin_inertia[i];
    wl.inv_spin_inertia[k] = 1.0 / d.spin_inertia[i];
  }
  // wheel-centre world z = z_cog − sinθ·x + cosθ·sinφ·y + cosθ·cosφ·zc must equal R0 − ρ_i:
  // sinθ = b, cosθ·sinφ = −c, and z_cog = cog_height gives zc
  d.static_pitch = std::asin(std::clamp(plane(1), -1.0, 1.0));
  d.static_roll = std::asin(std::clamp(-plane(2) / std::cos(d.static_pitch), -1.0, 1.0));
  d.wheel_centre_z_B = (d.unloaded_radius - plane(0) - p.cog_height) /
                       (std::cos(d.static_pitch) * std::cos(d.static_roll));

  // contact patch: half length from the circle–plane intersection, half width from WIDTH
  d.contact_half_length = std::sqrt(2.0 * d.unloaded_radius * mean_rho);
  d.contact_half_width = 0.5 * tyre.dimension.width;
  const double equal_area_radius =
      std::sqrt(4.0 * d.contact_half_length * d.contact_half_width / kPi);
  d.bore_radius = (2.0 / 3.0) * equal_area_radius;
  d.bore_relaxation_length = d.contact_half_length;

  // stiffnesses at the nominal load
  const double fz0 = tyre.vertical.fnomin * tyre.scaling.lfzo;
  const MagicFormulaInput probe{fz0, 0.0, 0.0, 0.0, 0.0, 1.0};
  const double h = 1e-4;
  MagicFormulaInput kappa_probe = probe;
  kappa_probe.kappa = h;
  MagicFormulaInput kappa_probe_minus = probe;
  kappa_probe_minus.kappa = -h;
  const double kx = (EvaluateMagicFormula(d.tyre, kappa_probe).fx -
                     EvaluateMagicFormula(d.tyre, kappa_probe_minus).fx) /
                    (2.0 * h);
  MagicFormulaInput alpha_probe = probe;
  alpha_probe.alpha = h;
  MagicFormulaInput alpha_probe_minus = probe;
  alpha_probe_minus.alpha = -h;
  const double ky = std::abs((EvaluateMagicFormula(d.tyre, alpha_probe).fy -
                              EvaluateMagicFormula(d.tyre, alpha_probe_minus).fy) /
                             (2.0 * h));
  const RelaxationLengths lengths = ComputeRelaxationLengths(tyre, fz0, 0.0);
  const double sigma_kappa = std::max(lengths.sigma_kappa, p.relaxation.min_length);
  const double sigma_alpha = std::max(lengths.sigma_alpha, p.relaxation.min_length);
  const double k_patch_x = std::abs(kx) / sigma_kappa;
  const double k_patch_y = ky / sigma_alpha;
  const double re0 = EffectiveRollingRadius(p, mean_rho);
  double min_spin_inertia = d.spin_inertia[0];
  for (std::size_t i = 1; i < n; ++i)
    min_spin_inertia = std::min(min_spin_inertia, d.spin_inertia[i]);
  const double corner_mass = p.mass / static_cast<double>(n);
  d.patch_damping_x =
      2.0 * p.patch_damping_ratio * std::sqrt(k_patch_x * min_spin_inertia / Square(re0));
  d.patch_damping_y = 2.0 * p.patch_damping_ratio * std::sqrt(k_patch_y * corner_mass);
  d.peak_friction_x = std::abs(tyre.longitudinal.pdx1 * tyre.scaling.lmux);
  d.peak_friction_y = std::abs(tyre.lateral.pdy1 * tyre.scaling.lmuy);

  // bore: brush model, c_p = |Kyα|/(2a²), k = ∫ c_p·s² ds = c_p·2a³/3 = |Kyα|·a/3
  d.bore_stiffness = p.bore_stiffness > 0.0 ? p.bore_stiffness : ky * d.contact_half_length / 3.0;
  double min_steer_inertia = p.wheels[0].steer_inertia;
  for (std::size_t i = 1; i < n; ++i) {
    min_steer_inertia = std::min(min_steer_inertia, p.wheels[i].steer_inertia);
  }
  d.bore_damping = 2.0 * p.bore_damping_ratio * std::sqrt(d.bore_stiffness * min_steer_inertia);
  d.rolling_resistance_arm =
      tyre.rolling.present ? d.unloaded_radius * std::abs(tyre.rolling.qsy1) * tyre.scaling.lmy
                           : 0.0;
  d.low_speed = tyre.model.vxlow;
  d.relaxation_constants = MakeRelaxationConstants(p.relaxation);
}

VehicleModel ThesisRobotModel(const MagicFormulaParams& tyre) {
  return VehicleModel(ThesisRobotParams(tyre));
}

VehicleParams ThesisRobotParams(const MagicFormulaParams& tyre) {
  VehicleParams p;
  p.mass = 296.09;
  p.cog_height = 0.2536;
  // Fig. 3.5 in ADAMS/Car axes (x rearward, y right, z up), products as positive integrals
  // (∫zx dm = +37.56 kg m^2); in ISO axes x and y change sign, so ∫xz dm = −37.56 and the
  // tensor entry −∫xz dm = +37.56 (docs/vehicle_model.md)
  p.inertia_B << 134.020142, 0.0, 37.560531, 0.0, 308.91953695, 0.0, 37.560531, 0.0, 302.66363517;
  p.tyre = tyre;
  p.relaxation = MakeRelaxationParams(tyre);
  const bool file_is_left = tyre.model.tyre_side == TyreSide::kLeft;
  const struct {
    const char* name;
    double x, y;
  } wheels[4] = {
      {"fl", 0.5021, 0.5}, {"fr", 0.5021, -0.5}, {"rl", -0.4979, 0.5}, {"rr", -0.4979, -0.5}};
  for (const auto& w : wheels) {
    WheelParams wheel;
    wheel.name = w.name;
    wheel.position_B = Vector2(w.x, w.y);
    wheel.mirror_tyre = file_is_left ? (w.y < 0.0) : (w.y > 0.0);
    p.wheels.push_back(wheel);
  }
  return p;
}

VehicleState InitialState(const VehicleModel& model, const Road& road, const Pose2& pose,
                          double speed, std::span<const double> steer_angles) {
  VehicleState state;
  const VehicleParams& params = model.params();
  const VehicleDerived& d = model.derived();
  const std::size_t n = std::min(params.wheels.size(), kMaxVehicleWheels);
  // the road under the CoG lifts the whole vehicle (mean enveloped height under the wheels)
  const Eigen::Quaterniond yaw(Eigen::AngleAxisd(pose.theta, Eigen::Vector3d::UnitZ()));
  double mean_height = 0.0;
  std::array<double, kMaxVehicleWheels> heights{};
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d p_B(params.wheels[i].position_B.x(), params.wheels[i].position_B.y(),
                              0.0);
    const Eigen::Vector3d p_W = yaw * p_B + Eigen::Vector3d(pose.x, pose.y, 0.0);
    const double delta = i < steer_angles.size() ? steer_angles[i] : 0.0;
    const double heading = pose.theta + delta;
    heights[i] = road.EnvelopedHeight(p_W.x(), p_W.y(), std::cos(heading), std::sin(heading),
                                      2.0 * d.contact_half_length, params.contact_samples);
    mean_height += heights[i] / static_cast<double>(n);
  }
  state.orientation_WB = yaw * Eigen::AngleAxisd(d.static_pitch, Eigen::Vector3d::UnitY()) *
                         Eigen::AngleAxisd(d.static_roll, Eigen::Vector3d::UnitX());
  state.orientation_WB.normalize();
  state.position_W = Eigen::Vector3d(pose.x, pose.y, params.cog_height + mean_height);
  const Eigen::Matrix3d rotation = state.orientation_WB.toRotationMatrix();
  // horizontal velocity along the body heading
  const Eigen::Vector3d v_W(speed * std::cos(pose.theta), speed * std::sin(pose.theta), 0.0);
  state.velocity_B = rotation.transpose() * v_W;
  for (std::size_t i = 0; i < n; ++i) {
    WheelState& w = state.wheels[i];
    const WheelParams& wp = params.wheels[i];
    const double delta = i < steer_angles.size() ? steer_angles[i] : 0.0;
    w.steer_angle = std::clamp(delta, wp.min_steer_angle, wp.max_steer_angle);
    w.road_height = heights[i];
    const double re = EffectiveRollingRadius(params, d.static_deflection[i]);
    // free rolling along the wheel heading; the lateral slip starts at its steady value
    const double vx = speed * std::cos(w.steer_angle);
    const double vy = -speed * std::sin(w.steer_angle);  // velocity along the wheel's y axis
    if (std::abs(vx) > 1e-9) {
      const double limit = std::tan(params.relaxation.max_abs_alpha);
      w.slip.tan_alpha = std::clamp(vy / std::abs(vx), -limit, limit);
    }
    // the patch starts at the slip where Fx = 0 (the file's shifts SHx, SVx make it ≠ 0), so
    // the vehicle does not start with a longitudinal push; Newton on Fx(κ)
    const double mirror = wp.mirror_tyre ? -1.0 : 1.0;
    MagicFormulaInput mf;
    mf.fz = d.static_load[i];
    mf.alpha = mirror * std::atan(w.slip.tan_alpha);
    mf.vx = vx;
    double kappa = 0.0;
    for (int iteration = 0; iteration < 8; ++iteration) {
      const double h = 1e-6;
      mf.kappa = kappa + h;
      const double f_plus = EvaluateMagicFormula(d.tyre, mf).fx;
      mf.kappa = kappa - h;
      const double f_minus = EvaluateMagicFormula(d.tyre, mf).fx;
      const double slope = (f_plus - f_minus) / (2.0 * h);
      if (!(std::abs(slope) > 1e-9)) break;
      kappa = std::clamp(kappa - 0.5 * (f_plus + f_minus) / slope, -0.1, 0.1);
    }
    w.slip.kappa = kappa;
    // free rolling in steady state: κ' = (Ω·Re − Vx)/|Vx|
    w.spin_rate = (vx + std::abs(vx) * kappa) / re;
  }
  return state;
}

}  // namespace omnisteer::plant
