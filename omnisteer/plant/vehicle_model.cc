// The vehicle step: chassis Newton–Euler; per wheel, four wheels per lane-parallel pass
// (omnisteer/core/internal/lanes.h): contact kinematics, vertical tyre, relaxed Magic Formula forces,
// bore torque, steering and spin DOF (docs/vehicle_model.md).

#include "omnisteer/plant/vehicle_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "omnisteer/core/internal/lanes.h"
#include "omnisteer/plant/internal/vehicle_lanes.h"
#include "omnisteer/plant/tyre/internal/magic_formula_lanes.h"
#include "omnisteer/plant/tyre/internal/relaxation_lanes.h"
#include "omnisteer/plant/tyre/magic_formula.h"

namespace omnisteer::plant {

namespace {

/// Unit quaternion of the rotation vector `theta` (the exponential map). For the small turns
/// of one step (|θ| < 0.02 rad) cos(|θ|/2) and sin(|θ|/2)/|θ| are their series in |θ|²
/// (first omitted terms below 1e-20): no square root, division or reduction.
Eigen::Quaterniond ExpMap(const Eigen::Vector3d& theta) {
  const double angle2 = theta.squaredNorm();
  if (angle2 < 4e-4) {
    const double h2 = 0.25 * angle2;  // (|θ|/2)²
    const double c = 1.0 - h2 * (1.0 / 2.0 - h2 * (1.0 / 24.0 - h2 * (1.0 / 720.0)));
    const double s = 0.5 * (1.0 - h2 * (1.0 / 6.0 - h2 * (1.0 / 120.0 - h2 * (1.0 / 5040.0))));
    return Eigen::Quaterniond(c, s * theta.x(), s * theta.y(), s * theta.z());
  }
  const double angle = std::sqrt(angle2);
  Lanes sin_half;
  Lanes cos_half;
  lanes::SinCos(lanes::Splat(0.5 * angle), &sin_half, &cos_half);
  const double s = sin_half[0] / angle;
  return Eigen::Quaterniond(cos_half[0], s * theta.x(), s * theta.y(), s * theta.z());
}

/// `q` scaled to unit length. Within 1e-6 of unit length (a product of unit quaternions) one
/// Newton step of 1/√(|q|²), q·(3 − |q|²)/2, whose error (3/8)·(|q|² − 1)² is below the
/// rounding; otherwise q/|q|.
[[gnu::always_inline]] inline Eigen::Quaterniond Normalized(const Eigen::Quaterniond& q) {
  const double n2 = q.squaredNorm();
  const double e = n2 - 1.0;
  const double scale = (e < 1e-6 && e > -1e-6) ? 0.5 * (3.0 - n2) : 1.0 / std::sqrt(n2);
  return Eigen::Quaterniond(scale * q.w(), scale * q.x(), scale * q.y(), scale * q.z());
}

/// Whether the chassis state is finite (the wheels' states are checked lane by lane).
bool ChassisIsFinite(const VehicleState& s) {
  return s.position_W.allFinite() && s.velocity_B.allFinite() && s.angular_velocity_B.allFinite() &&
         s.orientation_WB.coeffs().allFinite();
}

using lanes::Select;
using lanes::SelectOrZero;
using lanes::Splat;

static_assert(kMaxVehicleWheels % kLaneWidth == 0, "every batch of wheels fills its lanes");

// the fields moved four at a time between the lanes and the wheels (lanes::Transpose)
#define OMNISTEER_NEXT_FIELD(type, a, b) (offsetof(type, b) == offsetof(type, a) + sizeof(double))
static_assert(OMNISTEER_NEXT_FIELD(WheelState, steer_angle, steer_rate) &&
              OMNISTEER_NEXT_FIELD(WheelState, steer_rate, spin_rate) &&
              offsetof(WheelState, slip) == offsetof(WheelState, spin_rate) + sizeof(double) &&
              offsetof(RelaxationState, kappa) == 0);
static_assert(OMNISTEER_NEXT_FIELD(WheelOutput, steer_angle, steer_rate) &&
              OMNISTEER_NEXT_FIELD(WheelOutput, steer_rate, spin_rate) &&
              OMNISTEER_NEXT_FIELD(WheelOutput, spin_rate, fz) &&
              OMNISTEER_NEXT_FIELD(WheelOutput, fz, fx) &&
              OMNISTEER_NEXT_FIELD(WheelOutput, fx, fy) &&
              OMNISTEER_NEXT_FIELD(WheelOutput, fy, mz) &&
              OMNISTEER_NEXT_FIELD(WheelOutput, mz, bore_torque) &&
              OMNISTEER_NEXT_FIELD(WheelOutput, bore_torque, slip_ratio) &&
              OMNISTEER_NEXT_FIELD(WheelOutput, slip_ratio, slip_angle) &&
              OMNISTEER_NEXT_FIELD(WheelOutput, slip_angle, camber) &&
              OMNISTEER_NEXT_FIELD(WheelOutput, camber, motor_torque) &&
              OMNISTEER_NEXT_FIELD(WheelOutput, motor_torque, drive_torque) &&
              OMNISTEER_NEXT_FIELD(WheelOutput, drive_torque, brake_torque) &&
              OMNISTEER_NEXT_FIELD(WheelOutput, brake_torque, steer_torque) &&
              OMNISTEER_NEXT_FIELD(WheelOutput, steer_torque, effective_radius));
#undef OMNISTEER_NEXT_FIELD

/// Four fields of four wheels: lane k of `fields[j]` to field j of wheel k, starting at
/// `first_field` of each (four consecutive doubles).
template <typename Wheel>
[[gnu::always_inline]] inline void ScatterFour(const Lanes (&fields)[4], Wheel* wheels,
                                               double Wheel::*first_field) {
  Lanes per_wheel[4];
  lanes::Transpose(fields[0], fields[1], fields[2], fields[3], per_wheel);
  for (int k = 0; k < 4; ++k) lanes::Store(per_wheel[k], &(wheels[k].*first_field));
}

/// The three components of a vector per lane.
struct Vec3Lanes {
  Lanes x{}, y{}, z{};
};

/// R·u per lane for one rotation matrix R.
[[gnu::always_inline]] inline Vec3Lanes Rotate(const Eigen::Matrix3d& r, const Vec3Lanes& u) {
  return {r(0, 0) * u.x + r(0, 1) * u.y + r(0, 2) * u.z,
          r(1, 0) * u.x + r(1, 1) * u.y + r(1, 2) * u.z,
          r(2, 0) * u.x + r(2, 1) * u.y + r(2, 2) * u.z};
}

/// Rᵀ·u per lane.
[[gnu::always_inline]] inline Vec3Lanes RotateBack(const Eigen::Matrix3d& r, const Vec3Lanes& u) {
  return {r(0, 0) * u.x + r(1, 0) * u.y + r(2, 0) * u.z,
          r(0, 1) * u.x + r(1, 1) * u.y + r(2, 1) * u.z,
          r(0, 2) * u.x + r(1, 2) * u.y + r(2, 2) * u.z};
}

/// v + w × r per lane (velocity of a body point r for the body twist v, w).
[[gnu::always_inline]] inline Vec3Lanes PointVelocity(const Eigen::Vector3d& v,
                                                      const Eigen::Vector3d& w,
                                                      const Vec3Lanes& r) {
  return {v.x() + (w.y() * r.z - w.z() * r.y), v.y() + (w.z() * r.x - w.x() * r.z),
          v.z() + (w.x() * r.y - w.y() * r.x)};
}

}  // namespace

VehicleOutput Step(const VehicleModel& model, const Road& road, const VehicleInput& input,
                   double dt, VehicleState* state) noexcept {
  VehicleOutput out;
  Step(model, road, input, dt, state, &out);
  return out;
}

namespace {

/// The step, with the energy terms (kinetic and potential energy, dissipated and drive power)
/// where `kEnergies`.
template <bool kEnergies>
void StepImpl(const VehicleModel& model, const Road& road, const VehicleInput& input, double dt,
              VehicleState* state, VehicleOutput* output) noexcept {
  VehicleOutput& out = *output;
  const VehicleParams& params = model.params();
  const VehicleDerived& d = model.derived();
  const std::size_t n = std::min(params.wheels.size(), kMaxVehicleWheels);
  out.wheel_count = static_cast<int>(n);
  out.wheels_lifted = 0;
  if (n == 0 || !(dt > 0.0) || !std::isfinite(dt)) {
    out.finite = false;
    return;
  }
  VehicleState& s = *state;
  const Eigen::Matrix3d rotation = s.orientation_WB.toRotationMatrix();
  const Eigen::Vector3d v = s.velocity_B;
  const Eigen::Vector3d w = s.angular_velocity_B;
  const double mg = params.mass * params.gravity;

  Eigen::Vector3d force_B = rotation.transpose() * Eigen::Vector3d(0.0, 0.0, -mg);
  double dissipated = 0.0;
  // the wheels' forces, moments, powers and energies, summed per lane over the batches and
  // over the lanes at the end
  Vec3Lanes wheel_force_B;
  Vec3Lanes wheel_moment_B;
  Lanes dissipated_lanes{};
  Lanes drive_power_lanes{};
  Lanes spring_energy_lanes{};
  Lanes wheel_energy_lanes{};
  LaneMask wheels_finite = ~LaneMask{};

  // aerodynamic drag at the CoG (no wind)
  if (params.air_drag_area > 0.0) {
    const double speed = v.norm();
    const double k = 0.5 * params.air_density * params.air_drag_area;
    force_B -= k * speed * v;
    if constexpr (kEnergies) dissipated += k * speed * speed * speed;
  }
  const double yaw_rate_W = (rotation * w).z();
  const double two_a = 2.0 * d.contact_half_length;
  const bool rough = road.spec().rough;
  // a flat road with one μ (Road::IsUniform) is the same under every wheel
  const bool uniform_road = road.IsUniform();
  const RoadSample uniform = uniform_road ? road.UniformSample() : RoadSample{0.0, 0.0};
  const double inv_dt = 1.0 / dt;
  const double inv_low_speed = d.low_speed > 0.0 ? 1.0 / d.low_speed : 0.0;
  const double bore_decay_rate = dt / d.bore_relaxation_length;  // z = |Vx|·dt/σ_b per |Vx|
  const double inv_bore_stiffness = 1.0 / d.bore_stiffness;
  const MotorParams& motor = params.motor;
  const double drive_gain = motor.gear_ratio * motor.gear_efficiency;
  const double regen_gain = motor.gear_ratio / motor.gear_efficiency;

  // kLaneWidth wheels at a time; every formula acts on each lane (wheel) on its own
  for (std::size_t b = 0; b * kLaneWidth < n; ++b) {
    const WheelLanes& wl = d.wheel_lanes[b];
    const std::size_t first = b * kLaneWidth;
    const std::size_t count = std::min<std::size_t>(kLaneWidth, n - first);

    // the state and the inputs of these wheels (a batch's lanes are always within the
    // arrays; inactive lanes are set to 0)
    const WheelState* wheel_states = &s.wheels[first];
    Lanes first_four[4];  // δ, δ̇, Ω, κ' of the four wheels
    lanes::Transpose(lanes::Load(&wheel_states[0].steer_angle),
                     lanes::Load(&wheel_states[1].steer_angle),
                     lanes::Load(&wheel_states[2].steer_angle),
                     lanes::Load(&wheel_states[3].steer_angle), first_four);
    Lanes delta = first_four[0], rate = first_four[1], omega = first_four[2],
          kappa0 = first_four[3];
    Lanes tan_alpha0, bore0, road_height0;
#pragma GCC unroll 4
    for (std::size_t k = 0; k < kLaneWidth; ++k) {
      tan_alpha0[k] = wheel_states[k].slip.tan_alpha;
      bore0[k] = wheel_states[k].bore_angle;
      road_height0[k] = wheel_states[k].road_height;
    }
    Lanes steer_in = lanes::Load(&input.steer_torque[first]);
    Lanes motor_in = lanes::Load(&input.motor_torque[first]);
    Lanes brake_in = lanes::Load(&input.brake_torque[first]);
    // a joint the input holds (a seized joint) is locked as the model's locked ones are
    LaneMask steer_free = wl.steer_free;
#pragma GCC unroll 4
    for (std::size_t k = 0; k < kLaneWidth; ++k) {
      if (input.steer_held[first + k]) steer_free[k] = 0;
    }
    if (count < kLaneWidth) {
      for (Lanes* x : {&delta, &rate, &omega, &kappa0, &tan_alpha0, &bore0, &road_height0,
                       &steer_in, &motor_in, &brake_in}) {
        *x = SelectOrZero(wl.active, *x);
      }
    }

    // --- 1. contact geometry and vertical tyre
    Lanes sin_d;
    Lanes cos_d;
    lanes::SinCos(delta, &sin_d, &cos_d);
    const Vec3Lanes spin_B{-sin_d, cos_d, Splat(0.0)};
    const Vec3Lanes spin_W = Rotate(rotation, spin_B);
    const Vec3Lanes r_centre_B{wl.x, wl.y, Splat(d.wheel_centre_z_B)};
    Vec3Lanes centre_W = Rotate(rotation, r_centre_B);
    centre_W.x += s.position_W.x();
    centre_W.y += s.position_W.y();
    centre_W.z += s.position_W.z();
    const Vec3Lanes centre_velocity_W = Rotate(rotation, PointVelocity(v, w, r_centre_B));

    // contact axes: e_x = spin × up normalised (the wheel heading in the road plane);
    // spin_W is a unit vector: no overflow, so no hypot
    const Lanes cos_gamma = lanes::Sqrt(spin_W.x * spin_W.x + spin_W.y * spin_W.y);
    const LaneMask leaning = cos_gamma > 1e-9;
    const Lanes inv_cos_gamma = 1.0 / cos_gamma;
    Lanes ex_x = spin_W.y * inv_cos_gamma;
    Lanes ex_y = -spin_W.x * inv_cos_gamma;
    if (lanes::Any(~leaning)) {
      // a spin axis standing vertical (γ = ±90°): the body's x-axis is the wheel heading
      const double norm =
          std::sqrt(rotation(0, 0) * rotation(0, 0) + rotation(1, 0) * rotation(1, 0));
      ex_x = Select(leaning, ex_x, Splat(rotation(0, 0) / norm));
      ex_y = Select(leaning, ex_y, Splat(rotation(1, 0) / norm));
    }
    const Lanes ey_x = -ex_y;
    const Lanes ey_y = ex_x;
    // spin_W × e_x: in the wheel plane, towards the road
    const Vec3Lanes down_W{-spin_W.z * ex_y, spin_W.z * ex_x, spin_W.x * ex_y - spin_W.y * ex_x};

    // road under the wheel centre, enveloped over the contact length
    Lanes height = Splat(uniform.height);
    Lanes mu = Splat(std::max(uniform.mu, 0.0));
    if (!uniform_road) {
      for (std::size_t k = 0; k < count; ++k) {
        const double x = centre_W.x[k];
        const double y = centre_W.y[k];
        height[k] =
            rough ? road.EnvelopedHeight(x, y, ex_x[k], ex_y[k], two_a, params.contact_samples)
                  : road.Height(x, y);
        mu[k] = std::max(road.Friction(x, y), 0.0);
      }
    }
    {
      // an injected friction (NaN, the default, keeps the road's)
      const Lanes mu_override = lanes::Load(&input.friction_override[first]);
      mu = Select(lanes::IsFinite(mu_override), lanes::Max(mu_override, 0.0), mu);
    }
    const Lanes height_rate = (height - road_height0) * inv_dt;

    // vertical tyre: radial deflection along the wheel plane, unilateral spring-damper
    const Lanes inv_safe_cos = 1.0 / lanes::Max(cos_gamma, 0.1);
    const Lanes distance = (centre_W.z - height) * inv_safe_cos;
    const Lanes rho = d.unloaded_radius - distance;
    const Lanes rho_rate = -(centre_velocity_W.z - height_rate) * inv_safe_cos;
    const LaneMask in_contact = (rho > 0.0) & wl.active;
    const Lanes fz = SelectOrZero(
        in_contact,
        lanes::Max(Splat(0.0), d.vertical_stiffness * rho + d.vertical_damping * rho_rate));
    if constexpr (kEnergies) {
      spring_energy_lanes += SelectOrZero(in_contact, 0.5 * d.vertical_stiffness * rho * rho);
      dissipated_lanes += SelectOrZero(in_contact, (fz - d.vertical_stiffness * rho) * rho_rate);
    }
    const Lanes lever = Select(in_contact, distance, Splat(d.unloaded_radius));
    const Vec3Lanes contact_W{centre_W.x + lever * down_W.x, centre_W.y + lever * down_W.y,
                              centre_W.z + lever * down_W.z};
    const Vec3Lanes down_B = RotateBack(rotation, down_W);
    const Vec3Lanes r_contact_B{r_centre_B.x + lever * down_B.x, r_centre_B.y + lever * down_B.y,
                                r_centre_B.z + lever * down_B.z};
    const Vec3Lanes contact_velocity_W = Rotate(rotation, PointVelocity(v, w, r_contact_B));
    const Lanes vx = centre_velocity_W.x * ex_x + centre_velocity_W.y * ex_y;
    const Lanes vsy = contact_velocity_W.x * ey_x + contact_velocity_W.y * ey_y;
    const Lanes wheel_yaw_rate = yaw_rate_W + rate;

    // --- 2. the tyre: relaxed slips, Magic Formula, carcass damping, bore torque (a lifted
    // wheel's patch carries no force and no deflection)
    const LaneMask loaded = fz > 0.0;
    // camber: the wheel plane's lean, atan(spin_z/cos γ) = asin(spin_z) for the unit spin axis
    // (its atan and the rolling radius's at once where a register holds eight lanes)
    const Lanes camber_tan = spin_W.z * inv_cos_gamma;
    const Lanes deflection = SelectOrZero(in_contact, rho);
    Lanes gamma;
    Lanes re;
    if (EffectiveRollingRadiusHasAtan(params)) {
      Lanes atan_of_argument;
      lanes::AtanOfBoth(camber_tan, EffectiveRollingRadiusAtanArgument(params, deflection), &gamma,
                        &atan_of_argument);
      re = EffectiveRollingRadius(params, deflection, atan_of_argument);
    } else {
      gamma = lanes::Atan(camber_tan);
      re = EffectiveRollingRadius(params, deflection);
    }
    RelaxationLanesInput relax_in;
    relax_in.vx = vx;
    relax_in.slip_velocity_x = vx - omega * re;
    relax_in.slip_velocity_y = vsy;
    ComputeRelaxationLengths(params.tyre, fz, gamma, &relax_in.sigma_kappa, &relax_in.sigma_alpha);
    Lanes kappa = kappa0;
    Lanes tan_alpha = tan_alpha0;
    const Lanes alpha = Step(d.relaxation_constants, relax_in, dt, &kappa, &tan_alpha);

    MagicFormulaLanesInput mf_in;
    mf_in.fz = fz;
    mf_in.kappa = kappa;
    mf_in.alpha = wl.mirror * alpha;
    mf_in.tan_alpha = wl.mirror * tan_alpha;
    mf_in.gamma = wl.mirror * gamma;
    mf_in.vx = vx;
    mf_in.friction_scale = mu;
    const MagicFormulaLanesOutput mf = EvaluateMagicFormula(d.tyre, mf_in);

    // carcass damping on the realised patch deflection rate (zero in steady state and
    // while the patch slides at the slip bound), limited to the friction peak
    const double min_length = params.relaxation.min_length;
    const Lanes sigma_kappa = lanes::Max(relax_in.sigma_kappa, min_length);
    const Lanes sigma_alpha = lanes::Max(relax_in.sigma_alpha, min_length);
    const Lanes ux_rate = sigma_kappa * (kappa - kappa0) * inv_dt;
    const Lanes uy_rate = sigma_alpha * (tan_alpha - tan_alpha0) * inv_dt;
    const Lanes fy_raw = wl.mirror * mf.fy;
    const Lanes limit_x = lanes::Max(lanes::Abs(mf.fx), d.peak_friction_x * mu * fz);
    const Lanes limit_y = lanes::Max(lanes::Abs(fy_raw), d.peak_friction_y * mu * fz);
    const Lanes fx =
        SelectOrZero(loaded, lanes::Clamp(mf.fx + d.patch_damping_x * ux_rate, -limit_x, limit_x));
    const Lanes fy =
        SelectOrZero(loaded, lanes::Clamp(fy_raw - d.patch_damping_y * uy_rate, -limit_y, limit_y));
    const Lanes mz = SelectOrZero(loaded, wl.mirror * mf.mz);
    const Lanes my = SelectOrZero(loaded, mf.my);

    // bore torque: patch twist σ_b·dφ/dt + |Vx|·φ = σ_b·(wheel yaw rate), sliding at the limit
    const Lanes z = lanes::Abs(vx) * bore_decay_rate;
    Lanes decay;
    Lanes phi;
    lanes::ExpDecay(z, &decay, &phi);
    const Lanes bore_limit = mu * fz * d.bore_radius;
    const Lanes twist_limit = bore_limit * inv_bore_stiffness;
    const Lanes twist = SelectOrZero(
        loaded,
        lanes::Clamp(bore0 * (1.0 + decay) + wheel_yaw_rate * dt * phi, -twist_limit, twist_limit));
    const Lanes twist_rate = (twist - bore0) * inv_dt;
    const Lanes bore =
        SelectOrZero(loaded, lanes::Clamp(-d.bore_stiffness * twist - d.bore_damping * twist_rate,
                                          -bore_limit, bore_limit));
    if constexpr (kEnergies) {
      dissipated_lanes += SelectOrZero(
          loaded, -bore * wheel_yaw_rate -
                      0.5 * d.bore_stiffness * (twist * twist - bore0 * bore0) * inv_dt -
                      mz * wheel_yaw_rate);
    }

    // --- 3. motor through the gear: losses both ways (regeneration needs ratio/η at the wheel)
    const Lanes demand = SelectOrZero(lanes::IsFinite(motor_in), motor_in);
    // regenerating: torque against the rotation; at a standstill (|Ω| below 1e-6 rad/s) no
    // power flows and the gear passes the torque as when driving, so that rounding noise in a
    // held wheel's Ω cannot switch the gear's efficiency between ratio·η and ratio/η every step
    const LaneMask regenerating = (demand * omega < 0.0) & (lanes::Abs(omega) > 1e-6);
    Lanes motor_limit = MotorTorqueLimit(motor, omega);
    if (!motor.regenerative) motor_limit = Select(regenerating, Splat(0.0), motor_limit);
    const Lanes motor_torque = lanes::Clamp(demand, -motor_limit, motor_limit);
    const Lanes drive_torque =
        motor_torque * Select(regenerating, Splat(regen_gain), Splat(drive_gain));

    // spin DOF with the friction brake as discrete-time Coulomb friction
    const Lanes free_torque = drive_torque - re * fx + my;
    const Lanes omega_free = omega + dt * free_torque * wl.inv_spin_inertia;
    const Lanes brake_demand = SelectOrZero(lanes::IsFinite(brake_in), brake_in);
    const Lanes brake_cap = lanes::Clamp(brake_demand, 0.0, params.brake.max_torque);
    // below VXLOW the rolling resistance the Magic Formula fades out holds the wheel as
    // Coulomb friction, so a standing vehicle has no free rolling mode (no creep)
    const Lanes fade =
        d.low_speed > 0.0 ? lanes::Min(lanes::Abs(vx) * inv_low_speed, 1.0) : Splat(1.0);
    const Lanes rolling_cap = d.rolling_resistance_arm * fz * (1.0 - fade);
    const Lanes friction_cap = brake_cap + rolling_cap;
    const Lanes spin_friction =
        lanes::Clamp(wl.spin_inertia * omega_free * inv_dt, -friction_cap, friction_cap);
    const Lanes brake =
        SelectOrZero(friction_cap > 0.0, spin_friction * (brake_cap / friction_cap));
    const Lanes omega_new = omega_free - dt * spin_friction * wl.inv_spin_inertia;
    const Lanes omega_mid = 0.5 * (omega + omega_new);
    if constexpr (kEnergies) dissipated_lanes += spin_friction * omega_mid;

    // steering DOF: joint damping, discrete-time Coulomb friction, hard stops
    const Lanes steer_torque = SelectOrZero(lanes::IsFinite(steer_in), steer_in);
    const Lanes tyre_moment = mz + bore;
    const Lanes joint_free = steer_torque + tyre_moment - wl.steer_damping * rate;
    const Lanes rate_free = rate + dt * joint_free * wl.inv_steer_inertia;
    const Lanes joint_friction =
        lanes::Clamp(wl.steer_inertia * rate_free * inv_dt, -wl.steer_friction, wl.steer_friction);
    const Lanes rate_slid = rate_free - dt * joint_friction * wl.inv_steer_inertia;
    const Lanes angle = delta + dt * rate_slid;
    const LaneMask past_max = angle > wl.max_steer_angle;
    const LaneMask past_min = angle < wl.min_steer_angle;
    const Lanes angle_stopped =
        Select(past_max, wl.max_steer_angle, Select(past_min, wl.min_steer_angle, angle));
    const Lanes rate_stopped = Select(past_max, lanes::Min(rate_slid, 0.0),
                                      Select(past_min, lanes::Max(rate_slid, 0.0), rate_slid));
    const Lanes rate_new = SelectOrZero(steer_free, rate_stopped);
    const Lanes angle_new = Select(steer_free, angle_stopped, delta);
    if constexpr (kEnergies) {
      dissipated_lanes +=
          SelectOrZero(steer_free, wl.steer_damping * rate * rate + joint_friction * rate_new);
    }
    // the joint passes the tyre moment on, minus what accelerates the steering inertia
    const Lanes steer_reaction = tyre_moment - wl.steer_inertia * (rate_new - rate) * inv_dt;

    // chassis: tyre force at the contact point, joint reactions
    const Vec3Lanes force_W{fx * ex_x + fy * ey_x, fx * ex_y + fy * ey_y, fz};
    const Vec3Lanes tyre_force_B = RotateBack(rotation, force_W);
    const Lanes spin_moment = re * fx - drive_torque + spin_friction;
    wheel_force_B.x += tyre_force_B.x;
    wheel_force_B.y += tyre_force_B.y;
    wheel_force_B.z += tyre_force_B.z;
    wheel_moment_B.x +=
        r_contact_B.y * tyre_force_B.z - r_contact_B.z * tyre_force_B.y + spin_moment * spin_B.x;
    wheel_moment_B.y +=
        r_contact_B.z * tyre_force_B.x - r_contact_B.x * tyre_force_B.z + spin_moment * spin_B.y;
    wheel_moment_B.z +=
        r_contact_B.x * tyre_force_B.y - r_contact_B.y * tyre_force_B.x + steer_reaction;

    if constexpr (kEnergies) {
      // powers: slip as applied (the chassis sees Re·Fx about the spin axis, the wheel −Re·Fx)
      const Lanes spin_pitch = spin_B.x * w.x() + spin_B.y * w.y();
      const Lanes contact_vx = contact_velocity_W.x * ex_x + contact_velocity_W.y * ex_y;
      const Lanes steer_rate_mid = 0.5 * (rate + rate_new);
      dissipated_lanes +=
          -fx * (contact_vx + re * spin_pitch - re * omega_mid) - fy * vsy - my * omega_mid;
      drive_power_lanes += drive_torque * omega_mid + steer_torque * steer_rate_mid;
      wheel_energy_lanes +=
          0.5 * wl.spin_inertia * omega * omega + 0.5 * wl.steer_inertia * rate * rate;
    }

    // the new state and the outputs of these wheels (a lifted wheel keeps no slip)
    const Lanes kappa_kept = SelectOrZero(loaded, kappa);
    const Lanes tan_alpha_kept = SelectOrZero(loaded, tan_alpha);
    const Lanes alpha_kept = SelectOrZero(loaded, alpha);
    const Lanes brake_out = -brake;
    const LaneMask saturated = lanes::Abs(demand) > motor_limit;
    wheels_finite &= lanes::IsFinite(angle_new) & lanes::IsFinite(rate_new) &
                     lanes::IsFinite(omega_new) & lanes::IsFinite(kappa_kept) &
                     lanes::IsFinite(tan_alpha_kept) & lanes::IsFinite(twist);
    // four fields at a time through a transpose: straight into the arrays for a full batch,
    // else into rows of which the wheels there are are copied
    const auto write = [&](WheelState* ws, WheelOutput* wo) {
      ScatterFour({angle_new, rate_new, omega_new, kappa_kept}, ws, &WheelState::steer_angle);
      ScatterFour({angle_new, rate_new, omega_new, fz}, wo, &WheelOutput::steer_angle);
      ScatterFour({fx, fy, mz, bore}, wo, &WheelOutput::fx);
      ScatterFour({kappa_kept, alpha_kept, gamma, motor_torque}, wo, &WheelOutput::slip_ratio);
      ScatterFour({drive_torque, brake_out, steer_torque, re}, wo, &WheelOutput::drive_torque);
#pragma GCC unroll 4
      for (std::size_t k = 0; k < kLaneWidth; ++k) {
        ws[k].slip.tan_alpha = tan_alpha_kept[k];
        ws[k].bore_angle = twist[k];
        ws[k].road_height = height[k];
        wo[k].mu = mu[k];
        wo[k].contact_x = contact_W.x[k];
        wo[k].contact_y = contact_W.y[k];
        wo[k].in_contact = loaded[k] != 0;
        wo[k].motor_saturated = saturated[k] != 0;
      }
    };
    if (count == kLaneWidth) {
      write(&s.wheels[first], &out.wheels[first]);
    } else {
      std::array<WheelState, kLaneWidth> state_rows;
      std::array<WheelOutput, kLaneWidth> output_rows;
      write(state_rows.data(), output_rows.data());
      for (std::size_t k = 0; k < count; ++k) {
        s.wheels[first + k] = state_rows[k];
        out.wheels[first + k] = output_rows[k];
      }
    }
    for (std::size_t k = 0; k < count; ++k) out.wheels_lifted += loaded[k] != 0 ? 0 : 1;
    wheels_finite |= ~wl.active;
  }
  const Lanes forces =
      lanes::Sums(wheel_force_B.x, wheel_force_B.y, wheel_force_B.z, wheel_moment_B.x);
  const Lanes moments_powers =
      lanes::Sums(wheel_moment_B.y, wheel_moment_B.z, dissipated_lanes, drive_power_lanes);
  force_B += Eigen::Vector3d(forces[0], forces[1], forces[2]);
  const Eigen::Vector3d moment_B(forces[3], moments_powers[0], moments_powers[1]);
  const Eigen::Matrix3d& inertia = params.inertia_B;
  if constexpr (kEnergies) {
    // energies of the state at the start of the step (the instant of the forces)
    const Lanes energies = lanes::Sums(spring_energy_lanes, wheel_energy_lanes, Lanes{}, Lanes{});
    out.kinetic_energy =
        0.5 * params.mass * v.squaredNorm() + 0.5 * w.dot(inertia * w) + energies[1];
    out.potential_energy = mg * s.position_W.z() + energies[0];
    out.dissipated_power = dissipated + moments_powers[2];
    out.drive_power = moments_powers[3];
  } else {
    out.kinetic_energy = out.potential_energy = out.dissipated_power = out.drive_power = 0.0;
  }

  // chassis Newton–Euler in B, semi-implicit Euler: velocities first, then the pose
  const Eigen::Vector3d acceleration_B = force_B / params.mass;
  const Eigen::Vector3d v_dot = acceleration_B - w.cross(v);
  const Eigen::Vector3d w_dot = d.inertia_inverse_B * (moment_B - w.cross(inertia * w));
  const Eigen::Vector3d v_new = v + dt * v_dot;
  const Eigen::Vector3d w_new = w + dt * w_dot;
  // the half step's rotation composed with itself is the whole step's (same axis)
  const Eigen::Quaterniond half_turn = ExpMap(0.5 * dt * w_new);
  const Eigen::Quaterniond q_half = Normalized(s.orientation_WB * half_turn);
  s.orientation_WB = Normalized(q_half * half_turn);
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
      lanes::Atan2(Lanes{r_new(1, 0), r_new(2, 1), -r_new(2, 0), 0.0},
                   Lanes{r_new(0, 0), r_new(2, 2),
                         std::sqrt(r_new(2, 1) * r_new(2, 1) + r_new(2, 2) * r_new(2, 2)), 1.0});
  out.pose.theta = angles[0];
  out.z = s.position_W.z();
  out.pitch = angles[2];
  out.roll = angles[1];
  out.twist_B = Twist2{v_new.x(), v_new.y(), w_new.z()};
  out.acceleration_B = acceleration_B;
  out.speed = std::sqrt(v_new.x() * v_new.x() + v_new.y() * v_new.y());
  out.finite = ChassisIsFinite(s) && !lanes::Any(~wheels_finite) &&
               std::isfinite(out.dissipated_power) && std::isfinite(out.kinetic_energy);
}

}  // namespace

void Step(const VehicleModel& model, const Road& road, const VehicleInput& input, double dt,
          VehicleState* state, VehicleOutput* output, Energies energies) noexcept {
  if (energies == Energies::kComputed) {
    StepImpl<true>(model, road, input, dt, state, output);
  } else {
    StepImpl<false>(model, road, input, dt, state, output);
  }
}

VehicleOutput OutputAtState(const VehicleModel& model, const Road& road,
                            const VehicleInput& input, double dt,
                            const VehicleState& state) noexcept {
  VehicleState next = state;
  VehicleOutput out;
  Step(model, road, input, dt, &next, &out, Energies::kSkipped);
  // the kinematics of the instant itself, not of the step's end
  const Eigen::Matrix3d r = state.orientation_WB.toRotationMatrix();
  out.pose.x = state.position_W.x();
  out.pose.y = state.position_W.y();
  out.pose.theta = std::atan2(r(1, 0), r(0, 0));
  out.z = state.position_W.z();
  out.roll = std::atan2(r(2, 1), r(2, 2));
  out.pitch = std::atan2(-r(2, 0), std::sqrt(r(2, 1) * r(2, 1) + r(2, 2) * r(2, 2)));
  out.twist_B = Twist2{state.velocity_B.x(), state.velocity_B.y(), state.angular_velocity_B.z()};
  out.speed = std::sqrt(state.velocity_B.x() * state.velocity_B.x() +
                        state.velocity_B.y() * state.velocity_B.y());
  for (int i = 0; i < out.wheel_count; ++i) {
    out.wheels[i].steer_angle = state.wheels[i].steer_angle;
    out.wheels[i].steer_rate = state.wheels[i].steer_rate;
    out.wheels[i].spin_rate = state.wheels[i].spin_rate;
  }
  return out;
}

}  // namespace omnisteer::plant
