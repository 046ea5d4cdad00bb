#include "omnisteer/scenario/schema.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace omnisteer {
namespace {

enum class Mode { kSlow, kFast };

struct Inner {
  double length = 2.0;  // [m]
};

struct Spec {
  double period = 0.005;  // [s]
  int count = 3;
  bool on = true;
  Mode mode = Mode::kSlow;
  Inner inner;
};

SectionSchema<Spec> MakeSchema() {
  SectionSchema<Spec> s("top", "a test section");
  s.Number("period_s", "s", OMNISTEER_SCHEMA_FIELD(Spec, period), {.min_exclusive = 0.0},
           "the period")
      .Alias("period");
  s.Integer("count", OMNISTEER_SCHEMA_FIELD(Spec, count), 1, 10, "how many");
  s.Bool("on", OMNISTEER_SCHEMA_FIELD(Spec, on), "switched on");
  s.Choice("mode", OMNISTEER_SCHEMA_FIELD(Spec, mode),
           {{"slow", Mode::kSlow}, {"fast", Mode::kFast}}, "how fast");
  SectionSchema<Spec> inner("inner", "a nested map");
  inner.Number("length_cm", "cm", OMNISTEER_SCHEMA_FIELD(Spec, inner.length),
               {.min_inclusive = 0.0}, "a length", 0.01);
  s.Section(std::move(inner));
  return s;
}

std::vector<Problem> ReadInto(const std::string& text, Spec* spec) {
  YamlReader r = YamlReader::FromString(text, "t.yaml");
  MakeSchema().Read(r, r.root(), "", spec);
  return r.diagnostics().problems();
}

TEST(SchemaTest, ReadsEveryKindOfKeyInTheFilesUnit) {
  Spec spec;
  const std::vector<Problem> p =
      ReadInto("period_s: 0.01\ncount: 4\non: false\nmode: fast\ninner: {length_cm: 150}\n", &spec);
  EXPECT_TRUE(p.empty());
  EXPECT_DOUBLE_EQ(spec.period, 0.01);
  EXPECT_EQ(spec.count, 4);
  EXPECT_FALSE(spec.on);
  EXPECT_EQ(spec.mode, Mode::kFast);
  EXPECT_DOUBLE_EQ(spec.inner.length, 1.5);
}

TEST(SchemaTest, AnOlderNameReadsTheSameValueAndBothSpellingsAreAProblem) {
  Spec old_name;
  EXPECT_TRUE(ReadInto("period: 0.02\n", &old_name).empty());
  EXPECT_EQ(old_name.period, 0.02);
  Spec both;
  const std::vector<Problem> p = ReadInto("period_s: 0.02\nperiod: 0.03\n", &both);
  ASSERT_EQ(p.size(), 1U);
  EXPECT_EQ(p[0].key_path, "period");
  EXPECT_EQ(p[0].line, 2);
  EXPECT_NE(p[0].message.find("both spell the key period_s"), std::string::npos) << p[0].message;
}

TEST(SchemaTest, EveryProblemAtOnceWithTheNearestKey) {
  Spec spec;
  const std::vector<Problem> p =
      ReadInto("period_s: 0\ncont: 2\nmode: medium\ninner: {length_cm: -1, width: 2}\n", &spec);
  ASSERT_EQ(p.size(), 5U);
  EXPECT_EQ(p[0].key_path, "cont");
  EXPECT_EQ(p[0].message,
            "unknown key; did you mean 'count'? expected one of: period_s, count, on, mode, inner");
  EXPECT_EQ(p[1].key_path, "period_s");
  EXPECT_EQ(p[1].message, "must be > 0, found 0");
  EXPECT_EQ(p[2].key_path, "mode");
  EXPECT_EQ(p[2].message, "found 'medium', expected one of: slow, fast");
  EXPECT_EQ(p[3].key_path, "inner.width");
  EXPECT_EQ(p[3].message, "unknown key; expected one of: length_cm");  // nothing near
  EXPECT_EQ(p[4].key_path, "inner.length_cm");
  EXPECT_EQ(p[4].line, 4);
  EXPECT_DOUBLE_EQ(spec.period, 0.005);  // a rejected value leaves the default
}

TEST(SchemaTest, TheReferenceTakesItsDefaultsFromTheSpec) {
  std::vector<KeyReference> rows;
  MakeSchema().Reference("top", Spec{}, &rows);
  ASSERT_EQ(rows.size(), 6U);
  EXPECT_EQ(rows[0].path, "top.period_s");
  EXPECT_EQ(rows[0].unit, "s");
  EXPECT_EQ(rows[0].range, "> 0");
  EXPECT_EQ(rows[0].default_value, "0.005");
  EXPECT_EQ(rows[0].aliases, "period");
  EXPECT_EQ(rows[1].range, "[1, 10]");
  EXPECT_EQ(rows[3].type, "one of slow \\| fast");
  EXPECT_EQ(rows[3].default_value, "slow");
  EXPECT_EQ(rows[5].path, "top.inner.length_cm");
  EXPECT_EQ(rows[5].default_value, "200");
  const std::string markdown = KeyReferenceMarkdown(rows);
  EXPECT_NE(markdown.find("| `top.period_s` | number | s | > 0 | 0.005 | the period (older name: "
                          "`period`) |"),
            std::string::npos)
      << markdown;
}

TEST(SchemaTest, AKeyPathIsSpelledAsTheFileSpellsIt) {
  const SectionSchema<Spec> s = MakeSchema();
  EXPECT_EQ(s.AsSpelledIn(YAML::Load("period: 1"), "period_s"), "period");
  EXPECT_EQ(s.AsSpelledIn(YAML::Load("period_s: 1"), "period"), "period_s");
  EXPECT_EQ(s.AsSpelledIn(YAML::Load("{}"), "period"), "period_s");
  EXPECT_EQ(s.AsSpelledIn(YAML::Load("{}"), "inner.length_cm"), "inner.length_cm");
  EXPECT_EQ(s.AsSpelledIn(YAML::Load("{}"), "unknown.key[2]"), "unknown.key[2]");
  // a section the file does not have: looked up in a const map, an invalid node
  const YAML::Node root = YAML::Load("a: 1");
  EXPECT_EQ(s.AsSpelledIn(root["missing"], "period"), "period_s");
  EXPECT_EQ(s.AsSpelledIn(root["missing"], "inner.length_cm"), "inner.length_cm");
}

TEST(SchemaTest, RulesAndNumbersForTheReference) {
  EXPECT_EQ(DescribeRule({}), "");
  EXPECT_EQ(DescribeRule({.min_inclusive = 0.0}), ">= 0");
  EXPECT_EQ(DescribeRule({.min_exclusive = 0.0, .max_inclusive = 1.0}), "(0, 1]");
  EXPECT_EQ(DescribeRule({.max_exclusive = 0.0}), "< 0");
  EXPECT_EQ(FormatReferenceNumber(0.5235987755982988 / (3.14159265358979323846 / 180.0)), "30");
  EXPECT_EQ(FormatReferenceNumber(1.0 / 0.0, true), "off");
}

}  // namespace
}  // namespace omnisteer
