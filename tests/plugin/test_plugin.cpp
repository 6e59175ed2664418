// The loadable plugin (plugin/lammps/lammps_plugin.cpp, bagnold_plugin.so) in a
// real LAMMPS: Debian's source of the installed version built with PLUGIN,
// GRANULAR and MPI by scripts/build-lammps.sh. That `lmp` loads the .so with
// `plugin load` and runs our decks; its results must equal bagnold-lmp's
// (Debian's liblammps with the styles compiled in) to the last bit, on 1 and
// 2 ranks: both are the same LAMMPS source compiled with Debian's flags, so
// any difference is the plugin's.
//
// Where no such LAMMPS is built the tests skip, naming the command that builds
// it; with BAGNOLD_REQUIRE_PLUGIN_LMP=1 (CI) a missing build fails instead.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "lmp_runner.hpp"

using bagnold::test::LmpRun;
using bagnold::test::numbers_after;
using bagnold::test::read_text;
using bagnold::test::run_lmp;
using bagnold::test::run_program;

namespace {

const std::string kStatic = std::string(BAGNOLD_DECKS) + "/static.lmp";
const std::string kWithPlugin = std::string(BAGNOLD_DECKS) + "/with_plugin.lmp";
const std::string kChute = std::string(BAGNOLD_INPUTS) + "/lammps/chute.lmp";
const std::string kChuteContinue = std::string(BAGNOLD_INPUTS) + "/lammps/chute_continue.lmp";

// $BAGNOLD_PLUGIN_LMP, else what scripts/build-lammps.sh --print names; empty if neither.
std::string plugin_lmp() {
  if (const char* env = std::getenv("BAGNOLD_PLUGIN_LMP"); env != nullptr && *env != '\0') return env;
  const std::string cmd = std::string("bash '") + BAGNOLD_BUILD_LAMMPS_SCRIPT + "' --print 2>/dev/null";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  if (!pipe) return {};
  std::string out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, pipe.get()) != nullptr) out += buf;
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return std::filesystem::is_regular_file(out) ? out : std::string();
}

// The command that runs lmp. In an AddressSanitizer build the plugin carries
// ASan, which must be the first library of the (uninstrumented) lmp process,
// and lmp has no frame pointers: its malloc stacks are unwound the slow way,
// so that tests/sanitize/lsan.supp can name the library a leak is in.
std::vector<std::string> lmp_program(const std::string& lmp) {
#ifdef BAGNOLD_ASAN_RUNTIME
  const char* options = std::getenv("ASAN_OPTIONS");
  return {"env", std::string("LD_PRELOAD=") + BAGNOLD_ASAN_RUNTIME,
          std::string("ASAN_OPTIONS=") + (options != nullptr ? std::string(options) + ":" : "") +
              "fast_unwind_on_malloc=0",
          lmp};
#else
  return {lmp};
#endif
}

bool required() {
  const char* env = std::getenv("BAGNOLD_REQUIRE_PLUGIN_LMP");
  return env != nullptr && std::string(env) == "1";
}

#define REQUIRE_PLUGIN_LMP(lmp)                                                                                   \
  const std::string lmp = plugin_lmp();                                                                           \
  if (lmp.empty()) {                                                                                              \
    if (required()) FAIL() << "BAGNOLD_REQUIRE_PLUGIN_LMP=1 but no LAMMPS with PLUGIN: run scripts/build-lammps.sh"; \
    GTEST_SKIP() << "no LAMMPS with the PLUGIN package: scripts/build-lammps.sh builds one (~10 min)";           \
  }

std::vector<std::string> output_lines(const std::string& output, const std::vector<std::string>& tags) {
  std::vector<std::string> lines;
  for (const auto& tag : tags) {
    const auto at = output.rfind("\n" + tag + " ");
    lines.push_back(at == std::string::npos ? std::string() : output.substr(at + 1, output.find('\n', at + 1) - at - 1));
  }
  return lines;
}

// The quick geometry (inputs/README.md) with lengths short enough for a test
// (set-up, 1 tau of flow, 5 blocks of 0.5 tau measured): equality, not
// physics, is the point, and it is tested on every number the fix writes.
std::vector<std::pair<std::string, std::string>> quick_chute_vars() {
  return {{"theta", "24"},      {"kn", "2e5"},      {"Lx", "10"},        {"Lz", "5"},
          {"H", "20"},          {"exclude", "5"},   {"t_equil", "1"},    {"t_sample", "2.5"},
          {"block_tau", "0.5"}, {"seed", "52391"},  {"out", "chute.json"}, {"restart_out", "chute.restart"}};
}

}  // namespace

// The shipped chute deck as a user runs it in their own LAMMPS: its `plugin`
// variable names the .so, which it loads before any bagnold/ style is used.
class PluginChute : public ::testing::TestWithParam<int> {};

TEST_P(PluginChute, SummaryEqualsBagnoldLmpBitForBit) {
  REQUIRE_PLUGIN_LMP(lmp);
  const int ranks = GetParam();
  auto vars = quick_chute_vars();
  const auto builtin = run_lmp(kChute, vars, ranks);
  vars.emplace_back("plugin", BAGNOLD_PLUGIN_SO);
  const auto plugin = run_program(lmp_program(lmp), kChute, vars, ranks);
  ASSERT_EQ(builtin.exit_code, 0) << builtin.output;
  ASSERT_EQ(plugin.exit_code, 0) << plugin.output;
  EXPECT_NE(plugin.output.find("Loading plugin: fix bagnold/slab: Bagnold-stress slab profiles by bagnold project"),
            std::string::npos)
      << plugin.output;
  const auto a = read_text(builtin.dir + "/chute.json");
  const auto b = read_text(plugin.dir + "/chute.json");
  // Not vacuous: a summary with its blocks and profile was written.
  ASSERT_GT(a.size(), 1000u) << builtin.output;
  const auto summary = nlohmann::json::parse(a);
  ASSERT_GE(summary.at("blocks").get<int>(), 4) << a.substr(0, 400);
  ASSERT_TRUE(summary.contains("profile")) << a.substr(0, 400);
  EXPECT_TRUE(a == b) << "fix bagnold/slab summaries differ on " << ranks << " ranks:\nbagnold-lmp: " << a.substr(0, 600)
                      << "\nplugin:      " << b.substr(0, 600);
  // The restart the plugin run wrote continues in a ladder stage just as bagnold-lmp's does.
  const std::vector<std::pair<std::string, std::string>> stage = {
      {"theta", "24"},     {"kn", "4e5"},        {"kn_from", "2e5"},     {"ramp_tau", "0.5"},
      {"H", "20"},         {"exclude", "5"},     {"t_equil", "0.5"},     {"t_sample", "2.5"},
      {"block_tau", "0.5"}, {"out", "stage.json"}, {"restart_out", "stage.restart"}};
  auto builtin_vars = stage, plugin_vars = stage;
  builtin_vars.emplace_back("restart_in", builtin.dir + "/chute.restart");
  plugin_vars.emplace_back("restart_in", plugin.dir + "/chute.restart");
  plugin_vars.emplace_back("plugin", BAGNOLD_PLUGIN_SO);
  const auto builtin_stage = run_lmp(kChuteContinue, builtin_vars, ranks);
  const auto plugin_stage = run_program(lmp_program(lmp), kChuteContinue, plugin_vars, ranks);
  ASSERT_EQ(builtin_stage.exit_code, 0) << builtin_stage.output;
  ASSERT_EQ(plugin_stage.exit_code, 0) << plugin_stage.output;
  const auto sa = read_text(builtin_stage.dir + "/stage.json");
  const auto sb = read_text(plugin_stage.dir + "/stage.json");
  ASSERT_GT(sa.size(), 1000u) << builtin_stage.output;
  EXPECT_TRUE(sa == sb) << "ladder-stage summaries differ on " << ranks << " ranks";
}

INSTANTIATE_TEST_SUITE_P(Ranks, PluginChute, ::testing::Values(1, 2));

// The hand-built configuration of test_styles.cpp (decks/static.lmp, with
// velocities so damping and tangential forces enter): every style contributes
// to its output, printed with 15 significant digits. decks/with_plugin.lmp
// loads the .so, lists it, unloads every style, lists again, loads it anew and
// then runs the deck: what runs is the second load.
class PluginStatic : public ::testing::TestWithParam<std::tuple<int, std::string>> {};

TEST_P(PluginStatic, ReloadedPluginGivesTheBuiltInResults) {
  REQUIRE_PLUGIN_LMP(lmp);
  const auto [ranks, newton] = GetParam();
  std::vector<std::pair<std::string, std::string>> vars = {{"newton", newton}, {"moving", "1"}};
  const auto builtin = run_lmp(kStatic, vars, ranks);
  vars.emplace_back("plugin", BAGNOLD_PLUGIN_SO);
  vars.emplace_back("deck", kStatic);
  const auto plugin = run_program(lmp_program(lmp), kWithPlugin, vars, ranks);
  ASSERT_EQ(builtin.exit_code, 0) << builtin.output;
  ASSERT_EQ(plugin.exit_code, 0) << plugin.output;
  // plugin list names the five styles; after the unloads it names none.
  const auto& out = plugin.output;
  for (const auto& style : {"command style plugin bagnold/silbert", "command style plugin bagnold/register",
                            "compute style plugin bagnold/coord", "compute style plugin bagnold/forceratio",
                            "fix style plugin bagnold/slab"})
    EXPECT_NE(out.find(style), std::string::npos) << style << "\n" << out;
  const auto first = out.find("LIST loaded");
  const auto empty = out.find("LIST unloaded");
  const auto again = out.find("LIST reloaded");
  ASSERT_TRUE(first != std::string::npos && empty != std::string::npos && again != std::string::npos) << out;
  EXPECT_NE(out.substr(first, empty - first).find("5: "), std::string::npos) << out;
  EXPECT_EQ(out.substr(empty, again - empty).find("1: "), std::string::npos) << "styles left after unload\n" << out;
  EXPECT_NE(out.substr(again).find("fix style plugin bagnold/slab"), std::string::npos) << out;
  // The known values of test_styles.cpp (mean Z = 10/9, 9 particles), then equality to the digit.
  const auto result = numbers_after(out, "RESULT");
  ASSERT_EQ(result.size(), 9u) << out;
  EXPECT_NEAR(result[0], 10.0 / 9.0, 1e-12);
  EXPECT_EQ(result[1], 9.0);
  const std::vector<std::string> tags = {"RESULT", "PRESS", "SLAB2"};
  EXPECT_EQ(output_lines(out, tags), output_lines(builtin.output, tags));
  const auto setup = [](const std::string& text) {
    const auto at = text.find("bagnold/silbert: k_n");
    return at == std::string::npos ? std::string() : text.substr(at, text.find("\n  target", at) - at);
  };
  ASSERT_FALSE(setup(out).empty()) << out;
  EXPECT_EQ(setup(out), setup(builtin.output));
}

INSTANTIATE_TEST_SUITE_P(RanksAndNewton, PluginStatic,
                         ::testing::Combine(::testing::Values(1, 2), ::testing::Values("on", "off")));

// bagnold/silbert's reach into LAMMPS' internals (the granular pair's k_t and
// instance, the history fix, the restart's per-atom data: dynamic_cast and
// pointers to members across the .so boundary): the restart case of
// test_restart.cpp with mismatched pair instances and a 10x stiffer k_n
// right after read_restart, written and read by the plugin in a real LAMMPS.
TEST(PluginLmp, ShearHistoryAcrossRestart) {
  REQUIRE_PLUGIN_LMP(lmp);
  const std::string deck = std::string(BAGNOLD_DECKS) + "/restart.lmp";
  for (int ranks : {1, 2}) {
    const auto written = run_program(lmp_program(lmp), kWithPlugin,
                                     {{"plugin", BAGNOLD_PLUGIN_SO}, {"deck", deck}, {"phase", "write"},
                                      {"extra_pair", "1"}},
                                     ranks);
    ASSERT_EQ(written.exit_code, 0) << written.output;
    const auto read = run_program(lmp_program(lmp), kWithPlugin,
                                  {{"plugin", BAGNOLD_PLUGIN_SO},
                                   {"deck", deck},
                                   {"phase", "read"},
                                   {"restart", written.dir + "/two.restart"},
                                   {"kn_read", "2e6"}},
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

// That LAMMPS alone knows no bagnold/ style: what the tests above ran came from the .so.
TEST(PluginLmp, WithoutThePluginTheStylesAreUnknown) {
  REQUIRE_PLUGIN_LMP(lmp);
  const auto run = run_program(lmp_program(lmp), kStatic, {});
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.output.find("Unknown command: bagnold/silbert"), std::string::npos) << run.output;
}

// A .so that is not a plugin (here: a text file) is reported by LAMMPS and the
// deck then stops at the first bagnold/ style, not in a crash.
TEST(PluginLmp, ABadPluginPathIsReported) {
  REQUIRE_PLUGIN_LMP(lmp);
  const auto run = run_program(lmp_program(lmp), kWithPlugin, {{"plugin", kStatic}, {"deck", kStatic}});
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.output.find("Open of file " + kStatic + " failed"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("Unknown command: bagnold/silbert"), std::string::npos) << run.output;
}
