#include "omnisteer/sweep/overrides.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/sweep/test/test_support.h"

namespace omnisteer::sweep {
namespace {

using test::HasProblem;
using test::TempDirWithBase;

std::vector<Problem> Problems(const std::string& path, const std::vector<std::string>& sets) {
  try {
    (void)ReadScenarioWithOverrides(path, ParseOverrides(sets));
  } catch (const InputError& e) {
    return e.problems();
  }
  ADD_FAILURE() << "expected InputError";
  return {};
}

TEST(OverridesTest, EachSetChangesItsKeyInOrder) {
  const std::string base = (TempDirWithBase("overrides") / "base.yaml").string();
  const sim::ScenarioSpec plain = ReadScenarioWithOverrides(base, {});
  EXPECT_DOUBLE_EQ(plain.vehicle.mass, 296.09);
  const sim::ScenarioSpec s = ReadScenarioWithOverrides(
      base, ParseOverrides({"vehicle.mass=350", "duration=0.5", "vehicle.mass=400",
                            "inputs.steer.angle_deg=2"}));
  EXPECT_DOUBLE_EQ(s.vehicle.mass, 400.0);  // the later one wins
  EXPECT_DOUBLE_EQ(s.duration, 0.5);
  EXPECT_EQ(s.name, plain.name);  // the name, as without --set
  // a new key below an existing map
  EXPECT_DOUBLE_EQ(
      ReadScenarioWithOverrides(base, ParseOverrides({"vehicle.cog_height=0.3"})).vehicle.cog_height,
      0.3);
}

// A key the controller's schema renamed is set by either spelling: the one the file holds
TEST(OverridesTest, AKeyIsSetUnderTheSpellingOfTheFile) {
  const std::filesystem::path dir = TempDirWithBase("overrides_alias");
  const std::string base = (dir / "closed.yaml").string();
  std::ofstream(base) << "duration: 2\ntrajectory: {generator: straight}\n"
                         "controller: {t_pt1_v: 0.2}\n";
  const sim::ScenarioSpec s =
      ReadScenarioWithOverrides(base, ParseOverrides({"controller.t_pt1_v_s=0.3"}));
  EXPECT_DOUBLE_EQ(s.closed_loop->controller.twist.speed.t_pt1_v, 0.3);
  const sim::ScenarioSpec t = ReadScenarioWithOverrides(
      base, ParseOverrides({"controller.t_pt1_v=0.4", "controller.max_phi_error=0.3"}));
  EXPECT_DOUBLE_EQ(t.closed_loop->controller.twist.speed.t_pt1_v, 0.4);
  EXPECT_DOUBLE_EQ(t.closed_loop->controller.twist.body_angle.max_phi_error, 0.3);
}

TEST(OverridesTest, BadSetsAreNamedWithTheirText) {
  const std::string base = (TempDirWithBase("overrides_bad") / "base.yaml").string();
  // malformed: every one at once
  std::vector<Problem> p = [&] {
    try {
      (void)ParseOverrides({"vehicle.mass", "=3", "vehicle..mass=1", "vehicle.mass=[1, 2"});
    } catch (const InputError& e) {
      return e.problems();
    }
    return std::vector<Problem>{};
  }();
  ASSERT_EQ(p.size(), 4U);
  EXPECT_TRUE(HasProblem(p, "--set", "'vehicle.mass': expected KEY=VALUE"));
  EXPECT_TRUE(HasProblem(p, "--set", "'vehicle.mass=[1, 2': the value is not YAML"));
  // a value the scenario refuses, an unknown key: the --set named, no line of the changed tree
  p = Problems(base, {"vehicle.mass=-5", "vehicle.masss=3"});
  EXPECT_TRUE(HasProblem(p, "--set vehicle.mass=-5: vehicle.mass", "must be > 0, found -5", 0));
  EXPECT_TRUE(HasProblem(p, "--set vehicle.masss=3: vehicle.masss", "unknown key", 0));
  // a list index the scenario does not have
  p = Problems(base, {"vehicle.wheels[7].x=1"});
  EXPECT_TRUE(HasProblem(p, "--set", "'vehicle.wheels[7].x=1': vehicle.wheels"));
}

}  // namespace
}  // namespace omnisteer::sweep
