// The loadable plugin (plugin/lammps/plugin_loader.cpp and lammps_plugin.cpp:
// bagnold_plugin.so and the bagnold_plugin_styles.so it opens) in a real
// LAMMPS, in two versions, each built with PLUGIN, GRANULAR and MPI by
// scripts/build-lammps.sh and each with the plugin compiled against its own
// source:
//  - Debian's (the source of the installed liblammps-dev, LAMMPS 29 Sep
//    2021): its results must equal bagnold-lmp's (Debian's liblammps with the
//    styles compiled in) to the last bit, on 1 and 2 ranks: both are the same
//    LAMMPS source compiled with Debian's flags, so any difference is the
//    plugin's;
//  - LAMMPS 4 Feb 2025 (trixie's source): the static deck gives bagnold-lmp's
//    forces and stresses to round-off, and the quick chute its B_yy, B_xy,
//    phi and Z within their combined errors (a chaotic flow whose neighbour
//    lists LAMMPS now orders differently cannot match bitwise), on 1 and 2
//    ranks, which agree with each other in the same way.
// And a plugin of one version in the LAMMPS of the other registers no style
// and says why, naming both versions.
//
// Where a LAMMPS or its plugin is not built the tests skip, naming the command
// that builds it; with BAGNOLD_REQUIRE_PLUGIN_LMP=1 (CI) a missing build fails instead.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "bagnold/analysis/study.hpp"
#include "bagnold/analysis/rulers.hpp"
#include "lmp_runner.hpp"

using bagnold::test::LmpRun;
using bagnold::test::numbers_after;
using bagnold::test::read_text;
using bagnold::test::run_lmp;
using bagnold::test::run_program;

namespace {

const std::string kStatic = std::string(BAGNOLD_DECKS) + "/static.lmp";
const std::string kWithPlugin = std::string(BAGNOLD_DECKS) + "/with_plugin.lmp";
const std::string kMismatch = std::string(BAGNOLD_DECKS) + "/mismatch.lmp";
const std::string kChute = std::string(BAGNOLD_INPUTS) + "/lammps/chute.lmp";
const std::string kChuteContinue = std::string(BAGNOLD_INPUTS) + "/lammps/chute_continue.lmp";

// A LAMMPS with the PLUGIN package and the bagnold_plugin.so compiled against its source.
struct Host {
  std::string label;     // gtest parameter name
  std::string version;   // LAMMPS_VERSION, "4 Feb 2025"
  int date;              // lammps_version(), 20250204
  std::string build;     // scripts/build-lammps.sh --lammps argument ("": the installed version's source)
  std::string lmp_env;   // environment variable naming its lmp
  std::string lmp_hint;  // the lmp of the tree the plugin was configured against ("" if none)
  std::string plugin;    // bagnold_plugin.so for it ("" if not built)
};

const Host& debian_host() {
  static const Host h{"Debian", BAGNOLD_DEBIAN_LAMMPS_TEXT, BAGNOLD_DEBIAN_LAMMPS_DATE, "", "BAGNOLD_PLUGIN_LMP", "",
                      BAGNOLD_PLUGIN_SO};
  return h;
}
const Host& lammps2025_host() {
  static const Host h{"Lammps20250204", "4 Feb 2025", 20250204, "20250204", "BAGNOLD_PLUGIN_LMP_20250204",
                      BAGNOLD_PLUGIN_LMP_20250204_HINT, BAGNOLD_PLUGIN_SO_20250204};
  return h;
}
std::string host_name(const ::testing::TestParamInfo<Host>& info) { return info.param.label; }

// $<lmp_env>, else the lmp of the configured tree, else what
// scripts/build-lammps.sh [--lammps V] --print names; empty if none.
std::string lmp_of(const Host& host) {
  if (const char* env = std::getenv(host.lmp_env.c_str()); env != nullptr && *env != '\0') return env;
  if (!host.lmp_hint.empty() && std::filesystem::is_regular_file(host.lmp_hint)) return host.lmp_hint;
  const std::string cmd = std::string("bash '") + BAGNOLD_BUILD_LAMMPS_SCRIPT + "'" +
                          (host.build.empty() ? "" : " --lammps " + host.build) + " --print 2>/dev/null";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  if (!pipe) return {};
  std::string out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, pipe.get()) != nullptr) out += buf;
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return std::filesystem::is_regular_file(out) ? out : std::string();
}

// Why `host` cannot be tested here ("" if it can).
std::string missing(const Host& host, const std::string& lmp) {
  const std::string build = "scripts/build-lammps.sh" + (host.build.empty() ? "" : " --lammps " + host.build);
  if (lmp.empty()) return "no LAMMPS " + host.version + " with the PLUGIN package: " + build + " builds one";
  if (host.plugin.empty())
    return "no bagnold_plugin.so for LAMMPS " + host.version + ": configure bagnold again after " + build +
           " (BAGNOLD_PLUGIN_LAMMPS=auto finds that build)";
  return "";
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

// Declares `lmp`, the LAMMPS of `host`, or skips (fails under BAGNOLD_REQUIRE_PLUGIN_LMP=1).
#define REQUIRE_HOST(host, lmp)                                                        \
  const std::string lmp = lmp_of(host);                                                \
  if (const std::string why = missing(host, lmp); !why.empty()) {                      \
    if (required()) FAIL() << "BAGNOLD_REQUIRE_PLUGIN_LMP=1 but " << why;              \
    GTEST_SKIP() << why;                                                               \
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

// What the chute comparisons across versions and ranks read from a summary:
// the bulk values with their block-average errors.
struct Bulk {
  std::string what;
  double byy, byy_err, bxy, bxy_err, phi, phi_err, z, z_err;
  int blocks;
};

Bulk bulk_of(const std::string& what, const std::string& json_text) {
  const auto j = nlohmann::json::parse(json_text);
  auto v = [&](const char* key, const char* field) { return j.at(key).at(field).get<double>(); };
  return {what,        v("Byy", "mean"), v("Byy", "err"), v("Bxy", "mean"), v("Bxy", "err"), v("phi", "mean"),
          v("phi", "err"), v("Z", "mean"), v("Z", "err"),   j.at("blocks").get<int>()};
}

// Every pair of summaries agrees in B_yy, B_xy, phi and Z within z combined
// errors, z the 95 % family-wise band over the 4 quantities of every pair
// (analysis' familywise_z, as the study's engine cross-check judges two
// engines): a correct plugin fails one such comparison 5 % of the time.
// Returns the table of differences in combined errors, for the test's output.
std::string expect_within_combined_errors(const std::vector<std::pair<Bulk, Bulk>>& pairs) {
  const double z = bagnold::analysis::familywise_z(4 * static_cast<int>(pairs.size()));
  std::ostringstream table;
  table << "band " << z << " combined errors (95 % family-wise over " << 4 * pairs.size() << ")\n";
  for (const auto& [a, b] : pairs) {
    const struct {
      const char* name;
      double x, ex, y, ey;
    } rows[] = {{"B_yy", a.byy, a.byy_err, b.byy, b.byy_err},
                {"B_xy", a.bxy, a.bxy_err, b.bxy, b.bxy_err},
                {"phi", a.phi, a.phi_err, b.phi, b.phi_err},
                {"Z", a.z, a.z_err, b.z, b.z_err}};
    for (const auto& r : rows) {
      // Not vacuous: both measured, with an error estimate from >= 4 blocks.
      EXPECT_GE(a.blocks, 4) << a.what;
      EXPECT_GE(b.blocks, 4) << b.what;
      EXPECT_TRUE(std::isfinite(r.x) && std::isfinite(r.y)) << r.name;
      EXPECT_GT(r.ex, 0.0) << r.name << " " << a.what;
      EXPECT_GT(r.ey, 0.0) << r.name << " " << b.what;
      const double combined = std::hypot(r.ex, r.ey);
      const double sigmas = std::abs(r.x - r.y) / combined;
      table << "  " << a.what << " vs " << b.what << ": " << r.name << " " << r.x << " +- " << r.ex << " vs " << r.y
            << " +- " << r.ey << ": " << sigmas << " combined errors\n";
      EXPECT_LE(sigmas, z) << r.name << ": " << a.what << " " << r.x << " +- " << r.ex << ", " << b.what << " "
                           << r.y << " +- " << r.ey;
    }
  }
  return table.str();
}

// Numbers of the line starting with `tag` equal to round-off: both runs
// evaluate the same contact force expressions on the same configuration, but
// another LAMMPS version may visit the pairs of its neighbour lists in
// another order, so a sum of contact terms can differ in its last bits. The
// tolerance, in units of the line's largest magnitude: 64 ulp for that
// arithmetic (a value sums the terms of at most the deck's 5 contacts, each a
// product of a few factors: a few ulp each, 64 with room), plus 1e-14 for
// the print (15 significant digits round each value by up to 5e-15 of
// itself). Above that a difference is physics, not round-off.
void expect_equal_to_round_off(const std::string& tag, const std::string& got, const std::string& want) {
  const auto a = numbers_after(got, tag);
  const auto b = numbers_after(want, tag);
  ASSERT_FALSE(b.empty()) << tag << "\n" << want;
  ASSERT_EQ(a.size(), b.size()) << tag << "\n" << got;
  double scale = 0.0;
  for (double x : b) scale = std::max(scale, std::abs(x));
  const double tolerance = 64 * std::numeric_limits<double>::epsilon() * scale + 1e-14 * scale;
  for (std::size_t k = 0; k < a.size(); ++k)
    EXPECT_NEAR(a[k], b[k], tolerance) << tag << " value " << k << " (scale " << scale << ")";
}

// The lengths (tau) of a chute compared across versions and ranks, after the
// set-up of quick_chute_vars(): bitwise equality is not expected there, so
// the comparison is statistical and needs blocks long and many enough for
// their spread to estimate the error.
struct ChuteLengths {
  std::string label;
  std::string t_equil, t_sample, block_tau;
};
// Short: 10 blocks of 1 tau after 2 tau of flow (the fix reports "steady"), a
// minute for the four runs. QuickPreset: the quick preset's own lengths
// (inputs/README.md: 80 + 60 tau, blocks of 4 tau), minutes (label slow).
const ChuteLengths kShortChute{"Short", "2", "10", "1"};
const ChuteLengths kQuickPresetChute{"QuickPreset", "80", "60", "4"};

std::vector<std::pair<std::string, std::string>> chute_vars(const ChuteLengths& lengths) {
  auto vars = quick_chute_vars();
  for (auto& [name, value] : vars) {
    if (name == "t_equil") value = lengths.t_equil;
    if (name == "t_sample") value = lengths.t_sample;
    if (name == "block_tau") value = lengths.block_tau;
  }
  return vars;
}

void PrintTo(const Host& host, std::ostream* os) { *os << host.label; }
void PrintTo(const ChuteLengths& lengths, std::ostream* os) { *os << lengths.label; }

}  // namespace

// The shipped chute deck as a user runs it in their own LAMMPS: its `plugin`
// variable names the .so, which it loads before any bagnold/ style is used.
class PluginChute : public ::testing::TestWithParam<int> {};

TEST_P(PluginChute, SummaryEqualsBagnoldLmpBitForBit) {
  REQUIRE_HOST(debian_host(), lmp);
  const int ranks = GetParam();
  auto vars = quick_chute_vars();
  const auto builtin = run_lmp(kChute, vars, ranks);
  vars.emplace_back("plugin", debian_host().plugin);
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
  plugin_vars.emplace_back("plugin", debian_host().plugin);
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

// The same deck in LAMMPS 4 Feb 2025 with the plugin compiled against it:
// `plugin load` registers the six styles, the deck runs with them, and its
// bulk B_yy, B_xy, phi and Z agree with bagnold-lmp's (Debian's LAMMPS, the
// same deck and seed) on 1 and on 2 ranks, and the 1- and 2-rank runs in 2025
// agree with each other, all within their combined errors. Whether a
// summary is also identical to bagnold-lmp's, byte for byte, is printed.
class PluginChuteAcrossVersions : public ::testing::TestWithParam<ChuteLengths> {};

TEST_P(PluginChuteAcrossVersions, Lammps2025AgreesWithBagnoldLmpWithinErrorsOn1And2Ranks) {
  const Host& host = lammps2025_host();
  REQUIRE_HOST(host, lmp);
  std::vector<Bulk> debian, current;
  for (int ranks : {1, 2}) {
    auto vars = chute_vars(GetParam());
    const auto builtin = run_lmp(kChute, vars, ranks);
    vars.emplace_back("plugin", host.plugin);
    const auto plugin = run_program(lmp_program(lmp), kChute, vars, ranks);
    ASSERT_EQ(builtin.exit_code, 0) << builtin.output;
    ASSERT_EQ(plugin.exit_code, 0) << plugin.output;
    for (const auto& style :
         {"Loading plugin: bagnold/silbert: Silbert contact for gran/hooke/history by bagnold project",
          "Loading plugin: bagnold/register: re-register bagnold/ styles after clear by bagnold project",
          "Loading plugin: compute bagnold/coord: coordination number and P(Z) by bagnold project",
          "Loading plugin: compute bagnold/forceratio: |F|_2nd / |F|_max by bagnold project",
          "Loading plugin: fix bagnold/slab: Bagnold-stress slab profiles by bagnold project",
          "Loading plugin: fix bagnold/shear: stress of homogeneous Lees-Edwards shear by bagnold project"})
      EXPECT_NE(plugin.output.find(style), std::string::npos) << style << "\n" << plugin.output;
    EXPECT_NE(plugin.output.find("LAMMPS (" + host.version), std::string::npos) << plugin.output.substr(0, 300);
    const auto a = read_text(builtin.dir + "/chute.json");
    const auto b = read_text(plugin.dir + "/chute.json");
    ASSERT_GT(a.size(), 1000u) << builtin.output;
    ASSERT_GT(b.size(), 1000u) << plugin.output;
    debian.push_back(bulk_of("bagnold-lmp " + std::string(BAGNOLD_DEBIAN_LAMMPS_TEXT) + " on " +
                                 std::to_string(ranks) + " ranks",
                             a));
    current.push_back(bulk_of("plugin in " + host.version + " on " + std::to_string(ranks) + " ranks", b));
    std::printf("%d ranks: the summaries of bagnold-lmp and of the plugin in %s are %s\n", ranks,
                host.version.c_str(), a == b ? "identical, byte for byte" : "not identical");
  }
  const auto table = expect_within_combined_errors(
      {{debian[0], current[0]}, {debian[1], current[1]}, {current[0], current[1]}});
  std::printf("%s", table.c_str());
}

std::string lengths_name(const ::testing::TestParamInfo<ChuteLengths>& info) { return info.param.label; }
INSTANTIATE_TEST_SUITE_P(Lengths, PluginChuteAcrossVersions, ::testing::Values(kShortChute, kQuickPresetChute),
                         lengths_name);

// The hand-built configuration of test_styles.cpp (decks/static.lmp, with
// velocities so damping and tangential forces enter): every style contributes
// to its output, printed with 15 significant digits. decks/with_plugin.lmp
// loads the .so, lists it, unloads every style, lists again, loads it anew and
// then runs the deck: what runs is the second load. In Debian's LAMMPS the
// output equals bagnold-lmp's to the digit; in LAMMPS 2025 to round-off.
class PluginStatic : public ::testing::TestWithParam<std::tuple<Host, int, std::string>> {};

TEST_P(PluginStatic, ReloadedPluginGivesTheBuiltInResults) {
  const auto& [host, ranks, newton] = GetParam();
  REQUIRE_HOST(host, lmp);
  std::vector<std::pair<std::string, std::string>> vars = {{"newton", newton}, {"moving", "1"}};
  const auto builtin = run_lmp(kStatic, vars, ranks);
  vars.emplace_back("plugin", host.plugin);
  vars.emplace_back("deck", kStatic);
  const auto plugin = run_program(lmp_program(lmp), kWithPlugin, vars, ranks);
  ASSERT_EQ(builtin.exit_code, 0) << builtin.output;
  ASSERT_EQ(plugin.exit_code, 0) << plugin.output;
  // plugin list names the six styles; after the unloads it names none.
  const auto& out = plugin.output;
  for (const auto& style : {"command style plugin bagnold/silbert", "command style plugin bagnold/register",
                            "compute style plugin bagnold/coord", "compute style plugin bagnold/forceratio",
                            "fix style plugin bagnold/slab", "fix style plugin bagnold/shear"})
    EXPECT_NE(out.find(style), std::string::npos) << style << "\n" << out;
  const auto first = out.find("LIST loaded");
  const auto empty = out.find("LIST unloaded");
  const auto again = out.find("LIST reloaded");
  ASSERT_TRUE(first != std::string::npos && empty != std::string::npos && again != std::string::npos) << out;
  EXPECT_NE(out.substr(first, empty - first).find("6: "), std::string::npos) << out;
  EXPECT_EQ(out.substr(empty, again - empty).find("1: "), std::string::npos) << "styles left after unload\n" << out;
  EXPECT_NE(out.substr(again).find("fix style plugin bagnold/slab"), std::string::npos) << out;
  // The known values of test_styles.cpp (mean Z = 10/9, 9 particles), then equality.
  const auto result = numbers_after(out, "RESULT");
  ASSERT_EQ(result.size(), 9u) << out;
  EXPECT_NEAR(result[0], 10.0 / 9.0, 1e-12);
  EXPECT_EQ(result[1], 9.0);
  const std::vector<std::string> tags = {"RESULT", "PRESS", "SLAB2"};
  if (host.date == BAGNOLD_DEBIAN_LAMMPS_DATE) {
    EXPECT_EQ(output_lines(out, tags), output_lines(builtin.output, tags));
  } else {
    for (const auto& tag : tags) expect_equal_to_round_off(tag, out, builtin.output);
  }
  const auto setup = [](const std::string& text) {
    const auto at = text.find("bagnold/silbert: k_n");
    return at == std::string::npos ? std::string() : text.substr(at, text.find("\n  target", at) - at);
  };
  ASSERT_FALSE(setup(out).empty()) << out;
  EXPECT_EQ(setup(out), setup(builtin.output));
}

std::string static_name(const ::testing::TestParamInfo<std::tuple<Host, int, std::string>>& info) {
  return std::get<0>(info.param).label + "_" + std::to_string(std::get<1>(info.param)) + "ranks_newton_" +
         std::get<2>(info.param);
}
INSTANTIATE_TEST_SUITE_P(RanksAndNewton, PluginStatic,
                         ::testing::Combine(::testing::Values(debian_host(), lammps2025_host()), ::testing::Values(1, 2),
                                            ::testing::Values("on", "off")),
                         static_name);

class PluginLmp : public ::testing::TestWithParam<Host> {};

// bagnold/silbert's reach into LAMMPS' internals (the granular pair's k_t and
// instance, the history fix, the restart's per-atom data: dynamic_cast and
// pointers to members across the .so boundary): the restart case of
// test_restart.cpp with mismatched pair instances and a 10x stiffer k_n
// right after read_restart, written and read by the plugin in a real LAMMPS.
TEST_P(PluginLmp, ShearHistoryAcrossRestart) {
  const Host& host = GetParam();
  REQUIRE_HOST(host, lmp);
  const std::string deck = std::string(BAGNOLD_DECKS) + "/restart.lmp";
  for (int ranks : {1, 2}) {
    const auto written = run_program(lmp_program(lmp), kWithPlugin,
                                     {{"plugin", host.plugin}, {"deck", deck}, {"phase", "write"},
                                      {"extra_pair", "1"}},
                                     ranks);
    ASSERT_EQ(written.exit_code, 0) << written.output;
    const auto read = run_program(lmp_program(lmp), kWithPlugin,
                                  {{"plugin", host.plugin},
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
TEST_P(PluginLmp, WithoutThePluginTheStylesAreUnknown) {
  REQUIRE_HOST(GetParam(), lmp);
  const auto run = run_program(lmp_program(lmp), kStatic, {});
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.output.find("Unknown command: bagnold/silbert"), std::string::npos) << run.output;
}

// A .so that is not a plugin (here: a text file) is reported by LAMMPS and the
// deck then stops at the first bagnold/ style, not in a crash.
TEST_P(PluginLmp, ABadPluginPathIsReported) {
  REQUIRE_HOST(GetParam(), lmp);
  const auto run = run_program(lmp_program(lmp), kWithPlugin, {{"plugin", kStatic}, {"deck", kStatic}});
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.output.find("Open of file " + kStatic + " failed"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("Unknown command: bagnold/silbert"), std::string::npos) << run.output;
}

INSTANTIATE_TEST_SUITE_P(Versions, PluginLmp, ::testing::Values(debian_host(), lammps2025_host()), host_name);

// The plugin of one version in the LAMMPS of the other: `plugin load` ends in
// bagnold_plugin.so's message naming both versions, registers no style (the
// plugin list is empty and the next bagnold/ command is unknown, so LAMMPS
// stops with its error, exit code 1), on 1 and 2 ranks, the message once.
class PluginMismatch : public ::testing::TestWithParam<std::tuple<Host, Host>> {};

TEST_P(PluginMismatch, IsRefusedNamingBothVersions) {
  const auto& [built_for, loaded_into] = GetParam();
  REQUIRE_HOST(built_for, built_for_lmp);
  REQUIRE_HOST(loaded_into, lmp);
  const std::string message = "bagnold_plugin.so: compiled against LAMMPS " + built_for.version + " (" +
                              std::to_string(built_for.date) + ") but loaded into LAMMPS " + loaded_into.version +
                              " (" + std::to_string(loaded_into.date) + "); no bagnold/ style is registered.";
  for (int ranks : {1, 2}) {
    const auto run = run_program(lmp_program(lmp), kMismatch, {{"plugin", built_for.plugin}}, ranks);
    const auto& out = run.output;
    EXPECT_EQ(run.exit_code, 1) << ranks << " ranks\n" << out;
    const auto at = out.find(message);
    ASSERT_NE(at, std::string::npos) << message << "\n" << out;
    EXPECT_EQ(out.find(message, at + 1), std::string::npos) << "printed more than once\n" << out;
    const auto begin = out.find("LIST begin");
    const auto end = out.find("LIST end");
    ASSERT_TRUE(begin != std::string::npos && end != std::string::npos) << out;
    // A listed style reads "<kind> style plugin bagnold/<name>"; the refusal
    // itself may land inside the list when the ranks' output interleaves.
    EXPECT_EQ(out.substr(begin, end - begin).find("style plugin bagnold/"), std::string::npos) << out;
    EXPECT_NE(out.find("Unknown command: bagnold/register"), std::string::npos) << out;
    EXPECT_EQ(out.find("DECK COMPLETED"), std::string::npos) << out;
  }
}

std::string mismatch_name(const ::testing::TestParamInfo<std::tuple<Host, Host>>& info) {
  return "PluginOf" + std::get<0>(info.param).label + "_In" + std::get<1>(info.param).label;
}
INSTANTIATE_TEST_SUITE_P(Versions, PluginMismatch,
                         ::testing::Values(std::make_tuple(debian_host(), lammps2025_host()),
                                           std::make_tuple(lammps2025_host(), debian_host())),
                         mismatch_name);
