#pragma once
/// @file
/// Reading a waypoint file (YAML) into a TrajectorySpec, with every problem of the file reported
/// at once (file:line:column, key path, what was found and what was expected).
///
/// Format (exactly one of `waypoints`, `polar`, `pieces` + `start`):
/// @code
///   time_step: 0.005                    # optional [s], spacing in time of the intermediate
///                                       # points (default 0.005, the controller period)
///   lateral_acceleration_limit_g: 0.5   # optional feasibility limit [g] (default 0.5)
///   waypoints:                          # Cartesian form
///     - {x: 0,  y: 0,  v: 2.0, beta_deg: 0}        # x, y [m], v [m/s] required; beta_deg
///     - {x: 10, y: 10, v: 2.0}                     # optional (0); shape of the segment INTO
///     - {x: 20, y: 0,  v: 2.0, shape: line}        # this point: auto (default) | line | arc
///   polar:                              # polar form (eq. 4.2)
///     start: {x: 0, y: 0, v: 0.5, beta_deg: 0}
///     points:
///       - {distance: 15, direction_deg: 0, v: 2.0, beta_deg: 0, shape: auto}
///   start: {x: 0, y: 0, heading_deg: 0, v: 0.5, beta_deg: 0}   # piece form
///   pieces:
///     - {line: 20, v: 13.9}                             # straight of 20 m
///     - {clothoid: 15, curvature_end: 0.0256, v: 13.9}  # κ linear over 15 m to curvature_end
///     - {arc_deg: 120, v: 13.9}      # current κ, turning 120° (sign must match κ); or
///                                    # {arc: LENGTH} with the current κ; or
///                                    # {arc_deg: A, radius: R}: κ = sign(A)/R (a jump)
///     - {clothoid: 15, curvature_end: 0, v: 13.9}
///     - {line: 20, v: 0.3, beta_deg: 0}
/// @endcode
/// Ranges: time_step in (0, 1] s; lateral_acceleration_limit_g in (0, 5]; x, y within ±1e7 m;
/// v in [0, 100] m/s, and 0 only at the first and the last point (a segment needs
/// v_i + v_{i+1} > 0); beta_deg, heading_deg, direction_deg within ±720; distance and lengths
/// > 0; radius > 0; |curvature_end| ≤ 100 1/m. Consecutive waypoints must not coincide; an `arc`
/// needs two points before it and three non-collinear points (see waypoints.h for the shapes).

#include <string>

#include "omnisteer/scenario/yaml_reader.h"
#include "omnisteer/trajectory/waypoints.h"

namespace omnisteer {

/// Reads the trajectory file `path`. Throws InputError listing every problem of the file.
[[nodiscard]] TrajectorySpec ReadTrajectoryFile(const std::string& path);

/// Reads trajectory YAML text; `name` stands for the file name in messages.
[[nodiscard]] TrajectorySpec ReadTrajectoryYaml(const std::string& text, const std::string& name);

/// The keys `speed_profile` (given | fastest) and `speed_profile_reserve` (in [0, 1)) of a
/// trajectory section at `path` into `spec` (problems go to the reader's diagnostics).
void ReadSpeedProfileKeys(YamlReader& reader, const YAML::Node& node, const std::string& path,
                          TrajectorySpec* spec);

/// Reads the forms above from the map `node` whose key path is `prefix` ("" for a whole file,
/// `trajectory` for a scenario's section: key paths become `trajectory.waypoints[2].v`). Records
/// every problem in `reader` (CheckSpec included when the form is complete) and does not throw;
/// the caller calls `reader.diagnostics().ThrowIfAny()`. With `generator_allowed`, `generator`
/// is listed among the allowed keys (the caller reads generator sections itself, see
/// trajectory_generator_file.h).
[[nodiscard]] TrajectorySpec ReadTrajectoryNode(YamlReader& reader, const YAML::Node& node,
                                                const std::string& prefix,
                                                bool generator_allowed = false);

/// Reads from a parsed file; throws InputError with the reader's problems and those of the spec's
/// geometry and timing (CheckSpec).
[[nodiscard]] TrajectorySpec ReadTrajectory(YamlReader& reader);

}  // namespace omnisteer
