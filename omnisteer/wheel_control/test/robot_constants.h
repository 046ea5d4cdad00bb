#pragma once
/// @file
/// The thesis robot's constants that the actuator tests share.

namespace omnisteer::test {

inline constexpr double kSteerInertia =
    3.2674;  ///< wheel about the steering axis [kg m²], Tab. B.4
inline constexpr double kSpinInertia = 1.3154;  ///< wheel about the spin axis [kg m²], Tab. B.4
inline constexpr double kControllerPeriod = 0.005;  ///< T_csim [s], Tab. B.3

}  // namespace omnisteer::test
