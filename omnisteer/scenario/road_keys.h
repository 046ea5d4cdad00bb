#pragma once
/// @file
/// The keys of a scenario's `road:` section (scenario/schema.h; their reference is
/// docs/scenario_keys.md). ReadRoadSection (vehicle_file.h) reads the section through it.

#include "omnisteer/plant/road/road.h"
#include "omnisteer/scenario/schema.h"

namespace omnisteer {

/// `road:`: type, the ISO 8608 profile's keys and `friction:` (mu, the μ-split, patches).
[[nodiscard]] const SectionSchema<plant::RoadSpec>& RoadSchema();

}  // namespace omnisteer
