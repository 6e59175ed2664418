// The blocking analysis (Flyvbjerg & Petersen, J. Chem. Phys. 91, 461
// (1989)) against AR(1) series, whose error of the mean is known in closed
// form: for x_t = rho x_{t-1} + e_t (unit normal e_t), sigma_x^2 = 1/(1 -
// rho^2) and
//   var(mean of n) = sigma_x^2 / n [1 + 2 sum_{k<n} (1 - k/n) rho^k]
//                  -> sigma_x^2 (1 + rho) / (1 - rho) / n  (n >> 1/(1 - rho)).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bagnold/schema/blocking.hpp"
#include "bagnold/schema/estimate.hpp"

namespace schema = bagnold::schema;

namespace {

std::vector<double> ar1(std::mt19937_64& rng, double rho, std::size_t n) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> v(n);
  double x = g(rng) / std::sqrt(1.0 - rho * rho);  // stationary from the start
  for (auto& y : v) {
    x = rho * x + g(rng);
    y = x;
  }
  return v;
}

// The exact variance of the mean of m consecutive values.
double ar1_variance_of_mean(double rho, std::size_t m) {
  double s = 1.0, rk = 1.0;
  for (std::size_t k = 1; k < m; ++k) {
    rk *= rho;
    s += 2.0 * (1.0 - static_cast<double>(k) / static_cast<double>(m)) * rk;
  }
  return s / (1.0 - rho * rho) / static_cast<double>(m);
}

double ar1_error_of_mean(double rho, std::size_t n) { return std::sqrt(ar1_variance_of_mean(rho, n)); }

}  // namespace

TEST(Blocking, LevelsHalveTheBlocksAndCarryTheirOwnUncertainty) {
  const auto b = schema::blocking_analysis({1, 2, 3, 4, 5, 6, 7, 8, 9});
  ASSERT_EQ(b.levels.size(), 3u);  // 9, 4 (the odd last value dropped), 2
  EXPECT_EQ(b.levels[1].blocks, 4u);
  EXPECT_EQ(b.levels[1].block_length, 2u);
  // Level 0 by hand: c0 = sum (x - 5)^2 / 9 = 60/9, error = sqrt(c0 / 8).
  EXPECT_NEAR(b.levels[0].error, std::sqrt(60.0 / 9.0 / 8.0), 1e-15);
  EXPECT_NEAR(b.levels[0].uncertainty, b.levels[0].error / 4.0, 1e-15);  // sqrt(2 * 8)
  // Level 1: 1.5, 3.5, 5.5, 7.5: c0 = 5, error = sqrt(5/3).
  EXPECT_NEAR(b.levels[1].error, std::sqrt(5.0 / 3.0), 1e-14);
  EXPECT_FALSE(b.plateau);  // 9 values cannot confirm one
  EXPECT_TRUE(std::isnan(b.plateau_error.mean));
  EXPECT_TRUE(schema::blocking_analysis({}).levels.empty());
  EXPECT_TRUE(schema::blocking_analysis({3.0}).levels.empty());
  EXPECT_FALSE(schema::blocking_analysis(std::vector<double>(64, 1.0)).plateau);  // no spread, no error
}

// One AR(1) series of 2^16 values at rho = 0.9: the true error is sqrt(19) =
// 4.36 times the naive one. The naive (level 0) error is shown too small by
// far more than its uncertainty, the plateau matches the closed form within
// its own uncertainty (this seed; over many seeds see the next test), and
// block_estimate's AR(1) factor, capped at 3, falls short and is flagged.
TEST(Blocking, PlateauOfAnAr1SeriesIsItsKnownError) {
  const double rho = 0.9;
  const std::size_t n = 1 << 16;
  std::mt19937_64 rng(1989);
  const auto v = ar1(rng, rho, n);
  const double truth = ar1_error_of_mean(rho, n);
  EXPECT_NEAR(truth, std::sqrt((1 + rho) / (1 - rho) / (1 - rho * rho) / n), 1e-3 * truth);  // the asymptote
  const auto b = schema::blocking_analysis(v);
  const auto& naive = b.levels[0];
  EXPECT_LT(naive.error + 3 * naive.uncertainty, truth / 4);
  ASSERT_TRUE(b.plateau);
  EXPECT_NEAR(b.plateau_error.mean, truth, b.plateau_error.error)
      << "plateau at level " << b.plateau_level << " (" << b.levels[b.plateau_level].blocks << " blocks)";
  EXPECT_GE(b.levels[b.plateau_level].blocks, 8u);
  const auto e = schema::block_estimate(v);
  EXPECT_LT(e.error, 0.8 * truth);
  EXPECT_TRUE(schema::error_understated(e.error, b));
  EXPECT_FALSE(schema::error_understated(truth, b));
}

// The plateau and its uncertainty over 400 seeds (2^14 values, rho = 0.9):
// the plateau lies within one of its uncertainties of the closed form in
// 68.3 % of series and within two in 95.4 % (binomial standard errors 2.3 %
// and 1.0 % over 400: accept 3 of them below). Its mean is the true error
// but for the bias of a finite block length, computed here exactly for the
// level most series stop at (the expected blocked variance is (var(block
// mean) - var(mean)) / (blocks - 1)); accept 3 standard errors of the mean
// ratio beyond that bias.
TEST(Blocking, PlateauUncertaintyIsCalibrated) {
  const double rho = 0.9;
  const std::size_t n = 1 << 14;
  const int seeds = 400;
  std::mt19937_64 rng(461);
  const double truth = ar1_error_of_mean(rho, n);
  int plateaus = 0, within1 = 0, within2 = 0;
  double sum = 0.0, sum2 = 0.0;
  std::vector<int> at_level(16, 0);
  for (int s = 0; s < seeds; ++s) {
    const auto b = schema::blocking_analysis(ar1(rng, rho, n));
    if (!b.plateau) continue;
    ++plateaus;
    ++at_level[b.plateau_level];
    const double d = std::fabs(b.plateau_error.mean - truth);
    within1 += d <= b.plateau_error.error;
    within2 += d <= 2 * b.plateau_error.error;
    const double r = b.plateau_error.mean / truth;
    sum += r;
    sum2 += r * r;
  }
  ASSERT_GE(plateaus, 0.95 * seeds);
  EXPECT_GE(within1, (0.683 - 3 * 0.023) * plateaus);
  EXPECT_GE(within2, (0.954 - 3 * 0.010) * plateaus);
  std::size_t typical = 0;
  for (std::size_t k = 0; k < at_level.size(); ++k)
    if (at_level[k] > at_level[typical]) typical = k;
  const std::size_t length = std::size_t{1} << typical, blocks = n / length;
  const double expected =
      std::sqrt((ar1_variance_of_mean(rho, length) - ar1_variance_of_mean(rho, n)) / static_cast<double>(blocks - 1));
  const double bias = expected / truth - 1.0;  // about -1 % at 64 blocks of 256
  const double mean = sum / plateaus, se = std::sqrt((sum2 / plateaus - mean * mean) / plateaus);
  EXPECT_NEAR(mean, 1.0, 3 * se + std::fabs(bias)) << "bias at level " << typical << ": " << bias;
}

// Correlated blocks beyond what an AR(1) factor capped at 3 covers (block
// means of a flow with rho = 0.95 between neighbours: the true factor is
// sqrt(39) = 6.2). Without the blocking check, the reported error is taken
// as it is and a 2-error interval covers the true mean (0) in ~67 % of 400
// series of 4096 values, not 95 %: the first expectation below is the test
// that fails an understated error. With the check, the understated error is
// caught (flagged in >= 95 % of the series), and the plateau that replaces
// it covers >= 90 % (measured 93 %: the plateau's residual bias of ~5 % at
// these lengths is what the margin is for). Independent blocks are not
// flagged (< 2 %: 2000 series of 1024; measured 0.5 %).
TEST(Blocking, CatchesAnUnderstatedErrorOfCorrelatedBlocks) {
  std::mt19937_64 rng(91);
  const int seeds = 400;
  int covered_reported = 0, flagged = 0, plateaus = 0, covered_plateau = 0;
  for (int s = 0; s < seeds; ++s) {
    const auto v = ar1(rng, 0.95, 4096);
    const auto e = schema::block_estimate(v);
    const auto b = schema::blocking_analysis(v);
    covered_reported += std::fabs(e.mean) < 2 * e.error;
    if (!schema::error_understated(e.error, b)) continue;
    ++flagged;
    if (!b.plateau) continue;
    ++plateaus;
    covered_plateau += std::fabs(e.mean) < 2 * b.plateau_error.mean;
  }
  EXPECT_LT(covered_reported, 0.80 * seeds) << "the reported error would pass as it is";
  EXPECT_GE(flagged, 0.95 * seeds);
  EXPECT_GE(plateaus, 0.90 * flagged);
  EXPECT_GE(covered_plateau, 0.90 * plateaus);
  int false_alarms = 0;
  for (int s = 0; s < 2000; ++s) {
    const auto v = ar1(rng, 0.0, 1024);
    false_alarms += schema::error_understated(schema::block_estimate(v).error, schema::blocking_analysis(v));
  }
  EXPECT_LT(false_alarms, 0.02 * 2000);
}

// A mean that shifts by 0.3 sigma halfway through 4096 independent values:
// the error still rises at blocks long enough to see the shift, so the
// plateau is claimed only where the rise has stopped (level 6 or 7 in all
// of 200 series; without the no-later-rise rule it stops at level 5 in 185
// of them, where the optimal-length criterion is first met).
TEST(Blocking, PlateauWaitsForTheRiseToStop) {
  std::mt19937_64 rng(2048);
  std::normal_distribution<double> g(0.0, 1.0);
  int early = 0, plateaus = 0;
  for (int s = 0; s < 200; ++s) {
    std::vector<double> v(4096);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = g(rng) + (i < v.size() / 2 ? 0.15 : -0.15);
    const auto b = schema::blocking_analysis(v);
    plateaus += b.plateau;
    early += b.plateau && b.plateau_level < 6;
  }
  EXPECT_EQ(plateaus, 200);
  EXPECT_EQ(early, 0);
}

// Too few blocks to find a plateau (a chute's 13 block means, an ED run's
// 20): none is claimed, for independent or correlated values alike (2000
// series each). At 20 values only a chance dip of blocks of 2 below the
// values meets the optimal-length criterion (a plateau in ~4 % of
// independent series without the dip rule, at ~0.56 of the true error).
TEST(Blocking, ShortSeriesClaimNoPlateau) {
  std::mt19937_64 rng(13);
  int claimed = 0;
  for (int s = 0; s < 2000; ++s)
    for (std::size_t n : {13, 20})
      for (double rho : {0.0, 0.5, 0.95}) claimed += schema::blocking_analysis(ar1(rng, rho, n)).plateau;
  EXPECT_EQ(claimed, 0);
}
