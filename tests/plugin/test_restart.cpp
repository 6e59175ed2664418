// The shear history of a live contact across write_restart / read_restart
// (tests/plugin/decks/restart.lmp): a sticking two-sphere contact whose
// tangential displacement grew for 20 steps is written to a restart file and
// read back in a new process that re-issues bagnold/silbert. The tangential
// force right after must equal the one before, on 1 and 2 ranks:
//  - extra_pair 1: the writing process's granular pair was its second pair
//    object, so its history fix is NEIGH_HISTORY_HH1 while the reading
//    process's is NEIGH_HISTORY_HH0. Plain LAMMPS then reports "Unused restart
//    file ... fix info" and the force is 0 (measured with the styles of commit
//    b54bac5); bagnold/silbert assigns the restart's history to its pair.
//  - kn_read = 10 kn: a stiffness change right after read_restart (the first
//    stage of inputs/lammps/chute_continue.lmp) multiplied F_t by 10 (b54bac5);
//    the history, still in the atoms' restart data, is rescaled by k_t,old/k_t,new.
// The normal force follows Hooke's law at the fixed overlap 1e-3.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>

#include "lmp_runner.hpp"

using bagnold::test::numbers_after;
using bagnold::test::run_lmp;

class RestartHistory : public ::testing::TestWithParam<std::tuple<int, int, int>> {};

TEST_P(RestartHistory, TangentialForceUnchangedAcrossRestart) {
  const auto [ranks, extra_pair, factor] = GetParam();
  const std::string deck = BAGNOLD_DECKS "/restart.lmp";
  const double kn = 2e5;
  const auto written = run_lmp(deck, {{"phase", "write"}, {"extra_pair", std::to_string(extra_pair)}}, ranks);
  ASSERT_EQ(written.exit_code, 0) << written.output;
  const std::string file = written.dir + "/two.restart";
  const auto read = run_lmp(
      deck, {{"phase", "read"}, {"restart", file}, {"kn_read", std::to_string(kn * factor)}}, ranks);
  ASSERT_EQ(read.exit_code, 0) << read.output;
  const auto before = numbers_after(written.output, "BEFORE");
  const auto after = numbers_after(read.output, "AFTER");
  ASSERT_EQ(before.size(), 2u) << written.output;
  ASSERT_EQ(after.size(), 2u) << read.output;
  EXPECT_NEAR(before[0], kn * 1e-3, 1e-6);
  EXPECT_NEAR(after[0], factor * kn * 1e-3, 1e-5 * factor);
  ASSERT_GT(std::abs(before[1]), 1e-3) << "no tangential force was built up: the test would be vacuous";
  EXPECT_NEAR(after[1] / before[1], 1.0, 1e-12) << read.output;
  EXPECT_EQ(read.output.find("Unused restart file"), std::string::npos) << read.output;
  EXPECT_NE(read.output.find("All restart file peratom fix info was re-assigned"), std::string::npos)
      << read.output;
  if (extra_pair == 1) {
    EXPECT_NE(read.output.find("the restart's shear history NEIGH_HISTORY_HH1 is assigned"), std::string::npos)
        << read.output;
  }
}

INSTANTIATE_TEST_SUITE_P(RanksPairInstanceStiffness, RestartHistory,
                         ::testing::Combine(::testing::Values(1, 2), ::testing::Values(0, 1),
                                            ::testing::Values(1, 10)));
