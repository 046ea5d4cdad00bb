#pragma once
/// @file
/// One run of a sweep: the base scenario with the run's overrides (VariantBuilder), run without
/// a time series, and its record — the per-run JSON of `DIR/runs/` and the row of results.csv.
///
/// A variant is the base scenario's YAML tree with each varied key set by its path
/// (key_path.h), emitted as YAML text and read by sim::ReadScenarioYaml, so every check of a
/// scenario file applies to every variant. A key that does not exist in the scenario schema is a
/// bad sweep file (CheckVariationKeys); a value rejected for one variant makes that run
/// `bad_variant` with the scenario reader's messages as its reason.
///
/// The record of a run (`runs/<shard>/<id>.json`):
/// @code
///   {"run_id": 12, "status": "passed", "reason": "", "seed": 1,
///    "variant": {"trajectory.speed_kmh": "30", …},   // the cells of the varied keys
///    "summary": {…},                                  // io summary JSON (null for bad_variant)
///    "times": {"setup_s": …, "simulation_s": …, "output_s": …,   // wall clock
///              "cpu_s": …}}                                        // CPU time of the run
/// @endcode
/// Status: `passed` (the run ended as `omnisteer run` exits 0: goal_reached or duration, or an
/// open-loop run completed), `monitor_fault`, `non_finite`, `time_limit`, `bad_variant`, `error`
/// (anything else that went wrong, with its message). The row: run_id, the varied keys, status,
/// reason, seed, then the flattened summary fields (SummaryColumns).
///
/// A VariantBuilder holds its own parsed copy of the base tree: use one per thread.

#include <yaml-cpp/yaml.h>

#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/sim/scenario_file.h"
#include "omnisteer/sweep/key_path.h"
#include "omnisteer/sweep/sweep_file.h"

namespace omnisteer::sweep {

/// Every status a run record can have (`status` of the record and of the results table).
inline constexpr std::array<std::string_view, 7> kRunStatuses = {
    "passed",     "monitor_fault", "non_finite", "time_limit", "fault_undetected",
    "bad_variant", "error"};

/// Builds the scenario of any run id of a sweep.
class VariantBuilder {
 public:
  /// Parses the base text; throws InputError when it is not YAML.
  explicit VariantBuilder(const SweepSpec& spec);

  /// The scenario YAML text of run `run_id`; `error` receives a structural problem (a list index
  /// that does not exist, a key below a plain value), which makes the run a bad variant.
  [[nodiscard]] std::string ScenarioText(long long run_id, std::string* error);
  /// The cells of the varied values of run `run_id`, in the order of the variations.
  [[nodiscard]] std::vector<std::string> Cells(long long run_id) const;
  /// The scenario of run `run_id`; throws InputError (the variant is bad).
  [[nodiscard]] sim::ScenarioSpec Scenario(long long run_id);

  [[nodiscard]] const SweepSpec& spec() const { return spec_; }
  /// True when the base scenario (with run 0's overrides) is closed loop (`trajectory:`).
  [[nodiscard]] bool closed_loop() const { return closed_loop_; }

 private:
  const SweepSpec& spec_;
  YAML::Node base_;
  std::vector<std::vector<PathStep>> paths_;
  std::vector<std::vector<YAML::Node>> values_;  // parsed, per variation
  bool seed_varied_ = false;
  bool closed_loop_ = false;
};

/// Problems of the sweep file found by building run 0: a varied key that the scenario schema
/// does not know, or that cannot be set in the base tree; and, when run 0 is rejected and the base
/// scenario on its own is rejected too, the base scenario's problems (at its own lines). Empty
/// when the keys and the base are fine.
[[nodiscard]] std::vector<Problem> CheckVariationKeys(const SweepSpec& spec);

/// A hash of everything that defines the runs (the parsed base scenario, keys, values, groups,
/// seeds), hex; results of one sweep in a directory must carry the same.
[[nodiscard]] std::string SweepFingerprint(const SweepSpec& spec);

/// Options of each run.
struct VariantRunOptions {
  double wall_time_limit = 0.0;  ///< [s] per run; 0: none
};

/// Runs run `run_id` and returns its record; never throws for a bad variant or a failed run.
[[nodiscard]] nlohmann::json RunVariant(VariantBuilder& builder, long long run_id,
                                        const VariantRunOptions& options = {});

/// The summary columns of results.csv for a closed- or open-loop sweep: every scalar field of
/// the io summary JSON (nested objects joined with '.', a list as its length), in the JSON's
/// (alphabetical) order, without the fields that differ between identical runs (wall_time_s,
/// real_time_factor) or say nothing per run (omnisteer, scenario, description, mode,
/// termination_detail — the detail is in `reason`).
[[nodiscard]] std::vector<std::string> SummaryColumns(bool closed_loop);

/// The summary columns whose values are text (compared with == and != in conditions).
[[nodiscard]] std::vector<std::string> StringSummaryColumns(bool closed_loop);

/// The header of results.csv: run_id, the varied keys, status, reason, seed, `summary_columns`.
[[nodiscard]] std::vector<std::string> TableHeader(const SweepSpec& spec,
                                                   const std::vector<std::string>& summary_columns);

/// The cells of a record in the order of TableHeader.
[[nodiscard]] std::vector<std::string> RecordCells(const nlohmann::json& record,
                                                   const SweepSpec& spec,
                                                   const std::vector<std::string>& summary_columns);

/// The cells of a record in the order of a results.csv `header` (TableHeader: run_id, the
/// varied keys, status, reason, seed, the summary columns), as RecordCells gives them, without
/// the sweep file: the manifest's header is enough (a report of a sweep killed before its first
/// table). Throws nlohmann::json::exception for a damaged record (a field missing, a status that
/// is not text).
[[nodiscard]] std::vector<std::string> RecordCellsForHeader(
    const nlohmann::json& record, const std::vector<std::string>& header);

/// The flattened summary of a record with status, reason, seed and the varied keys: the fields a
/// condition (condition.h) can name. Numbers as numbers, null where the summary has none. An
/// event that never happened (first_lift_time_s, time_to_goal_s: null in the summary) is +inf
/// here, "never", and first_lift_wheel "none", so `first_lift_time_s < 10` is false for a run
/// without a lift; time_to_goal_s of a commanded twist (no goal) stays null.
[[nodiscard]] nlohmann::json RecordFields(const nlohmann::json& record);

/// One CSV row of cells (no newline at its end), quoted where needed (RFC 4180: a quoted cell
/// keeps its commas and line breaks, a quote is doubled).
[[nodiscard]] std::string CsvLine(const std::vector<std::string>& cells);

}  // namespace omnisteer::sweep
