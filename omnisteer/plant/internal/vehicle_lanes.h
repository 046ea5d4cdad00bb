#pragma once
/// @file
/// The per-lane forms of the vehicle model's inline helpers (omnisteer/plant/vehicle_model.h),
/// for the step. Internal to the library (built with its instruction set; not installed).

#include "omnisteer/core/internal/lanes.h"
#include "omnisteer/plant/vehicle_model.h"

namespace omnisteer::plant {

/// The argument BREFF·ρd of that atan, per lane.
[[nodiscard]] inline Lanes EffectiveRollingRadiusAtanArgument(const VehicleParams& params,
                                                              Lanes deflection) noexcept {
  const TyreVerticalParams& v = params.tyre.vertical;
  return v.breff * (lanes::Max(deflection, 0.0) * (v.vertical_stiffness / v.fnomin));
}
/// The radius per lane given `atan_of_argument` = atan(BREFF·ρd) (unused without the terms),
/// for a caller that evaluates that atan together with another.
[[nodiscard]] inline Lanes EffectiveRollingRadius(const VehicleParams& params, Lanes deflection,
                                                  Lanes atan_of_argument) noexcept {
  const double r0 = params.tyre.dimension.unloaded_radius;
  const Lanes rho = lanes::Max(deflection, 0.0);
  if (!EffectiveRollingRadiusHasAtan(params)) return r0 - rho * (1.0 / 3.0);
  const TyreVerticalParams& v = params.tyre.vertical;
  const double scale = v.fnomin / v.vertical_stiffness;
  const Lanes rho_d = rho * (v.vertical_stiffness / v.fnomin);
  return r0 - scale * (v.dreff * atan_of_argument + v.freff * rho_d);
}
/// The same per lane (lane k: deflection[k]); the single-wheel function is lane 0 of this
/// (inline: it runs in the step).
[[nodiscard]] inline Lanes EffectiveRollingRadius(const VehicleParams& params,
                                                  Lanes deflection) noexcept {
  const Lanes atan_of_argument =
      EffectiveRollingRadiusHasAtan(params)
          ? lanes::Atan(EffectiveRollingRadiusAtanArgument(params, deflection))
          : lanes::Splat(0.0);
  return EffectiveRollingRadius(params, deflection, atan_of_argument);
}

/// `MotorTorqueLimit` per lane; the single-wheel function is lane 0 of this (inline: it runs in the step).
[[nodiscard]] inline Lanes MotorTorqueLimit(const MotorParams& motor, Lanes wheel_rate) noexcept {
  const Lanes w = lanes::Abs(wheel_rate);
  // beyond the top speed (and NaN) no torque; constant power above the base speed
  return lanes::Select(w <= motor.max_wheel_speed,
                       lanes::Select(w <= motor.base_wheel_speed, lanes::Splat(motor.peak_torque),
                                     motor.peak_torque * motor.base_wheel_speed / w),
                       lanes::Splat(0.0));
}

}  // namespace omnisteer::plant
