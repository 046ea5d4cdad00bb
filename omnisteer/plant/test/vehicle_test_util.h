#pragma once
// Shared set-up of the vehicle model tests: the thesis robot on the shipped default tyre.

#include "omnisteer/plant/tyre/magic_formula_params.h"
#include "omnisteer/plant/vehicle_model.h"

namespace omnisteer::plant::testing {

inline const MagicFormulaParams& RobotTyre() {
  static const MagicFormulaParams tyre = LoadMagicFormulaParams("data/tyres/robot_10in.tir");
  return tyre;
}

inline const VehicleParams& Robot() {
  static const VehicleParams params = ThesisRobotParams(RobotTyre());
  return params;
}

}  // namespace omnisteer::plant::testing
