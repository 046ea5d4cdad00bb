#include "omnisteer/io/json_summary.h"
#include "omnisteer/core/test/temp_dir.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

namespace omnisteer::io {
namespace {

namespace fs = std::filesystem;

TEST(JsonSummaryTest, HoldsTheRequiredKeysAndWritesAtomically) {
  sim::RunSummary s;
  s.scenario = "study";
  s.termination = sim::Termination::kNonFinite;
  s.max_longitudinal_acceleration_g = 0.61;
  s.min_wheel_load_n = 12.5;
  s.min_wheel_load_wheel = "fl";
  s.final_speed_mps = std::numeric_limits<double>::quiet_NaN();
  sim::ScenarioSpec spec;
  spec.description = "d";
  const nlohmann::json j = SummaryToJson(s, spec);
  for (const char* key :
       {"termination", "max_longitudinal_acceleration_g", "max_lateral_acceleration_g",
        "min_wheel_load_n", "wheel_lift_time_s", "max_abs_slip_ratio",
        "max_abs_steering_torque_nm", "final_speed_mps", "real_time_factor", "step_count"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["termination"], "non_finite_state");
  EXPECT_EQ(j["min_wheel_load_wheel"], "fl");
  EXPECT_TRUE(j["final_speed_mps"].is_null());

  const fs::path dir = test_support::FreshTempDir("json_summary");
  WriteJsonAtomically(j, dir / "summary.json");
  EXPECT_FALSE(fs::exists(dir / "summary.json.tmp"));
  std::ifstream in(dir / "summary.json");
  const nlohmann::json back = nlohmann::json::parse(in);
  EXPECT_DOUBLE_EQ(back["max_longitudinal_acceleration_g"].get<double>(), 0.61);
  EXPECT_THROW(WriteJsonAtomically(j, "/nonexistent_dir_for_omnisteer/summary.json"),
               std::runtime_error);
}

}  // namespace
}  // namespace omnisteer::io
