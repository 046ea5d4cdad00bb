#pragma once
/// @file
/// The fastest modes of the vehicle model and the largest plant step that integrates them
/// stably (docs/vehicle_model.md, "Step size").
///
/// The plant step is semi-implicit (symplectic) Euler: the tyre patch deflections (relaxation,
/// bore twist) and the chassis positions advance first with the rates of the step's start, then
/// the rates with the forces of the new deflections, the carcass and joint damping taken from
/// the start of the step. For one mode, x'' + 2ζω·x' + ω²·x = 0, the step map has the trace
/// 2 − 2ζωh − ω²h² and the determinant 1 − 2ζωh; by the Jury criterion it is stable while
/// (ωh)² + 4ζ(ωh) < 4, that is for
///
///   h < h* = 2·(√(1 + ζ²) − ζ) / ω        (h* = 2/ω undamped, 1.24/ω at ζ = 0.5).
///
/// The modes, at the static wheel load on flat ground and μ = 1 (the largest stiffnesses the
/// tyre shows near free rolling):
///  - wheel spin against the longitudinal patch: the carcass spring Cκ/σκ between the reflected
///    wheel inertia J/Re² and the corner mass, ω² = (Cκ/σκ)·(Re²/J + 1/m_corner), with the
///    patch damping c_x;
///  - the chassis on the lateral patch springs Cα/σα of its wheels, ω² = (Cα/σα)/m_corner;
///  - the steering joint on the patch twist (bore) spring, ω² = k_bore/J_s, with c_bore;
///  - the steering joint on the aligning moment's stiffness, ω² = |∂Mz/∂α|/J_s (undamped);
///  - the chassis on its tyres' vertical springs, heave ω² = Σkz/m and pitch and roll
///    ω² = Σkz·x²/Iyy, Σkz·y²/Ixx, with the tyre's vertical damping.
/// The actuators (the motor and steering controllers of a closed loop) are not plant modes:
/// their period is the controller's.

#include <string>
#include <vector>

#include "omnisteer/plant/vehicle_model.h"

namespace omnisteer::plant {

/// One mode of the vehicle model.
struct PlantMode {
  std::string name;     ///< what oscillates, e.g. "wheel spin on the longitudinal tyre patch"
  std::string keys;     ///< the scenario keys that set it, e.g. "vehicle.wheels[0].spin_inertia"
  int wheel = -1;       ///< the wheel (index), −1 for a chassis mode
  double omega = 0.0;   ///< undamped natural frequency ω [rad/s]
  double damping_ratio = 0.0;    ///< ζ [-]
  double max_stable_step = 0.0;  ///< h* = 2·(√(1 + ζ²) − ζ)/ω [s]
  std::string detail;   ///< the values it stands on, e.g. "J = 0.001 kg m², Re = 0.2 m, …"
};

/// h* = 2·(√(1 + ζ²) − ζ)/ω: the largest stable semi-implicit Euler step of one mode [s].
[[nodiscard]] double MaxStableStep(double omega, double damping_ratio) noexcept;

/// Every mode of `model`, the fastest (smallest h*) first.
[[nodiscard]] std::vector<PlantMode> PlantModes(const VehicleModel& model);

/// A step is too long beyond h* of the fastest mode, and near it beyond this share of h*
/// (the run is stable but its fastest mode is integrated with an error of tens of percent).
inline constexpr double kNearStableStepShare = 0.5;

}  // namespace omnisteer::plant
