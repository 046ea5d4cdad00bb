#pragma once
/// @file
/// Thinning a time series for display, never for the data (the files keep every row).
///
/// Min/max decimation for the time plots: with n rows and at most `max_points` points per trace
/// (n > max_points), row 0 and row n−1 are kept as they are and the rows 1 … n−2 in between are
/// split into B = ⌊(max_points − 2)/2⌋ buckets of consecutive rows (sizes differ by at most one).
/// Each bucket gives two points: the bucket's minimum and maximum, in the order they occur, drawn
/// at the bucket's first and last time. So every trace has exactly 2 + 2·B points, keeps the
/// first and the last sample and every extreme value exactly (the global minimum and maximum
/// among them), and a spike is never lost; the time of an extreme is off by less than one bucket
/// (duration/B). All channels of a run share the time base. With n ≤ max_points nothing is
/// thinned.
///
/// Stride decimation for the path and the animation: rows 0, k, 2k, … and always the last row,
/// k = ⌈(n − 1)/(max_points − 1)⌉ — real samples whose pose, wheel angles and time belong
/// together.

#include <cstddef>
#include <vector>

namespace omnisteer::report {

/// The buckets of a min/max decimation of `rows` rows.
struct MinMaxPlan {
  std::size_t rows = 0;
  bool thinned = false;                   ///< false: every row is kept
  std::vector<std::size_t> bucket_begin;  ///< first row of each bucket; a bucket ends where
                                          ///< the next begins (the last at rows − 1)
  /// Points per trace: `rows` when not thinned, else 2 + 2·buckets.
  [[nodiscard]] std::size_t size() const;
};

/// Plans the decimation of `rows` rows to at most `max_points` (≥ 4) points per trace.
[[nodiscard]] MinMaxPlan PlanMinMax(std::size_t rows, std::size_t max_points);

/// The shared time base: t[0], per bucket its first and last time, t[rows − 1].
[[nodiscard]] std::vector<double> MinMaxTime(const MinMaxPlan& plan, const std::vector<double>& t);

/// One channel: y[0], per bucket its minimum and maximum in order of occurrence, y[rows − 1].
[[nodiscard]] std::vector<double> MinMaxValues(const MinMaxPlan& plan,
                                               const std::vector<double>& y);

/// Row indices 0, k, 2k, …, rows − 1 with at most `max_points` (≥ 2) of them.
[[nodiscard]] std::vector<std::size_t> StrideRows(std::size_t rows, std::size_t max_points);

}  // namespace omnisteer::report
