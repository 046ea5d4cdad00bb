// Numbers as text for the result files: FormatGeneral9 against std::to_chars with 9
// significant digits (the text is the same), over 100 000 values of the magnitudes a time series
// holds: seeded, sign random, |x| log-uniform in [1e-6, 1e3], one in five exactly 0.

#include <benchmark/benchmark.h>

#include <charconv>
#include <cmath>
#include <random>
#include <vector>

#include "omnisteer/io/number_text.h"

namespace {

const std::vector<double>& Values() {
  static const std::vector<double> values = [] {
    std::mt19937_64 rng(8608);
    std::uniform_real_distribution<double> decade(-6.0, 3.0);
    std::vector<double> v(100000);
    for (double& x : v) {
      x = rng() % 5 == 0 ? 0.0 : std::pow(10.0, decade(rng)) * (rng() % 2 == 0 ? 1.0 : -1.0);
    }
    return v;
  }();
  return values;
}

template <typename Format>
void Run(benchmark::State& state, Format format) {
  const std::vector<double>& values = Values();
  char buffer[64];
  std::size_t chars = 0;
  for (auto _ : state) {
    for (const double x : values) chars += static_cast<std::size_t>(format(buffer, x) - buffer);
    benchmark::DoNotOptimize(chars);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long long>(values.size()));
  state.counters["ns_per_number"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * static_cast<double>(values.size()),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert, benchmark::Counter::kIs1000);
}

void BM_FormatGeneral9(benchmark::State& state) {
  Run(state, [](char* b, double x) { return omnisteer::io::FormatGeneral9(b, x); });
}
BENCHMARK(BM_FormatGeneral9)->Unit(benchmark::kMillisecond);

void BM_ToCharsGeneral9(benchmark::State& state) {
  Run(state, [](char* b, double x) {
    return std::to_chars(b, b + 64, x, std::chars_format::general, 9).ptr;
  });
}
BENCHMARK(BM_ToCharsGeneral9)->Unit(benchmark::kMillisecond);

}  // namespace
