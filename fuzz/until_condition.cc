// Fuzz target: the `--until` condition of `omnisteer limit` through Condition::Parse, with the
// fields `limit` gives it for a closed-loop run (the summary columns, status, reason, seed,
// run_id and a varied key), and without a field list; each parsed condition is evaluated on a
// passed run, on a run without a summary (nulls) and on an empty record.

#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "fuzz/fuzz_input.h"
#include "omnisteer/sweep/condition.h"
#include "omnisteer/sweep/variant_run.h"

namespace {

struct Fields {
  std::set<std::string> names;
  std::set<std::string> text{"status", "reason"};
  nlohmann::json passed = nlohmann::json::object();
  nlohmann::json unjudged = nlohmann::json::object();
};

const Fields& ClosedLoopFields() {
  static const Fields fields = [] {
    using namespace omnisteer::sweep;
    Fields f;
    for (const std::string& c : SummaryColumns(true)) f.names.insert(c);
    for (const std::string& c : StringSummaryColumns(true)) f.text.insert(c);
    for (const char* n : {"status", "reason", "seed", "run_id", "vehicle.mass"}) f.names.insert(n);
    double value = 0.25;
    for (const std::string& n : f.names) {
      const bool text = f.text.count(n) != 0;
      f.passed[n] = text ? nlohmann::json(n == "status" ? "passed" : "") : nlohmann::json(value);
      f.unjudged[n] = text ? nlohmann::json(n == "status" ? "bad_variant" : "x") : nlohmann::json();
      value = -2.0 * value;
    }
    return f;
  }();
  return fields;
}

void Evaluate(const omnisteer::sweep::Condition& condition, const Fields& f) {
  (void)condition.Evaluate(f.passed);
  (void)condition.Evaluate(f.unjudged);
  (void)condition.Evaluate(nlohmann::json::object());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace omnisteer;
  const std::string text = fuzz::Text(data, size);
  const Fields& fields = ClosedLoopFields();
  fuzz::AcceptInputErrors([&] {
    Evaluate(sweep::Condition::Parse(text, fields.names, fields.text), fields);
  });
  fuzz::AcceptInputErrors([&] { Evaluate(sweep::Condition::Parse(text), fields); });
  return 0;
}
