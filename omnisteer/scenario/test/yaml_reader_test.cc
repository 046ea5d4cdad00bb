#include "omnisteer/scenario/yaml_reader.h"

#include <gtest/gtest.h>

namespace omnisteer {
namespace {

TEST(YamlReaderTest, ReadsNumbersAndReportsEveryProblemWithLine) {
  YamlReader r = YamlReader::FromString(
      "a: 1.5\n"
      "b: abc\n"
      "c: -2\n"
      "d: .inf\n"
      "typo: 3\n",
      "test.yaml");
  EXPECT_EQ(r.Number(r.root(), "a", "").value(), 1.5);
  EXPECT_FALSE(r.Number(r.root(), "b", "").has_value());
  EXPECT_FALSE(r.Number(r.root(), "c", "", {.min_exclusive = 0.0}).has_value());
  EXPECT_FALSE(r.Number(r.root(), "d", "").has_value());
  EXPECT_FALSE(r.RequiredNumber(r.root(), "e", "").has_value());
  r.CheckKeys(r.root(), "", {"a", "b", "c", "d"});
  const auto& p = r.diagnostics().problems();
  ASSERT_EQ(p.size(), 5u);
  EXPECT_EQ(p[0].ToString(), "test.yaml:2:4: b: expected a number, found 'abc'");
  EXPECT_EQ(p[1].ToString(), "test.yaml:3:4: c: must be > 0, found -2");
  EXPECT_EQ(p[2].ToString(), "test.yaml:4:4: d: expected a finite number, found .inf");
  EXPECT_EQ(p[3].key_path, "e");
  EXPECT_NE(p[3].message.find("missing"), std::string::npos);
  EXPECT_EQ(p[4].line, 5);
  EXPECT_NE(p[4].message.find("expected one of: a, b, c, d"), std::string::npos);
  EXPECT_THROW(r.diagnostics().ThrowIfAny(), InputError);
}

// YAML keeps the first of a repeated key and drops the others silently: each repeat is an
// error naming the first's line, at every level CheckKeys looks at.
TEST(YamlReaderTest, ARepeatedKeyIsAnErrorNamingTheFirst) {
  YamlReader r = YamlReader::FromString(
      "a: 1\n"
      "b: {x: 1, x: 2}\n"
      "a: 2\n"
      "a: 3\n",
      "dup.yaml");
  r.CheckKeys(r.root(), "", {"a", "b"});
  r.CheckKeys(r.root()["b"], "b", {"x"});
  const auto& p = r.diagnostics().problems();
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0].ToString(),
            "dup.yaml:3:1: a: duplicate key (first at line 1), expected each key once");
  EXPECT_EQ(p[1].ToString(),
            "dup.yaml:4:1: a: duplicate key (first at line 1), expected each key once");
  EXPECT_EQ(p[2].ToString(),
            "dup.yaml:2:11: b.x: duplicate key (first at line 2), expected each key once");
}

TEST(YamlReaderTest, MalformedYamlNamesFileAndLine) {
  try {
    YamlReader::FromString("a: [1, 2\nb: 3\n", "bad.yaml");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_EQ(e.problems()[0].file, "bad.yaml");
    EXPECT_GT(e.problems()[0].line, 0);
    EXPECT_NE(std::string(e.what()).find("not valid YAML"), std::string::npos);
  }
}

TEST(YamlReaderTest, MissingFileIsAnInputError) {
  EXPECT_THROW(YamlReader::FromFile("does/not/exist.yaml"), InputError);
}

TEST(YamlReaderTest, StringChoicesAndIntegers) {
  YamlReader r = YamlReader::FromString("mode: crab\nn: 2.5\nm: 4\n", "t.yaml");
  EXPECT_FALSE(r.String(r.root(), "mode", "", {"car", "robot"}).has_value());
  EXPECT_FALSE(r.Integer(r.root(), "n", "", 0, 10).has_value());
  EXPECT_EQ(r.Integer(r.root(), "m", "", 0, 10).value(), 4);
  ASSERT_EQ(r.diagnostics().size(), 2u);
  EXPECT_NE(r.diagnostics().problems()[0].message.find("expected one of: car, robot"),
            std::string::npos);
}

}  // namespace
}  // namespace omnisteer
