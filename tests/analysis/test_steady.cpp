// SPEC's steady test (analysis/steady.hpp) on hand-made summaries: the force
// balance within max(3 sigma, 1 %), no u_x or gammadot trend beyond 2 % (and
// beyond 2 of its errors) over the window.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "bagnold/analysis/statistics.hpp"
#include "bagnold/analysis/steady.hpp"

namespace a = bagnold::analysis;

namespace {
a::SteadyInput flat(double check, double err) {
  return a::SteadyInput{{check, err}, {10.0, 0.05}, {0.0, 0.002}, 10, std::vector<double>(10, 0.4)};
}
}  // namespace

TEST(SteadyTest, ForceBalanceWithinThreeSigmaOrOnePercent) {
  // fig2's DE 25 deg 2e7 chute: 0.9695 +- 0.0055 misses max(0.0165, 0.01) -> transient.
  auto t = a::steady_test(flat(0.9695, 0.0055));
  EXPECT_FALSE(t.steady);
  EXPECT_NEAR(t.force_balance_tolerance, 0.0165, 1e-12);
  EXPECT_NE(t.why.find("force balance (B_xy/B_yy)/tan(theta) = 0.9695"), std::string::npos) << t.why;
  // Within 1 % with a tiny error: the 1 % floor holds it.
  t = a::steady_test(flat(0.992, 0.001));
  EXPECT_TRUE(t.steady) << t.why;
  EXPECT_NEAR(t.force_balance_tolerance, 0.01, 1e-12);
  // 2.5 % off but with 1 % errors: within 3 sigma.
  EXPECT_TRUE(a::steady_test(flat(0.975, 0.01)).steady);
  // Not measured is not steady.
  EXPECT_FALSE(a::steady_test(flat(std::nan(""), 0.01)).steady);
}

TEST(SteadyTest, TrendsBeyondTwoPercentAndTheirErrors) {
  auto in = flat(1.0, 0.005);
  in.ux_trend = {0.05, 0.01};  // 0.05 per block x 10 blocks / u_x 10 = 5 % +- 1 %
  auto t = a::steady_test(in);
  EXPECT_FALSE(t.steady);
  EXPECT_NEAR(t.ux_change.mean, 0.05, 1e-12);
  EXPECT_NE(t.why.find("bulk u_x changes by 5 +- 1 %"), std::string::npos) << t.why;
  in.ux_trend = {0.03, 0.02};  // 3 % +- 2 %: not beyond 2 of its errors
  EXPECT_TRUE(a::steady_test(in).steady);
  in.ux_trend = {-0.015, 0.001};  // -1.5 %: within 2 %, however precise
  EXPECT_TRUE(a::steady_test(in).steady);
  // gammadot rising 0.5 % a block over 10 blocks: ~5 %.
  in = flat(1.0, 0.005);
  for (int i = 0; i < 10; ++i) in.gammadot_blocks[static_cast<std::size_t>(i)] = 0.4 * (1 + 0.005 * i);
  t = a::steady_test(in);
  EXPECT_FALSE(t.steady);
  EXPECT_NEAR(t.gammadot_change.mean, 0.05, 0.003);
  EXPECT_NE(t.why.find("bulk gammadot changes by"), std::string::npos) << t.why;
}

// analysis::weighted_mean: the inverse-variance mean (closed form). 1 +- 0.1
// and 3 +- 0.1 give 2 with error 0.1/sqrt(2) scaled by sqrt(chi^2/dof) =
// sqrt(200/1): 1.0. A value without an error or without a finite mean is
// left out of the mean and of the count (dof stays 1). One value is itself;
// none with an error gives NaN.
TEST(WeightedMean, ValuesWithoutAnErrorGiveNoWeight) {
  const a::Estimate m = a::weighted_mean({{1, 0.1}, {3, 0.1}});
  EXPECT_NEAR(m.mean, 2.0, 1e-12);
  EXPECT_NEAR(m.error, 1.0, 1e-12);
  const double nan = std::nan("");
  const a::Estimate same = a::weighted_mean({{1, 0.1}, {100, 0}, {3, 0.1}, {nan, 0.1}, {7, nan}});
  EXPECT_EQ(same.mean, m.mean);
  EXPECT_EQ(same.error, m.error);
  const a::Estimate close = a::weighted_mean({{1, 1}, {1.5, 1}});  // chi^2/dof 0.125 < 1: not scaled
  EXPECT_NEAR(close.error, 1 / std::sqrt(2.0), 1e-12);
  const a::Estimate one = a::weighted_mean({{5, 0.2}, {9, 0}});
  EXPECT_EQ(one.mean, 5);
  EXPECT_EQ(one.error, 0.2);
  EXPECT_TRUE(std::isnan(a::weighted_mean({{5, 0}, {6, 0}}).mean));
}

// analysis::hold_error (Flyvbjerg & Petersen): correlated block means (AR(1),
// rho = 0.8, 512 blocks; true error of the mean sigma sqrt((1+rho)/(1-rho)/n)
// = 3x the naive one) get their error raised from the naive one to within a
// factor 1.5 of the truth (the blocking levels' own uncertainty at 4-8 blocks
// is 25-35 %); the error is never lowered.
TEST(HoldError, CorrelatedBlocksRaiseTheErrorIndependentOnesLittle) {
  std::vector<double> ar(512), iid(512);
  unsigned long long state = 12345;
  auto gauss = [&state] {  // Box-Muller on a 64-bit LCG: reproducible without <random>'s implementation freedom
    auto u = [&state] {
      state = state * 6364136223846793005ULL + 1442695040888963407ULL;
      return (static_cast<double>(state >> 11) + 0.5) / 9007199254740992.0;
    };
    return std::sqrt(-2 * std::log(u())) * std::cos(6.283185307179586 * u());
  };
  double x = 0;
  for (std::size_t i = 0; i < 512; ++i) {
    x = 0.8 * x + std::sqrt(1 - 0.64) * gauss();
    ar[i] = x;
    iid[i] = gauss();
  }
  auto naive = [](const std::vector<double>& v) {
    double m = 0, ss = 0;
    for (double y : v) m += y;
    m /= static_cast<double>(v.size());
    for (double y : v) ss += (y - m) * (y - m);
    return std::sqrt(ss / static_cast<double>(v.size() - 1) / static_cast<double>(v.size()));
  };
  const double truth = std::sqrt((1 + 0.8) / (1 - 0.8) / 512.0);
  a::Estimate e{0.0, naive(ar)};
  EXPECT_TRUE(a::hold_error(e, ar));
  EXPECT_GT(e.error, 1.5 * naive(ar));
  EXPECT_GT(e.error, truth / 1.5);
  EXPECT_LT(e.error, truth * 1.5);
  a::Estimate big{0.0, 10.0};
  EXPECT_FALSE(a::hold_error(big, ar));
  EXPECT_EQ(big.error, 10.0);
  a::Estimate f{0.0, naive(iid)};
  a::hold_error(f, iid);
  EXPECT_LT(f.error, 1.6 * naive(iid));
}
