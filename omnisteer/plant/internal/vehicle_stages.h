#pragma once
/// @file
/// The stages of the vehicle step (omnisteer/plant/vehicle_model.h, docs/vehicle_model.md), in
/// the order the step runs them for each batch of kLaneWidth wheels:
///
///   1. `Contact`       contact geometry and the vertical tyre: wheel axes, road under the
///                      wheel, deflection and load, contact point and its velocity;
///   2. `Slips`         camber, rolling radius, the relaxed (transient) slips;
///   3. `TyreForces`    the Magic Formula, carcass damping and the bore torque;
///   4. `WheelDynamics` motor through the gear, the spin DOF with the brake, the steering DOF;
///   5. `AddWheelLoads` the tyre force and the joint reactions on the chassis;
///
/// and then once for the chassis:
///
///   6. `IntegrateChassis` Newton–Euler in B and the semi-implicit Euler step of the pose.
///
/// Each stage is a pure function of its inputs (inline: the step's code is the same as one
/// function's). Internal to the library (lane vectors in their arguments; not installed); the
/// unit tests of plant_vehicle_stages_test check each one on its own.

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "omnisteer/core/internal/lanes.h"
#include "omnisteer/plant/internal/vehicle_lanes.h"
#include "omnisteer/plant/tyre/internal/magic_formula_lanes.h"
#include "omnisteer/plant/tyre/internal/relaxation_lanes.h"
#include "omnisteer/plant/vehicle_model.h"

namespace omnisteer::plant::stages {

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

/// What every wheel of one step shares: the model, the road, the chassis state at the start
/// of the step and the step's constants.
struct StepContext {
  const VehicleParams& params;
  const VehicleDerived& derived;
  const Road& road;
  Eigen::Matrix3d rotation;      ///< R_WB at the start of the step
  Eigen::Vector3d position_W;    ///< CoG [m]
  Eigen::Vector3d v;             ///< CoG velocity in B [m/s]
  Eigen::Vector3d w;             ///< angular velocity in B [rad/s]
  double yaw_rate_W = 0.0;       ///< (R·w)_z [rad/s]
  double dt = 0.0;               ///< [s]
  double inv_dt = 0.0;           ///< 1/dt [1/s]
  double two_a = 0.0;            ///< contact length 2a [m]
  bool rough = false;            ///< the road has a rough profile (enveloped over 2a)
  bool uniform_road = false;     ///< flat with one μ everywhere (Road::IsUniform)
  RoadSample uniform{0.0, 0.0};  ///< the road's sample when uniform
  double inv_low_speed = 0.0;    ///< 1/VXLOW (0: no fade)
  double bore_decay_rate = 0.0;  ///< dt/σ_bore [s/m]
  double inv_bore_stiffness = 0.0;  ///< 1/k_bore [rad/(N m)]
  double drive_gain = 0.0;          ///< gear ratio · η (driving)
  double regen_gain = 0.0;          ///< gear ratio / η (regenerating)
};

/// The context of a step from `state` of length `dt` (> 0).
[[nodiscard]] inline StepContext MakeStepContext(const VehicleModel& model, const Road& road,
                                                 const VehicleState& state, double dt) noexcept {
  const VehicleParams& params = model.params();
  const VehicleDerived& d = model.derived();
  StepContext c{params, d, road, state.orientation_WB.toRotationMatrix(), state.position_W,
                state.velocity_B, state.angular_velocity_B};
  c.yaw_rate_W = (c.rotation * c.w).z();
  c.dt = dt;
  c.two_a = 2.0 * d.contact_half_length;
  c.rough = road.spec().rough;
  c.uniform_road = road.IsUniform();
  c.uniform = c.uniform_road ? road.UniformSample() : RoadSample{0.0, 0.0};
  c.inv_dt = 1.0 / dt;
  c.inv_low_speed = d.low_speed > 0.0 ? 1.0 / d.low_speed : 0.0;
  c.bore_decay_rate = dt / d.bore_relaxation_length;  // z = |Vx|·dt/σ_b per |Vx|
  c.inv_bore_stiffness = 1.0 / d.bore_stiffness;
  const MotorParams& motor = params.motor;
  c.drive_gain = motor.gear_ratio * motor.gear_efficiency;
  c.regen_gain = motor.gear_ratio / motor.gear_efficiency;
  return c;
}

/// The state and the inputs of one batch of wheels (inactive lanes 0).
struct WheelBatch {
  Lanes delta{}, rate{}, omega{};      ///< δ [rad], δ̇ [rad/s], Ω [rad/s]
  Lanes kappa0{}, tan_alpha0{};        ///< transient slips at the start of the step
  Lanes bore0{};                       ///< patch twist at the start [rad]
  Lanes road_height0{};                ///< road height of the last step [m]
  Lanes steer_in{}, motor_in{}, brake_in{};  ///< the input torques as given [N m]
  Lanes friction_override{};           ///< the input's μ (NaN: the road's)
  LaneMask steer_free{};               ///< the joint moves (not locked, not held)
};

/// Stage 1: contact geometry and vertical tyre of one batch.
struct ContactLanes {
  Vec3Lanes spin_B;            ///< spin axis in B
  Lanes ex_x{}, ex_y{};        ///< contact x-axis (heading in the road plane) in W
  Lanes ey_x{}, ey_y{};        ///< contact y-axis in W
  Lanes cos_gamma{};           ///< |spin axis in the road plane| = cos γ
  Lanes inv_cos_gamma{};       ///< 1/cos γ
  Lanes camber_tan{};          ///< tan γ = spin_z/cos γ
  Lanes height{};              ///< road height under the wheel (enveloped) [m]
  Lanes mu{};                  ///< friction at the patch
  Lanes rho{}, rho_rate{};     ///< radial deflection [m] and its rate [m/s]
  LaneMask in_contact{};       ///< ρ > 0 (active lanes only)
  Lanes fz{};                  ///< vertical load [N], ≥ 0
  Vec3Lanes contact_W;         ///< contact point in W [m]
  Vec3Lanes r_contact_B;       ///< contact point in B relative to the CoG [m]
  Vec3Lanes contact_velocity_W;  ///< [m/s]
  Lanes vx{};                  ///< wheel-centre velocity along the heading [m/s]
  Lanes vsy{};                 ///< contact-point velocity across the heading [m/s]
  Lanes wheel_yaw_rate{};      ///< yaw rate of the wheel (chassis + steering) [rad/s]
};

[[gnu::always_inline]] inline ContactLanes Contact(const StepContext& c, const WheelLanes& wl,
                                                   const WheelBatch& in,
                                                   std::size_t count) noexcept {
  using lanes::Select;
  using lanes::SelectOrZero;
  using lanes::Splat;
  const VehicleDerived& d = c.derived;
  const Eigen::Matrix3d& rotation = c.rotation;
  ContactLanes k;
  Lanes sin_d;
  Lanes cos_d;
  lanes::SinCos(in.delta, &sin_d, &cos_d);
  k.spin_B = Vec3Lanes{-sin_d, cos_d, Splat(0.0)};
  const Vec3Lanes spin_W = Rotate(rotation, k.spin_B);
  const Vec3Lanes r_centre_B{wl.x, wl.y, Splat(d.wheel_centre_z_B)};
  Vec3Lanes centre_W = Rotate(rotation, r_centre_B);
  centre_W.x += c.position_W.x();
  centre_W.y += c.position_W.y();
  centre_W.z += c.position_W.z();
  const Vec3Lanes centre_velocity_W = Rotate(rotation, PointVelocity(c.v, c.w, r_centre_B));

  // contact axes: e_x = spin × up normalised (the wheel heading in the road plane);
  // spin_W is a unit vector: no overflow, so no hypot
  k.cos_gamma = lanes::Sqrt(spin_W.x * spin_W.x + spin_W.y * spin_W.y);
  const LaneMask leaning = k.cos_gamma > 1e-9;
  k.inv_cos_gamma = 1.0 / k.cos_gamma;
  k.ex_x = spin_W.y * k.inv_cos_gamma;
  k.ex_y = -spin_W.x * k.inv_cos_gamma;
  if (lanes::Any(~leaning)) {
    // a spin axis standing vertical (γ = ±90°): the body's x-axis is the wheel heading
    const double norm =
        std::sqrt(rotation(0, 0) * rotation(0, 0) + rotation(1, 0) * rotation(1, 0));
    k.ex_x = Select(leaning, k.ex_x, Splat(rotation(0, 0) / norm));
    k.ex_y = Select(leaning, k.ex_y, Splat(rotation(1, 0) / norm));
  }
  k.ey_x = -k.ex_y;
  k.ey_y = k.ex_x;
  // spin_W × e_x: in the wheel plane, towards the road
  const Vec3Lanes down_W{-spin_W.z * k.ex_y, spin_W.z * k.ex_x,
                         spin_W.x * k.ex_y - spin_W.y * k.ex_x};

  // road under the wheel centre, enveloped over the contact length
  k.height = Splat(c.uniform.height);
  k.mu = Splat(std::max(c.uniform.mu, 0.0));
  if (!c.uniform_road) {
    for (std::size_t j = 0; j < count; ++j) {
      const double x = centre_W.x[j];
      const double y = centre_W.y[j];
      k.height[j] = c.rough ? c.road.EnvelopedHeight(x, y, k.ex_x[j], k.ex_y[j], c.two_a,
                                                     c.params.contact_samples)
                            : c.road.Height(x, y);
      k.mu[j] = std::max(c.road.Friction(x, y), 0.0);
    }
  }
  // an injected friction (NaN, the default, keeps the road's)
  k.mu = Select(lanes::IsFinite(in.friction_override), lanes::Max(in.friction_override, 0.0),
                k.mu);
  const Lanes height_rate = (k.height - in.road_height0) * c.inv_dt;

  // vertical tyre: radial deflection along the wheel plane, unilateral spring-damper
  const Lanes inv_safe_cos = 1.0 / lanes::Max(k.cos_gamma, 0.1);
  const Lanes distance = (centre_W.z - k.height) * inv_safe_cos;
  k.rho = d.unloaded_radius - distance;
  k.rho_rate = -(centre_velocity_W.z - height_rate) * inv_safe_cos;
  k.in_contact = (k.rho > 0.0) & wl.active;
  k.fz = SelectOrZero(k.in_contact, lanes::Max(Splat(0.0), d.vertical_stiffness * k.rho +
                                                                d.vertical_damping * k.rho_rate));
  const Lanes lever = Select(k.in_contact, distance, Splat(d.unloaded_radius));
  k.contact_W = Vec3Lanes{centre_W.x + lever * down_W.x, centre_W.y + lever * down_W.y,
                          centre_W.z + lever * down_W.z};
  const Vec3Lanes down_B = RotateBack(rotation, down_W);
  k.r_contact_B = Vec3Lanes{r_centre_B.x + lever * down_B.x, r_centre_B.y + lever * down_B.y,
                            r_centre_B.z + lever * down_B.z};
  k.contact_velocity_W = Rotate(rotation, PointVelocity(c.v, c.w, k.r_contact_B));
  k.vx = centre_velocity_W.x * k.ex_x + centre_velocity_W.y * k.ex_y;
  k.vsy = k.contact_velocity_W.x * k.ey_x + k.contact_velocity_W.y * k.ey_y;
  k.wheel_yaw_rate = c.yaw_rate_W + in.rate;
  // camber: the wheel plane's lean, atan(spin_z/cos γ) = asin(spin_z) for the unit spin axis
  k.camber_tan = spin_W.z * k.inv_cos_gamma;
  return k;
}

/// Stage 2: camber, rolling radius and the relaxed slips of one batch.
struct SlipLanes {
  LaneMask loaded{};            ///< Fz > 0: the patch carries force
  Lanes gamma{};                ///< camber γ [rad]
  Lanes re{};                   ///< effective rolling radius [m]
  Lanes sigma_kappa{}, sigma_alpha{};  ///< relaxation lengths [m] (before the minimum)
  Lanes kappa{}, tan_alpha{};   ///< transient slips at the end of the step
  Lanes alpha{};                ///< atan(tan α') [rad]
};

[[gnu::always_inline]] inline SlipLanes Slips(const StepContext& c, const WheelBatch& in,
                                              const ContactLanes& k) noexcept {
  using lanes::SelectOrZero;
  const VehicleParams& params = c.params;
  SlipLanes sl;
  sl.loaded = k.fz > 0.0;
  // (camber's atan and the rolling radius's at once where a register holds eight lanes)
  const Lanes deflection = SelectOrZero(k.in_contact, k.rho);
  if (EffectiveRollingRadiusHasAtan(params)) {
    Lanes atan_of_argument;
    lanes::AtanOfBoth(k.camber_tan, EffectiveRollingRadiusAtanArgument(params, deflection),
                      &sl.gamma, &atan_of_argument);
    sl.re = EffectiveRollingRadius(params, deflection, atan_of_argument);
  } else {
    sl.gamma = lanes::Atan(k.camber_tan);
    sl.re = EffectiveRollingRadius(params, deflection);
  }
  RelaxationLanesInput relax_in;
  relax_in.vx = k.vx;
  relax_in.slip_velocity_x = k.vx - in.omega * sl.re;
  relax_in.slip_velocity_y = k.vsy;
  ComputeRelaxationLengths(params.tyre, k.fz, sl.gamma, &relax_in.sigma_kappa,
                           &relax_in.sigma_alpha);
  sl.sigma_kappa = relax_in.sigma_kappa;
  sl.sigma_alpha = relax_in.sigma_alpha;
  sl.kappa = in.kappa0;
  sl.tan_alpha = in.tan_alpha0;
  sl.alpha = Step(c.derived.relaxation_constants, relax_in, c.dt, &sl.kappa, &sl.tan_alpha);
  return sl;
}

/// Whether a loaded lane's tyre input was taken at the end of the file's range: the transient
/// slips held at their bounds by the relaxation (relaxation.h), the load and the camber (and an
/// asymmetric slip range) by the Magic Formula (magic_formula.cc).
[[gnu::always_inline]] inline LaneMask TyreInputClamped(const StepContext& c,
                                                        const SlipLanes& sl,
                                                        const MagicFormulaLanesInput& mf_in) {
  const TyreRangeParams& range = c.params.tyre.ranges;
  const RelaxationConstants& bounds = c.derived.relaxation_constants;
  const LaneMask clamped =
      (lanes::Abs(sl.kappa) >= bounds.params.max_abs_kappa) |
      (lanes::Abs(sl.tan_alpha) >= bounds.max_tan_alpha) | (mf_in.fz > range.fzmax) |
      (mf_in.kappa < range.kpumin) | (mf_in.kappa > range.kpumax) |
      (mf_in.alpha < range.alpmin) | (mf_in.alpha > range.alpmax) |
      (mf_in.gamma < range.cammin) | (mf_in.gamma > range.cammax);
  return clamped & sl.loaded;
}

/// Stage 3: the tyre's forces and moments of one batch (a lifted wheel's patch carries no force
/// and no deflection).
struct TyreForceLanes {
  Lanes fx{}, fy{};   ///< contact forces along e_x, e_y [N]
  Lanes mz{};         ///< aligning moment [N m]
  Lanes my{};         ///< rolling resistance moment [N m]
  Lanes twist{};      ///< patch twist at the end of the step [rad]
  Lanes bore{};       ///< bore torque [N m]
  LaneMask clamped{};  ///< tyre input taken at the range's end (TyreInputClamped)
};

[[gnu::always_inline]] inline TyreForceLanes TyreForces(const StepContext& c,
                                                        const WheelLanes& wl,
                                                        const WheelBatch& in,
                                                        const ContactLanes& k,
                                                        const SlipLanes& sl) noexcept {
  using lanes::SelectOrZero;
  const VehicleDerived& d = c.derived;
  TyreForceLanes f;
  MagicFormulaLanesInput mf_in;
  mf_in.fz = k.fz;
  mf_in.kappa = sl.kappa;
  mf_in.alpha = wl.mirror * sl.alpha;
  mf_in.tan_alpha = wl.mirror * sl.tan_alpha;
  mf_in.gamma = wl.mirror * sl.gamma;
  mf_in.vx = k.vx;
  mf_in.friction_scale = k.mu;
  const MagicFormulaLanesOutput mf = EvaluateMagicFormula(d.tyre, mf_in);
  f.clamped = TyreInputClamped(c, sl, mf_in);

  // carcass damping on the realised patch deflection rate (zero in steady state and
  // while the patch slides at the slip bound), limited to the friction peak
  const double min_length = c.params.relaxation.min_length;
  const Lanes sigma_kappa = lanes::Max(sl.sigma_kappa, min_length);
  const Lanes sigma_alpha = lanes::Max(sl.sigma_alpha, min_length);
  const Lanes ux_rate = sigma_kappa * (sl.kappa - in.kappa0) * c.inv_dt;
  const Lanes uy_rate = sigma_alpha * (sl.tan_alpha - in.tan_alpha0) * c.inv_dt;
  const Lanes fy_raw = wl.mirror * mf.fy;
  const Lanes limit_x = lanes::Max(lanes::Abs(mf.fx), d.peak_friction_x * k.mu * k.fz);
  const Lanes limit_y = lanes::Max(lanes::Abs(fy_raw), d.peak_friction_y * k.mu * k.fz);
  f.fx = SelectOrZero(sl.loaded,
                      lanes::Clamp(mf.fx + d.patch_damping_x * ux_rate, -limit_x, limit_x));
  f.fy = SelectOrZero(sl.loaded,
                      lanes::Clamp(fy_raw - d.patch_damping_y * uy_rate, -limit_y, limit_y));
  f.mz = SelectOrZero(sl.loaded, wl.mirror * mf.mz);
  f.my = SelectOrZero(sl.loaded, mf.my);

  // bore torque: patch twist σ_b·dφ/dt + |Vx|·φ = σ_b·(wheel yaw rate), sliding at the limit
  const Lanes z = lanes::Abs(k.vx) * c.bore_decay_rate;
  Lanes decay;
  Lanes phi;
  lanes::ExpDecay(z, &decay, &phi);
  const Lanes bore_limit = k.mu * k.fz * d.bore_radius;
  const Lanes twist_limit = bore_limit * c.inv_bore_stiffness;
  f.twist = SelectOrZero(sl.loaded, lanes::Clamp(in.bore0 * (1.0 + decay) +
                                                     k.wheel_yaw_rate * c.dt * phi,
                                                 -twist_limit, twist_limit));
  const Lanes twist_rate = (f.twist - in.bore0) * c.inv_dt;
  f.bore = SelectOrZero(sl.loaded,
                        lanes::Clamp(-d.bore_stiffness * f.twist - d.bore_damping * twist_rate,
                                     -bore_limit, bore_limit));
  return f;
}

/// Stage 4: motor, spin DOF (with the friction brake) and steering DOF of one batch.
struct WheelMotionLanes {
  Lanes demand{};         ///< finite motor demand [N m] (non-finite: 0)
  Lanes motor_limit{};    ///< motor torque limit at Ω [N m]
  Lanes motor_torque{};   ///< applied motor-side torque [N m]
  Lanes drive_torque{};   ///< at the wheel [N m]
  Lanes spin_friction{};  ///< brake + rolling Coulomb friction on the spin DOF [N m]
  Lanes brake{};          ///< the brake's share of it [N m]
  Lanes omega_new{};      ///< Ω at the end of the step [rad/s]
  Lanes omega_mid{};      ///< mean Ω over the step [rad/s]
  Lanes steer_torque{};   ///< finite steering torque [N m] (non-finite: 0)
  Lanes joint_friction{};  ///< steering-joint Coulomb friction [N m]
  Lanes rate_new{};       ///< δ̇ at the end [rad/s]
  Lanes angle_new{};      ///< δ at the end [rad]
  Lanes steer_reaction{};  ///< moment of the steering joint on the chassis about z [N m]
  LaneMask non_finite_input{};  ///< a non-finite torque was applied as 0 (active lanes)
};

[[gnu::always_inline]] inline WheelMotionLanes WheelDynamics(const StepContext& c,
                                                             const WheelLanes& wl,
                                                             const WheelBatch& in,
                                                             const ContactLanes& k,
                                                             const SlipLanes& sl,
                                                             const TyreForceLanes& f) noexcept {
  using lanes::Select;
  using lanes::SelectOrZero;
  using lanes::Splat;
  const VehicleDerived& d = c.derived;
  const MotorParams& motor = c.params.motor;
  const double dt = c.dt;
  WheelMotionLanes m;
  // motor through the gear: losses both ways (regeneration needs ratio/η at the wheel)
  m.demand = SelectOrZero(lanes::IsFinite(in.motor_in), in.motor_in);
  // regenerating: torque against the rotation; at a standstill (|Ω| below 1e-6 rad/s) no
  // power flows and the gear passes the torque as when driving, so that rounding noise in a
  // held wheel's Ω cannot switch the gear's efficiency between ratio·η and ratio/η every step
  const LaneMask regenerating = (m.demand * in.omega < 0.0) & (lanes::Abs(in.omega) > 1e-6);
  m.motor_limit = MotorTorqueLimit(motor, in.omega);
  if (!motor.regenerative) m.motor_limit = Select(regenerating, Splat(0.0), m.motor_limit);
  m.motor_torque = lanes::Clamp(m.demand, -m.motor_limit, m.motor_limit);
  m.drive_torque =
      m.motor_torque * Select(regenerating, Splat(c.regen_gain), Splat(c.drive_gain));

  // spin DOF with the friction brake as discrete-time Coulomb friction
  const Lanes free_torque = m.drive_torque - sl.re * f.fx + f.my;
  const Lanes omega_free = in.omega + dt * free_torque * wl.inv_spin_inertia;
  const Lanes brake_demand = SelectOrZero(lanes::IsFinite(in.brake_in), in.brake_in);
  const Lanes brake_cap = lanes::Clamp(brake_demand, 0.0, c.params.brake.max_torque);
  // below VXLOW the rolling resistance the Magic Formula fades out holds the wheel as
  // Coulomb friction, so a standing vehicle has no free rolling mode (no creep)
  const Lanes fade = d.low_speed > 0.0 ? lanes::Min(lanes::Abs(k.vx) * c.inv_low_speed, 1.0)
                                       : Splat(1.0);
  const Lanes rolling_cap = d.rolling_resistance_arm * k.fz * (1.0 - fade);
  const Lanes friction_cap = brake_cap + rolling_cap;
  m.spin_friction =
      lanes::Clamp(wl.spin_inertia * omega_free * c.inv_dt, -friction_cap, friction_cap);
  m.brake = SelectOrZero(friction_cap > 0.0, m.spin_friction * (brake_cap / friction_cap));
  m.omega_new = omega_free - dt * m.spin_friction * wl.inv_spin_inertia;
  m.omega_mid = 0.5 * (in.omega + m.omega_new);

  // steering DOF: joint damping, discrete-time Coulomb friction, hard stops
  m.steer_torque = SelectOrZero(lanes::IsFinite(in.steer_in), in.steer_in);
  m.non_finite_input = ~(lanes::IsFinite(in.steer_in) & lanes::IsFinite(in.motor_in) &
                         lanes::IsFinite(in.brake_in)) &
                       wl.active;
  const Lanes tyre_moment = f.mz + f.bore;
  const Lanes joint_free = m.steer_torque + tyre_moment - wl.steer_damping * in.rate;
  const Lanes rate_free = in.rate + dt * joint_free * wl.inv_steer_inertia;
  m.joint_friction = lanes::Clamp(wl.steer_inertia * rate_free * c.inv_dt, -wl.steer_friction,
                                  wl.steer_friction);
  const Lanes rate_slid = rate_free - dt * m.joint_friction * wl.inv_steer_inertia;
  const Lanes angle = in.delta + dt * rate_slid;
  const LaneMask past_max = angle > wl.max_steer_angle;
  const LaneMask past_min = angle < wl.min_steer_angle;
  const Lanes angle_stopped =
      Select(past_max, wl.max_steer_angle, Select(past_min, wl.min_steer_angle, angle));
  const Lanes rate_stopped = Select(past_max, lanes::Min(rate_slid, 0.0),
                                    Select(past_min, lanes::Max(rate_slid, 0.0), rate_slid));
  m.rate_new = SelectOrZero(in.steer_free, rate_stopped);
  m.angle_new = Select(in.steer_free, angle_stopped, in.delta);
  // the joint passes the tyre moment on, minus what accelerates the steering inertia
  m.steer_reaction = tyre_moment - wl.steer_inertia * (m.rate_new - in.rate) * c.inv_dt;
  return m;
}

/// The wheels' loads on the chassis, summed per lane over the batches.
struct ChassisLoadLanes {
  Vec3Lanes force_B;   ///< [N]
  Vec3Lanes moment_B;  ///< about the CoG [N m]
};

/// Stage 5: adds one batch's tyre forces at the contact points and the joint reactions (spin:
/// Re·Fx − drive torque + spin friction about the spin axis; steering: the reaction about z).
[[gnu::always_inline]] inline void AddWheelLoads(const StepContext& c, const ContactLanes& k,
                                                 const SlipLanes& sl, const TyreForceLanes& f,
                                                 const WheelMotionLanes& m,
                                                 ChassisLoadLanes* loads) noexcept {
  const Vec3Lanes force_W{f.fx * k.ex_x + f.fy * k.ey_x, f.fx * k.ex_y + f.fy * k.ey_y, k.fz};
  const Vec3Lanes tyre_force_B = RotateBack(c.rotation, force_W);
  const Lanes spin_moment = sl.re * f.fx - m.drive_torque + m.spin_friction;
  const Vec3Lanes& r = k.r_contact_B;
  loads->force_B.x += tyre_force_B.x;
  loads->force_B.y += tyre_force_B.y;
  loads->force_B.z += tyre_force_B.z;
  loads->moment_B.x +=
      r.y * tyre_force_B.z - r.z * tyre_force_B.y + spin_moment * k.spin_B.x;
  loads->moment_B.y +=
      r.z * tyre_force_B.x - r.x * tyre_force_B.z + spin_moment * k.spin_B.y;
  loads->moment_B.z += r.x * tyre_force_B.y - r.y * tyre_force_B.x + m.steer_reaction;
}

/// Unit quaternion of the rotation vector `theta` (the exponential map). For the small turns
/// of one step (|θ| < 0.02 rad) cos(|θ|/2) and sin(|θ|/2)/|θ| are their series in |θ|²
/// (first omitted terms below 1e-20): no square root, division or reduction.
[[gnu::always_inline]] inline Eigen::Quaterniond ExpMap(const Eigen::Vector3d& theta) {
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

/// Stage 6: chassis Newton–Euler in B under `force_B` and `moment_B` (at the instant of the
/// start of the step), then semi-implicit Euler: velocities first, then the pose with the new
/// angular velocity (the half step's rotation composed with itself is the whole step's).
/// Returns the CoG acceleration in B [m/s²].
[[gnu::always_inline]] inline Eigen::Vector3d IntegrateChassis(const StepContext& c,
                                                               const Eigen::Vector3d& force_B,
                                                               const Eigen::Vector3d& moment_B,
                                                               VehicleState* state) noexcept {
  const Eigen::Matrix3d& inertia = c.params.inertia_B;
  const Eigen::Vector3d& v = c.v;
  const Eigen::Vector3d& w = c.w;
  const double dt = c.dt;
  const Eigen::Vector3d acceleration_B = force_B / c.params.mass;
  const Eigen::Vector3d v_dot = acceleration_B - w.cross(v);
  const Eigen::Vector3d w_dot = c.derived.inertia_inverse_B * (moment_B - w.cross(inertia * w));
  const Eigen::Vector3d v_new = v + dt * v_dot;
  const Eigen::Vector3d w_new = w + dt * w_dot;
  const Eigen::Quaterniond half_turn = ExpMap(0.5 * dt * w_new);
  const Eigen::Quaterniond q_half = Normalized(state->orientation_WB * half_turn);
  state->orientation_WB = Normalized(q_half * half_turn);
  state->position_W += dt * (q_half * v_new);
  state->velocity_B = v_new;
  state->angular_velocity_B = w_new;
  state->time += dt;
  return acceleration_B;
}

}  // namespace omnisteer::plant::stages
