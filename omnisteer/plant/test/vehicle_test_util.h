#pragma once
// Shared set-up of the vehicle model tests: the thesis robot on the shipped default tyre.

#include "omnisteer/plant/tyre/magic_formula_params.h"
#include "omnisteer/plant/vehicle_model.h"

namespace omnisteer::plant::testing {

inline const MagicFormulaParams& RobotTyre() {
  static const MagicFormulaParams tyre = LoadMagicFormulaParams("data/tyres/robot_10in.tir");
  return tyre;
}

/// The thesis robot's spec on the default tyre (for a test that changes fields and makes a
/// model of them).
inline const VehicleParams& RobotParams() {
  static const VehicleParams params = ThesisRobotParams(RobotTyre());
  return params;
}

/// The model of the thesis robot on the default tyre.
inline const VehicleModel& Robot() {
  static const VehicleModel model(RobotParams());
  return model;
}

}  // namespace omnisteer::plant::testing
