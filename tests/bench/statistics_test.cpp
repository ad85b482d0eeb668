// The comparison tables' statistics against values computed by hand.

#include "gvdx/bench/statistics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace gvdx {
namespace {

TEST(Statistics, StudentQuantilesMatchTheTables) {
  // t(0.975, dof) as printed in every statistics textbook's table.
  EXPECT_NEAR(studentT975(1), 12.706, 5e-4);
  EXPECT_NEAR(studentT975(4), 2.776, 5e-4);
  EXPECT_NEAR(studentT975(8), 2.306, 5e-4);
  EXPECT_NEAR(studentT975(9), 2.262, 5e-4);   // the first value of the expansion
  EXPECT_NEAR(studentT975(19), 2.093, 5e-4);  // 20 paired starts
  EXPECT_NEAR(studentT975(30), 2.042, 5e-4);
  EXPECT_NEAR(studentT975(120), 1.980, 5e-4);
  EXPECT_NEAR(studentT975(100000), 1.960, 5e-4);
  EXPECT_TRUE(std::isnan(studentT975(0)));
}

TEST(Statistics, MeanIntervalIsTTimesTheStandardError) {
  // 1..5: mean 3, sample std sqrt(2.5), half width 2.77645 * sqrt(2.5) / sqrt(5) = 1.96324.
  const MeanInterval m = meanInterval95({1, 2, 3, 4, 5});
  EXPECT_EQ(m.n, 5);
  EXPECT_DOUBLE_EQ(m.mean, 3.0);
  ASSERT_TRUE(m.half_width_95);
  EXPECT_NEAR(*m.half_width_95, 1.96324, 1e-5);
  EXPECT_TRUE(m.excludesZero());

  const MeanInterval one = meanInterval95({7});
  EXPECT_EQ(one.n, 1);
  EXPECT_DOUBLE_EQ(one.mean, 7.0);
  EXPECT_FALSE(one.half_width_95);  // one value has no spread to estimate
  EXPECT_FALSE(one.excludesZero());
  EXPECT_EQ(meanInterval95({}).n, 0);
}

TEST(Statistics, PairedDifferenceUsesOnlyTheTrialsBothHave) {
  // Trials 0-2 are shared: differences 2, 1, 4, mean 7/3, std sqrt(7/3), half width
  // 4.30265 * sqrt(7/3) / sqrt(3) = 3.79459: the interval holds zero.
  const TrialValues a = {{0, 10}, {1, 12}, {2, 15}, {3, 99}};
  const TrialValues b = {{0, 8}, {1, 11}, {2, 11}, {4, 5}};
  const MeanInterval d = pairedDifference95(a, b);
  EXPECT_EQ(d.n, 3);
  EXPECT_NEAR(d.mean, 7.0 / 3.0, 1e-12);
  ASSERT_TRUE(d.half_width_95);
  EXPECT_NEAR(*d.half_width_95, 3.79459, 1e-5);
  EXPECT_FALSE(d.excludesZero());
  // Differences 5, 6, 7: 6 ± 4.30265 / sqrt(3) = 6 ± 2.48414 lies above zero; reversed, below.
  const TrialValues c = {{0, 5}, {1, 6}, {2, 7}}, zero = {{0, 0}, {1, 0}, {2, 0}};
  EXPECT_NEAR(*pairedDifference95(c, zero).half_width_95, 2.48414, 1e-5);
  EXPECT_TRUE(pairedDifference95(c, zero).excludesZero());
  EXPECT_TRUE(pairedDifference95(zero, c).excludesZero());
}

TEST(Statistics, MedianOfOddAndEvenCounts) {
  EXPECT_EQ(median({3, 1, 2}), 2.0);
  EXPECT_EQ(median({4, 1, 3, 2}), 2.5);
  EXPECT_FALSE(median({}));
}

}  // namespace
}  // namespace gvdx
