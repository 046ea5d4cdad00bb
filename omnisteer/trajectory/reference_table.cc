#include "omnisteer/trajectory/reference_table.h"

#include <algorithm>
#include <cmath>

#include "omnisteer/core/check.h"

namespace omnisteer {

ReferenceTable::ReferenceTable(std::vector<ReferenceRow> rows,
                               std::vector<ReferenceSegment> segments,
                               std::vector<std::size_t> user_rows, double time_step)
    : rows_(std::move(rows)),
      segments_(std::move(segments)),
      user_rows_(std::move(user_rows)),
      time_step_(time_step) {
  OMNISTEER_CHECK(!rows_.empty());
  for (std::size_t i = 1; i < rows_.size(); ++i) OMNISTEER_CHECK(rows_[i].t > rows_[i - 1].t);
}

double ReferenceTable::length() const {
  return user_rows_.empty() ? 0.0 : rows_[user_rows_.back()].s - rows_[user_rows_.front()].s;
}

double ReferenceTable::duration() const {
  return user_rows_.empty() ? 0.0 : rows_[user_rows_.back()].t - rows_[user_rows_.front()].t;
}

std::size_t ReferenceTable::RowAtOrBeforeTime(double t) const {
  auto it = std::upper_bound(rows_.begin(), rows_.end(), t,
                             [](double value, const ReferenceRow& r) { return value < r.t; });
  if (it == rows_.begin()) return 0;
  return static_cast<std::size_t>(it - rows_.begin()) - 1;
}

std::size_t ReferenceTable::RowAtOrBeforeArcLength(double s) const {
  auto it = std::upper_bound(rows_.begin(), rows_.end(), s,
                             [](double value, const ReferenceRow& r) { return value < r.s; });
  if (it == rows_.begin()) return 0;
  return static_cast<std::size_t>(it - rows_.begin()) - 1;
}

ReferenceSample ReferenceTable::Interpolate(std::size_t i, double fraction) const {
  const ReferenceRow& r0 = rows_[i];
  if (fraction <= 0.0 || i + 1 >= rows_.size()) return r0;
  const ReferenceRow& r1 = rows_[i + 1];
  if (fraction >= 1.0) return r1;
  auto lerp = [fraction](double a, double b) { return a + fraction * (b - a); };
  ReferenceSample out = r0;
  out.user_point = false;
  out.x = lerp(r0.x, r1.x);
  out.y = lerp(r0.y, r1.y);
  out.s = lerp(r0.s, r1.s);
  out.beta = lerp(r0.beta, r1.beta);
  out.v = lerp(r0.v, r1.v);
  out.t = lerp(r0.t, r1.t);
  Vector2 tangent(lerp(r0.tx, r1.tx), lerp(r0.ty, r1.ty));
  const double norm = tangent.norm();
  tangent = norm > 0.0 ? Vector2(tangent / norm) : Vector2(r0.tx, r0.ty);
  out.tx = tangent.x();
  out.ty = tangent.y();
  out.curvature = lerp(r0.curvature, r1.curvature);
  if (std::abs(out.curvature) > 1e-12) {
    out.cx = out.x - out.ty / out.curvature;
    out.cy = out.y + out.tx / out.curvature;
  } else {
    out.curvature = 0.0;
    out.cx = 0.0;
    out.cy = 0.0;
  }
  return out;
}

ReferenceSample ReferenceTable::AtTime(double t) const {
  const std::size_t i = RowAtOrBeforeTime(t);
  if (i + 1 >= rows_.size()) return rows_.back();
  const double t0 = rows_[i].t;
  const double t1 = rows_[i + 1].t;
  return Interpolate(i, (t - t0) / (t1 - t0));
}

ReferenceSample ReferenceTable::AtArcLength(double s) const {
  // first row of a run of rows with equal s (standstill)
  auto it = std::lower_bound(rows_.begin(), rows_.end(), s,
                             [](const ReferenceRow& r, double value) { return r.s < value; });
  if (it == rows_.begin()) return rows_.front();
  if (it == rows_.end()) return rows_.back();
  if (it->s == s) return *it;
  const std::size_t i = static_cast<std::size_t>(it - rows_.begin()) - 1;
  const double s0 = rows_[i].s;
  const double s1 = rows_[i + 1].s;
  return Interpolate(i, (s - s0) / (s1 - s0));
}

}  // namespace omnisteer
