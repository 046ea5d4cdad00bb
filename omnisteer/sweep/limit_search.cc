#include "omnisteer/sweep/limit_search.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace omnisteer::sweep {

LimitResult FindLimit(double lower, double upper, double tolerance, int parallel,
                      const LimitEvaluator& evaluate) {
  if (!(lower < upper) || !std::isfinite(lower) || !std::isfinite(upper)) {
    throw std::invalid_argument("the range needs lower < upper, both finite");
  }
  if (!(tolerance > 0.0)) throw std::invalid_argument("the tolerance must be > 0");
  const int k = std::max(1, parallel);
  LimitResult result;
  auto run = [&](const std::vector<double>& values) {
    std::vector<LimitProbe> probes = evaluate(values);
    if (probes.size() != values.size()) {
      throw std::logic_error("the evaluator returned another number of probes than values");
    }
    for (std::size_t i = 0; i < probes.size(); ++i) probes[i].value = values[i];
    result.probes.insert(result.probes.end(), probes.begin(), probes.end());
    return probes;
  };

  // both ends first
  const std::vector<LimitProbe> ends = run({lower, upper});
  if (!ends[0].passes) {
    result.outcome = LimitOutcome::kLowerFails;
    result.first_failure = lower;
    result.monotone = !ends[1].passes;
    if (ends[1].passes) result.limit = upper;
    return result;
  }
  if (ends[1].passes) {
    result.outcome = LimitOutcome::kUpperPasses;
    result.limit = upper;
    return result;
  }
  double pass = lower;
  double fail = upper;
  while (fail - pass > tolerance) {
    std::vector<double> values;
    for (int i = 1; i <= k; ++i) values.push_back(pass + (fail - pass) * i / (k + 1));
    const std::vector<LimitProbe> probes = run(values);
    // the lowest failure bounds the bracket; the highest pass below it is the new pass
    std::size_t first_fail = probes.size();
    for (std::size_t i = 0; i < probes.size(); ++i) {
      if (!probes[i].passes) {
        first_fail = i;
        break;
      }
    }
    for (std::size_t i = first_fail; i < probes.size(); ++i) {
      if (probes[i].passes) result.monotone = false;
    }
    const double new_fail = first_fail < probes.size() ? probes[first_fail].value : fail;
    const double new_pass = first_fail > 0 ? probes[first_fail - 1].value : pass;
    pass = new_pass;
    fail = new_fail;
  }
  result.outcome = LimitOutcome::kFound;
  result.limit = pass;
  result.first_failure = fail;
  return result;
}

}  // namespace omnisteer::sweep
