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
  EXPECT_NEAR(bd::trend({1.0, 3.0, 5.0, 7.0}).mean, 2.0, 1e-14);
  EXPECT_NEAR(bd::trend({1.0, 3.0, 5.0, 7.0}).error, 0.0, 1e-14);
  EXPECT_TRUE(std::isnan(bd::trend({1.0, 2.0}).mean));
}

// A steady (trend-free) but correlated series (AR(1), rho = 0.77: 20 blocks of
// 1.5 tau where 10 blocks of 3 tau had rho = 0.6) is flagged by a 3-sigma
// slope test ~30 % of the time with the iid slope error; with the AR(1)
// factor ~10 % (the rest is the noise of rho estimated from 20 values, which
// the slab status's second condition, a 2 % change of u_x, filters further).
// Measured over 4000 series: accept corrected < 15 % and naive > 20 %.
TEST(Trend, CorrelatedSteadySeriesIsFlaggedLessOften) {
  std::mt19937 rng(77);
  std::normal_distribution<double> g(0.0, 1.0);
  const double rho = 0.77;
  const int n = 20, series = 4000;
  int flagged = 0, flagged_naive = 0;
  for (int s = 0; s < series; ++s) {
    std::vector<double> v(n);
    double x = g(rng) / std::sqrt(1 - rho * rho);
    for (auto& y : v) {
      x = rho * x + g(rng);
      y = x;
    }
    const auto t = bd::trend(v);
    flagged += std::fabs(t.mean) > 3 * t.error;
    double tbar = (n - 1) / 2.0, ybar = 0, stt = 0, ssr = 0;
    for (double y : v) ybar += y;
    ybar /= n;
    for (int k = 0; k < n; ++k) stt += (k - tbar) * (k - tbar);
    for (int k = 0; k < n; ++k) {
      const double r = v[k] - ybar - t.mean * (k - tbar);
      ssr += r * r;
    }
    flagged_naive += std::fabs(t.mean) > 3 * std::sqrt(ssr / (n - 2) / stt);
  }
  EXPECT_LT(flagged, 0.15 * series);
  EXPECT_GT(flagged_naive, 0.20 * series);
}
