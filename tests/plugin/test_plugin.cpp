// The loadable plugin (plugin/lammps/lammps_plugin.cpp, bagnold_plugin.so) against
// the compiled-in styles of bagnold-lmp. Debian's LAMMPS has no PLUGIN
// package, so bagnold-plugin-host (plugin_host.cpp) loads the .so exactly as
// LAMMPS' PLUGIN/plugin.cpp does and registers what lammpsplugin_init()
// hands over. The deck is the hand-built configuration of test_styles.cpp
// (tests/plugin/decks/static.lmp, with velocities so damping and tangential
// forces enter): every style (bagnold/silbert, compute bagnold/coord,
// compute bagnold/forceratio, fix bagnold/slab) contributes to its output,
// printed with 15 significant digits, which must agree to the digit.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include "lmp_runner.hpp"

using bagnold::test::numbers_after;
using bagnold::test::run_lmp;
using bagnold::test::run_program;

namespace {

const std::string kStatic = std::string(BAGNOLD_DECKS) + "/static.lmp";

std::vector<std::string> output_lines(const std::string& output, const std::vector<std::string>& tags) {
  std::vector<std::string> lines;
  for (const auto& tag : tags) {
    const auto at = output.rfind("\n" + tag + " ");
    lines.push_back(at == std::string::npos ? std::string() : output.substr(at + 1, output.find('\n', at + 1) - at - 1));
  }
  return lines;
}

}  // namespace

class PluginVsBuiltIn : public ::testing::TestWithParam<std::tuple<int, std::string>> {};

TEST_P(PluginVsBuiltIn, SameResultsToTheDigit) {
  const auto [ranks, newton] = GetParam();
  const std::vector<std::pair<std::string, std::string>> vars = {{"newton", newton}, {"moving", "1"}};
  const auto builtin = run_lmp(kStatic, vars, ranks);
  const auto plugin = run_program({BAGNOLD_PLUGIN_HOST, "-plugin", BAGNOLD_PLUGIN_SO}, kStatic, vars, ranks);
  ASSERT_EQ(builtin.exit_code, 0) << builtin.output;
  ASSERT_EQ(plugin.exit_code, 0) << plugin.output;
  // Five styles, each handed over through lammpsplugin_init's callback.
  EXPECT_NE(plugin.output.find("plugin host: 5 styles registered"), std::string::npos) << plugin.output;
  EXPECT_NE(plugin.output.find("(compute style bagnold/coord, for LAMMPS 29 Sep 2021)"), std::string::npos)
      << plugin.output;
  // Not vacuous: the outputs carry the known values of test_styles.cpp (mean Z = 10/9, 9 particles).
  const auto result = numbers_after(plugin.output, "RESULT");
  ASSERT_EQ(result.size(), 9u) << plugin.output;
  EXPECT_NEAR(result[0], 10.0 / 9.0, 1e-12);
  EXPECT_EQ(result[1], 9.0);
  ASSERT_EQ(numbers_after(plugin.output, "PRESS").size(), 12u) << plugin.output;
  ASSERT_EQ(numbers_after(plugin.output, "SLAB2").size(), 4u) << plugin.output;
  const std::vector<std::string> tags = {"RESULT", "PRESS", "SLAB2"};
  EXPECT_EQ(output_lines(plugin.output, tags), output_lines(builtin.output, tags));
  // bagnold/silbert's set-up report (k_n, k_t, gamma_n, gamma_t, t_c, dt) is the same too.
  const auto setup = [](const std::string& out) {
    const auto at = out.find("bagnold/silbert: k_n");
    return at == std::string::npos ? std::string() : out.substr(at, out.find("\n  target", at) - at);
  };
  ASSERT_FALSE(setup(plugin.output).empty()) << plugin.output;
  EXPECT_EQ(setup(plugin.output), setup(builtin.output));
}

INSTANTIATE_TEST_SUITE_P(RanksAndNewton, PluginVsBuiltIn,
                         ::testing::Combine(::testing::Values(1, 2), ::testing::Values("on", "off")));

// bagnold/silbert's reach into LAMMPS' internals (the granular pair's k_t and
// instance, the history fix, the restart's per-atom data: dynamic_cast and
// pointers to members across the .so boundary) from the plugin: the restart
// case of test_restart.cpp with mismatched pair instances and a 10x stiffer
// k_n right after read_restart, written and read by the plugin host.
TEST(PluginHost, ShearHistoryAcrossRestart) {
  const std::vector<std::string> host = {BAGNOLD_PLUGIN_HOST, "-plugin", BAGNOLD_PLUGIN_SO};
  const std::string deck = std::string(BAGNOLD_DECKS) + "/restart.lmp";
  for (int ranks : {1, 2}) {
    const auto written = run_program(host, deck, {{"phase", "write"}, {"extra_pair", "1"}}, ranks);
    ASSERT_EQ(written.exit_code, 0) << written.output;
    const auto read =
        run_program(host, deck, {{"phase", "read"}, {"restart", written.dir + "/two.restart"}, {"kn_read", "2e6"}},
                    ranks);
    ASSERT_EQ(read.exit_code, 0) << read.output;
    const auto before = numbers_after(written.output, "BEFORE");
    const auto after = numbers_after(read.output, "AFTER");
    ASSERT_EQ(before.size(), 2u) << written.output;
    ASSERT_EQ(after.size(), 2u) << read.output;
    ASSERT_GT(std::abs(before[1]), 1e-3);
    EXPECT_NEAR(after[1] / before[1], 1.0, 1e-12) << ranks << " ranks\n" << read.output;
    EXPECT_NEAR(after[0], 10 * before[0], 1e-9 * after[0]);
    EXPECT_NE(read.output.find("the restart's shear history NEIGH_HISTORY_HH1 is assigned"), std::string::npos)
        << read.output;
  }
}

// The host alone knows no bagnold/ style: what the test above ran came from the .so.
TEST(PluginHost, WithoutThePluginTheStylesAreUnknown) {
  const auto run = run_program({BAGNOLD_PLUGIN_HOST}, kStatic, {});
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.output.find("Unknown command: bagnold/silbert"), std::string::npos) << run.output;
}
