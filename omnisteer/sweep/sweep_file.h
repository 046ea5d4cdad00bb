#pragma once
/// @file
/// A sweep file: a base scenario and variations of its keys (docs/sweeps.md).
/// @code
///   name: iso_speed_mass             # optional (default: the file name without .yaml)
///   base: ../thesis/iso3888_2_robot.yaml   # a scenario file, relative to the sweep file
///   seed: 1                          # seed of the random samples and of per-run seeds [int ≥ 0]
///   seeds: base                      # base: every run keeps the base scenario's `seed`;
///                                    # per_run: seed = Hash(sweep seed, run id) for each run
///   variations:
///     - key: trajectory.speed_kmh    # a key path of the scenario (dots, [i] for list elements)
///       grid: {start: 20, stop: 40, count: 5, spacing: linear}   # or spacing: log
///       group: speed                 # optional: variations of one group advance together (zip)
///     - key: trajectory.start_speed_kmh
///       values: [20, 25, 30, 35, 40]
///       group: speed
///     - key: vehicle.mass
///       random: {distribution: uniform, min: 250, max: 350, count: 4}
///       # normal: mean, std (optional min/max clip); log_uniform: min > 0, max;
///       # integer: true rounds every sample
/// @endcode
/// Variations combine as a cartesian product, in the order listed (the first one varies
/// slowest); a group is one dimension, at the place of its first member, and its members must
/// have the same number of values. Every problem of the file is reported at once with
/// file:line:column and key path, together with the base scenario's own problems (at its
/// lines, "in the base scenario: …") that no variant can mend: a base that is not UTF-8 YAML,
/// an unknown key; and, when the sweep file has problems of its own, every other problem of the
/// base that is not at, above or below a varied key. Whether a varied key exists in the
/// scenario is checked by the sweep itself (CheckVariationKeys), not here.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace omnisteer::sweep {

/// One value of a variation.
struct SweepValue {
  std::string yaml;  ///< the value as flow YAML text (a scalar, a list or a map)
  std::string cell;  ///< the value as written to results.csv (a number in shortest round-trip)
};

/// One varied key.
struct Variation {
  std::string key;                ///< key path in the scenario, e.g. `vehicle.wheels[2].x`
  std::vector<SweepValue> values;  ///< in order; never empty in a valid file
  std::string group;               ///< zip group; empty: a dimension of its own
  std::string where;               ///< `file:line:column` of its `key:` (for messages)
};

/// How the scenario's top-level `seed` is set per run.
enum class SeedMode {
  kBase,    ///< every run keeps the base scenario's seed (common random numbers)
  kPerRun,  ///< seed = RunSeed(sweep seed, run id)
};

/// A sweep, as read.
struct SweepSpec {
  std::string file;                  ///< the sweep file
  std::string name = "sweep";
  std::filesystem::path base_file;   ///< the base scenario (resolved against the sweep file)
  std::string base_text;             ///< its text
  std::uint64_t seed = 1;
  SeedMode seeds = SeedMode::kBase;
  std::vector<Variation> variations;
  /// The product's dimensions in order; each lists the variation indices that advance together.
  std::vector<std::vector<std::size_t>> dimensions;
};

/// Reads a sweep file and its base scenario's text; throws InputError listing every problem of
/// both (see above).
[[nodiscard]] SweepSpec ReadSweepFile(const std::string& path);

/// Reads sweep YAML text; `name` stands for the file in messages and `base_dir` resolves `base:`.
[[nodiscard]] SweepSpec ReadSweepYaml(const std::string& text, const std::string& name,
                                      const std::filesystem::path& base_dir);

/// `count` values from `start` to `stop` inclusive, linear or logarithmic (start, stop > 0).
[[nodiscard]] std::vector<double> GridValues(double start, double stop, int count, bool log);

/// Shortest round-trip decimal text of a double ("0.1", "296.09", "1e-09").
[[nodiscard]] std::string FormatCell(double value);

}  // namespace omnisteer::sweep
