#include "omnisteer/sweep/variants.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace omnisteer::sweep {
namespace {

SweepSpec Spec(std::vector<std::size_t> sizes, std::vector<std::vector<std::size_t>> dims) {
  SweepSpec s;
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    Variation v;
    v.key = "k" + std::to_string(i);
    for (std::size_t j = 0; j < sizes[i]; ++j) v.values.push_back({std::to_string(j), std::to_string(j)});
    s.variations.push_back(v);
  }
  s.dimensions = std::move(dims);
  return s;
}

TEST(VariantsTest, CartesianProductInListedOrderFirstSlowest) {
  const SweepSpec s = Spec({2, 3}, {{0}, {1}});
  ASSERT_EQ(RunCount(s), 6);
  // run id = i0 * 3 + i1
  for (long long id = 0; id < 6; ++id) {
    const std::vector<std::size_t> idx = ValueIndices(s, id);
    EXPECT_EQ(idx[0], static_cast<std::size_t>(id / 3));
    EXPECT_EQ(idx[1], static_cast<std::size_t>(id % 3));
  }
}

TEST(VariantsTest, GroupMembersAdvanceTogether) {
  // k0 and k2 zipped (3 values each), k1 its own dimension of 2
  const SweepSpec s = Spec({3, 2, 3}, {{0, 2}, {1}});
  ASSERT_EQ(RunCount(s), 6);
  std::set<std::vector<std::size_t>> seen;
  for (long long id = 0; id < 6; ++id) {
    const std::vector<std::size_t> idx = ValueIndices(s, id);
    EXPECT_EQ(idx[0], idx[2]);
    EXPECT_EQ(idx[0], static_cast<std::size_t>(id / 2));
    seen.insert(idx);
  }
  EXPECT_EQ(seen.size(), 6u);
}

TEST(VariantsTest, NoVariationsIsOneRun) {
  const SweepSpec s;
  EXPECT_EQ(RunCount(s), 1);
  EXPECT_TRUE(ValueIndices(s, 0).empty());
}

TEST(VariantsTest, UniformNumbersAreAPureFunctionOfTheirCounter) {
  double sum = 0.0;
  for (std::uint64_t i = 0; i < 20000; ++i) {
    const double u = UniformUnit(5, 9, i);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    EXPECT_EQ(u, UniformUnit(5, 9, i));
    sum += u;
  }
  // mean of 20000 uniforms: standard error 1/sqrt(12·20000) = 0.002
  EXPECT_NEAR(sum / 20000.0, 0.5, 0.01);
  EXPECT_NE(UniformUnit(5, 9, 0), UniformUnit(5, 10, 0));
  EXPECT_NE(UniformUnit(5, 9, 0), UniformUnit(6, 9, 0));
  // SplitMix64 reference value (first output for state 0)
  EXPECT_EQ(SplitMix64(0), 0xe220a8397b1dcdafULL);
}

TEST(VariantsTest, NormalSamplesHaveUnitVariance) {
  double sum = 0.0;
  double sum2 = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double z = StandardNormal(1, 2, static_cast<std::uint64_t>(i));
    ASSERT_TRUE(std::isfinite(z));
    sum += z;
    sum2 += z * z;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.03);
  EXPECT_NEAR(sum2 / n, 1.0, 0.05);
}

TEST(VariantsTest, RunSeedsDependOnRunAndSweepSeedOnly) {
  std::set<std::uint64_t> seeds;
  for (long long id = 0; id < 1000; ++id) {
    const std::uint64_t s = RunSeed(1, id);
    EXPECT_LT(s, 1ULL << 53);
    EXPECT_EQ(s, RunSeed(1, id));
    seeds.insert(s);
  }
  EXPECT_EQ(seeds.size(), 1000u);
  EXPECT_NE(RunSeed(1, 0), RunSeed(2, 0));
}

}  // namespace
}  // namespace omnisteer::sweep
