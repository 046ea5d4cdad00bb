// The vehicle step: chassis Newton–Euler, per wheel vertical tyre, contact kinematics,
// relaxed Magic Formula forces, bore torque, steering and spin DOF (docs/vehicle_model.md).

#include "omnisteer/plant/vehicle_model.h"

#include <algorithm>
#include <cmath>

#include "omnisteer/core/fast_math.h"
#include "omnisteer/plant/tyre/magic_formula.h"

namespace omnisteer::plant {

namespace {

/// Unit quaternion of the rotation vector `theta` (the exponential map).
Eigen::Quaterniond ExpMap(const Eigen::Vector3d& theta) {
  const double angle = theta.norm();
  if (angle < 1e-12) {
    return Eigen::Quaterniond(1.0, 0.5 * theta.x(), 0.5 * theta.y(), 0.5 * theta.z());
  }
  double sin_half = 0.0;
  double cos_half = 0.0;
  FastSinCos(0.5 * angle, &sin_half, &cos_half);
  const double s = sin_half / angle;
  return Eigen::Quaterniond(cos_half, s * theta.x(), s * theta.y(), s * theta.z());
}

bool IsFinite(const VehicleState& s, std::size_t n) {
  bool ok = s.position_W.allFinite() && s.velocity_B.allFinite() &&
            s.angular_velocity_B.allFinite() && s.orientation_WB.coeffs().allFinite();
  for (std::size_t i = 0; i < n; ++i) {
    const WheelState& w = s.wheels[i];
    ok = ok && std::isfinite(w.steer_angle) && std::isfinite(w.steer_rate) &&
         std::isfinite(w.spin_rate) && std::isfinite(w.slip.kappa) &&
         std::isfinite(w.slip.tan_alpha) && std::isfinite(w.bore_angle);
  }
  return ok;
}

}  // namespace

namespace {

/// What the contact geometry of one wheel gives the tyre and the chassis.
struct WheelContact {
  Eigen::Vector3d r_centre_B;          ///< wheel centre in B [m]
  Eigen::Vector3d spin_B;              ///< spin axis in B
  Eigen::Vector3d e_x, e_y;            ///< contact axes in W (road plane)
  Eigen::Vector3d contact_W;           ///< contact point in W [m]
  Eigen::Vector3d r_contact_B;         ///< contact point in B [m]
  Eigen::Vector3d contact_velocity_W;  ///< [m/s]
};

/// Per-lane quantities of the tyre pass (lane k of batch b is wheel kLaneWidth·b + k).
struct TyreLanes {
  Lanes rho{}, fz{}, vx{}, omega{}, vsy{}, mirror{}, mu{}, yaw_rate{};
  Lanes spin_z{}, cos_gamma{};  ///< world z of the spin axis and its horizontal length
  Lanes kappa{}, tan_alpha{}, bore_angle{};  ///< tyre state before the step
};

constexpr std::size_t kBatches = (kMaxVehicleWheels + kLaneWidth - 1) / kLaneWidth;

}  // namespace

VehicleOutput Step(const VehicleParams& params, const Road& road, const VehicleInput& input,
                   double dt, VehicleState* state) noexcept {
  VehicleOutput out;
  const VehicleDerived& d = params.derived;
  const std::size_t n = std::min(params.wheels.size(), kMaxVehicleWheels);
  out.wheel_count = static_cast<int>(n);
  if (!d.ready || !(dt > 0.0) || !std::isfinite(dt)) {
    out.finite = false;
    return out;
  }
  VehicleState& s = *state;
  const Eigen::Matrix3d rotation = s.orientation_WB.toRotationMatrix();
  const Eigen::Vector3d v = s.velocity_B;
  const Eigen::Vector3d w = s.angular_velocity_B;
  const Eigen::Vector3d up_W = Eigen::Vector3d::UnitZ();
  const double mg = params.mass * params.gravity;

  Eigen::Vector3d force_B = rotation.transpose() * Eigen::Vector3d(0.0, 0.0, -mg);
  Eigen::Vector3d moment_B = Eigen::Vector3d::Zero();
  double dissipated = 0.0;
  double drive_power = 0.0;
  double spring_energy = 0.0;
  double wheel_energy = 0.0;

  // aerodynamic drag at the CoG (no wind)
  if (params.air_drag_area > 0.0) {
    const double speed = v.norm();
    const double k = 0.5 * params.air_density * params.air_drag_area;
    force_B -= k * speed * v;
    dissipated += k * speed * speed * speed;
  }
  const double yaw_rate_W = (rotation * w).z();
  const double two_a = 2.0 * d.contact_half_length;
  const bool rough = road.spec().rough;

  const double inv_dt = 1.0 / dt;
  const double inv_low_speed = d.low_speed > 0.0 ? 1.0 / d.low_speed : 0.0;
  // steering angles' sines and cosines, kLaneWidth wheels at a time
  std::array<Lanes, kBatches> sin_delta{};
  std::array<Lanes, kBatches> cos_delta{};
  for (std::size_t b = 0; b * kLaneWidth < n; ++b) {
    Lanes delta{};
    for (std::size_t k = 0; k < kLaneWidth && b * kLaneWidth + k < n; ++k) {
      delta[k] = s.wheels[b * kLaneWidth + k].steer_angle;
    }
    lanes::SinCos(delta, &sin_delta[b], &cos_delta[b]);
  }

  // --- 1. contact geometry and vertical tyre, wheel by wheel
  std::array<WheelContact, kMaxVehicleWheels> contact;
  std::array<TyreLanes, kBatches> tyre{};
  for (std::size_t i = 0; i < n; ++i) {
    const WheelParams& wp = params.wheels[i];
    WheelState& ws = s.wheels[i];
    WheelContact& wc = contact[i];
    TyreLanes& tl = tyre[i / kLaneWidth];
    const std::size_t k = i % kLaneWidth;
    const double sin_d = sin_delta[i / kLaneWidth][k];
    const double cos_d = cos_delta[i / kLaneWidth][k];
    wc.r_centre_B = Eigen::Vector3d(wp.position_B.x(), wp.position_B.y(), params.wheel_centre_z_B);
    wc.spin_B = Eigen::Vector3d(-sin_d, cos_d, 0.0);
    const Eigen::Vector3d spin_W = rotation * wc.spin_B;
    const Eigen::Vector3d centre_W = s.position_W + rotation * wc.r_centre_B;
    const Eigen::Vector3d centre_velocity_W = rotation * (v + w.cross(wc.r_centre_B));

    // contact axes: e_x = spin × up normalised (the wheel heading in the road plane)
    // spin_W is a unit vector: no overflow, so no hypot
    const double cos_gamma = std::sqrt(spin_W.x() * spin_W.x() + spin_W.y() * spin_W.y());
    wc.e_x = Eigen::Vector3d(spin_W.y(), -spin_W.x(), 0.0);
    if (cos_gamma > 1e-9) {
      wc.e_x /= cos_gamma;
    } else {
      wc.e_x = Eigen::Vector3d(rotation(0, 0), rotation(1, 0), 0.0).normalized();
    }
    wc.e_y = Eigen::Vector3d(-wc.e_x.y(), wc.e_x.x(), 0.0);
    const Eigen::Vector3d down_W = spin_W.cross(wc.e_x);  // in the wheel plane, towards the road

    // road under the wheel centre, enveloped over the contact length
    const RoadSample sample = road.At(centre_W.x(), centre_W.y());
    const double height = rough ? road.EnvelopedHeight(centre_W.x(), centre_W.y(), wc.e_x.x(),
                                                       wc.e_x.y(), two_a, params.contact_samples)
                                : sample.height;
    const double height_rate = (height - ws.road_height) * inv_dt;
    ws.road_height = height;

    // vertical tyre: radial deflection along the wheel plane, unilateral spring-damper
    const double safe_cos = std::max(cos_gamma, 0.1);
    const double distance = (centre_W.z() - height) / safe_cos;
    const double rho = d.unloaded_radius - distance;
    const double rho_rate = -(centre_velocity_W.z() - height_rate) / safe_cos;
    const bool in_contact = rho > 0.0;
    const double fz =
        in_contact ? std::max(0.0, d.vertical_stiffness * rho + d.vertical_damping * rho_rate)
                   : 0.0;
    if (in_contact) {
      spring_energy += 0.5 * d.vertical_stiffness * rho * rho;
      dissipated += (fz - d.vertical_stiffness * rho) * rho_rate;
    }
    const double lever = in_contact ? distance : d.unloaded_radius;
    wc.contact_W = centre_W + lever * down_W;
    wc.r_contact_B = wc.r_centre_B + lever * (rotation.transpose() * down_W);
    wc.contact_velocity_W = rotation * (v + w.cross(wc.r_contact_B));

    tl.rho[k] = in_contact ? rho : 0.0;
    tl.fz[k] = fz;
    tl.vx[k] = centre_velocity_W.dot(wc.e_x);
    tl.omega[k] = ws.spin_rate;
    tl.vsy[k] = wc.contact_velocity_W.dot(wc.e_y);
    tl.spin_z[k] = spin_W.z();
    tl.cos_gamma[k] = cos_gamma;
    tl.mirror[k] = wp.mirror_tyre ? -1.0 : 1.0;
    tl.mu[k] = std::max(sample.mu, 0.0);
    tl.yaw_rate[k] = yaw_rate_W + ws.steer_rate;
    tl.kappa[k] = ws.slip.kappa;
    tl.tan_alpha[k] = ws.slip.tan_alpha;
    tl.bore_angle[k] = ws.bore_angle;
  }

  // --- 2. the tyres, kLaneWidth wheels at a time: relaxed slips, Magic Formula, carcass
  // damping, bore torque (a lifted wheel's patch carries no force and no deflection)
  for (std::size_t b = 0; b * kLaneWidth < n; ++b) {
    const TyreLanes& tl = tyre[b];
    const LaneMask loaded = tl.fz > 0.0;
    // camber: the wheel plane's lean, atan(spin_z/cos γ) = asin(spin_z) for the unit spin axis
    const Lanes gamma = lanes::Atan(tl.spin_z / tl.cos_gamma);
    const Lanes re = EffectiveRollingRadius(params, tl.rho);
    RelaxationLanesInput relax_in;
    relax_in.vx = tl.vx;
    relax_in.slip_velocity_x = tl.vx - tl.omega * re;
    relax_in.slip_velocity_y = tl.vsy;
    ComputeRelaxationLengths(params.tyre, tl.fz, gamma, &relax_in.sigma_kappa,
                             &relax_in.sigma_alpha);
    Lanes kappa = tl.kappa;
    Lanes tan_alpha = tl.tan_alpha;
    const Lanes alpha = Step(d.relaxation_constants, relax_in, dt, &kappa, &tan_alpha);

    MagicFormulaLanesInput mf_in;
    mf_in.fz = tl.fz;
    mf_in.kappa = kappa;
    mf_in.alpha = tl.mirror * alpha;
    mf_in.tan_alpha = tl.mirror * tan_alpha;
    mf_in.gamma = tl.mirror * gamma;
    mf_in.vx = tl.vx;
    mf_in.friction_scale = tl.mu;
    const MagicFormulaLanesOutput mf = EvaluateMagicFormula(params.tyre, d.tyre_constants, mf_in);

    // carcass damping on the realised patch deflection rate (zero in steady state and
    // while the patch slides at the slip bound), limited to the friction peak
    const double min_length = params.relaxation.min_length;
    const Lanes sigma_kappa = lanes::Max(relax_in.sigma_kappa, min_length);
    const Lanes sigma_alpha = lanes::Max(relax_in.sigma_alpha, min_length);
    const Lanes ux_rate = sigma_kappa * (kappa - tl.kappa) * inv_dt;
    const Lanes uy_rate = sigma_alpha * (tan_alpha - tl.tan_alpha) * inv_dt;
    const Lanes fy_raw = tl.mirror * mf.fy;
    const Lanes limit_x = lanes::Max(lanes::Abs(mf.fx), d.peak_friction_x * tl.mu * tl.fz);
    const Lanes limit_y = lanes::Max(lanes::Abs(fy_raw), d.peak_friction_y * tl.mu * tl.fz);
    const Lanes fx = lanes::Clamp(mf.fx + d.patch_damping_x * ux_rate, -limit_x, limit_x);
    const Lanes fy = lanes::Clamp(fy_raw - d.patch_damping_y * uy_rate, -limit_y, limit_y);
    const Lanes mz = tl.mirror * mf.mz;

    // bore torque: patch twist σ_b·dφ/dt + |Vx|·φ = σ_b·(wheel yaw rate), sliding at the limit
    const Lanes z = lanes::Abs(tl.vx) * dt / d.bore_relaxation_length;
    const Lanes decay = lanes::Expm1(-z);
    const Lanes phi = lanes::Select(z > 1e-12, -decay / z, 1.0 - 0.5 * z);
    const Lanes bore_limit = tl.mu * tl.fz * d.bore_radius;
    const Lanes twist_limit = bore_limit / d.bore_stiffness;
    const Lanes twist = lanes::Clamp(tl.bore_angle * (1.0 + decay) + tl.yaw_rate * dt * phi,
                                     -twist_limit, twist_limit);
    const Lanes twist_rate = (twist - tl.bore_angle) * inv_dt;
    const Lanes bore = lanes::Clamp(-d.bore_stiffness * twist - d.bore_damping * twist_rate,
                                    -bore_limit, bore_limit);
    const Lanes patch_loss =
        -bore * tl.yaw_rate -
        0.5 * d.bore_stiffness * (twist * twist - tl.bore_angle * tl.bore_angle) * inv_dt -
        mz * tl.yaw_rate;

    for (std::size_t k = 0; k < kLaneWidth && b * kLaneWidth + k < n; ++k) {
      const std::size_t i = b * kLaneWidth + k;
      WheelState& ws = s.wheels[i];
      WheelOutput& wo = out.wheels[i];
      const bool on = loaded[k] != 0;
      ws.slip.kappa = on ? kappa[k] : 0.0;
      ws.slip.tan_alpha = on ? tan_alpha[k] : 0.0;
      ws.bore_angle = on ? twist[k] : 0.0;
      wo.fz = tl.fz[k];
      wo.fx = on ? fx[k] : 0.0;
      wo.fy = on ? fy[k] : 0.0;
      wo.mz = on ? mz[k] : 0.0;
      wo.bore_torque = on ? bore[k] : 0.0;
      wo.slip_angle = on ? alpha[k] : 0.0;
      wo.effective_radius = re[k];
      wo.camber = gamma[k];
      wo.mu = tl.mu[k];
      // rolling resistance moment, kept in the motor field until the spin DOF uses it
      wo.motor_torque = on ? mf.my[k] : 0.0;
      if (on) dissipated += patch_loss[k];
    }
  }

  // --- 3. motor, brake, spin and steering DOF, and the chassis loads, wheel by wheel
  for (std::size_t i = 0; i < n; ++i) {
    const WheelParams& wp = params.wheels[i];
    WheelState& ws = s.wheels[i];
    WheelOutput& wo = out.wheels[i];
    const WheelContact& wc = contact[i];
    const double fz = wo.fz;
    const double fx = wo.fx;
    const double fy = wo.fy;
    const double mz = wo.mz;
    const double my = wo.motor_torque;
    const double bore = wo.bore_torque;
    const double re = wo.effective_radius;
    const double omega = ws.spin_rate;
    const double vx = tyre[i / kLaneWidth].vx[i % kLaneWidth];

    // motor through the gear: losses both ways (regeneration needs ratio/η at the wheel)
    const MotorParams& motor = params.motor;
    const double demand = std::isfinite(input.motor_torque[i]) ? input.motor_torque[i] : 0.0;
    const bool regenerating = demand * omega < 0.0;
    double motor_limit = MotorTorqueLimit(motor, omega);
    if (regenerating && !motor.regenerative) motor_limit = 0.0;
    const double motor_torque = std::clamp(demand, -motor_limit, motor_limit);
    const double drive_torque = regenerating
                                    ? motor_torque * motor.gear_ratio / motor.gear_efficiency
                                    : motor_torque * motor.gear_ratio * motor.gear_efficiency;

    // spin DOF with the friction brake as discrete-time Coulomb friction
    const double spin_inertia = d.spin_inertia[i];
    const double inv_spin_inertia = d.inv_spin_inertia[i];
    const double free_torque = drive_torque - re * fx + my;
    const double omega_free = omega + dt * free_torque * inv_spin_inertia;
    const double brake_demand = std::isfinite(input.brake_torque[i]) ? input.brake_torque[i] : 0.0;
    const double brake_cap = std::clamp(brake_demand, 0.0, params.brake.max_torque);
    // below VXLOW the rolling resistance the Magic Formula fades out holds the wheel as
    // Coulomb friction, so a standing vehicle has no free rolling mode (no creep)
    const double fade = d.low_speed > 0.0 ? std::min(std::abs(vx) * inv_low_speed, 1.0) : 1.0;
    const double rolling_cap = d.rolling_resistance_arm * fz * (1.0 - fade);
    const double friction_cap = brake_cap + rolling_cap;
    const double spin_friction =
        std::clamp(spin_inertia * omega_free * inv_dt, -friction_cap, friction_cap);
    const double brake = friction_cap > 0.0 ? spin_friction * (brake_cap / friction_cap) : 0.0;
    const double omega_new = omega_free - dt * spin_friction * inv_spin_inertia;
    const double omega_mid = 0.5 * (omega + omega_new);
    dissipated += spin_friction * omega_mid;
    ws.spin_rate = omega_new;

    // steering DOF: joint damping, discrete-time Coulomb friction, hard stops
    const double steer_torque = std::isfinite(input.steer_torque[i]) ? input.steer_torque[i] : 0.0;
    const double tyre_moment = mz + bore;
    const double rate = ws.steer_rate;
    double rate_new = 0.0;
    if (!wp.steer_locked) {
      const double j = wp.steer_inertia;
      const double inv_j = d.inv_steer_inertia[i];
      const double joint_free = steer_torque + tyre_moment - wp.steer_damping * rate;
      const double rate_free = rate + dt * joint_free * inv_j;
      const double friction =
          std::clamp(j * rate_free * inv_dt, -wp.steer_friction, wp.steer_friction);
      rate_new = rate_free - dt * friction * inv_j;
      double angle = ws.steer_angle + dt * rate_new;
      if (angle > wp.max_steer_angle) {
        angle = wp.max_steer_angle;
        rate_new = std::min(rate_new, 0.0);
      } else if (angle < wp.min_steer_angle) {
        angle = wp.min_steer_angle;
        rate_new = std::max(rate_new, 0.0);
      }
      ws.steer_angle = angle;
      dissipated += wp.steer_damping * rate * rate + friction * rate_new;
    }
    const double steer_rate_mid = 0.5 * (rate + rate_new);
    // the joint passes the tyre moment on, minus what accelerates the steering inertia
    const double steer_reaction = tyre_moment - wp.steer_inertia * (rate_new - rate) * inv_dt;
    ws.steer_rate = rate_new;

    // chassis: tyre force at the contact point, joint reactions
    const Eigen::Vector3d force_W = fx * wc.e_x + fy * wc.e_y + fz * up_W;
    const Eigen::Vector3d tyre_force_B = rotation.transpose() * force_W;
    force_B += tyre_force_B;
    moment_B += wc.r_contact_B.cross(tyre_force_B);
    moment_B += (re * fx - drive_torque + spin_friction) * wc.spin_B;
    moment_B.z() += steer_reaction;

    // powers: slip as applied (the chassis sees Re·Fx about the spin axis, the wheel −Re·Fx)
    const double spin_pitch = wc.spin_B.dot(w);
    dissipated += -fx * (wc.contact_velocity_W.dot(wc.e_x) + re * spin_pitch - re * omega_mid) -
                  fy * wc.contact_velocity_W.dot(wc.e_y) - my * omega_mid;
    drive_power += drive_torque * omega_mid + steer_torque * steer_rate_mid;
    wheel_energy += 0.5 * spin_inertia * omega * omega + 0.5 * wp.steer_inertia * rate * rate;

    wo.steer_angle = ws.steer_angle;
    wo.steer_rate = ws.steer_rate;
    wo.spin_rate = ws.spin_rate;
    wo.slip_ratio = ws.slip.kappa;
    wo.motor_torque = motor_torque;
    wo.drive_torque = drive_torque;
    wo.brake_torque = -brake;
    wo.steer_torque = steer_torque;
    wo.contact_x = wc.contact_W.x();
    wo.contact_y = wc.contact_W.y();
    wo.in_contact = fz > 0.0;
    wo.motor_saturated = std::abs(demand) > motor_limit;
    if (!(fz > 0.0)) ++out.wheels_lifted;
  }

  // energies of the state at the start of the step (the instant of the forces)
  const Eigen::Matrix3d& inertia = params.inertia_B;
  out.kinetic_energy =
      0.5 * params.mass * v.squaredNorm() + 0.5 * w.dot(inertia * w) + wheel_energy;
  out.potential_energy = mg * s.position_W.z() + spring_energy;
  out.dissipated_power = dissipated;
  out.drive_power = drive_power;

  // chassis Newton–Euler in B, semi-implicit Euler: velocities first, then the pose
  const Eigen::Vector3d acceleration_B = force_B / params.mass;
  const Eigen::Vector3d v_dot = acceleration_B - w.cross(v);
  const Eigen::Vector3d w_dot = d.inertia_inverse_B * (moment_B - w.cross(inertia * w));
  const Eigen::Vector3d v_new = v + dt * v_dot;
  const Eigen::Vector3d w_new = w + dt * w_dot;
  // the half step's rotation composed with itself is the whole step's (same axis)
  const Eigen::Quaterniond half_turn = ExpMap(0.5 * dt * w_new);
  const Eigen::Quaterniond q_half = (s.orientation_WB * half_turn).normalized();
  s.orientation_WB = (q_half * half_turn).normalized();
  s.position_W += dt * (q_half * v_new);
  s.velocity_B = v_new;
  s.angular_velocity_B = w_new;
  s.time += dt;

  const Eigen::Matrix3d r_new = s.orientation_WB.toRotationMatrix();
  out.pose.x = s.position_W.x();
  out.pose.y = s.position_W.y();
  // ZYX Euler angles, the three at once: yaw = atan2(r10, r00), roll = atan2(r21, r22),
  // pitch = asin(−r20) = atan2(−r20, √(r21² + r22²))
  const Lanes angles =
      lanes::Atan2(Lanes{r_new(1, 0), r_new(2, 1),  -r_new(2, 0), 0.0},
                   Lanes{r_new(0, 0), r_new(2, 2),
                         std::sqrt(r_new(2, 1) * r_new(2, 1) + r_new(2, 2) * r_new(2, 2)), 1.0});
  out.pose.theta = angles[0];
  out.z = s.position_W.z();
  out.pitch = angles[2];
  out.roll = angles[1];
  out.twist_B = Twist2{v_new.x(), v_new.y(), w_new.z()};
  out.acceleration_B = acceleration_B;
  out.speed = std::hypot(v_new.x(), v_new.y());
  out.finite =
      IsFinite(s, n) && std::isfinite(out.dissipated_power) && std::isfinite(out.kinetic_energy);
  return out;
}

}  // namespace omnisteer::plant
