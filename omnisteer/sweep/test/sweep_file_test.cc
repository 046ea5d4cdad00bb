#include "omnisteer/sweep/sweep_file.h"

#include <gtest/gtest.h>

#include <cmath>

#include "omnisteer/sweep/test/test_support.h"

namespace omnisteer::sweep {
namespace {

using test::Dump;
using test::HasProblem;
using test::TempDirWithBase;

std::vector<Problem> Problems(const std::string& text, const std::filesystem::path& dir) {
  try {
    (void)ReadSweepYaml(text, "sweep.yaml", dir);
  } catch (const InputError& e) {
    return e.problems();
  }
  ADD_FAILURE() << "expected InputError for:\n" << text;
  return {};
}

TEST(SweepFileTest, ReadsValuesGridRandomAndGroups) {
  const auto dir = TempDirWithBase("file_reads");
  const SweepSpec s = ReadSweepYaml(R"(name: study
base: base.yaml
seed: 7
seeds: per_run
variations:
  - key: vehicle.mass
    values: [250, 300.5]
  - key: initial.speed_kmh
    grid: {start: 10, stop: 20, count: 3}
    group: speed
  - key: inputs.drive.speed_kmh
    values: [10, 15, 20]
    group: speed
  - key: road.friction.mu
    random: {distribution: uniform, min: 0.5, max: 1.0, count: 4}
)",
                                    "sweep.yaml", dir);
  EXPECT_EQ(s.name, "study");
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.seeds, SeedMode::kPerRun);
  ASSERT_EQ(s.variations.size(), 4u);
  EXPECT_EQ(s.variations[0].values[1].cell, "300.5");
  EXPECT_EQ(s.variations[1].values[1].cell, "15");
  EXPECT_EQ(s.variations[2].group, "speed");
  EXPECT_EQ(s.variations[3].values.size(), 4u);
  // the group is one dimension at the place of its first member
  ASSERT_EQ(s.dimensions.size(), 3u);
  EXPECT_EQ(s.dimensions[1], (std::vector<std::size_t>{1, 2}));
  EXPECT_NE(s.base_text.find("duration: 0.2"), std::string::npos);
  EXPECT_EQ(s.variations[0].where, "sweep.yaml:6:10");
}

TEST(SweepFileTest, ReportsEveryProblemWithLineAndKeyPath) {
  const auto dir = TempDirWithBase("file_problems");
  const std::vector<Problem> p = Problems(R"(base: missing.yaml
colour: red
variations:
  - key: vehicle..mass
    values: [1]
  - key: a
    values: [1]
    grid: {start: 0, stop: 1, count: 2}
  - key: b
    grid: {start: 0, stop: 1, count: 0}
  - key: c
    grid: {start: -1, stop: 1, count: 3, spacing: log}
  - key: d
    random: {distribution: normal, min: 0, max: 1, count: 2}
  - key: e
    values: [1, 2]
    group: g
  - key: f
    values: [1, 2, 3]
    group: g
  - key: e
    values: []
)",
                                          dir);
  EXPECT_TRUE(HasProblem(p, "base", "cannot open the base scenario", 1)) << Dump(p);
  EXPECT_TRUE(HasProblem(p, "colour", "unknown key", 2)) << Dump(p);
  EXPECT_TRUE(HasProblem(p, "variations[0].key", "vehicle..mass", 4)) << Dump(p);
  EXPECT_TRUE(HasProblem(p, "variations[1]", "expected exactly one", 6)) << Dump(p);
  EXPECT_TRUE(HasProblem(p, "variations[2].grid.count", "must be in [1, ")) << Dump(p);
  EXPECT_TRUE(HasProblem(p, "variations[3].grid.spacing", "log spacing")) << Dump(p);
  EXPECT_TRUE(HasProblem(p, "variations[4].random.mean", "required")) << Dump(p);
  EXPECT_TRUE(HasProblem(p, "variations[6]", "group 'g': found 3 values, expected 2")) << Dump(p);
  EXPECT_TRUE(HasProblem(p, "variations[7].key", "a second time")) << Dump(p);
  EXPECT_TRUE(HasProblem(p, "variations[7].values", "empty list")) << Dump(p);
}

// The sweep file's own problems and its base scenario's come at once: the base's unknown key
// always (no variant mends it), its other problems as well when the sweep file is bad anyway,
// except at a varied key (the variants set it: duration here).
TEST(SweepFileTest, TheBaseScenariosProblemsComeWithTheSweepFilesOwn) {
  const auto dir =
      TempDirWithBase("file_and_base", "duration: -1\nplant_step: 0.5\nvehicle: {mas: 300}\n");
  const std::vector<Problem> p = Problems(R"(base: base.yaml
seeds: per_runn
variations:
  - key: duration
    values: [1, 2]
    colour: red
)",
                                          dir);
  EXPECT_TRUE(HasProblem(p, "seeds", "found 'per_runn', expected one of: base, per_run", 2))
      << Dump(p);
  EXPECT_TRUE(HasProblem(p, "variations[0].colour", "unknown key", 6)) << Dump(p);
  const std::string base = (dir / "base.yaml").string();
  EXPECT_TRUE(
      HasProblem(p, "vehicle.mas",
                 "in the base scenario: unknown key; did you mean 'mass'? expected one of: mass",
                 3))
      << Dump(p);
  EXPECT_TRUE(HasProblem(p, "plant_step", "in the base scenario: must be <= 0.01, found 0.5", 2))
      << Dump(p);
  for (const Problem& q : p) {
    EXPECT_NE(q.key_path, "duration") << Dump(p);
    if (q.message.rfind("in the base scenario: ", 0) == 0) {
      EXPECT_EQ(q.file, base) << Dump(p);
    }
  }
  EXPECT_EQ(p.size(), 4u) << Dump(p);
}

// A sound sweep file: only what no variant can mend is reported with it, the base's unknown
// key; its out-of-range plant_step is the varied key's, and the variants set it.
TEST(SweepFileTest, AnUnknownKeyOfTheBaseIsReportedWithASoundSweepFile) {
  const auto dir =
      TempDirWithBase("base_unknown_key", "duration: 0.2\nplant_step: 0.5\nvehicle: {mas: 300}\n");
  const std::vector<Problem> p =
      Problems("base: base.yaml\nvariations:\n  - {key: plant_step, values: [0.001]}\n", dir);
  ASSERT_EQ(p.size(), 1u) << Dump(p);
  EXPECT_TRUE(HasProblem(p, "vehicle.mas", "in the base scenario: unknown key", 3)) << Dump(p);
}

// A base scenario that is not UTF-8 YAML is named as such, with the sweep file's problems.
TEST(SweepFileTest, ABaseThatIsNotUtf8IsNamedForWhatItIs) {
  const auto dir = TempDirWithBase("base_binary", std::string("du\0ration: 1\n", 13));
  const std::vector<Problem> p = Problems(
      "base: base.yaml\ncolour: red\nvariations:\n  - {key: duration, values: [1]}\n", dir);
  EXPECT_TRUE(HasProblem(p, "colour", "unknown key", 2)) << Dump(p);
  EXPECT_TRUE(HasProblem(p, "",
                         "in the base scenario: is a binary file (a NUL byte at offset 2), "
                         "expected UTF-8 YAML"))
      << Dump(p);
  EXPECT_EQ(p.size(), 2u) << Dump(p);
}

TEST(SweepFileTest, GridIsLinearOrLogarithmicWithExactEnds) {
  const std::vector<double> lin = GridValues(10.0, 60.0, 6, false);
  ASSERT_EQ(lin.size(), 6u);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(lin[i], 10.0 + 10.0 * i, 1e-12);
  const std::vector<double> log = GridValues(0.1, 1000.0, 5, true);
  ASSERT_EQ(log.size(), 5u);
  EXPECT_EQ(log.front(), 0.1);
  EXPECT_EQ(log.back(), 1000.0);
  EXPECT_NEAR(log[1], 1.0, 1e-12);
  EXPECT_NEAR(log[2], 10.0, 1e-11);
  EXPECT_EQ(GridValues(3.0, 5.0, 1, false), std::vector<double>{3.0});
  // whole numbers stay whole (a grid of seeds or look-ahead points)
  const std::vector<double> seeds = GridValues(1.0, 48.0, 48, false);
  for (int i = 0; i < 48; ++i) EXPECT_EQ(seeds[i], 1.0 + i);
}

TEST(SweepFileTest, RandomSamplesAreReproducibleAndDependOnTheSeed) {
  const auto dir = TempDirWithBase("file_random");
  auto read = [&](int seed) {
    return ReadSweepYaml("base: base.yaml\nseed: " + std::to_string(seed) + R"(
variations:
  - key: vehicle.mass
    random: {distribution: uniform, min: 250, max: 350, count: 50}
  - key: road.friction.mu
    random: {distribution: normal, mean: 0.8, std: 0.1, min: 0.6, max: 1.0, count: 50}
  - key: controller.look_ahead_points
    random: {distribution: uniform, min: 40, max: 80, count: 50, integer: true}
  - key: vehicle.cog_height
    random: {distribution: log_uniform, min: 0.1, max: 1.0, count: 50}
)",
                         "sweep.yaml", dir);
  };
  const SweepSpec a = read(3);
  const SweepSpec b = read(3);
  const SweepSpec c = read(4);
  for (std::size_t v = 0; v < a.variations.size(); ++v) {
    for (std::size_t i = 0; i < 50; ++i) {
      EXPECT_EQ(a.variations[v].values[i].cell, b.variations[v].values[i].cell);
    }
  }
  int differ = 0;
  for (std::size_t i = 0; i < 50; ++i) {
    differ += a.variations[0].values[i].cell != c.variations[0].values[i].cell ? 1 : 0;
    const double mass = std::stod(a.variations[0].values[i].cell);
    EXPECT_GE(mass, 250.0);
    EXPECT_LT(mass, 350.0);
    const double mu = std::stod(a.variations[1].values[i].cell);
    EXPECT_GE(mu, 0.6);
    EXPECT_LE(mu, 1.0);
    const double points = std::stod(a.variations[2].values[i].cell);
    EXPECT_EQ(points, std::round(points));
    EXPECT_GE(points, 40.0);
    EXPECT_LE(points, 80.0);
    const double h = std::stod(a.variations[3].values[i].cell);
    EXPECT_GE(h, 0.1);
    EXPECT_LE(h, 1.0);
  }
  EXPECT_GT(differ, 45);
}

}  // namespace
}  // namespace omnisteer::sweep
