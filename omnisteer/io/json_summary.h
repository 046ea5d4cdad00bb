#pragma once
/// @file
/// The run summary as JSON (`DIR/summary.json`): every field of `sim::RunSummary` under its
/// own name (units in the names, `_g`, `_n`, `_s`, `_deg`, `_nm`, `_mps`, `_m`), plus the
/// scenario's `description`, `duration_s` and `plant_step_s`, and the `omnisteer` version.
/// Non-finite numbers (which only a failed run can produce) are written as null.
/// The file is written atomically: to `summary.json.tmp`, then renamed.

#include <filesystem>
#include <nlohmann/json.hpp>

#include "omnisteer/sim/scenario_file.h"
#include "omnisteer/sim/summary.h"

namespace omnisteer::io {

/// `v` as a JSON number, or null where it is not finite (JSON has no NaN or infinity).
[[nodiscard]] nlohmann::json JsonNumber(double v);

/// The summary as a JSON object.
[[nodiscard]] nlohmann::json SummaryToJson(const sim::RunSummary& summary,
                                           const sim::ScenarioSpec& spec);

/// Writes `json` (indented) to `path` via `path`.tmp and a rename; throws std::runtime_error.
void WriteJsonAtomically(const nlohmann::json& json, const std::filesystem::path& path);

}  // namespace omnisteer::io
