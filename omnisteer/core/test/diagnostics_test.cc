#include "omnisteer/core/diagnostics.h"

#include <gtest/gtest.h>

namespace omnisteer {
namespace {

TEST(DiagnosticsTest, FormatsFileLineColumnAndKeyPath) {
  Problem p{"route.yaml", 7, 5, "waypoints[2].v", "must be > 0, found -1"};
  EXPECT_EQ(p.ToString(), "route.yaml:7:5: waypoints[2].v: must be > 0, found -1");
  Problem q{"", 0, 0, "wheels", "needs at least 2 wheels, found 1"};
  EXPECT_EQ(q.ToString(), "wheels: needs at least 2 wheels, found 1");
}

TEST(DiagnosticsTest, ThrowsEveryProblemAtOnce) {
  Diagnostics d;
  EXPECT_NO_THROW(d.ThrowIfAny());
  d.Add("a", "first");
  d.Add("b", "second");
  try {
    d.ThrowIfAny();
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems().size(), 2u);
    EXPECT_STREQ(e.what(), "a: first\nb: second");
  }
}

TEST(DiagnosticsTest, ValidateTextsSplitIntoKeyAndMessage) {
  const Problem p = ProblemFromText("trajectory.speed_kmh: found -1 km/h, expected > 0: a speed");
  EXPECT_EQ(p.key_path, "trajectory.speed_kmh");
  EXPECT_EQ(p.message, "found -1 km/h, expected > 0: a speed");  // only the first ": " splits
  // no ": ", or a space before it: the whole text is the message
  for (const std::string text : {"the reference is empty", "wheels not around the CoG: x = 3 m"}) {
    const Problem q = ProblemFromText(text);
    EXPECT_EQ(q.key_path, "") << text;
    EXPECT_EQ(q.message, text);
  }
  Diagnostics d;
  d.AddTexts({"b: second", "a: first"});
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d.problems()[0].key_path, "b");
  EXPECT_EQ(d.ToString(), "b: second\na: first");
}

}  // namespace
}  // namespace omnisteer
