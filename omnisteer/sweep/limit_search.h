#pragma once
/// @file
/// The limit of one key: the largest value in [lower, upper] that still passes, for a verdict
/// that is monotone in the value (passes up to some x*, fails above), by bisection.
///
/// Both ends are evaluated first: when the lower end fails there is no passing value
/// (`kLowerFails`); when the upper end passes the limit lies at or above it (`kUpperPasses`).
/// Otherwise the bracket [pass, fail] is narrowed until fail − pass ≤ tolerance; with
/// `parallel` = k > 1 each round evaluates k equally spaced interior points at once (k+1
/// sub-intervals), which takes ⌈log_{k+1}((upper − lower)/tolerance)⌉ rounds instead of
/// ⌈log₂(…)⌉. The result is the largest value seen to pass (within `tolerance` of x*). A pass
/// found above a failure in one round is reported as non-monotone (the bracket then keeps the
/// lowest failure).

#include <functional>
#include <string>
#include <vector>

namespace omnisteer::sweep {

/// One evaluated value.
struct LimitProbe {
  double value = 0.0;
  bool passes = false;
  std::string detail;  ///< what the evaluator says about the run (printed by the CLI)
};

/// How the search ended.
enum class LimitOutcome {
  kFound,        ///< lower passes, upper fails: limit in between
  kLowerFails,   ///< no value of the range passes
  kUpperPasses,  ///< the whole range passes
};

struct LimitResult {
  LimitOutcome outcome = LimitOutcome::kFound;
  double limit = 0.0;         ///< largest value that passed (kFound, kUpperPasses)
  double first_failure = 0.0; ///< smallest value that failed above it (kFound, kLowerFails)
  bool monotone = true;       ///< false when a pass was seen above a failure
  std::vector<LimitProbe> probes;  ///< in evaluation order
};

/// Evaluates a batch of values (in parallel if it likes), returning one probe per value, in order.
using LimitEvaluator = std::function<std::vector<LimitProbe>(const std::vector<double>&)>;

/// The search; throws std::invalid_argument when !(lower < upper) or tolerance ≤ 0.
[[nodiscard]] LimitResult FindLimit(double lower, double upper, double tolerance, int parallel,
                                    const LimitEvaluator& evaluate);

}  // namespace omnisteer::sweep
