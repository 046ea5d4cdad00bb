#include "omnisteer/sweep/variant_run.h"

#include <charconv>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <exception>
#include <limits>
#include <string_view>

#include "omnisteer/io/closed_loop_output.h"
#include "omnisteer/io/json_summary.h"
#include "omnisteer/sim/closed_loop_run.h"
#include "omnisteer/sim/scenario_keys.h"
#include "omnisteer/sim/scenario_run.h"
#include "omnisteer/sweep/variants.h"

namespace omnisteer::sweep {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// CPU time of the calling thread [s]
double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

YAML::Node ParseBase(const SweepSpec& spec) {
  try {
    YAML::Node root = YAML::Load(spec.base_text);
    if (!root.IsMap()) {
      throw InputError({Problem{spec.base_file.string(), 0, 0, "",
                                "the base scenario is not a map of keys"}});
    }
    return root;
  } catch (const YAML::Exception& e) {
    throw InputError({Problem{spec.base_file.string(), e.mark.line + 1, e.mark.column + 1, "",
                              "the base scenario is not valid YAML: " + e.msg}});
  }
}

// the problems of a failed variant as one line: "key.path: message; …" (their file positions
// refer to the generated text, so they are left out)
std::string ReasonOf(const InputError& e) {
  std::string out;
  for (const Problem& p : e.problems()) {
    if (!out.empty()) out += "; ";
    out += p.key_path.empty() ? p.message : p.key_path + ": " + p.message;
  }
  return out.empty() ? std::string(e.what()) : out;
}

// the status of a run in the sweep's table, from how it ended (open or closed loop)
const char* StatusOf(sim::Termination t) {
  switch (t) {
    case sim::Termination::kCompleted:
    case sim::Termination::kGoalReached:
    case sim::Termination::kDuration:
      return "passed";
    case sim::Termination::kMonitorFault:
      return "monitor_fault";
    case sim::Termination::kNonFinite:
      return "non_finite";
    case sim::Termination::kWallTimeLimit:
      return "time_limit";
    case sim::Termination::kFaultUndetected:
      return "fault_undetected";
  }
  return "error";
}

bool Excluded(const std::string& key) {
  for (const char* k : {"omnisteer", "scenario", "description", "mode", "wall_time_s",
                        "real_time_factor", "termination_detail"}) {
    if (key == k) return true;
  }
  return false;
}

void Flatten(const nlohmann::json& j, const std::string& prefix, nlohmann::json& out,
             std::vector<std::string>* order) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (prefix.empty() && Excluded(key)) continue;
    if (it->is_object()) {
      Flatten(*it, key, out, order);
      continue;
    }
    out[key] = it->is_array() ? nlohmann::json(it->size()) : *it;
    if (order != nullptr) order->push_back(key);
  }
}

std::string CellOf(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_unsigned()) return std::to_string(v.get<unsigned long long>());
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number_float()) return FormatCell(v.get<double>());
  return v.dump();
}

}  // namespace

VariantBuilder::VariantBuilder(const SweepSpec& spec) : spec_(spec), base_(ParseBase(spec)) {
  for (const Variation& v : spec.variations) {
    std::string error;
    // a key a schema declares is set under the spelling the base file uses (its older name or
    // its name), so that a sweep of either spelling varies the one value
    auto path = ParseKeyPath(sim::ScenarioKeyAsSpelledIn(base_, v.key), &error);
    if (!path) throw InputError({Problem{v.where, 0, 0, v.key, error}});
    paths_.push_back(*path);
    std::vector<YAML::Node> parsed;
    for (const SweepValue& value : v.values) parsed.push_back(YAML::Load(value.yaml));
    values_.push_back(std::move(parsed));
    if (v.key == "seed") seed_varied_ = true;
  }
  if (!base_["name"].IsDefined()) base_["name"] = spec.base_file.stem().string();
  std::string ignored;
  const YAML::Node first = YAML::Load(ScenarioText(0, &ignored));
  closed_loop_ = first.IsMap() && first["trajectory"].IsDefined();
}

std::string VariantBuilder::ScenarioText(long long run_id, std::string* error) {
  YAML::Node root = YAML::Clone(base_);
  const std::vector<std::size_t> indices = ValueIndices(spec_, run_id);
  if (spec_.seeds == SeedMode::kPerRun && !seed_varied_) {
    root["seed"] = RunSeed(spec_.seed, run_id);
  }
  for (std::size_t i = 0; i < paths_.size(); ++i) {
    const std::string problem = SetByPath(root, paths_[i], YAML::Clone(values_[i][indices[i]]));
    if (!problem.empty() && error != nullptr && error->empty()) *error = problem;
  }
  YAML::Emitter e;
  e << root;
  return e.c_str();
}

std::vector<std::string> VariantBuilder::Cells(long long run_id) const {
  std::vector<std::string> cells;
  const std::vector<std::size_t> indices = ValueIndices(spec_, run_id);
  for (std::size_t i = 0; i < spec_.variations.size(); ++i) {
    cells.push_back(spec_.variations[i].values[indices[i]].cell);
  }
  return cells;
}

sim::ScenarioSpec VariantBuilder::Scenario(long long run_id) {
  std::string error;
  const std::string text = ScenarioText(run_id, &error);
  if (!error.empty()) throw InputError("", error);
  return sim::ReadScenarioYaml(text, spec_.base_file.string(), spec_.base_file.parent_path());
}

std::vector<Problem> CheckVariationKeys(const SweepSpec& spec) {
  std::vector<Problem> problems;
  VariantBuilder builder(spec);
  auto report = [&](const Variation& v, const std::string& message) {
    // v.where is file:line:column
    Problem p;
    const std::size_t c2 = v.where.rfind(':');
    const std::size_t c1 = c2 == std::string::npos ? c2 : v.where.rfind(':', c2 - 1);
    if (c1 != std::string::npos) {
      p.file = v.where.substr(0, c1);
      p.line = std::atoi(v.where.c_str() + c1 + 1);
      p.column = std::atoi(v.where.c_str() + c2 + 1);
    } else {
      p.file = v.where;
    }
    p.key_path = v.key;
    p.message = message;
    problems.push_back(std::move(p));
  };
  std::string error;
  const std::string text = builder.ScenarioText(0, &error);
  if (!error.empty()) {
    for (const Variation& v : spec.variations) {
      if (error.rfind(v.key, 0) == 0 || IsAtOrBelow(v.key, error.substr(0, error.find(':')))) {
        report(v, "cannot be set in the base scenario " + spec.base_file.string() + ": " + error);
        return problems;
      }
    }
    report(spec.variations.front(), error);
    return problems;
  }
  try {
    (void)sim::ReadScenarioYaml(text, spec.base_file.string(), spec.base_file.parent_path());
  } catch (const InputError& e) {
    for (const Problem& p : e.problems()) {
      if (p.message.rfind("unknown key", 0) != 0) continue;
      for (const Variation& v : spec.variations) {
        if (IsAtOrBelow(v.key, p.key_path)) {
          report(v, "is not a key of the scenario (" + p.key_path + ": " + p.message + ")");
        }
      }
    }
    if (!problems.empty()) return problems;
    // run 0 is bad: when the base scenario on its own is bad too, that is bad input (with the
    // base file's own lines), not a row per run
    try {
      (void)sim::ReadScenarioYaml(spec.base_text, spec.base_file.string(),
                                  spec.base_file.parent_path());
    } catch (const InputError& base_error) {
      for (Problem p : base_error.problems()) {
        p.message = "in the base scenario: " + p.message;
        problems.push_back(std::move(p));
      }
    }
  }
  return problems;
}

std::string SweepFingerprint(const SweepSpec& spec) {
  std::string canon;
  try {
    YAML::Emitter e;
    e << YAML::Load(spec.base_text);
    canon = e.c_str();
  } catch (const YAML::Exception&) {
    canon = spec.base_text;
  }
  canon += "\nseed " + std::to_string(spec.seed) +
           (spec.seeds == SeedMode::kPerRun ? " per_run\n" : " base\n");
  for (const Variation& v : spec.variations) {
    canon += v.key + " group " + v.group + ":";
    for (const SweepValue& value : v.values) canon += " " + value.yaml;
    canon += "\n";
  }
  std::uint64_t h = 1469598103934665603ULL;
  for (char c : canon) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

nlohmann::json RunVariant(VariantBuilder& builder, long long run_id,
                          const VariantRunOptions& options) {
  nlohmann::json record;
  record["run_id"] = run_id;
  nlohmann::json variant = nlohmann::json::object();
  const std::vector<std::string> cells = builder.Cells(run_id);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    variant[builder.spec().variations[i].key] = cells[i];
  }
  record["variant"] = variant;
  record["seed"] = nullptr;
  record["summary"] = nullptr;
  record["status"] = "error";
  record["reason"] = "";
  const Clock::time_point t0 = Clock::now();
  const double cpu0 = ThreadCpuSeconds();
  Clock::time_point t1 = t0;
  Clock::time_point t2 = t0;
  try {
    sim::ScenarioSpec spec;
    try {
      spec = builder.Scenario(run_id);
    } catch (const InputError& e) {
      record["status"] = "bad_variant";
      record["reason"] = ReasonOf(e);
      return record;
    }
    record["seed"] = spec.seed;
    if (spec.closed_loop) {
      sim::ClosedLoopSetup setup;
      try {
        setup = sim::MakeClosedLoopScenario(spec);
      } catch (const InputError& e) {
        record["status"] = "bad_variant";
        record["reason"] = ReasonOf(e);
        return record;
      }
      setup.wall_time_limit = options.wall_time_limit;
      t1 = Clock::now();
      const sim::ClosedLoopSummary summary = sim::RunClosedLoop(setup, nullptr);
      t2 = Clock::now();
      record["summary"] = io::ClosedLoopSummaryToJson(summary, spec, setup.vehicle.params());
      record["status"] = StatusOf(summary.termination);
      if (record["status"] != "passed") {
        // name the monitor that stopped the run
        std::string reason = summary.termination_detail;
        for (const motion_control::MonitorEvent& e : summary.monitor_events) {
          if (!e.fault) continue;
          const bool named = e.wheel >= 0 && static_cast<std::size_t>(e.wheel) < setup.vehicle.wheel_count();
          reason = std::string(motion_control::MonitorName(e.monitor)) +
                   (named ? " (" + setup.vehicle.params().wheels[static_cast<std::size_t>(e.wheel)].name + ")"
                          : std::string()) +
                   ": " + reason;
          break;
        }
        record["reason"] = reason;
      }
    } else {
      sim::ScenarioSetup setup;
      try {
        setup = sim::MakeScenarioSetup(spec);
      } catch (const InputError& e) {
        record["status"] = "bad_variant";
        record["reason"] = ReasonOf(e);
        return record;
      }
      sim::RunOptions run_options;
      run_options.wall_time_limit = options.wall_time_limit;
      t1 = Clock::now();
      const sim::RunSummary summary = sim::RunScenario(setup, run_options, nullptr);
      t2 = Clock::now();
      record["summary"] = io::SummaryToJson(summary, spec);
      record["status"] = StatusOf(summary.termination);
      if (record["status"] != "passed") record["reason"] = summary.termination_detail;
    }
  } catch (const std::exception& e) {
    record["status"] = "error";
    record["reason"] = e.what();
  }
  const Clock::time_point t3 = Clock::now();
  record["times"] = {{"setup_s", Seconds(t0, t1)},
                     {"simulation_s", Seconds(t1, t2)},
                     {"output_s", Seconds(t2, t3)},
                     {"cpu_s", ThreadCpuSeconds() - cpu0}};
  return record;
}

namespace {

// the summary of a default run, flattened: the column set of a kind of run
nlohmann::json TemplateFields(bool closed_loop, std::vector<std::string>* order) {
  const sim::ScenarioSpec spec;
  nlohmann::json j;
  if (closed_loop) {
    j = io::ClosedLoopSummaryToJson(sim::ClosedLoopSummary{}, spec, plant::VehicleParams{});
  } else {
    j = io::SummaryToJson(sim::RunSummary{}, spec);
  }
  nlohmann::json flat = nlohmann::json::object();
  Flatten(j, "", flat, order);
  return flat;
}

}  // namespace

std::vector<std::string> SummaryColumns(bool closed_loop) {
  std::vector<std::string> order;
  (void)TemplateFields(closed_loop, &order);
  return order;
}

std::vector<std::string> StringSummaryColumns(bool closed_loop) {
  std::vector<std::string> out;
  const nlohmann::json flat = TemplateFields(closed_loop, nullptr);
  for (const auto& [key, value] : flat.items()) {
    // first_lift_wheel: a wheel's name, null when none lifted
    if (value.is_string() || key == "first_lift_wheel") out.push_back(key);
  }
  return out;
}

std::vector<std::string> TableHeader(const SweepSpec& spec,
                                     const std::vector<std::string>& summary_columns) {
  std::vector<std::string> header{"run_id"};
  for (const Variation& v : spec.variations) header.push_back(v.key);
  for (const char* k : {"status", "reason", "seed"}) header.emplace_back(k);
  header.insert(header.end(), summary_columns.begin(), summary_columns.end());
  return header;
}

std::vector<std::string> RecordCells(const nlohmann::json& record, const SweepSpec& spec,
                                     const std::vector<std::string>& summary_columns) {
  return RecordCellsForHeader(record, TableHeader(spec, summary_columns));
}

std::vector<std::string> RecordCellsForHeader(const nlohmann::json& record,
                                              const std::vector<std::string>& header) {
  nlohmann::json flat = nlohmann::json::object();
  if (record.at("summary").is_object()) Flatten(record.at("summary"), "", flat, nullptr);
  const nlohmann::json& variant = record.at("variant");
  // a damaged record (a status that is not text) throws here
  const std::string& status = record.at("status").get_ref<const std::string&>();
  std::vector<std::string> cells;
  cells.reserve(header.size());
  bool before_status = true;  // the varied keys stand between run_id and status
  for (std::size_t i = 0; i < header.size(); ++i) {
    const std::string& c = header[i];
    if (i == 0) {
      cells.push_back(CellOf(record.at("run_id")));
    } else if (before_status && c != "status") {
      cells.push_back(variant.contains(c) ? CellOf(variant[c]) : std::string());
    } else if (before_status) {
      before_status = false;
      cells.push_back(status);
    } else if (c == "reason" || c == "seed") {
      cells.push_back(CellOf(record.at(c)));
    } else {
      cells.push_back(flat.contains(c) ? CellOf(flat[c]) : std::string());
    }
  }
  return cells;
}

nlohmann::json RecordFields(const nlohmann::json& record) {
  nlohmann::json flat = nlohmann::json::object();
  if (record.at("summary").is_object()) {
    Flatten(record.at("summary"), "", flat, nullptr);
    // an event that never happened (null in the summary) compares as happening never: at +inf,
    // its wheel as "none"; a field that does not apply (time_to_goal_s of a commanded twist)
    // stays null
    const bool tracking = !flat.contains("control") || flat["control"] == "trajectory";
    for (const char* time_field : {"first_lift_time_s", "time_to_goal_s"}) {
      if (!flat.contains(time_field) || !flat[time_field].is_null()) continue;
      if (std::string_view(time_field) == "time_to_goal_s" && !tracking) continue;
      flat[time_field] = std::numeric_limits<double>::infinity();
    }
    if (flat.contains("first_lift_wheel") && flat["first_lift_wheel"].is_null()) {
      flat["first_lift_wheel"] = "none";
    }
  }
  flat["status"] = record.at("status");
  flat["reason"] = record.at("reason");
  flat["seed"] = record.at("seed");
  flat["run_id"] = record.at("run_id");
  // a varied value that is a number compares as one
  for (const auto& [key, value] : record.at("variant").items()) {
    flat[key] = value;
    if (!value.is_string()) continue;
    const std::string& text = value.get_ref<const std::string&>();
    double v = 0.0;
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, v);
    if (ec == std::errc() && ptr == end && !text.empty()) flat[key] = v;
  }
  return flat;
}

std::string CsvLine(const std::vector<std::string>& cells) {
  std::string line;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i > 0) line += ',';
    const std::string& c = cells[i];
    if (c.find_first_of(",\"\n\r") == std::string::npos) {
      line += c;
      continue;
    }
    // RFC 4180: a quoted cell keeps its commas and line breaks (a reason of several problems,
    // one per line), a quote doubled
    line += '"';
    for (char ch : c) {
      if (ch == '"') line += '"';
      line += ch;
    }
    line += '"';
  }
  return line;
}

}  // namespace omnisteer::sweep
