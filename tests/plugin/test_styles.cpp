// The styles on a hand-built configuration with known contacts, forces and
// approach velocities (tests/plugin/decks/static.lmp), on 1 and 2 MPI ranks,
// newton on and off, and their argument errors.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "lmp_runner.hpp"

using bagnold::test::numbers_after;
using bagnold::test::run_lmp;

namespace {

const std::string kStatic = std::string(BAGNOLD_DECKS) + "/static.lmp";
const std::string kErrors = std::string(BAGNOLD_DECKS) + "/errors.lmp";

struct StaticResult {
  std::vector<double> result, press, slab2, young;
  std::string output;
};

StaticResult run_static(int ranks, const std::string& newton, int moving, const std::string& ylo = "-1",
                        const std::string& yhi = "10", const std::string& group = "all",
                        const std::vector<std::pair<std::string, std::string>>& more = {}) {
  std::vector<std::pair<std::string, std::string>> vars{
      {"newton", newton}, {"moving", std::to_string(moving)}, {"ylo", ylo}, {"yhi", yhi}, {"group", group}};
  vars.insert(vars.end(), more.begin(), more.end());
  const auto run = run_lmp(kStatic, vars, ranks);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  return {numbers_after(run.output, "RESULT"), numbers_after(run.output, "PRESS"),
          numbers_after(run.output, "SLAB2"), numbers_after(run.output, "YOUNG"), run.output};
}

}  // namespace

// Contacts (overlaps): 1-2 0.1, 1-3 0.05, 4-5 0.02, 5-6 0.04, 7-8 0.05 (across
// the periodic x boundary), 9 alone. At rest the forces are k_n * overlap.
TEST(StaticConfiguration, CoordinationAndForceRatioByHand) {
  const auto r = run_static(1, "on", 0);
  ASSERT_EQ(r.result.size(), 9u) << r.output;
  EXPECT_NEAR(r.result[0], 10.0 / 9.0, 1e-12);  // mean Z
  EXPECT_EQ(r.result[1], 9.0);                  // particles
  EXPECT_NEAR(r.result[2], 1.0 / 9.0, 1e-12);   // P(0)
  EXPECT_NEAR(r.result[3], 6.0 / 9.0, 1e-12);   // P(1)
  EXPECT_NEAR(r.result[4], 2.0 / 9.0, 1e-12);   // P(2)
  // particles 1 and 5: forces in ratio 1:2 -> 0.5; all others have < 2 contacts
  EXPECT_NEAR(r.result[5], 1.0 / 9.0, 1e-9);
  EXPECT_NEAR(r.result[6], 0.5, 1e-9);
  EXPECT_EQ(r.result[8], 2.0);
}

TEST(StaticConfiguration, HeightRangeSelectsParticles) {
  // y in [2, 6): particles 5 (Z 2), 6 (1), 7 (1), 8 (1), 9 (0).
  const auto r = run_static(1, "on", 0, "2", "6");
  ASSERT_EQ(r.result.size(), 9u) << r.output;
  EXPECT_NEAR(r.result[0], 1.0, 1e-12);
  EXPECT_EQ(r.result[1], 5.0);
  EXPECT_NEAR(r.result[5], 0.5 / 5.0, 1e-9);
}

TEST(StaticConfiguration, BaseParticlesArePartnersButNotMeasured) {
  // group flow leaves out particles 2 and 3, as the chute decks leave out the
  // frozen base (docs/styles/compute_bagnold_coord.md): particle 1 keeps its two
  // contacts with them, but they are neither counted nor averaged. Flow
  // particles 1, 4-9 have Z = 2, 1, 2, 1, 1, 1, 0; 1 and 5 have force ratio 0.5.
  // Slab 2 (1 <= y < 2) holds particles 1 and 4 of the group.
  const double pi = 3.14159265358979323846;
  for (int ranks : {1, 2})
    for (const char* newton : {"on", "off"}) {
      const auto r = run_static(ranks, newton, 0, "-1", "10", "flow");
      ASSERT_EQ(r.result.size(), 9u) << r.output;
      EXPECT_NEAR(r.result[0], 8.0 / 7.0, 1e-12) << ranks << " ranks newton " << newton;
      EXPECT_EQ(r.result[1], 7.0);
      EXPECT_NEAR(r.result[2], 1.0 / 7.0, 1e-12);  // P(0): particle 9
      EXPECT_NEAR(r.result[3], 4.0 / 7.0, 1e-12);  // P(1): 4, 6, 7, 8
      EXPECT_NEAR(r.result[4], 2.0 / 7.0, 1e-12);  // P(2): 1, 5
      EXPECT_NEAR(r.result[5], 1.0 / 7.0, 1e-9);
      EXPECT_NEAR(r.result[6], 0.5, 1e-9);
      EXPECT_EQ(r.result[8], 2.0);
      ASSERT_EQ(r.slab2.size(), 4u) << r.output;
      EXPECT_NEAR(r.slab2[0], 2 * pi / 6 / 36.0, 1e-12);
    }
}

TEST(StaticConfiguration, SlabContactStressByHand) {
  // Slab 2 (1 <= y < 2) contains particles 1-4 (phi = 4 (pi/6) / 36); its
  // contact P_yy gets half of the 4-5 virial (branch 0.98 * force 0.02 k_n),
  // slab 3 the other half plus half of 5-6 (0.96 * 0.04 k_n).
  const auto r = run_static(1, "on", 0);
  ASSERT_EQ(r.slab2.size(), 4u) << r.output;
  const double pi = 3.14159265358979323846, kn = 2e5, vol = 36.0;
  EXPECT_NEAR(r.slab2[0], 4 * pi / 6 / vol, 1e-12);
  EXPECT_NEAR(r.slab2[2], 0.5 * 0.98 * 0.02 * kn / vol, 1e-9);
  EXPECT_NEAR(r.slab2[3], (0.5 * 0.98 * 0.02 + 0.5 * 0.96 * 0.04) * kn / vol, 1e-9);
}

TEST(StaticConfiguration, SlabSumEqualsGlobalPressureTensor) {
  // With velocities (zero mean per slab, so peculiar = LAMMPS' full velocities)
  // the forces include damping and tangential history; the slab average of
  // P_kin + P_con must equal compute pressure's tensor.
  for (int moving : {0, 1}) {
    const auto r = run_static(1, "on", moving);
    ASSERT_EQ(r.press.size(), 12u) << r.output;
    for (int k = 0; k < 6; ++k)
      EXPECT_NEAR(r.press[6 + k], r.press[k], 1e-9 * (1 + std::fabs(r.press[k])))
          << "moving " << moving << " component " << k;
  }
}

TEST(StaticConfiguration, SameOnOneAndTwoRanksNewtonOnAndOff) {
  const auto ref = run_static(1, "on", 1);
  ASSERT_EQ(ref.result.size(), 9u) << ref.output;
  for (int ranks : {1, 2})
    for (const char* newton : {"on", "off"}) {
      const auto r = run_static(ranks, newton, 1);
      ASSERT_EQ(r.result.size(), ref.result.size()) << r.output;
      for (std::size_t k = 0; k < ref.result.size(); ++k)
        EXPECT_NEAR(r.result[k], ref.result[k], 1e-12 * (1 + std::fabs(ref.result[k])))
            << ranks << " ranks newton " << newton << " RESULT " << k;
      ASSERT_EQ(r.press.size(), ref.press.size());
      for (std::size_t k = 0; k < ref.press.size(); ++k)
        EXPECT_NEAR(r.press[k], ref.press[k], 1e-10 * (1 + std::fabs(ref.press[k])))
            << ranks << " ranks newton " << newton << " PRESS " << k;
    }
}

// moving 2: contact 1-2 (overlap 0.1) closes at 2 (age 0.05), 7-8 (0.05,
// across the periodic x boundary, so on two ranks across the ranks too) at 2
// (age 0.025); 1-3 and 4-5 separate, 5-6 is at rest. YOUNG: the default
// window t_c/10 = 5e-4 (from bagnold_tc) sees no young contact; window 0.06
// sees both, 0.03 only 7-8. Young contacts per particle and the rate
// (= that / window) must come out exactly, on any ranks and newton setting.
TEST(StaticConfiguration, YoungContactsByHandOnOneAndTwoRanks) {
  struct Case {
    std::string group, window;
    double young_per_particle;
  };
  for (const Case& c : {Case{"all", "0.06", 4.0 / 9.0}, Case{"all", "0.03", 2.0 / 9.0},
                        Case{"flow", "0.06", 3.0 / 7.0}, Case{"flow", "0.03", 2.0 / 7.0}})
    for (int ranks : {1, 2})
      for (const char* newton : {"on", "off"}) {
        const auto r = run_static(ranks, newton, 2, "-1", "10", c.group, {{"window", c.window}});
        ASSERT_EQ(r.young.size(), 4u) << r.output;
        const std::string where = c.group + " window " + c.window + ", " + std::to_string(ranks) + " ranks newton " + newton;
        EXPECT_EQ(r.young[0], 0.0) << where;
        EXPECT_EQ(r.young[1], 0.0) << where;
        EXPECT_NEAR(r.young[2], c.young_per_particle, 1e-14) << where;
        EXPECT_NEAR(r.young[3], c.young_per_particle / std::stod(c.window), 1e-12) << where;
      }
}

TEST(StaticConfiguration, WithoutContactDurationTheRateIsNotMeasured) {
  // No bagnold_tc and no window keyword: NaN, never a number (and a warning);
  // the compute with a window still measures.
  const auto r = run_static(1, "on", 2, "-1", "10", "all", {{"tc", "delete"}});
  ASSERT_EQ(r.young.size(), 4u) << r.output;
  EXPECT_TRUE(std::isnan(r.young[0]));
  EXPECT_TRUE(std::isnan(r.young[1]));
  EXPECT_NEAR(r.young[2], 4.0 / 9.0, 1e-14);
  EXPECT_NE(r.output.find("the collision rate is not measured"), std::string::npos) << r.output;
}

namespace {
struct ErrorCase {
  std::string cmd;
  std::string expected;
  std::string silbert = "yes";
  std::string pair = "gran";
};
void PrintTo(const ErrorCase& c, std::ostream* os) { *os << c.cmd; }
class StyleErrors : public ::testing::TestWithParam<ErrorCase> {};
}  // namespace

TEST_P(StyleErrors, ClearMessageAndFailure) {
  const auto& c = GetParam();
  const auto run = run_lmp(kErrors, {{"cmd", c.cmd}, {"silbert", c.silbert}, {"pair", c.pair}});
  EXPECT_NE(run.exit_code, 0) << run.output;
  EXPECT_EQ(run.output.find("DECK COMPLETED"), std::string::npos);
  EXPECT_NE(run.output.find(c.expected), std::string::npos) << "expected '" << c.expected << "' in\n" << run.output;
}

INSTANTIATE_TEST_SUITE_P(
    Arguments, StyleErrors,
    ::testing::Values(
        ErrorCase{"bagnold/silbert en 0.9", "missing required keyword kn", "no"},
        ErrorCase{"bagnold/silbert kn -1 en 0.9", "kn = -1 must be > 0", "no"},
        ErrorCase{"bagnold/silbert kn 2e5", "missing required keyword en", "no"},
        ErrorCase{"bagnold/silbert kn 2e5 en 1.5", "en = 1.5 must be in (0, 1]", "no"},
        ErrorCase{"bagnold/silbert kn 2e5 en 0.9 et 2", "et = 2 must be in [-1, 1]", "no"},
        ErrorCase{"bagnold/silbert kn 2e5 en 0.9 dt_fraction 0.5", "dt_fraction = 0.5 must be >= 1", "no"},
        ErrorCase{"bagnold/silbert kn 2e5 en 0.9 calibrated maybe", "calibrated = maybe must be yes or no", "no"},
        ErrorCase{"bagnold/silbert kn 2e5 en 0.9 xmu 2e4", "xmu = 2e4 must be in (0, 1e4]", "no"},
        ErrorCase{"bagnold/silbert kn 2e5 en 0.9 frobnicate 1", "unknown keyword frobnicate", "no"},
        ErrorCase{"bagnold/silbert kn 2e5 en 0.9 et", "keyword et needs a value", "no"},
        ErrorCase{"compute c all bagnold/coord zmax 0", "zmax = 0 must be in [1, 100]"},
        ErrorCase{"compute c all bagnold/coord ylo 5 yhi 1", "ylo = 5 must be below yhi = 1"},
        ErrorCase{"compute c all bagnold/coord bogus 1", "unknown keyword bogus"},
        ErrorCase{"compute c all bagnold/coord window 0", "window = 0 must be a time > 0"},
        ErrorCase{"compute c all bagnold/coord window -2e-4", "window = -2e-4 must be a time > 0"},
        ErrorCase{"compute c all bagnold/forceratio window 1e-4", "unknown keyword window"},
        ErrorCase{"compute c all bagnold/forceratio yhi", "keyword yhi needs a value"},
        ErrorCase{"compute c all bagnold/forceratio zmax 3", "unknown keyword zmax"},
        ErrorCase{"compute c all bagnold/coord", "requires pair style gran/hooke/history", "no", "soft"},
        ErrorCase{"fix f all bagnold/slab 0 0 4 4", "Nevery = 0 must be >= 1"},
        ErrorCase{"fix f all bagnold/slab 1 4 0 4", "ylo = 4 must be below yhi = 0"},
        ErrorCase{"fix f all bagnold/slab 1 0 4 0", "nslab = 0 is outside 1 <= nslab <= 100000"},
        ErrorCase{"fix f all bagnold/slab 1 0 4", "expected 'fix ID group bagnold/slab Nevery ylo yhi nslab"},
        ErrorCase{"fix f all bagnold/slab 1 0 4 4 block 0", "block = 0 must be >= 1"},
        ErrorCase{"fix f all bagnold/slab 1 0 4 4 bulk 3", "keyword bulk needs two values"},
        ErrorCase{"fix f all bagnold/slab 1 0 4 4 bulk 3 1", "bulk lo = 3 must be below bulk hi = 1"},
        ErrorCase{"fix f all bagnold/slab 1 0 4 4 exclude -1", "exclude = -1 must be a finite distance >= 0"},
        ErrorCase{"fix f all bagnold/slab 1 0 4 4 exclude 0 coord nope", "compute ID nope does not exist"},
        ErrorCase{"fix f all bagnold/slab 1 0 4 4 wibble 2", "unknown keyword wibble"},
        ErrorCase{"fix f all bagnold/slab 1 0 4 4 exclude 0", "requires pair style gran/hooke/history", "no", "soft"},
        ErrorCase{"fix f all bagnold/slab 1 0 12 12 bulk 20 30", "bulk 20 30 contains no slab of the slab grid ylo = 0 .. yhi = 12"},
        ErrorCase{"fix f all bagnold/slab 1 0 12 12 bulk 3.2 3.4", "bulk 3.2 3.4 contains no slab"},
        ErrorCase{"fix f all bagnold/slab 1 0 12 12", "exclude = 10 leaves no slab of the slab grid ylo = 0 .. yhi = 12"},
        ErrorCase{"fix f all bagnold/slab 1 0 inf 12", "yhi = inf must be a finite height"},
        ErrorCase{"fix f all bagnold/slab 1 0 12 12 bulk 0 nan", "bulk 0 nan must be two finite heights"},
        ErrorCase{"fix f all bagnold/slab 1 0 12 100000000", "nslab = 100000000 is outside 1 <= nslab <= 100000"},
        ErrorCase{"fix f all bagnold/slab 1 0 4 4 exclude 0 file /nonexistent/bagnold/slab.json",
                  "file = /nonexistent/bagnold/slab.json cannot be written"},
        ErrorCase{"bagnold/register now", "bagnold/register takes no arguments"},
        // Not-a-number, infinite and mistyped values: each named with its keyword.
        ErrorCase{"bagnold/silbert kn inf en 0.9", "kn = inf must be a finite number", "no"},
        ErrorCase{"bagnold/silbert kn nan en 0.9", "kn = nan must be a finite number", "no"},
        ErrorCase{"bagnold/silbert kn abc en 0.9", "kn = abc is not a number", "no"},
        ErrorCase{"bagnold/silbert kn 2e5 en nan", "en = nan must be a finite number", "no"},
        ErrorCase{"bagnold/silbert kn 2e5 en 0.9 dt_fraction inf", "dt_fraction = inf must be a finite number", "no"},
        ErrorCase{"bagnold/silbert kn 2e5 en 0.9 kt_ratio 2/0", "kt_ratio 2/0 divides by zero", "no"},
        ErrorCase{"bagnold/silbert kn 2e5 en 0.9 kt_ratio -1", "kt_ratio = -1 must be a finite number >= 0", "no"},
        ErrorCase{"bagnold/silbert kn 2e5 en 0.9 mass 0", "mass = 0 must be > 0", "no"},
        ErrorCase{"bagnold/silbert kn 2e5 en 0.9 warn_fraction 0.5", "warn_fraction = 0.5 must be >= 1", "no"},
        ErrorCase{"bagnold/silbert kn 2e5 en 0.9 calibrated yes mass 2", "calibrated yes assumes mass 1", "no"},
        ErrorCase{"compute c all bagnold/coord zmax 2.5", "zmax = 2.5 is not an integer"},
        ErrorCase{"compute c all bagnold/coord window nan", "window = nan must be a time > 0"},
        ErrorCase{"compute c all bagnold/coord window inf", "window = inf must be a time > 0"},
        ErrorCase{"compute c all bagnold/forceratio ylo nan", "ylo = nan must be below yhi"},
        ErrorCase{"fix f all bagnold/slab 1 0 4 4 exclude inf", "exclude = inf must be a finite distance >= 0"},
        ErrorCase{"fix f all bagnold/slab -1 0 4 4", "Nevery = -1 must be >= 1"},
        ErrorCase{"fix f all bagnold/slab 1 0 4 -5", "nslab = -5 is outside 1 <= nslab <= 100000"},
        ErrorCase{"fix f all bagnold/slab 1 0 4 4.5", "nslab = 4.5 is not an integer"},
        ErrorCase{"fix f all bagnold/slab 1 nan 4 4", "ylo = nan must be below yhi = 4"},
        ErrorCase{"fix f all bagnold/slab 1 0 4 4 block 99999999999", "block = 99999999999 is not an integer"},
        ErrorCase{"fix f all bagnold/slab 1 0 4 4 exclude 0 forceratio nope", "compute ID nope does not exist"}));

TEST(SlabFix, BulkEmptiedByTheFreeSurfaceIsAnError) {
  // A grid of 40 d with the default exclude = 10 d over a layer 2 d thick:
  // the bulk [ylo + exclude, surface - exclude] is empty once the surface is
  // measured. The run stops with the values named, never prints NaN.
  const auto run = run_lmp(std::string(BAGNOLD_DECKS) + "/thin_layer.lmp", {});
  EXPECT_NE(run.exit_code, 0) << run.output;
  EXPECT_EQ(run.output.find("DECK COMPLETED"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("the bulk below the free surface is empty: ylo + exclude = 10 is not below "
                            "surface - exclude"),
            std::string::npos)
      << run.output;
  EXPECT_EQ(run.output.find("nan"), std::string::npos) << run.output;
}

TEST(Registration, StylesSurviveClear) {
  // `clear` rebuilds LAMMPS' compute/fix maps; bagnold/register (or
  // bagnold/silbert) makes our computes and fixes known again.
  const std::string deck = std::string(BAGNOLD_DECKS) + "/clear.lmp";
  const auto again = run_lmp(deck, {});
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("CLEAR OK"), std::string::npos) << again.output;
}
