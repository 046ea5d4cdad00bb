#include "omnisteer/tracking/locator.h"

#include <cmath>
#include <limits>

namespace omnisteer {
namespace {

Vector2 Position(const ReferenceRow& r) { return {r.x, r.y}; }

// first dot-product test of segment j: g_j = (P − S_j)·(S_{j+1} − S_{j−1}) (eq. 4.15);
// segment j−1 passes its second test (eq. 4.16) exactly when g_j < 0
double Test(const std::vector<ReferenceRow>& rows, std::size_t j, const Vector2& p, int* count) {
  ++*count;
  return (p - Position(rows[j])).dot(Position(rows[j + 1]) - Position(rows[j - 1]));
}

// direction of segment i, the row tangent where two rows coincide
Vector2 SegmentDirection(const std::vector<ReferenceRow>& rows, std::size_t i) {
  const Vector2 u = Position(rows[i + 1]) - Position(rows[i]);
  if (u.squaredNorm() > 1e-24) return u;
  return {rows[i].tx, rows[i].ty};
}

// distance from p to segment i (clamped projection), to pick among several matches
double SegmentDistance(const std::vector<ReferenceRow>& rows, std::size_t i, const Vector2& p) {
  const Vector2 a = Position(rows[i]);
  const Vector2 u = Position(rows[i + 1]) - a;
  const double uu = u.squaredNorm();
  double lambda = uu > 0.0 ? (p - a).dot(u) / uu : 0.0;
  lambda = std::fmin(std::fmax(lambda, 0.0), 1.0);
  return (p - (a + lambda * u)).norm();
}

// the whole table: nearest segment passing both tests, else the nearest segment
std::size_t Scan(const std::vector<ReferenceRow>& rows, const Vector2& p, int* count) {
  const std::size_t last = rows.size() - 3;
  std::size_t best = 1, nearest = 1;
  double best_distance = std::numeric_limits<double>::infinity();
  double nearest_distance = best_distance;
  double g_i = Test(rows, 1, p, count);
  for (std::size_t i = 1; i <= last; ++i) {
    const double g_next = Test(rows, i + 1, p, count);
    const double d = SegmentDistance(rows, i, p);
    if (g_i >= 0.0 && g_next < 0.0 && d < best_distance) {
      best_distance = d;
      best = i;
    }
    if (d < nearest_distance) {
      nearest_distance = d;
      nearest = i;
    }
    g_i = g_next;
  }
  return std::isfinite(best_distance) ? best : nearest;
}

}  // namespace

LocatorOutput Step(const LocatorParams& params, const ReferenceTable& table, const Vector2& p_W,
                   LocatorState* state) noexcept {
  LocatorOutput out;
  const std::vector<ReferenceRow>& rows = table.rows();
  if (rows.size() < 4) return out;
  out.valid = true;
  const std::size_t first = 1, last = rows.size() - 3;  // segments with S0 … S3 in the table

  std::size_t i = 0;
  if (!state->initialised) {
    i = Scan(rows, p_W, &out.iterations);
    out.rescanned = true;
  } else {
    i = std::min(std::max(state->index, first), last);
    // forward while P is past S2 (eq. 4.16 fails)
    bool moved = false;
    while (i < last && Test(rows, i + 1, p_W, &out.iterations) >= 0.0) {
      ++i;
      moved = true;
    }
    // backward, within the window, while P is behind S1 (eq. 4.15 fails)
    if (!moved) {
      int steps = 0;
      while (Test(rows, i, p_W, &out.iterations) < 0.0) {
        if (i == first) break;
        if (steps == params.backward_window_rows) {
          i = Scan(rows, p_W, &out.iterations);
          out.rescanned = true;
          break;
        }
        --i;
        ++steps;
      }
    }
  }
  state->index = i;
  state->initialised = true;
  out.index = i;

  // clamped at either end of the table
  int scratch = 0;
  out.before_start = i == first && Test(rows, first, p_W, &scratch) < 0.0;
  out.beyond_end = i == last && Test(rows, last + 1, p_W, &scratch) >= 0.0;

  // projection and signed distance (eq. 4.20, App. B.6)
  const ReferenceRow& s1 = rows[i];
  const ReferenceRow& s2 = rows[i + 1];
  const Vector2 a = Position(s1);
  const Vector2 u = SegmentDirection(rows, i);
  const double lambda = (p_W - a).dot(u) / u.squaredNorm();
  out.fraction = std::fmin(std::fmax(lambda, 0.0), 1.0);
  const double hesse = SignedLineDistance(a, u, p_W);  // positive left of u
  if (s1.curvature != 0.0) {
    // side from the curvature centre (Fig. 4.14)
    const Vector2 c{s1.cx, s1.cy};
    const double r_path = 0.5 * ((a - c).norm() + (Position(s2) - c).norm());
    const bool inside = (p_W - c).norm() < r_path;
    out.side = inside ? PathSide::kInside : PathSide::kOutside;
    const double left = (s1.curvature > 0.0) == inside ? 1.0 : -1.0;
    out.cross_track_error = left * std::abs(hesse);
  } else {
    out.side = PathSide::kStraight;
    out.cross_track_error = hesse;
  }
  out.arc_length = s1.s + out.fraction * (s2.s - s1.s);
  const double s_goal =
      table.user_rows().empty() ? rows.back().s : rows[table.user_rows().back()].s;
  out.distance_to_goal = s_goal - out.arc_length;
  return out;
}

}  // namespace omnisteer
