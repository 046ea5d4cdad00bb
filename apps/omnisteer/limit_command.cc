// `omnisteer limit SCENARIO.yaml --key K --range a:b --until "EXPR"`: the largest value of a
// scenario key in [a, b] for which the run does not meet EXPR (a condition on its summary,
// omnisteer/sweep/condition.h), by bisection (omnisteer/sweep/limit_search.h). Prints every run
// it took and the result (docs/sweeps.md).

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "apps/omnisteer/command.h"
#include "omnisteer/files/atomic_file.h"
#include "omnisteer/core/diagnostics.h"
#include "omnisteer/sweep/condition.h"
#include "omnisteer/sweep/limit_search.h"
#include "omnisteer/sweep/results_dir.h"
#include "omnisteer/sweep/sweep_file.h"
#include "omnisteer/sweep/sweep_runner.h"
#include "omnisteer/sweep/variant_run.h"

namespace omnisteer::cli {

namespace {

namespace fs = std::filesystem;

struct LimitCommandOptions {
  std::string scenario;
  std::vector<std::string> keys;
  std::string range;
  std::string until;
  double tolerance = 0.0;  // 0: (b − a)/100
  int jobs = 1;
  double run_time_limit = 0.0;
  std::string output_dir;
};

std::pair<double, double> ParseRange(const std::string& text) {
  const std::size_t colon = text.find(':');
  auto number = [&](const std::string& s, double* v) {
    try {
      std::size_t used = 0;
      *v = std::stod(s, &used);
      return used == s.size() && std::isfinite(*v);
    } catch (const std::exception&) {
      return false;
    }
  };
  double a = 0.0;
  double b = 0.0;
  if (colon == std::string::npos || !number(text.substr(0, colon), &a) ||
      !number(text.substr(colon + 1), &b) || !(a < b)) {
    throw InputError("--range", "found '" + text + "', expected LOWER:UPPER with LOWER < UPPER");
  }
  return {a, b};
}

// a sweep of one run: the scenario with every key set to `value`
sweep::SweepSpec OneRun(const sweep::SweepSpec& base, double value) {
  sweep::SweepSpec s = base;
  const std::string cell = sweep::FormatCell(value);
  for (sweep::Variation& v : s.variations) v.values = {{cell, cell}};
  return s;
}

// a value for the terminal (limit.json keeps every digit)
std::string Short(double v) { return fmt::format("{:.6g}", v); }

std::string Detail(const nlohmann::json& fields, const std::vector<std::string>& names) {
  const std::string status = fields.value("status", std::string("?"));
  std::string out = "status " + status;
  if (status != "passed") {
    std::string reason = fields.value("reason", std::string());
    if (reason.size() > 90) reason = reason.substr(0, 87) + "...";
    out += " (" + reason + ")";
  }
  for (const std::string& n : names) {
    if (n == "status") continue;
    const nlohmann::json v = fields.contains(n) ? fields[n] : nlohmann::json();
    std::string text;
    if (v.is_null()) {
      text = "-";
    } else if (v.is_number_float()) {
      text = fmt::format("{:.4g}", v.get<double>());
    } else if (v.is_string()) {
      text = v.get<std::string>();
    } else {
      text = v.dump();
    }
    out += ", " + n + " " + text;
  }
  return out;
}

int Run(const LimitCommandOptions& o) {
  const auto [lower, upper] = ParseRange(o.range);
  const double tolerance = o.tolerance > 0.0 ? o.tolerance : (upper - lower) / 100.0;

  // the scenario as the base of a one-variation sweep
  sweep::SweepSpec base;
  base.file = o.scenario;
  base.name = fs::path(o.scenario).stem().string();
  base.base_file = o.scenario;
  {
    std::ifstream in(o.scenario, std::ios::binary);
    if (!in) throw InputError({Problem{o.scenario, 0, 0, "", "cannot open the file"}});
    base.base_text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  for (const std::string& key : o.keys) {
    sweep::Variation v;
    v.key = key;
    v.where = "--key";
    std::string error;
    if (!sweep::ParseKeyPath(key, &error)) throw InputError("--key", error);
    base.dimensions.push_back({base.variations.size()});
    base.variations.push_back(v);
  }
  // the keys must exist in the scenario (built at the lower end); the scenario itself must read
  const sweep::SweepSpec first = OneRun(base, lower);
  if (std::vector<Problem> p = sweep::CheckVariationKeys(first); !p.empty()) {
    for (Problem& q : p) {
      q.file.clear();
      q.line = q.column = 0;
      q.key_path = "--key " + q.key_path;
    }
    throw InputError(std::move(p));
  }
  (void)sim::ReadScenarioFile(o.scenario);

  // the condition, with the fields of this kind of run
  const sweep::VariantBuilder probe_builder(first);
  std::set<std::string> fields;
  std::set<std::string> text_fields{"status", "reason"};
  for (const std::string& c : sweep::SummaryColumns(probe_builder.closed_loop())) fields.insert(c);
  for (const std::string& c : sweep::StringSummaryColumns(probe_builder.closed_loop())) {
    text_fields.insert(c);
  }
  for (const char* f : {"status", "reason", "seed", "run_id"}) fields.insert(f);
  for (const std::string& k : o.keys) fields.insert(k);
  const sweep::Condition condition = sweep::Condition::Parse(o.until, fields, text_fields);

  std::printf("limit of %s in [%s, %s] until \"%s\" (tolerance %s)\n", o.keys.front().c_str(),
              sweep::FormatCell(lower).c_str(), sweep::FormatCell(upper).c_str(), o.until.c_str(),
              sweep::FormatCell(tolerance).c_str());
  std::fflush(stdout);
  nlohmann::json probes_json = nlohmann::json::array();
  sweep::VariantRunOptions run_options;
  run_options.wall_time_limit = o.run_time_limit;
  const int jobs = sweep::DefaultJobs(o.jobs, 1);

  const sweep::LimitEvaluator evaluate = [&](const std::vector<double>& values) {
    std::vector<nlohmann::json> records(values.size());
    std::vector<std::thread> threads;
    for (std::size_t i = 0; i < values.size(); ++i) {
      threads.emplace_back([&, i] {
        const sweep::SweepSpec one = OneRun(base, values[i]);
        sweep::VariantBuilder builder(one);
        records[i] = sweep::RunVariant(builder, 0, run_options);
      });
    }
    for (std::thread& t : threads) t.join();
    std::vector<sweep::LimitProbe> probes;
    for (std::size_t i = 0; i < values.size(); ++i) {
      const nlohmann::json f = sweep::RecordFields(records[i]);
      sweep::LimitProbe p;
      p.value = values[i];
      p.passes = !condition.Evaluate(f);
      p.detail = Detail(f, condition.fields());
      std::printf("  %s = %-10s %-6s %s\n", o.keys.front().c_str(), Short(values[i]).c_str(),
                  p.passes ? "passes" : "fails", p.detail.c_str());
      std::fflush(stdout);
      nlohmann::json pj = {{"value", values[i]}, {"passes", p.passes}, {"record", records[i]}};
      probes_json.push_back(pj);
      probes.push_back(std::move(p));
    }
    return probes;
  };
  const sweep::LimitResult r = sweep::FindLimit(lower, upper, tolerance, jobs, evaluate);

  const std::string key = o.keys.front();
  const std::size_t runs = r.probes.size();
  int code = kExitOk;
  std::string outcome;
  switch (r.outcome) {
    case sweep::LimitOutcome::kFound:
      outcome = "found";
      std::printf("limit: %s = %s passes, %s fails (%zu runs)\n", key.c_str(),
                  Short(r.limit).c_str(), Short(r.first_failure).c_str(), runs);
      break;
    case sweep::LimitOutcome::kUpperPasses:
      outcome = "upper_passes";
      std::printf("limit: the whole range passes: %s = %s (the upper end) passes; the limit is "
                  "above it (%zu runs)\n",
                  key.c_str(), sweep::FormatCell(upper).c_str(), runs);
      break;
    case sweep::LimitOutcome::kLowerFails:
      outcome = "lower_fails";
      std::printf("limit: no value passes: %s = %s (the lower end) already fails (%zu runs)\n",
                  key.c_str(), sweep::FormatCell(lower).c_str(), runs);
      code = kExitLimitExceeded;
      break;
  }
  if (!r.monotone) {
    std::printf("  note: a value passed above one that failed: the condition is not monotone in "
                "%s, the result is one of its limits\n",
                key.c_str());
  }
  if (!o.output_dir.empty()) {
    const fs::path dir(o.output_dir);
    CreateOutputFolder(dir, "-o");
    nlohmann::json j;
    j["scenario"] = o.scenario;
    j["keys"] = o.keys;
    j["range"] = {lower, upper};
    j["until"] = o.until;
    j["tolerance"] = tolerance;
    j["outcome"] = outcome;
    j["limit"] = r.outcome == sweep::LimitOutcome::kLowerFails ? nlohmann::json() : nlohmann::json(r.limit);
    j["first_failure"] =
        r.outcome == sweep::LimitOutcome::kUpperPasses ? nlohmann::json() : nlohmann::json(r.first_failure);
    j["monotone"] = r.monotone;
    j["runs"] = probes_json;
    WriteTextAtomically(j.dump(1) + "\n", dir / "limit.json");
    std::printf("  output                             %s\n", (dir / "limit.json").string().c_str());
  }
  return code;
}

}  // namespace

CommandRunner RegisterLimitCommand(CLI::App& app) {
  auto options = std::make_shared<LimitCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "limit",
      "Find the largest value of a scenario key in a range that still passes: bisection on the "
      "runs' summaries, a run failing when it meets the --until condition (e.g. \"cones_hit > "
      "0\"). Prints every run it took. Exit 0: found (or the whole range passes), 3: the lower "
      "end already fails, 2: bad input.");
  sub->add_option("scenario", options->scenario, "scenario file (YAML)")->required();
  sub->add_option("-k,--key", options->keys,
                  "key path to vary (repeat to set several keys to the same value, e.g. "
                  "trajectory.speed_kmh and trajectory.start_speed_kmh)")
      ->required();
  sub->add_option("-r,--range", options->range, "LOWER:UPPER of the value")->required();
  sub->add_option("-u,--until", options->until,
                  "condition on summary fields that makes a run fail: field op number (> >= < "
                  "<= == !=) joined by and/or, e.g. \"cones_hit > 0 or status != passed\"")
      ->required();
  sub->add_option("-t,--tolerance", options->tolerance,
                  "stop when the bracket is this narrow (default: (UPPER - LOWER)/100)")
      ->check(CLI::PositiveNumber);
  sub->add_option("-j,--jobs", options->jobs,
                  "runs per round, in parallel (1: plain bisection; 0: the cores)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--run-time-limit", options->run_time_limit,
                  "wall-clock limit of each run [s] (0: none)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("-o,--output", options->output_dir, "write DIR/limit.json (every run's record)");
  return [options] { return Run(*options); };
}

}  // namespace omnisteer::cli
