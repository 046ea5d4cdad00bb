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

}  // namespace
}  // namespace omnisteer
