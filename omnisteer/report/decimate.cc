#include "omnisteer/report/decimate.h"

#include <algorithm>

#include "omnisteer/core/check.h"

namespace omnisteer::report {

std::size_t MinMaxPlan::size() const { return thinned ? 2 + 2 * bucket_begin.size() : rows; }

MinMaxPlan PlanMinMax(std::size_t rows, std::size_t max_points) {
  OMNISTEER_CHECK(max_points >= 4);
  MinMaxPlan plan;
  plan.rows = rows;
  if (rows <= max_points) return plan;
  plan.thinned = true;
  const std::size_t inner = rows - 2;  // rows 1 … rows − 2
  const std::size_t buckets = (max_points - 2) / 2;
  plan.bucket_begin.reserve(buckets);
  for (std::size_t b = 0; b < buckets; ++b) plan.bucket_begin.push_back(1 + b * inner / buckets);
  return plan;
}

namespace {

std::size_t BucketEnd(const MinMaxPlan& plan, std::size_t b) {
  return b + 1 < plan.bucket_begin.size() ? plan.bucket_begin[b + 1] : plan.rows - 1;
}

}  // namespace

std::vector<double> MinMaxTime(const MinMaxPlan& plan, const std::vector<double>& t) {
  OMNISTEER_CHECK(t.size() == plan.rows);
  if (!plan.thinned) return t;
  std::vector<double> out;
  out.reserve(plan.size());
  out.push_back(t.front());
  for (std::size_t b = 0; b < plan.bucket_begin.size(); ++b) {
    out.push_back(t[plan.bucket_begin[b]]);
    out.push_back(t[BucketEnd(plan, b) - 1]);
  }
  out.push_back(t.back());
  return out;
}

std::vector<double> MinMaxValues(const MinMaxPlan& plan, const std::vector<double>& y) {
  OMNISTEER_CHECK(y.size() == plan.rows);
  if (!plan.thinned) return y;
  std::vector<double> out;
  out.reserve(plan.size());
  out.push_back(y.front());
  for (std::size_t b = 0; b < plan.bucket_begin.size(); ++b) {
    const auto first = y.begin() + static_cast<std::ptrdiff_t>(plan.bucket_begin[b]);
    const auto last = y.begin() + static_cast<std::ptrdiff_t>(BucketEnd(plan, b));
    const auto [lo, hi] = std::minmax_element(first, last);
    if (lo <= hi) {
      out.push_back(*lo);
      out.push_back(*hi);
    } else {
      out.push_back(*hi);
      out.push_back(*lo);
    }
  }
  out.push_back(y.back());
  return out;
}

std::vector<std::size_t> StrideRows(std::size_t rows, std::size_t max_points) {
  OMNISTEER_CHECK(max_points >= 2);
  std::vector<std::size_t> out;
  if (rows == 0) return out;
  const std::size_t k = rows <= max_points ? 1 : (rows - 1 + max_points - 2) / (max_points - 1);
  for (std::size_t i = 0; i < rows; i += k) out.push_back(i);
  if (out.back() != rows - 1) out.push_back(rows - 1);
  return out;
}

}  // namespace omnisteer::report
