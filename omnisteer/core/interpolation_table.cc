#include "omnisteer/core/interpolation_table.h"

#include <cmath>
#include <cstddef>
#include <sstream>

namespace omnisteer {

double InterpolationTable::At(double x) const noexcept {
  const std::size_t n = breakpoints.size() < values.size() ? breakpoints.size() : values.size();
  if (n == 0 || std::isnan(x)) return n == 0 ? 0.0 : x;
  if (n == 1) return values[0];
  // the interval [x_i, x_{i+1}] holding x; the end intervals when outside
  std::size_t i = 0;
  if (x <= breakpoints[0]) {
    if (extrapolation == Extrapolation::kClamp) return values[0];
    i = 0;
  } else if (x >= breakpoints[n - 1]) {
    if (extrapolation == Extrapolation::kClamp) return values[n - 1];
    i = n - 2;
  } else {
    // tables are short (Tab. B.2 has two rows): a linear scan beats a binary search
    while (i + 2 < n && x >= breakpoints[i + 1]) ++i;
  }
  const double x0 = breakpoints[i], x1 = breakpoints[i + 1];
  const double y0 = values[i], y1 = values[i + 1];
  return y0 + (y1 - y0) * ((x - x0) / (x1 - x0));
}

std::vector<std::string> Validate(const InterpolationTable& table, std::string_view key) {
  std::vector<std::string> problems;
  const std::string k(key);
  if (table.breakpoints.empty()) {
    problems.push_back(k + ".breakpoints: found an empty list, expected at least one breakpoint");
  }
  if (table.breakpoints.size() != table.values.size()) {
    std::ostringstream m;
    m << k << ".values: found " << table.values.size() << " values for " << table.breakpoints.size()
      << " breakpoints, expected one value per breakpoint";
    problems.push_back(m.str());
  }
  for (std::size_t i = 0; i < table.breakpoints.size(); ++i) {
    const double x = table.breakpoints[i];
    if (!std::isfinite(x)) {
      std::ostringstream m;
      m << k << ".breakpoints[" << i << "]: found " << x << ", expected a finite number";
      problems.push_back(m.str());
    } else if (i > 0 && std::isfinite(table.breakpoints[i - 1]) &&
               !(x > table.breakpoints[i - 1])) {
      std::ostringstream m;
      m << k << ".breakpoints[" << i << "]: found " << x << " after " << table.breakpoints[i - 1]
        << ", expected strictly increasing breakpoints";
      problems.push_back(m.str());
    }
  }
  for (std::size_t i = 0; i < table.values.size(); ++i) {
    if (!std::isfinite(table.values[i])) {
      std::ostringstream m;
      m << k << ".values[" << i << "]: found " << table.values[i] << ", expected a finite number";
      problems.push_back(m.str());
    }
  }
  return problems;
}

}  // namespace omnisteer
