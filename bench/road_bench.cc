// Speed of the road: a height-and-friction query, a 5-sample enveloped height over a contact
// length, and building a 500 m class C road (two tracks, 0.02 m grid, band 0.01 … 10 cycles/m).

#include <benchmark/benchmark.h>

#include "omnisteer/plant/road/road.h"

namespace {

using omnisteer::plant::Road;
using omnisteer::plant::RoadClass;
using omnisteer::plant::RoadSpec;

RoadSpec ClassC500m() {
  RoadSpec spec;
  spec.rough = true;
  spec.roughness.road_class = RoadClass::kC;
  spec.roughness.length = 500.0;
  spec.roughness.sample_spacing = 0.02;
  spec.roughness.min_wavenumber = 0.01;
  spec.roughness.max_wavenumber = 10.0;
  spec.friction.split = true;
  spec.friction.mu_left = 0.3;
  spec.friction.patches.push_back({100.0, 120.0, -2.0, 2.0, 0.5});
  spec.friction.patches.push_back({200.0, 210.0, 0.0, 2.0, 0.2});
  return spec;
}

const Road& RoughRoad() {
  static const Road road(ClassC500m());
  return road;
}

void BM_RoadAt(benchmark::State& state) {
  const Road& road = RoughRoad();
  double x = 0.0;
  for (auto _ : state) {
    // walk along the road so the query cannot be hoisted
    x += 0.0137;
    if (x > 480.0) x = 0.0;
    const auto sample = road.At(x, 0.2);
    benchmark::DoNotOptimize(sample);
  }
}
BENCHMARK(BM_RoadAt);

void BM_RoadEnvelopedHeight5(benchmark::State& state) {
  const Road& road = RoughRoad();
  double x = 0.0;
  for (auto _ : state) {
    x += 0.0137;
    if (x > 480.0) x = 0.0;
    const double height = road.EnvelopedHeight(x, 0.2, 1.0, 0.0, 0.1, 5);
    benchmark::DoNotOptimize(height);
  }
}
BENCHMARK(BM_RoadEnvelopedHeight5);

void BM_RoadBuildClassC500m(benchmark::State& state) {
  const RoadSpec spec = ClassC500m();
  for (auto _ : state) {
    const Road road(spec);
    benchmark::DoNotOptimize(road.LeftProfile().data());
  }
}
BENCHMARK(BM_RoadBuildClassC500m)->Unit(benchmark::kMillisecond);

}  // namespace
