#include "omnisteer/sweep/condition.h"

#include <gtest/gtest.h>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/sweep/variant_run.h"

namespace omnisteer::sweep {
namespace {

const nlohmann::json kRun = {{"cones_hit", 0},
                             {"max_abs_cross_track_error_m", 0.15},
                             {"status", "passed"},
                             {"termination", "goal_reached"},
                             {"time_to_goal_s", nullptr}};

bool Eval(const std::string& text) { return Condition::Parse(text).Evaluate(kRun); }

std::string ErrorOf(const std::string& text, const std::set<std::string>& fields = {},
                    const std::set<std::string>& strings = {}) {
  try {
    (void)Condition::Parse(text, fields, strings);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ConditionTest, ComparesNumbers) {
  EXPECT_FALSE(Eval("cones_hit > 0"));
  EXPECT_TRUE(Eval("cones_hit >= 0"));
  EXPECT_TRUE(Eval("cones_hit == 0"));
  EXPECT_FALSE(Eval("cones_hit != 0"));
  EXPECT_TRUE(Eval("max_abs_cross_track_error_m < 0.2"));
  EXPECT_FALSE(Eval("max_abs_cross_track_error_m <= 0.1"));
  EXPECT_TRUE(Eval("max_abs_cross_track_error_m>-1e3"));
}

TEST(ConditionTest, ComparesText) {
  EXPECT_TRUE(Eval("termination != duration"));
  EXPECT_FALSE(Eval("status != passed"));
  EXPECT_TRUE(Eval("status == 'passed'"));
}

// A status word no run has ("pased") would fail every run: exit 2 with the words a status can be.
TEST(ConditionTest, AStatusIsOneOfTheRunStatuses) {
  for (std::string_view s : kRunStatuses) {
    EXPECT_NO_THROW((void)Condition::Parse("status != " + std::string(s))) << s;
  }
  try {
    (void)Condition::Parse("cones_hit > 0 or status != pased");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "at character 28: found 'pased', expected a status: one of passed, "
                  "monitor_fault, non_finite, time_limit, fault_undetected, bad_variant, error"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW((void)Condition::Parse("status == 'Passed'"), InputError);
}

TEST(ConditionTest, AndBindsTighterThanOrAndParenthesesGroup) {
  // false and false or true = true;  false and (false or true) = false
  EXPECT_TRUE(Eval("cones_hit > 0 and cones_hit > 1 or cones_hit == 0"));
  EXPECT_FALSE(Eval("cones_hit > 0 and (cones_hit > 1 or cones_hit == 0)"));
  EXPECT_TRUE(Eval("(status != passed) or (max_abs_cross_track_error_m > 0.1)"));
}

TEST(ConditionTest, AMissingOrNullValueMeetsTheCondition) {
  EXPECT_TRUE(Eval("time_to_goal_s > 100"));
  EXPECT_TRUE(Eval("time_to_goal_s < 100"));
  EXPECT_TRUE(Condition::Parse("cones_hit > 0").Evaluate(nlohmann::json::object()));
}

TEST(ConditionTest, ListsTheFieldsItNames) {
  const Condition c = Condition::Parse("cones_hit > 0 or status != passed or cones_hit > 3");
  EXPECT_EQ(c.fields(), (std::vector<std::string>{"cones_hit", "status"}));
}

TEST(ConditionTest, BadExpressionsAreClearInputErrors) {
  EXPECT_NE(ErrorOf("cones_hit = 0").find("expected one of > >= < <= == !="), std::string::npos);
  EXPECT_NE(ErrorOf("cones_hit >").find("found the end, expected a number or a word"),
            std::string::npos);
  EXPECT_NE(ErrorOf("cones_hit > 0 and").find("expected a field name"), std::string::npos);
  EXPECT_NE(ErrorOf("(cones_hit > 0").find("expected ')'"), std::string::npos);
  EXPECT_NE(ErrorOf("cones_hit > 0 cones_hit").find("expected 'and', 'or' or the end"),
            std::string::npos);
  EXPECT_NE(ErrorOf("cones > 0", {"cones_hit"}).find("unknown field 'cones'; expected one of: cones_hit"),
            std::string::npos);
  EXPECT_NE(ErrorOf("cones_hit > many", {"cones_hit"}).find("a number (cones_hit is a number)"),
            std::string::npos);
  EXPECT_NE(ErrorOf("status > passed", {"status"}, {"status"}).find("== or !="), std::string::npos);
  EXPECT_NE(ErrorOf("status == 'passed").find("not closed"), std::string::npos);
  EXPECT_NE(ErrorOf("a > 1 # b").find("unexpected character '#'"), std::string::npos);
}

// Parentheses nest up to 100 deep; deeper is an input error at the 101st '(' (each level was a
// recursion of the parser, and 100 000 of them overflowed the stack).
TEST(ConditionTest, ParenthesesNestAtMostAHundredDeep) {
  const auto nested = [](int depth) {
    return std::string(static_cast<std::size_t>(depth), '(') + "cones_hit > 0" +
           std::string(static_cast<std::size_t>(depth), ')');
  };
  EXPECT_FALSE(Condition::Parse(nested(100)).Evaluate(kRun));
  EXPECT_NE(ErrorOf(nested(101))
                .find("at character 101: found parentheses nested 101 deep, expected at most 100"),
            std::string::npos);
  EXPECT_NE(ErrorOf(nested(100000)).find("expected at most 100"), std::string::npos);
}

}  // namespace
}  // namespace omnisteer::sweep
