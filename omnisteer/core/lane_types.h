#pragma once
/// @file
/// The lane vectors of the plant's per-wheel arithmetic: `Lanes` holds one double per wheel,
/// kLaneWidth wheels at once (GCC/Clang vector extensions). Only the types are here. Their size
/// is the same for every target, their alignment is not: GCC aligns a 32-byte vector to 32 bytes
/// with AVX and to 16 without. A struct of an installed header that holds them is therefore
/// declared `alignas(kLanesAlignment)` with members of whole vectors (WheelLanes in
/// vehicle_model.h), so that it has one layout in a user's build and in the library's. The operations
/// on them (omnisteer/core/internal/lanes.h) may use the instruction set the library is built
/// for; they are not installed, and no installed header calls them.

#include <cstddef>
#include <cstdint>

namespace omnisteer {

/// Wheels evaluated together (a vehicle of up to 2·kLaneWidth wheels takes two passes).
inline constexpr int kLaneWidth = 4;

/// One double per lane.
using Lanes = double __attribute__((vector_size(kLaneWidth * sizeof(double))));
/// The result of a comparison of `Lanes`: all bits set (true) or clear (false) per lane.
using LaneMask = std::int64_t __attribute__((vector_size(kLaneWidth * sizeof(std::int64_t))));

/// Eight lanes: two sets of four side by side, for two independent evaluations of one
/// function at once (Atan, SinCos, Sqrt): one register where the target has 512-bit vectors,
/// two or four otherwise. Lane k of the result is what the four-lane function gives for lane
/// k, to the bit.
using Lanes8 = double __attribute__((vector_size(2 * kLaneWidth * sizeof(double))));
/// A per-lane condition of Lanes8.
using LaneMask8 = std::int64_t __attribute__((vector_size(2 * kLaneWidth * sizeof(std::int64_t))));

/// The alignment of a struct of an installed header that holds `Lanes` (see the file comment).
inline constexpr std::size_t kLanesAlignment = sizeof(Lanes);

static_assert(sizeof(Lanes) == 32 && sizeof(LaneMask) == 32 && alignof(Lanes) <= kLanesAlignment,
              "Lanes: 32 bytes on every target");

}  // namespace omnisteer
