#pragma once
// Shared by the sweep tests: a fresh temporary folder with a short base scenario, and problem
// helpers.

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/core/test/temp_dir.h"

namespace omnisteer::sweep::test {

// an open-loop base scenario of 0.2 s: fast, and with keys in every section a sweep varies
inline constexpr char kShortBase[] = R"(name: short
duration: 0.2
plant_step: 0.001
vehicle: {mass: 296.09}
initial: {speed_kmh: 10}
inputs:
  drive: {type: speed_servo, speed_kmh: 10}
  steer: {layout: front_ackermann, angle_deg: 1}
)";

// `omnisteer_sweep_<name>` under the temporary directory, emptied, holding `base.yaml`
inline std::filesystem::path TempDirWithBase(const std::string& name,
                                             const std::string& base = kShortBase) {
  const std::filesystem::path dir = test_support::FreshTempDir("sweep_" + name);
  std::ofstream(dir / "base.yaml") << base;
  return dir;
}

inline bool HasProblem(const std::vector<Problem>& problems, const std::string& key,
                       const std::string& text, int line = -1) {
  for (const Problem& p : problems) {
    if (p.key_path == key && p.message.find(text) != std::string::npos &&
        (line < 0 || p.line == line)) {
      return true;
    }
  }
  return false;
}

inline std::string Dump(const std::vector<Problem>& problems) {
  std::string s;
  for (const Problem& p : problems) s += p.ToString() + "\n";
  return s;
}

}  // namespace omnisteer::sweep::test
