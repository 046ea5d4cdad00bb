// The vehicle step: the stages of omnisteer/plant/internal/vehicle_stages.h, four wheels per
// lane-parallel pass (omnisteer/core/internal/lanes.h), then the chassis (docs/vehicle_model.md).

#include "omnisteer/plant/vehicle_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "omnisteer/core/internal/lanes.h"
#include "omnisteer/plant/internal/vehicle_stages.h"

namespace omnisteer::plant {

namespace {

/// Whether the chassis state is finite (the wheels' states are checked lane by lane).
bool ChassisIsFinite(const VehicleState& s) {
  return s.position_W.allFinite() && s.velocity_B.allFinite() && s.angular_velocity_B.allFinite() &&
         s.orientation_WB.coeffs().allFinite();
}

using lanes::SelectOrZero;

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

/// The state and the inputs of the batch of wheels from `first` (a batch's lanes are always
/// within the arrays; inactive lanes are set to 0, the friction override aside).
[[gnu::always_inline]] inline stages::WheelBatch LoadBatch(const VehicleState& s,
                                                           const VehicleInput& input,
                                                           const WheelLanes& wl,
                                                           std::size_t first, std::size_t count) {
  stages::WheelBatch in;
  const WheelState* wheel_states = &s.wheels[first];
  Lanes first_four[4];  // δ, δ̇, Ω, κ' of the four wheels
  lanes::Transpose(lanes::Load(&wheel_states[0].steer_angle),
                   lanes::Load(&wheel_states[1].steer_angle),
                   lanes::Load(&wheel_states[2].steer_angle),
                   lanes::Load(&wheel_states[3].steer_angle), first_four);
  in.delta = first_four[0];
  in.rate = first_four[1];
  in.omega = first_four[2];
  in.kappa0 = first_four[3];
#pragma GCC unroll 4
  for (std::size_t k = 0; k < kLaneWidth; ++k) {
    in.tan_alpha0[k] = wheel_states[k].slip.tan_alpha;
    in.bore0[k] = wheel_states[k].bore_angle;
    in.road_height0[k] = wheel_states[k].road_height;
  }
  in.steer_in = lanes::Load(&input.steer_torque[first]);
  in.motor_in = lanes::Load(&input.motor_torque[first]);
  in.brake_in = lanes::Load(&input.brake_torque[first]);
  in.friction_override = lanes::Load(&input.friction_override[first]);
  // a joint the input holds (a seized joint) is locked as the model's locked ones are
  in.steer_free = wl.steer_free;
#pragma GCC unroll 4
  for (std::size_t k = 0; k < kLaneWidth; ++k) {
    if (input.steer_held[first + k]) in.steer_free[k] = 0;
  }
  if (count < kLaneWidth) {
    for (Lanes* x : {&in.delta, &in.rate, &in.omega, &in.kappa0, &in.tan_alpha0, &in.bore0,
                     &in.road_height0, &in.steer_in, &in.motor_in, &in.brake_in}) {
      *x = lanes::SelectOrZero(wl.active, *x);
    }
  }
  return in;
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
  using lanes::SelectOrZero;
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
  const stages::StepContext c = stages::MakeStepContext(model, road, s, dt);
  const Eigen::Vector3d& v = c.v;
  const Eigen::Vector3d& w = c.w;
  const double mg = params.mass * params.gravity;

  Eigen::Vector3d force_B = c.rotation.transpose() * Eigen::Vector3d(0.0, 0.0, -mg);
  double dissipated = 0.0;
  // the wheels' loads, powers and energies, summed per lane over the batches and over the
  // lanes at the end
  stages::ChassisLoadLanes loads;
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

  // kLaneWidth wheels at a time; every formula acts on each lane (wheel) on its own
  for (std::size_t b = 0; b * kLaneWidth < n; ++b) {
    const WheelLanes& wl = d.wheel_lanes[b];
    const std::size_t first = b * kLaneWidth;
    const std::size_t count = std::min<std::size_t>(kLaneWidth, n - first);
    const stages::WheelBatch in = LoadBatch(s, input, wl, first, count);

    const stages::ContactLanes k = stages::Contact(c, wl, in, count);
    const stages::SlipLanes sl = stages::Slips(c, in, k);
    const stages::TyreForceLanes f = stages::TyreForces(c, wl, in, k, sl);
    const stages::WheelMotionLanes m = stages::WheelDynamics(c, wl, in, k, sl, f);
    stages::AddWheelLoads(c, k, sl, f, m, &loads);

    s.warnings.tyre_input_clamped += lanes::Count(f.clamped);
    s.warnings.non_finite_input_zeroed += lanes::Count(m.non_finite_input);
    if constexpr (kEnergies) {
      // in the order of the stages: tyre spring and damper, bore, spin friction, steering
      // joint, then the slip powers
      spring_energy_lanes += SelectOrZero(k.in_contact, 0.5 * d.vertical_stiffness * k.rho * k.rho);
      dissipated_lanes +=
          SelectOrZero(k.in_contact, (k.fz - d.vertical_stiffness * k.rho) * k.rho_rate);
      dissipated_lanes += SelectOrZero(
          sl.loaded, -f.bore * k.wheel_yaw_rate -
                         0.5 * d.bore_stiffness * (f.twist * f.twist - in.bore0 * in.bore0) *
                             c.inv_dt -
                         f.mz * k.wheel_yaw_rate);
      dissipated_lanes += m.spin_friction * m.omega_mid;
      dissipated_lanes += SelectOrZero(in.steer_free, wl.steer_damping * in.rate * in.rate +
                                                          m.joint_friction * m.rate_new);
      // powers: slip as applied (the chassis sees Re·Fx about the spin axis, the wheel −Re·Fx)
      const Lanes spin_pitch = k.spin_B.x * w.x() + k.spin_B.y * w.y();
      const Lanes contact_vx =
          k.contact_velocity_W.x * k.ex_x + k.contact_velocity_W.y * k.ex_y;
      const Lanes steer_rate_mid = 0.5 * (in.rate + m.rate_new);
      dissipated_lanes += -f.fx * (contact_vx + sl.re * spin_pitch - sl.re * m.omega_mid) -
                          f.fy * k.vsy - f.my * m.omega_mid;
      drive_power_lanes += m.drive_torque * m.omega_mid + m.steer_torque * steer_rate_mid;
      wheel_energy_lanes += 0.5 * wl.spin_inertia * in.omega * in.omega +
                            0.5 * wl.steer_inertia * in.rate * in.rate;
    }

    // the new state and the outputs of these wheels (a lifted wheel keeps no slip)
    const Lanes kappa_kept = SelectOrZero(sl.loaded, sl.kappa);
    const Lanes tan_alpha_kept = SelectOrZero(sl.loaded, sl.tan_alpha);
    const Lanes alpha_kept = SelectOrZero(sl.loaded, sl.alpha);
    const Lanes brake_out = -m.brake;
    const LaneMask saturated = lanes::Abs(m.demand) > m.motor_limit;
    wheels_finite &= lanes::IsFinite(m.angle_new) & lanes::IsFinite(m.rate_new) &
                     lanes::IsFinite(m.omega_new) & lanes::IsFinite(kappa_kept) &
                     lanes::IsFinite(tan_alpha_kept) & lanes::IsFinite(f.twist);
    // four fields at a time through a transpose: straight into the arrays for a full batch,
    // else into rows of which the wheels there are are copied
    const auto write = [&](WheelState* ws, WheelOutput* wo) {
      ScatterFour({m.angle_new, m.rate_new, m.omega_new, kappa_kept}, ws,
                  &WheelState::steer_angle);
      ScatterFour({m.angle_new, m.rate_new, m.omega_new, k.fz}, wo, &WheelOutput::steer_angle);
      ScatterFour({f.fx, f.fy, f.mz, f.bore}, wo, &WheelOutput::fx);
      ScatterFour({kappa_kept, alpha_kept, sl.gamma, m.motor_torque}, wo,
                  &WheelOutput::slip_ratio);
      ScatterFour({m.drive_torque, brake_out, m.steer_torque, sl.re}, wo,
                  &WheelOutput::drive_torque);
#pragma GCC unroll 4
      for (std::size_t j = 0; j < kLaneWidth; ++j) {
        ws[j].slip.tan_alpha = tan_alpha_kept[j];
        ws[j].bore_angle = f.twist[j];
        ws[j].road_height = k.height[j];
        wo[j].mu = k.mu[j];
        wo[j].contact_x = k.contact_W.x[j];
        wo[j].contact_y = k.contact_W.y[j];
        wo[j].in_contact = sl.loaded[j] != 0;
        wo[j].motor_saturated = saturated[j] != 0;
      }
    };
    if (count == kLaneWidth) {
      write(&s.wheels[first], &out.wheels[first]);
    } else {
      std::array<WheelState, kLaneWidth> state_rows;
      std::array<WheelOutput, kLaneWidth> output_rows;
      write(state_rows.data(), output_rows.data());
      for (std::size_t j = 0; j < count; ++j) {
        s.wheels[first + j] = state_rows[j];
        out.wheels[first + j] = output_rows[j];
      }
    }
    for (std::size_t j = 0; j < count; ++j) out.wheels_lifted += sl.loaded[j] != 0 ? 0 : 1;
    s.warnings.wheel_lifted += lanes::Count(~sl.loaded & wl.active);
    wheels_finite |= ~wl.active;
  }
  const Lanes forces =
      lanes::Sums(loads.force_B.x, loads.force_B.y, loads.force_B.z, loads.moment_B.x);
  const Lanes moments_powers =
      lanes::Sums(loads.moment_B.y, loads.moment_B.z, dissipated_lanes, drive_power_lanes);
  force_B += Eigen::Vector3d(forces[0], forces[1], forces[2]);
  const Eigen::Vector3d moment_B(forces[3], moments_powers[0], moments_powers[1]);
  if constexpr (kEnergies) {
    // energies of the state at the start of the step (the instant of the forces)
    const Eigen::Matrix3d& inertia = params.inertia_B;
    const Lanes energies = lanes::Sums(spring_energy_lanes, wheel_energy_lanes, Lanes{}, Lanes{});
    out.kinetic_energy =
        0.5 * params.mass * v.squaredNorm() + 0.5 * w.dot(inertia * w) + energies[1];
    out.potential_energy = mg * s.position_W.z() + energies[0];
    out.dissipated_power = dissipated + moments_powers[2];
    out.drive_power = moments_powers[3];
  } else {
    out.kinetic_energy = out.potential_energy = out.dissipated_power = out.drive_power = 0.0;
  }

  out.acceleration_B = stages::IntegrateChassis(c, force_B, moment_B, &s);
  const Eigen::Vector3d& v_new = s.velocity_B;
  const Eigen::Vector3d& w_new = s.angular_velocity_B;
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
