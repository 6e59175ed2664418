// SPEC's steady test (analysis/steady.hpp) on hand-made summaries: the force
// balance within max(3 sigma, 1 %), no u_x or gammadot trend beyond 2 % (and
// beyond 2 of its errors) over the window.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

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
