#pragma once
/// @file
/// The runs of a sweep in a fixed order, each with a stable id, and the counter-based random
/// numbers behind the random samples and the per-run seeds.
///
/// Run ids are the mixed-radix numbers of the product's dimensions, the first dimension the
/// most significant digit: with dimensions of sizes n₀, n₁, …, run id
/// r = ((i₀·n₁ + i₁)·n₂ + i₂)… Decoding an id is O(dimensions), so nothing is enumerated up
/// front and any rank or thread can build any run from its id alone.
///
/// Random numbers are a pure function of (seed, stream, index) — SplitMix64 (Steele, Lea,
/// Flood 2014) over a mix of the three — never of a rank, thread or call order, and identical
/// on every platform (no std:: distribution, whose results the standard leaves open).

#include <cstdint>
#include <vector>

#include "omnisteer/core/random.h"
#include "omnisteer/sweep/sweep_file.h"

namespace omnisteer::sweep {

/// A uniform double in [0, 1) from (seed, stream, index), 53 random bits.
[[nodiscard]] double UniformUnit(std::uint64_t seed, std::uint64_t stream,
                                 std::uint64_t index) noexcept;

/// A standard normal sample from (seed, stream, index) (Box–Muller on two uniforms).
[[nodiscard]] double StandardNormal(std::uint64_t seed, std::uint64_t stream,
                                    std::uint64_t index) noexcept;

/// The scenario seed of run `run_id` under SeedMode::kPerRun: in [0, 2^53) (the range a
/// scenario's `seed` accepts).
[[nodiscard]] std::uint64_t RunSeed(std::uint64_t sweep_seed, long long run_id) noexcept;

/// Number of runs: the product of the dimension sizes (1 without variations); throws
/// InputError beyond 1e12.
[[nodiscard]] long long RunCount(const SweepSpec& spec);

/// Per variation (in the order of spec.variations), the index of its value in run `run_id`.
[[nodiscard]] std::vector<std::size_t> ValueIndices(const SweepSpec& spec, long long run_id);

}  // namespace omnisteer::sweep
