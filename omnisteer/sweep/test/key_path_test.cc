#include "omnisteer/sweep/key_path.h"

#include <gtest/gtest.h>

namespace omnisteer::sweep {
namespace {

std::vector<PathStep> Path(const std::string& text) {
  std::string error;
  auto p = ParseKeyPath(text, &error);
  EXPECT_TRUE(p.has_value()) << text << ": " << error;
  return p.value_or(std::vector<PathStep>{});
}

TEST(KeyPathTest, SplitsKeysAndIndices) {
  const std::vector<PathStep> p = Path("vehicle.wheels[2].x");
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0].key, "vehicle");
  EXPECT_EQ(p[1].key, "wheels");
  EXPECT_TRUE(p[2].key.empty());
  EXPECT_EQ(p[2].index, 2u);
  EXPECT_EQ(p[3].key, "x");
  EXPECT_EQ(Path("seed").size(), 1u);
  EXPECT_EQ(Path("inputs.drive[0][1]").size(), 4u);
}

TEST(KeyPathTest, RejectsMalformedPaths) {
  for (const char* bad : {"", "a..b", "a.", ".a", "a[", "a[]", "a[x]", "a b", "a-b", "a]"}) {
    std::string error;
    EXPECT_FALSE(ParseKeyPath(bad, &error).has_value()) << bad;
    EXPECT_NE(error.find("expected keys joined by '.'"), std::string::npos) << error;
  }
}

TEST(KeyPathTest, SetsExistingKeysAndCreatesMissingMaps) {
  YAML::Node root = YAML::Load("vehicle: {mass: 296}\nduration: 1\n");
  EXPECT_EQ(SetByPath(root, Path("vehicle.mass"), YAML::Node(350)), "");
  EXPECT_EQ(SetByPath(root, Path("road.friction.mu"), YAML::Node(0.5)), "");
  EXPECT_EQ(root["vehicle"]["mass"].as<int>(), 350);
  EXPECT_EQ(root["road"]["friction"]["mu"].as<double>(), 0.5);
  EXPECT_EQ(root["duration"].as<int>(), 1);
}

TEST(KeyPathTest, SetsListElementsAndNamesAMissingIndex) {
  YAML::Node root = YAML::Load("vehicle: {wheels: [{x: 1}, {x: 2}]}\nduration: 1\n");
  EXPECT_EQ(SetByPath(root, Path("vehicle.wheels[1].x"), YAML::Node(5)), "");
  EXPECT_EQ(root["vehicle"]["wheels"][1]["x"].as<int>(), 5);
  EXPECT_EQ(root["vehicle"]["wheels"][0]["x"].as<int>(), 1);
  EXPECT_EQ(SetByPath(root, Path("vehicle.wheels[4].x"), YAML::Node(5)),
            "vehicle.wheels[4]: the list has 2 elements");
  EXPECT_NE(SetByPath(root, Path("duration.x"), YAML::Node(5)).find("cannot take the key 'x'"),
            std::string::npos);
  EXPECT_NE(SetByPath(root, Path("vehicle[0]"), YAML::Node(5)).find("is not a list"),
            std::string::npos);
}

TEST(KeyPathTest, GetsWithoutCreating) {
  const YAML::Node root = YAML::Load("a: {b: [10, 20]}\n");
  ASSERT_TRUE(GetByPath(root, Path("a.b[1]")).has_value());
  EXPECT_EQ(GetByPath(root, Path("a.b[1]"))->as<int>(), 20);
  EXPECT_FALSE(GetByPath(root, Path("a.c")).has_value());
  EXPECT_FALSE(GetByPath(root, Path("a.b[2]")).has_value());
}

TEST(KeyPathTest, AtOrBelowFollowsWholeKeysAndIndices) {
  EXPECT_TRUE(IsAtOrBelow("vehicle.wheels[2].x", "vehicle.wheels"));
  EXPECT_TRUE(IsAtOrBelow("vehicle.wheels[2].x", "vehicle.wheels[2]"));
  EXPECT_TRUE(IsAtOrBelow("vehicle.wheels[2].x", "vehicle.wheels[2].x"));
  EXPECT_FALSE(IsAtOrBelow("vehicle.wheels[2].x", "vehicle.wheel"));
  EXPECT_FALSE(IsAtOrBelow("vehicle.wheels[2].x", "vehicle.wheels[2].x.y"));
  EXPECT_FALSE(IsAtOrBelow("vehicle.mass", ""));
  EXPECT_FALSE(IsAtOrBelow("", "vehicle"));
}

}  // namespace
}  // namespace omnisteer::sweep
