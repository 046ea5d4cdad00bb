#include "omnisteer/core/interpolation_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace omnisteer {
namespace {

bool HasMessage(const std::vector<std::string>& problems, const std::string& part) {
  for (const std::string& p : problems) {
    if (p.find(part) != std::string::npos) return true;
  }
  return false;
}

// three breakpoints with different slopes: 0→1 (slope 2), 1→3 (slope −0.5)
InterpolationTable Tent(Extrapolation e) { return {{0.0, 1.0, 3.0}, {1.0, 3.0, 2.0}, e}; }

TEST(InterpolationTableTest, ValuesAtBreakpoints) {
  const InterpolationTable t = Tent(Extrapolation::kClamp);
  EXPECT_EQ(t.At(0.0), 1.0);
  EXPECT_EQ(t.At(1.0), 3.0);
  EXPECT_EQ(t.At(3.0), 2.0);
}

TEST(InterpolationTableTest, LinearBetweenBreakpoints) {
  const InterpolationTable t = Tent(Extrapolation::kClamp);
  EXPECT_NEAR(t.At(0.25), 1.5, 1e-15);  // 1 + 2·0.25
  EXPECT_NEAR(t.At(2.0), 2.5, 1e-15);   // 3 − 0.5·1
  EXPECT_NEAR(t.At(2.9), 2.05, 1e-15);  // 3 − 0.5·1.9
}

TEST(InterpolationTableTest, ClampsOutsideByDefault) {
  const InterpolationTable t = Tent(Extrapolation::kClamp);
  EXPECT_EQ(t.At(-5.0), 1.0);
  EXPECT_EQ(t.At(10.0), 2.0);
}

TEST(InterpolationTableTest, LinearExtrapolationUsesTheEndSlopes) {
  const InterpolationTable t = Tent(Extrapolation::kLinear);
  EXPECT_NEAR(t.At(-1.0), -1.0, 1e-15);  // 1 − 2·1
  EXPECT_NEAR(t.At(5.0), 1.0, 1e-15);    // 2 − 0.5·2
}

TEST(InterpolationTableTest, TableB2GainOverCrossTrackError) {
  // Tab. B.2: p = 0 at S_e = 0, p = 4 at S_e = 2, extrapolated linearly beyond 2 m
  const InterpolationTable p{{0.0, 2.0}, {0.0, 4.0}, Extrapolation::kLinear};
  EXPECT_NEAR(p.At(0.5), 1.0, 1e-15);
  EXPECT_NEAR(p.At(3.0), 6.0, 1e-15);
}

TEST(InterpolationTableTest, OnePointTableIsConstantAndNanPropagates) {
  const InterpolationTable t{{1.0}, {7.0}, Extrapolation::kLinear};
  EXPECT_EQ(t.At(-3.0), 7.0);
  EXPECT_EQ(t.At(9.0), 7.0);
  EXPECT_TRUE(std::isnan(Tent(Extrapolation::kClamp).At(std::nan(""))));
}

TEST(InterpolationTableTest, ValidAcceptsSortedTable) {
  EXPECT_TRUE(Validate(Tent(Extrapolation::kClamp), "t").empty());
}

TEST(InterpolationTableTest, ValidateRejectsUnsortedEmptyMismatchedAndNonFinite) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(HasMessage(Validate({{}, {}, Extrapolation::kClamp}, "k"),
                         "k.breakpoints: found an empty list"));
  EXPECT_TRUE(HasMessage(Validate({{0.0, 1.0}, {1.0}, Extrapolation::kClamp}, "k"),
                         "k.values: found 1 values for 2 breakpoints"));
  const auto unsorted = Validate({{0.0, 2.0, 2.0}, {1.0, 2.0, 3.0}, Extrapolation::kClamp}, "k");
  EXPECT_TRUE(HasMessage(unsorted, "k.breakpoints[2]: found 2 after 2"));
  EXPECT_TRUE(HasMessage(unsorted, "expected strictly increasing"));
  EXPECT_TRUE(HasMessage(Validate({{1.0, 0.0}, {1.0, 2.0}, Extrapolation::kClamp}, "k"),
                         "k.breakpoints[1]: found 0 after 1"));
  EXPECT_TRUE(HasMessage(Validate({{0.0, inf}, {1.0, 2.0}, Extrapolation::kClamp}, "k"),
                         "k.breakpoints[1]: found inf, expected a finite number"));
  EXPECT_TRUE(HasMessage(Validate({{0.0, 1.0}, {1.0, std::nan("")}, Extrapolation::kClamp}, "k"),
                         "k.values[1]"));
}

}  // namespace
}  // namespace omnisteer
