// Google Benchmark of the trajectory module: building the reference table (matrix M) and
// querying it by arc length and by time.

#include <benchmark/benchmark.h>

#include <cmath>

#include "omnisteer/core/units.h"
#include "omnisteer/trajectory/reference_builder.h"
#include "omnisteer/trajectory/speed_profile.h"

namespace omnisteer {
namespace {

// the clothoid half circle at 50 km/h of scenarios/examples/clothoid_half_circle.yaml
TrajectorySpec HalfCircle() {
  TrajectorySpec spec;
  spec.form = TrajectoryForm::kPieces;
  spec.start.speed = 0.5;
  auto piece = [&](PieceSpecKind kind, double length, double curvature_end, double v) {
    PieceSpec p;
    p.kind = kind;
    p.length = length;
    p.curvature_end = curvature_end;
    p.speed = v;
    return p;
  };
  spec.pieces.push_back(piece(PieceSpecKind::kLine, 60.0, 0.0, 13.89));
  spec.pieces.push_back(piece(PieceSpecKind::kClothoid, 20.0, 0.025, 13.89));
  PieceSpec arc = piece(PieceSpecKind::kArc, 0.0, 0.0, 13.89);
  arc.has_angle = true;
  arc.angle = kPi - 0.025 * 20.0;
  spec.pieces.push_back(arc);
  spec.pieces.push_back(piece(PieceSpecKind::kClothoid, 20.0, 0.0, 13.89));
  spec.pieces.push_back(piece(PieceSpecKind::kLine, 20.0, 0.0, 13.89));
  spec.pieces.push_back(piece(PieceSpecKind::kLine, 40.0, 0.0, 0.2));
  return spec;
}

// 100 waypoints on a meandering route (alternating bends, auto shapes) at 3 m/s
TrajectorySpec Route100() {
  TrajectorySpec spec;
  double heading = 0.0;
  Vector2 p = Vector2::Zero();
  for (int i = 0; i < 100; ++i) {
    Waypoint w;
    w.position_W = p;
    w.speed = (i == 0 || i == 99) ? 0.0 : 3.0;
    spec.waypoints.push_back(w);
    heading += (i % 3 == 0) ? 0.0 : 0.3 * std::sin(0.2 * i);
    p += 5.0 * UnitVector(heading);
  }
  return spec;
}

void BM_BuildClothoidHalfCircle(benchmark::State& state) {
  const TrajectorySpec spec = HalfCircle();
  for (auto _ : state) {
    ReferenceTable table = BuildReference(spec);
    benchmark::DoNotOptimize(table);
    state.counters["rows"] = static_cast<double>(table.size());
  }
}
BENCHMARK(BM_BuildClothoidHalfCircle)->Unit(benchmark::kMillisecond);

// the fastest speed profile of the same path for the thesis robot (0.05 m grid, car mode), and
// the table built from it
void BM_FastestProfileClothoidHalfCircle(benchmark::State& state) {
  TrajectorySpec spec = HalfCircle();
  spec.body_mode = BodyMode::kCar;
  for (auto _ : state) {
    const SpeedProfile profile = FastestSpeedProfile(spec);
    ReferenceTable table = BuildReference(spec, profile);
    benchmark::DoNotOptimize(table);
    state.counters["grid_points"] = static_cast<double>(profile.samples.size());
  }
}
BENCHMARK(BM_FastestProfileClothoidHalfCircle)->Unit(benchmark::kMillisecond);

void BM_BuildRoute100Waypoints(benchmark::State& state) {
  const TrajectorySpec spec = Route100();
  for (auto _ : state) {
    ReferenceTable table = BuildReference(spec);
    benchmark::DoNotOptimize(table);
    state.counters["rows"] = static_cast<double>(table.size());
  }
}
BENCHMARK(BM_BuildRoute100Waypoints)->Unit(benchmark::kMillisecond);

void BM_QueryByArcLength(benchmark::State& state) {
  const ReferenceTable table = BuildReference(HalfCircle());
  const double length = table.length();
  double s = 0.0;
  for (auto _ : state) {
    s += 0.7071;
    if (s > length) s -= length;
    benchmark::DoNotOptimize(table.AtArcLength(s));
  }
}
BENCHMARK(BM_QueryByArcLength);

void BM_QueryByTime(benchmark::State& state) {
  const ReferenceTable table = BuildReference(HalfCircle());
  const double duration = table.duration();
  double t = 0.0;
  for (auto _ : state) {
    t += 0.0713;
    if (t > duration) t -= duration;
    benchmark::DoNotOptimize(table.AtTime(t));
  }
}
BENCHMARK(BM_QueryByTime);

}  // namespace
}  // namespace omnisteer
