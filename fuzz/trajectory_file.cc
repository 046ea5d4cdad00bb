// Fuzz target: a trajectory file (waypoints, polar, pieces, or a `trajectory:` section with a
// generator) read as `omnisteer trajectory` reads it, its reference built (BuildReference) and
// its feasibility checked.

#include "fuzz/fuzz_input.h"
#include "omnisteer/core/units.h"
#include "omnisteer/scenario/trajectory_file.h"
#include "omnisteer/scenario/trajectory_generator_file.h"
#include "omnisteer/scenario/yaml_reader.h"
#include "omnisteer/trajectory/feasibility.h"
#include "omnisteer/trajectory/reference_builder.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace omnisteer;
  fuzz::AcceptInputErrors([&] {
    YamlReader reader = YamlReader::FromString(fuzz::Text(data, size), "fuzz.yaml");
    TrajectorySection section;
    if (HasTrajectorySection(reader)) {
      section = ReadTrajectorySection(reader);
    } else {
      section.spec = ReadTrajectory(reader);
    }
    const ReferenceTable table = BuildReference(section.spec);
    FeasibilityOptions options;
    options.lateral_acceleration_limit = section.spec.lateral_acceleration_limit_g * kGravity;
    (void)CheckFeasibility(table, options).ToString();
  });
  return 0;
}
