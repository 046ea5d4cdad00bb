#include "omnisteer/sweep/variant_run.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <thread>

#include "omnisteer/sweep/condition.h"
#include "omnisteer/sweep/test/test_support.h"

namespace omnisteer::sweep {
namespace {

using test::Dump;
using test::TempDirWithBase;

SweepSpec Sweep(const std::string& name, const std::string& variations) {
  const auto dir = TempDirWithBase(name);
  return ReadSweepYaml("base: base.yaml\nvariations:\n" + variations, "sweep.yaml", dir);
}

TEST(VariantRunTest, AKeyOutsideTheScenarioIsABadSweepFile) {
  const SweepSpec s = Sweep("run_unknown_key",
                            "  - {key: vehicle.mass, values: [300]}\n"
                            "  - {key: vehicle.masss, values: [300]}\n"
                            "  - {key: road.frictio.mu, values: [1]}\n");
  const std::vector<Problem> p = CheckVariationKeys(s);
  ASSERT_EQ(p.size(), 2u) << Dump(p);
  EXPECT_EQ(p[0].key_path, "vehicle.masss");
  EXPECT_EQ(p[0].line, 4);
  EXPECT_NE(p[0].message.find("is not a key of the scenario"), std::string::npos) << Dump(p);
  EXPECT_EQ(p[1].key_path, "road.frictio.mu");
}

TEST(VariantRunTest, AMissingListIndexIsABadSweepFile) {
  const SweepSpec s = Sweep("run_missing_index", "  - {key: 'vehicle.wheels[3].x', values: [1]}\n");
  const std::vector<Problem> p = CheckVariationKeys(s);
  ASSERT_EQ(p.size(), 1u) << Dump(p);
  EXPECT_NE(p[0].message.find("cannot be set"), std::string::npos) << Dump(p);
}

TEST(VariantRunTest, ValidKeysPassTheCheckEvenWithABadFirstValue) {
  const SweepSpec s = Sweep("run_valid_keys",
                            "  - {key: vehicle.mass, values: [-5, 300]}\n"
                            "  - {key: road.friction.mu, values: [0.9]}\n"
                            "  - {key: seed, values: [3]}\n");
  EXPECT_TRUE(CheckVariationKeys(s).empty()) << Dump(CheckVariationKeys(s));
}

TEST(VariantRunTest, ABadBaseScenarioIsBadInputAtItsOwnLines) {
  const auto dir = TempDirWithBase("run_bad_base", "duration: -1\nvehicle: {mass: 300}\n");
  const SweepSpec s = ReadSweepYaml("base: base.yaml\nvariations:\n  - {key: vehicle.mass, values: [250]}\n",
                                    "sweep.yaml", dir);
  const std::vector<Problem> p = CheckVariationKeys(s);
  ASSERT_EQ(p.size(), 1u) << Dump(p);
  EXPECT_EQ(p[0].key_path, "duration");
  EXPECT_EQ(p[0].line, 1);
  EXPECT_NE(p[0].file.find("base.yaml"), std::string::npos);
  EXPECT_NE(p[0].message.find("in the base scenario"), std::string::npos);
}

TEST(VariantRunTest, OverridesReachTheScenario) {
  const SweepSpec s = Sweep("run_overrides",
                            "  - {key: vehicle.mass, values: [250, 350]}\n"
                            "  - {key: road.friction.mu, values: [0.5, 0.7, 0.9]}\n");
  VariantBuilder b(s);
  EXPECT_FALSE(b.closed_loop());
  // run 4 = mass index 1, mu index 1
  const sim::ScenarioSpec spec = b.Scenario(4);
  EXPECT_EQ(spec.vehicle.mass, 350.0);
  EXPECT_EQ(spec.name, "short");
  EXPECT_EQ(b.Cells(4), (std::vector<std::string>{"350", "0.7"}));
}

TEST(VariantRunTest, ABadValueIsABadVariantRowWithItsReason) {
  const SweepSpec s = Sweep("run_bad_value", "  - {key: vehicle.mass, values: [-5]}\n");
  VariantBuilder b(s);
  const nlohmann::json r = RunVariant(b, 0);
  EXPECT_EQ(r["status"], "bad_variant");
  EXPECT_NE(r["reason"].get<std::string>().find("vehicle.mass"), std::string::npos) << r.dump();
  EXPECT_TRUE(r["summary"].is_null());
  const std::vector<std::string> columns = SummaryColumns(false);
  const std::vector<std::string> cells = RecordCells(r, s, columns);
  EXPECT_EQ(cells.size(), TableHeader(s, columns).size());
  EXPECT_EQ(cells[1], "-5");
  EXPECT_EQ(cells[2], "bad_variant");
}

TEST(VariantRunTest, ARunGivesItsSummaryRowAndIsDeterministicAcrossThreads) {
  const SweepSpec s = Sweep("run_summary", "  - {key: vehicle.mass, values: [250, 350]}\n");
  nlohmann::json a;
  nlohmann::json b;
  std::thread t1([&] {
    VariantBuilder builder(s);
    a = RunVariant(builder, 1);
  });
  std::thread t2([&] {
    VariantBuilder builder(s);
    b = RunVariant(builder, 1);
  });
  t1.join();
  t2.join();
  ASSERT_EQ(a["status"], "passed") << a.dump();
  const std::vector<std::string> columns = SummaryColumns(false);
  EXPECT_EQ(RecordCells(a, s, columns), RecordCells(b, s, columns));
  EXPECT_EQ(a["seed"], 1);
  const nlohmann::json f = RecordFields(a);
  EXPECT_EQ(f["vehicle.mass"], 350.0);
  EXPECT_NEAR(f["simulated_time_s"].get<double>(), 0.2, 1e-9);
  // the timing fields are not columns: identical runs give identical rows
  for (const std::string& c : columns) {
    EXPECT_NE(c, "wall_time_s");
    EXPECT_NE(c, "real_time_factor");
  }
}

TEST(VariantRunTest, PerRunSeedsComeFromTheRunId) {
  const auto dir = TempDirWithBase("run_seeds");
  const SweepSpec s = ReadSweepYaml(
      "base: base.yaml\nseeds: per_run\nvariations:\n  - {key: vehicle.mass, values: [250, 350]}\n",
      "sweep.yaml", dir);
  VariantBuilder b(s);
  EXPECT_NE(b.Scenario(0).seed, b.Scenario(1).seed);
  EXPECT_EQ(b.Scenario(1).seed, VariantBuilder(s).Scenario(1).seed);
}

TEST(VariantRunTest, CsvCellsAreQuotedWhereNeeded) {
  // a line break stays inside its quoted cell (RFC 4180), so a reader gets the text back
  EXPECT_EQ(CsvLine({"a", "b,c", "say \"x\"", "two\nlines", ""}),
            "a,\"b,c\",\"say \"\"x\"\"\",\"two\nlines\",");
}

TEST(VariantRunTest, FingerprintChangesWithTheRunsOnly) {
  const SweepSpec a = Sweep("run_fp_a", "  - {key: vehicle.mass, values: [250, 350]}\n");
  const SweepSpec b = Sweep("run_fp_b", "  - {key: vehicle.mass, values: [250, 350]}  # same\n");
  const SweepSpec c = Sweep("run_fp_c", "  - {key: vehicle.mass, values: [250, 351]}\n");
  EXPECT_EQ(SweepFingerprint(a), SweepFingerprint(b));
  EXPECT_NE(SweepFingerprint(a), SweepFingerprint(c));
}

TEST(VariantRunTest, AnEventThatNeverHappenedComparesAsNever) {
  // a run without a lift-off and without reaching its goal: null in the summary
  nlohmann::json record = {{"run_id", 3},      {"status", "time_limit"}, {"reason", ""},
                           {"seed", nullptr},  {"variant", nlohmann::json::object()},
                           {"summary",
                            {{"control", "trajectory"},
                             {"first_lift_time_s", nullptr},
                             {"first_lift_wheel", nullptr},
                             {"time_to_goal_s", nullptr}}}};
  const Condition lifts_early =
      Condition::Parse("first_lift_time_s < 10", {}, {"first_lift_wheel"});
  const Condition slow = Condition::Parse("time_to_goal_s > 20");
  const Condition any_lift = Condition::Parse("first_lift_wheel != none");
  nlohmann::json f = RecordFields(record);
  EXPECT_EQ(f["first_lift_time_s"].get<double>(), std::numeric_limits<double>::infinity());
  EXPECT_EQ(f["first_lift_wheel"], "none");
  EXPECT_FALSE(lifts_early.Evaluate(f));  // never lifted: not "before 10 s"
  EXPECT_TRUE(slow.Evaluate(f));          // never arrived: slower than 20 s
  EXPECT_FALSE(any_lift.Evaluate(f));
  // a lift at 3 s, the goal at 12 s
  record["summary"]["first_lift_time_s"] = 3.0;
  record["summary"]["first_lift_wheel"] = "front_left";
  record["summary"]["time_to_goal_s"] = 12.0;
  f = RecordFields(record);
  EXPECT_TRUE(lifts_early.Evaluate(f));
  EXPECT_FALSE(slow.Evaluate(f));
  EXPECT_TRUE(any_lift.Evaluate(f));
  // a commanded twist has no goal: the field does not apply and cannot be judged (true)
  record["summary"]["control"] = "commanded_twist";
  record["summary"]["time_to_goal_s"] = nullptr;
  EXPECT_TRUE(Condition::Parse("time_to_goal_s < 20").Evaluate(RecordFields(record)));
  // a bad variant has no summary: every comparison counts as failing
  record["summary"] = nullptr;
  EXPECT_TRUE(lifts_early.Evaluate(RecordFields(record)));
}

TEST(VariantRunTest, FirstLiftWheelIsATextColumn) {
  const std::vector<std::string> text = StringSummaryColumns(false);
  EXPECT_NE(std::find(text.begin(), text.end(), "first_lift_wheel"), text.end());
  EXPECT_EQ(std::find(text.begin(), text.end(), "first_lift_time_s"), text.end());
}

}  // namespace
}  // namespace omnisteer::sweep
