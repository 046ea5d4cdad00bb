#pragma once
/// @file
/// The `trajectory:` section of a scenario file: either one of the forms of a waypoint file
/// (`waypoints`, `polar`, `pieces` + `start`, see trajectory_file.h, key paths prefixed
/// `trajectory.`) or a generator of the thesis's manoeuvres (§4.4, trajectory/generators.h):
/// @code
///   trajectory:
///     generator: iso3888_2     # corner | clothoid_half_circle | s_curve | iso3888_2 | straight
///                              # | acceleration_braking | mu_split_braking
///     mode: robot              # optional: car | robot | waypoints (default: the generator's)
///     time_step: 0.005         # optional [s], default 0.005
///     lateral_acceleration_limit_g: 0.5   # optional, default 0.5
///     speed_kmh: 30            # …and the generator's keys below, each optional
/// @endcode
/// Generator keys (defaults in generators.h; lengths in m, speeds in km/h (at most 360, i.e.
/// 100 m/s), angles in degrees):
/// - straight: length, speed_kmh, start_speed_kmh, end_speed_kmh, accelerate_distance,
///   brake_distance, heading_deg
/// - acceleration_braking: speed_kmh, acceleration_g, deceleration_g, cruise_length
/// - mu_split_braking: speed_kmh, acceleration_g, deceleration_g, cruise_length
/// - corner: leg_length, second_leg_length, speed_kmh, accelerate_distance, brake_distance,
///   replacement (none | chamfer | quarter_circle), radius, chamfer_segments, turn (left | right)
/// - clothoid_half_circle: speed_kmh, radius, clothoid_length, entry_length, exit_length,
///   start_speed_kmh, end_speed_kmh, speed_change (constant | accelerate | brake),
///   speed_change_kmh, body_turn (none | full | three_quarter), turn (left | right); with a
///   body_turn the mode defaults to `waypoints` (β per user point) and must be that
/// - s_curve: speed_kmh, start_speed_kmh, end_speed_kmh, entry_length, between_length,
///   exit_length, arcs (a list of {radius, angle_deg}, angle positive left)
/// - iso3888_2: vehicle_width, speed_kmh, start_speed_kmh, end_speed_kmh, entry_length,
///   exit_length, section_lengths (five numbers), lateral_gap, transition_fraction, cone_spacing
///
/// Every problem is reported at once with file:line:column and key path
/// (`trajectory.radius: found -1, expected > 0`); an unknown key is named with the allowed ones.

#include <optional>
#include <string>

#include "omnisteer/scenario/yaml_reader.h"
#include "omnisteer/trajectory/generators.h"
#include "omnisteer/trajectory/waypoints.h"

namespace omnisteer {

/// A trajectory section, read.
struct TrajectorySection {
  TrajectorySpec spec;    ///< the user points, generated or given
  std::string generator;  ///< the generator's name; empty for the waypoint / polar / pieces forms
  std::optional<Iso3888Track> iso3888_track;  ///< iso3888_2 only: lanes and cones
};

/// Reads the section `node` whose key path is `path`. Records every problem in `reader` and does
/// not throw; the caller calls `reader.diagnostics().ThrowIfAny()`.
/// `vehicle_width` is the default of an `iso3888_2` track's `vehicle_width` (the scenario's
/// vehicle: wheel track plus one tyre width); without it the generator's default (the thesis
/// robot, 1.105 m) applies.
[[nodiscard]] TrajectorySection ReadTrajectorySection(
    YamlReader& reader, const YAML::Node& node, const std::string& path = "trajectory",
    std::optional<double> vehicle_width = std::nullopt);

/// True when the top level of the parsed file is a map with a `trajectory` key.
[[nodiscard]] bool HasTrajectorySection(const YamlReader& reader);

/// Reads the `trajectory:` section of YAML text (other top-level keys are left to their
/// readers); `name` stands for the file name in messages. Throws InputError listing every
/// problem of the section.
[[nodiscard]] TrajectorySection ReadTrajectorySectionYaml(const std::string& text,
                                                          const std::string& name);
/// The same for a parsed file.
[[nodiscard]] TrajectorySection ReadTrajectorySection(YamlReader& reader);

}  // namespace omnisteer
