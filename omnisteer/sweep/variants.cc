#include "omnisteer/sweep/variants.h"

#include <cmath>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/core/random.h"

namespace omnisteer::sweep {

namespace {

std::uint64_t Mix(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) noexcept {
  return SplitMix64(SplitMix64(SplitMix64(seed) ^ stream) ^ index);
}

}  // namespace

double UniformUnit(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) noexcept {
  return UnitInterval(Mix(seed, stream, index));
}

double StandardNormal(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) noexcept {
  // two uniforms from sub-indices 2i and 2i+1; u1 in (0, 1] so the log is finite
  const double u1 = 1.0 - UniformUnit(seed, stream, 2 * index);
  const double u2 = UniformUnit(seed, stream, 2 * index + 1);
  return BoxMuller(u1, u2).first;
}

std::uint64_t RunSeed(std::uint64_t sweep_seed, long long run_id) noexcept {
  // stream 2^63 is not used by any variation (those use their index)
  return Mix(sweep_seed, 1ULL << 63, static_cast<std::uint64_t>(run_id)) >> 11;
}

long long RunCount(const SweepSpec& spec) {
  long long n = 1;
  for (const std::vector<std::size_t>& dim : spec.dimensions) {
    const auto size = static_cast<long long>(spec.variations.at(dim.front()).values.size());
    if (size == 0) return 0;
    if (n > 1'000'000'000'000LL / size) {
      throw InputError("variations", "the product of the variations exceeds 1e12 runs");
    }
    n *= size;
  }
  return n;
}

std::vector<std::size_t> ValueIndices(const SweepSpec& spec, long long run_id) {
  std::vector<std::size_t> indices(spec.variations.size(), 0);
  // the last dimension is the least significant digit
  long long rest = run_id;
  for (auto d = spec.dimensions.rbegin(); d != spec.dimensions.rend(); ++d) {
    const auto size = static_cast<long long>(spec.variations.at(d->front()).values.size());
    const auto digit = static_cast<std::size_t>(rest % size);
    rest /= size;
    for (std::size_t v : *d) indices[v] = digit;
  }
  return indices;
}

}  // namespace omnisteer::sweep
