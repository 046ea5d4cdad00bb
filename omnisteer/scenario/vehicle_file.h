#pragma once
/// @file
/// Reading the `vehicle:` and `road:` sections of a scenario file into `plant::VehicleParams`
/// and `plant::RoadSpec` (the full file format: docs/scenario_files.md).
///
/// Every key is optional and overrides the default, the thesis robot (`ThesisRobotParams`,
/// Tab. B.4, Fig. 3.5) on a flat road with μ = 1:
/// @code
///   vehicle:
///     mass: 296.09              # [kg] (> 0)
///     cog_height: 0.2536        # [m] CoG above flat ground at rest (> 0)
///     inertia: {ixx: 134.0, iyy: 308.9, izz: 302.7, ixy: 0, ixz: 37.6, iyz: 0}
///                               # [kg m^2] about the CoG in body axes (ISO 8855); ixy, ixz, iyz
///                               # are the off-diagonal entries of the inertia matrix as the
///                               # plant stores them (inertia_B(0,1), (0,2), (1,2)); keys given
///                               # override single entries; the matrix must be positive definite
///     tyre_file: my.tir         # relative to the scenario file; default: the shipped
///                               # tyres/robot_10in.tir (see data_dir.h for the lookup)
///     wheels:                   # replaces the whole wheel set; name, x, y required
///       - {name: fl, x: 0.5021, y: 0.5, steer_inertia: 3.2674, spin_inertia: 1.3154,
///          steer_damping: 2.0, steer_friction: 1.0, min_steer_deg: -135, max_steer_deg: 135}
///     motor: {peak_torque_nm: 20, gear_ratio: 7, gear_efficiency: 0.95,
///             base_speed_kmh: 30,   # or base_wheel_speed [rad/s], not both
///             top_speed_kmh: 50, regenerative: true, rotor_inertia: 0}
///     brake: {max_torque_nm: 400}
///     air_drag_area: 0          # c_w·A [m^2]
///   road:
///     type: iso8608             # flat (default) | iso8608
///     class: C                  # A … H (iso8608 only)
///     seed: 1                   # integer ≥ 0
///     length: 500               # [m] profile length from x_start
///     x_start: -10              # [m]
///     sample_spacing: 0.02      # [m]
///     min_wavenumber: 0.01      # [cycles/m]
///     max_wavenumber: 10        # [cycles/m]
///     track_correlation: 0      # 0 … 1
///     friction: {mu: 1.0, mu_left: 1.0, mu_right: 0.5, split_y: 0, split_x_start: 0,
///                patches: [{x_min: 10, x_max: 20, y_min: -5, y_max: 5, mu: 0.3}]}
///                               # mu_left or mu_right turns the μ-split on
/// @endcode
/// Speeds in km/h become wheel rates with the tyre's loaded radius at the static wheel load,
/// R0 − (m·g/N)/Cz (N wheels, Cz the tyre's vertical stiffness).
///
/// Unknown keys are errors naming the allowed ones; the problems of `ValidateVehicleParams` and
/// `ValidateRoadSpec` are merged into the same list, placed at the line of the key they name
/// where the file has it (else at the section).

#include <filesystem>
#include <string>

#include "omnisteer/plant/road/road.h"
#include "omnisteer/plant/vehicle_model.h"
#include "omnisteer/scenario/yaml_reader.h"

namespace omnisteer {

/// Path of the default tyre file relative to the data directory.
inline constexpr char kDefaultTyreFile[] = "tyres/robot_10in.tir";

/// Loads a tyre for a scenario: `tyre_file` relative to `base_dir` when not absolute, or the
/// default tyre (kDefaultTyreFile via FindDataFile) when `tyre_file` is empty. Throws InputError
/// (every problem of the .tir file, or "not found" with the places searched). The file's
/// warnings (an unknown key, with the nearest known one) go to `warnings` when given.
[[nodiscard]] plant::MagicFormulaParams LoadScenarioTyre(const std::string& tyre_file,
                                                         const std::filesystem::path& base_dir,
                                                         Diagnostics* warnings = nullptr);

/// Reads the `vehicle` section `node` (an undefined node: all defaults) found at key path
/// `path`. Problems go to the reader's diagnostics (nothing is thrown for bad content); the
/// result is only meaningful when the diagnostics are empty.
[[nodiscard]] plant::VehicleParams ReadVehicleSection(YamlReader& reader, const YAML::Node& node,
                                                      const std::string& path,
                                                      const std::filesystem::path& base_dir);

/// Reads the `road` section `node` (undefined: flat, μ = 1), problems into the reader.
[[nodiscard]] plant::RoadSpec ReadRoadSection(YamlReader& reader, const YAML::Node& node,
                                              const std::string& path);

/// Radius used to turn a vehicle speed into a wheel rate for the motor keys:
/// R0 − (m·g/N)/Cz, the loaded radius at the static wheel load [m].
[[nodiscard]] double StaticLoadedRadius(const plant::VehicleParams& params);

/// Adds the "key: message" strings of a Validate function to the reader's diagnostics, each at
/// the line of the deepest node of its key path that the file has (`vehicle.wheels[2].x` →
/// the `x` of the third wheel, or the wheel, or `vehicle`).
void AddValidationProblems(YamlReader& reader, const std::vector<std::string>& messages);

}  // namespace omnisteer
