// The portable lane arithmetic (omnisteer/core/internal/lanes.h without x86 intrinsics, built for
// the x86-64 baseline: 128-bit vectors and no FMA) against the x86 path of the reference program:
// every shipped scenario's summary agrees to 1e-6 relative.
//
// One exception, by physics: a run whose wheels leave the ground (summary wheel_lift_events > 0;
// of the shipped ones the half-mass class C rough road, 364 lift-offs in 20 s) is a switching
// system, and each lift-off turns a last-bit difference into another trajectory. The lane code is
// not the cause: built for the same instruction set as the x86 path, the portable path gives
// bit-identical time series for every shipped scenario (docs/vehicle_model.md); the difference is
// the instruction set's (fused multiply-adds, Eigen's vector width). Such a run is held to what
// stays robust: its distance to 1e-4 and its number of lift-offs to 5 %.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

namespace fs = std::filesystem;

// Runs `program run -q scenario -o out`; returns its exit code.
int RunScenario(const std::string& program, const fs::path& scenario, const fs::path& out) {
  const std::string command = "'" + program + "' run -q '" + scenario.string() + "' -o '" +
                              out.string() + "' > '" + out.string() + ".log' 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

nlohmann::json ReadJson(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return nlohmann::json();
  return nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
}

// What differs from run to run of the same scenario: the timing, the run's id and its files'
// hashes (io/run_files.h; the files' last bits differ between the paths).
bool IsTiming(const std::string& key) {
  return key == "wall_time_s" || key == "real_time_factor" || key == "run_id" || key == "files";
}

// Every number of `a` and `b` (recursively) within 1e-6 relative; strings and the structure equal.
void ExpectAgree(const nlohmann::json& a, const nlohmann::json& b, const std::string& where,
                 int* compared) {
  if (a.is_number() && b.is_number()) {
    const double x = a.get<double>();
    const double y = b.get<double>();
    ++*compared;
    EXPECT_LE(std::abs(x - y), 1e-6 * std::max(std::abs(x), std::abs(y)) + 1e-300)
        << where << ": x86 path " << x << ", portable path " << y;
    return;
  }
  ASSERT_EQ(a.type(), b.type()) << where;
  if (a.is_object()) {
    ASSERT_EQ(a.size(), b.size()) << where;
    for (auto it = a.begin(); it != a.end(); ++it) {
      if (IsTiming(it.key())) continue;
      ASSERT_TRUE(b.contains(it.key())) << where << "." << it.key();
      ExpectAgree(it.value(), b.at(it.key()), where + "." + it.key(), compared);
    }
  } else if (a.is_array()) {
    ASSERT_EQ(a.size(), b.size()) << where;
    for (std::size_t i = 0; i < a.size(); ++i) {
      ExpectAgree(a[i], b[i], where + "[" + std::to_string(i) + "]", compared);
    }
  } else {
    EXPECT_EQ(a, b) << where;
  }
}

TEST(LanesPathTest, EveryShippedScenarioSummaryAgreesWithTheX86Path) {
  const std::string reference = OMNISTEER_REFERENCE_CLI;
  ASSERT_FALSE(reference.empty()) << "configure with -DOMNISTEER_REFERENCE_PROGRAM=<x86 program>";
  ASSERT_TRUE(fs::exists(reference)) << reference;
  const fs::path out = fs::temp_directory_path() / ("omnisteer_lanes_path_" + std::to_string(::getpid()));
  fs::remove_all(out);
  fs::create_directories(out);
  std::vector<fs::path> scenarios;
  for (const char* dir : {"scenarios/design", "scenarios/thesis"}) {
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (entry.path().extension() == ".yaml") scenarios.push_back(entry.path());
    }
  }
  std::sort(scenarios.begin(), scenarios.end());
  ASSERT_GE(scenarios.size(), 15u);
  int compared = 0;
  for (const fs::path& scenario : scenarios) {
    SCOPED_TRACE(scenario.string());
    const fs::path a = out / (scenario.stem().string() + "_x86");
    const fs::path b = out / (scenario.stem().string() + "_portable");
    const int code_a = RunScenario(reference, scenario, a);
    const int code_b = RunScenario(OMNISTEER_CLI, scenario, b);
    EXPECT_EQ(code_a, code_b);
    const nlohmann::json summary_a = ReadJson(a / "summary.json");
    const nlohmann::json summary_b = ReadJson(b / "summary.json");
    ASSERT_TRUE(summary_a.is_object()) << a;
    ASSERT_TRUE(summary_b.is_object()) << b;
    if (summary_a.value("wheel_lift_events", 0) > 0) {
      const double da = summary_a.at("distance_m").get<double>();
      const double db = summary_b.at("distance_m").get<double>();
      EXPECT_LE(std::abs(da - db), 1e-4 * da) << "distance_m: " << da << " against " << db;
      const double la = summary_a.at("wheel_lift_events").get<double>();
      const double lb = summary_b.at("wheel_lift_events").get<double>();
      EXPECT_LE(std::abs(la - lb), 0.05 * la) << "wheel_lift_events: " << la << " against " << lb;
      std::printf("%s: wheels lift %g times; distance %.9g m against %.9g m\n",
                  scenario.stem().string().c_str(), la, da, db);
      continue;
    }
    ExpectAgree(summary_a, summary_b, scenario.stem().string(), &compared);
  }
  EXPECT_GT(compared, 600);  // 17 runs without lift-off, about 45 numbers each
  std::printf("compared %d summary numbers of %zu scenarios\n", compared, scenarios.size());
  fs::remove_all(out);
}

}  // namespace
