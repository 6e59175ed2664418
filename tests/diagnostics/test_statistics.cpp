#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bagnold/diagnostics/statistics.hpp"

namespace bd = bagnold::diagnostics;

TEST(BlockSeries, MeansOfCompleteBlocksOnly) {
  bd::BlockSeries s(3);
  for (double v : {1.0, 2.0, 3.0, 10.0, 11.0, 12.0, 100.0}) s.add(v);
  ASSERT_EQ(s.block_means().size(), 2u);
  EXPECT_DOUBLE_EQ(s.block_means()[0], 2.0);
  EXPECT_DOUBLE_EQ(s.block_means()[1], 11.0);
  const auto e = s.result();
  EXPECT_DOUBLE_EQ(e.mean, 6.5);
  EXPECT_DOUBLE_EQ(e.error, 4.5);  // std (sample) 6.364 / sqrt(2)
}

TEST(BlockSeries, ErrorOfWhiteNoiseMatchesSigmaOverRootN) {
  // 100 blocks of 100 unit-variance samples: error of the mean 1/sqrt(1e4) = 0.01,
  // itself uncertain by 1/sqrt(2*99) = 7 %: accept 25 %.
  std::mt19937 rng(12345);
  std::normal_distribution<double> g(0.0, 1.0);
  bd::BlockSeries s(100);
  for (int k = 0; k < 10000; ++k) s.add(g(rng));
  const auto e = s.result();
  EXPECT_NEAR(e.error, 0.01, 0.0025);
  EXPECT_LT(std::fabs(e.mean), 4 * 0.01);
}

TEST(Trend, RecoversSlopeAndFlagsNone) {
  EXPECT_NEAR(bd::trend({1.0, 3.0, 5.0, 7.0}).slope, 2.0, 1e-14);
  EXPECT_NEAR(bd::trend({1.0, 3.0, 5.0, 7.0}).error, 0.0, 1e-14);
  EXPECT_TRUE(std::isnan(bd::trend({1.0, 2.0}).slope));
  EXPECT_TRUE(std::isnan(bd::estimate({}).mean));
  EXPECT_TRUE(std::isnan(bd::estimate({1.0}).error));
}
