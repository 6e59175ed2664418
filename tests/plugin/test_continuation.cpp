// Stiffness continuation (bagnold/silbert re-issued under live contacts):
// a sticking contact's tangential force must be continuous across the change
// of k_t (its stored displacement is rescaled by k_t,old/k_t,new), while the
// normal force at fixed overlap follows k_n (Hooke's law, F_n = k_n delta).
#include <gtest/gtest.h>

#include "lmp_runner.hpp"

using bagnold::test::numbers_after;
using bagnold::test::run_lmp;

class Continuation : public ::testing::TestWithParam<int> {};

TEST_P(Continuation, TangentialForceContinuousNormalForceFollowsStiffness) {
  const int ranks = GetParam();
  const auto run = run_lmp(BAGNOLD_DECKS "/history.lmp", {{"kn", "2e5"}, {"factor", "10"}}, ranks);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto before = numbers_after(run.output, "BEFORE");
  const auto after = numbers_after(run.output, "AFTER");
  ASSERT_EQ(before.size(), 2u) << run.output;
  ASSERT_EQ(after.size(), 2u) << run.output;
  // Overlap 1e-3 at k_n = 2e5: |F_n| = 200 before, 2000 after (exact Hooke).
  EXPECT_NEAR(before[0], 2e5 * 1e-3, 1e-6);
  EXPECT_NEAR(after[0], 2e6 * 1e-3, 1e-5);
  // 20 steps of v_t = 0.01 stored a tangential displacement: F_t != 0 ...
  ASSERT_GT(std::abs(before[1]), 1e-6);
  // ... and the stiffer spring carries exactly the same force (10x without the rescale).
  EXPECT_NEAR(after[1] / before[1], 1.0, 1e-12);
  if (ranks == 1) {
    EXPECT_NE(run.output.find("rescaled the tangential history of 2 contacts"), std::string::npos) << run.output;
  }
}

INSTANTIATE_TEST_SUITE_P(Ranks, Continuation, ::testing::Values(1, 2));
