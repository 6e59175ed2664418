// Campaign bookkeeping that needs no simulation: a chute result from another
// version of its deck is stale (re-run), not finished work.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "bagnold/analysis/result_file.hpp"
#include "bagnold/theory/contact.hpp"
#include "campaign.hpp"
#include "campaign_estimate.hpp"
#include "chute_deck.hpp"

namespace fs = std::filesystem;
namespace a = bagnold::analysis;
namespace apps = bagnold::apps;

namespace {
fs::path temp_dir() {
  const auto d = fs::path(::testing::TempDir()) /
                 ("bagnold_campaign_" + std::to_string(::getpid()) + "_" +
                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::create_directories(d);
  return d;
}
void write_chute(const fs::path& file, const char* fingerprint) {
  a::ResultWriter w(file.string(), "chute");
  w.set_status(bagnold::schema::Status::steady);
  w.parameter("theta", 24.0);
  w.parameter("kn", 2e5);
  if (fingerprint) w.parameter("deck_fingerprint", std::string(fingerprint));
  w.summary("phi", 0.56);
  w.commit();
}
}  // namespace

// FNV-1a 64 reference values (Fowler-Noll-Vo test vectors): "" -> cbf29ce484222325, "a" -> af63dc4c8601ec8c.
TEST(DeckFingerprint, IsFnv1a64OfTheBytes) {
  const auto d = temp_dir();
  std::ofstream(d / "empty").close();
  std::ofstream(d / "a") << "a";
  EXPECT_EQ(apps::deck_fingerprint((d / "empty").string()), "cbf29ce484222325");
  EXPECT_EQ(apps::deck_fingerprint((d / "a").string()), "af63dc4c8601ec8c");
  EXPECT_EQ(apps::deck_fingerprint((d / "missing").string()), "");
  fs::remove_all(d);
}

TEST(Campaign, ChuteResultFromAnotherDeckIsStale) {
  const auto d = temp_dir();
  apps::RunSpec lammps{"chute_24_2e5", "chute", {"chute", "--theta", "24", "--kn", "2e5"}, 1};
  apps::RunSpec liggghts{"lig_24_2e5", "chute", {"chute", "--theta", "24", "--engine", "liggghts"}, 1};
  apps::RunSpec ed{"ed_055", "ed", {"ed", "--phi", "0.55"}, 1};
  const std::string now = apps::deck_fingerprint(apps::default_chute_deck("lammps"));
  const std::string now_lig = apps::deck_fingerprint(apps::default_chute_deck("liggghts"));
  ASSERT_EQ(now.size(), 16u) << apps::default_chute_deck("lammps");
  ASSERT_NE(now, now_lig);

  write_chute(d / "same.h5", now.c_str());
  write_chute(d / "other.h5", "0123456789abcdef");
  write_chute(d / "old.h5", nullptr);  // written before fingerprints existed
  write_chute(d / "lig.h5", now_lig.c_str());
  EXPECT_TRUE(apps::run_is_complete((d / "other.h5").string()));  // complete, but...
  EXPECT_FALSE(apps::chute_deck_changed((d / "same.h5").string(), lammps));
  EXPECT_TRUE(apps::chute_deck_changed((d / "other.h5").string(), lammps));  // ...stale
  EXPECT_TRUE(apps::chute_deck_changed((d / "old.h5").string(), lammps));
  EXPECT_FALSE(apps::chute_deck_changed((d / "lig.h5").string(), liggghts));
  EXPECT_TRUE(apps::chute_deck_changed((d / "lig.h5").string(), lammps));  // LIGGGHTS deck is not the LAMMPS one
  EXPECT_FALSE(apps::chute_deck_changed((d / "other.h5").string(), ed));  // ED runs have no deck
  fs::remove_all(d);
}

namespace {
std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
void write_text(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }
// text with its first `from` replaced by `to` (which must be there).
std::string edit(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}
}  // namespace

// The shipped chute deck, edited where no number can change: a comment, blank
// lines, blanks, the thermo interval and columns, a dump-only variable.
// Edited where numbers change: a fix's number, a variable the flow reads,
// lost atoms no longer ignored.
TEST(DeckPhysicsFingerprint, IgnoresOutputAndCommentsNotPhysics) {
  const std::string deck = read_text(apps::default_chute_deck("lammps"));
  ASSERT_FALSE(deck.empty());
  const std::string physics = apps::deck_physics_text(deck);
  std::string quiet = "# a new comment\n\n" + deck + "\n   \n";
  quiet = edit(quiet, "fix       calm all viscous 2.0", "fix calm  all\tviscous 2.0   # calm");
  quiet = edit(quiet, "variable  thermo_tau  index 5", "variable  thermo_tau  index 7");
  quiet = edit(quiet, "thermo_style custom step time atoms ke c_vflow c_ytopc\n", "thermo_style custom step time ke\n");
  quiet = edit(quiet, "thermo    1000", "thermo    250");
  quiet = edit(quiet, "thermo_modify flush yes", "thermo_modify flush no norm yes");
  quiet = edit(quiet, "id type x y z vx vy vz radius\" \"dump_modify", "id x y z\" \"dump_modify");
  quiet = edit(quiet, "variable  dump_every  index 0 ", "variable  dump_every  index 20 ");
  EXPECT_EQ(apps::deck_physics_text(quiet), physics);
  EXPECT_EQ(physics.find("thermo_tau"), std::string::npos);
  EXPECT_EQ(physics.find("dump"), std::string::npos);  // the dump lines, all inside ifs, and their variables
  EXPECT_EQ(physics.find('#'), std::string::npos);
  EXPECT_NE(physics.find("fix calm all viscous 2.0\n"), std::string::npos);
  for (const auto& [from, to] : {std::pair{"fix       calm all viscous 2.0", "fix       calm all viscous 2.5"},
                                 std::pair{"variable  block_tau   index 4", "variable  block_tau   index 3"},
                                 std::pair{"thermo_modify lost ignore", "thermo_modify lost error"},
                                 std::pair{"neighbor      0.2 bin", "neighbor      0.3 bin"}})
    EXPECT_NE(apps::deck_physics_text(edit(deck, from, to)), physics) << to;
}

// Output lines stay in when they invoke a compute that counts between
// invocations (a thermo line more often changes what it counts), and a loop
// variable that only print reads still sets how often the loop runs.
TEST(DeckPhysicsFingerprint, KeepsWhatCanStillChangeNumbers) {
  const std::string counting = "compute c all bagnold/coord\nthermo_style custom step c_c\nthermo 100\nrun 1000\n";
  EXPECT_NE(apps::deck_physics_text(counting), apps::deck_physics_text(edit(counting, "thermo 100", "thermo 10")));
  // ...also through a variable that a fix reads too (it stays, and the thermo line invoking it counts).
  const std::string through = "compute c all bagnold/coord\nvariable z equal c_c[1]\nfix f all print 10 \"${z}\"\n"
                              "thermo_style custom step v_z\nthermo 100\nrun 1000\n";
  EXPECT_NE(apps::deck_physics_text(through), apps::deck_physics_text(edit(through, "thermo 100", "thermo 10")));
  const std::string stateless = "compute c all reduce ave vx\nthermo_style custom step c_c\nthermo 100\nrun 1000\n";
  EXPECT_EQ(apps::deck_physics_text(stateless), apps::deck_physics_text(edit(stateless, "thermo 100", "thermo 10")));
  const std::string loop = "variable i loop 3\nlabel l\nprint \"stage ${i}\"\nrun 10\nnext i\njump SELF l\n";
  EXPECT_NE(apps::deck_physics_text(loop), apps::deck_physics_text(edit(loop, "loop 3", "loop 4")));
  EXPECT_EQ(apps::deck_physics_text(loop), apps::deck_physics_text(edit(loop, "stage", "at stage")));
  // An if with any command that is not output stays whole.
  const std::string mixed = "variable a index 1\nif \"${a} > 0\" then \"print hi\" \"fix 1 all viscous 2.0\"\nrun 10\n";
  EXPECT_NE(apps::deck_physics_text(mixed), apps::deck_physics_text(edit(mixed, "viscous 2.0", "viscous 2.5")));
  EXPECT_NE(apps::deck_physics_text(mixed), apps::deck_physics_text(edit(mixed, "index 1", "index 0")));
  const std::string printing = "variable a index 1\nif \"${a} > 0\" then \"print hi\" else \"print lo\"\nrun 10\n";
  EXPECT_EQ(apps::deck_physics_text(printing), "run 10\n");
  // A # inside quotes is not a comment; & joins lines.
  EXPECT_EQ(apps::deck_physics_text("if \"${a} > 0\" then \"run 5 # x\"  # y\nfix 1 all &\n  nve\n"),
            "if \"${a} > 0\" then \"run 5 # x\"\nfix 1 all nve\n");
  EXPECT_EQ(apps::deck_physics_fingerprint("/nonexistent/deck"), "");
}

// A campaign's judgement of a result against the deck now: by the physics
// fingerprint where the result records one, by the bytes where it predates it
// (a result of a byte-identical deck stays current; one of other bytes is
// stale, since what it was run with is unknown).
TEST(Campaign, ResultIsStaleOnlyWhenTheDecksPhysicsChanged) {
  const auto d = temp_dir();
  const std::string deck = read_text(apps::default_chute_deck("lammps"));
  write_text(d / "deck.lmp", deck);
  write_text(d / "quiet.lmp", edit("# edited\n" + deck, "thermo    1000", "thermo    10"));
  write_text(d / "physics.lmp", edit(deck, "fix       calm all viscous 2.0", "fix       calm all viscous 2.5"));
  auto result = [&](const char* name, bool physics, bool bytes) {
    a::ResultWriter w((d / name).string(), "chute");
    w.set_status(bagnold::schema::Status::steady);
    if (bytes) w.parameter("deck_fingerprint", apps::deck_fingerprint((d / "deck.lmp").string()));
    if (physics) w.parameter("deck_physics_fingerprint", apps::deck_physics_fingerprint((d / "deck.lmp").string()));
    w.commit();
    return (d / name).string();
  };
  const auto both = result("both.h5", true, true), old = result("old.h5", false, true);
  const auto quiet = (d / "quiet.lmp").string(), physics = (d / "physics.lmp").string(), same = (d / "deck.lmp").string();
  EXPECT_NE(apps::deck_fingerprint(quiet), apps::deck_fingerprint(same));
  EXPECT_FALSE(apps::result_deck_changed(both, same));
  EXPECT_FALSE(apps::result_deck_changed(both, quiet));  // nothing to re-run
  EXPECT_TRUE(apps::result_deck_changed(both, physics));
  EXPECT_FALSE(apps::result_deck_changed(old, same));  // an older result of these very bytes stays current
  EXPECT_TRUE(apps::result_deck_changed(old, quiet));
  EXPECT_TRUE(apps::result_deck_changed(old, physics));
  EXPECT_TRUE(apps::result_deck_changed(result("none.h5", false, false), same));
  fs::remove_all(d);
}

// The cost model behind each emitted job's --time and --ntasks
// (campaign.hpp estimate_run_cost; rates measured in docs/cluster.md).
namespace {
apps::RunSpec ed_run(const char* n, const char* eq, const char* av) {
  return {"ed", "ed", {"ed", "--phi", "0.55", "--n", n, "--equilibrate", eq, "--average", av}, 1, ""};
}
apps::RunSpec chute_run(std::vector<std::string> extra, int np, std::string after = "") {
  std::vector<std::string> args = {"chute", "--theta", "24", "--kn", "2e5", "--en", "0.9", "--et", "0.9"};
  args.insert(args.end(), extra.begin(), extra.end());
  return {"chute", "chute", args, np, std::move(after)};
}
double t_c(double kn) { return bagnold::theory::silbert_contact(kn, 0.9, 0.9).t_c; }
}  // namespace

TEST(CostModel, EdRunIsCollisionsAtTheMeasuredRates) {
  // N = 500, 2e4 + 2e4 per particle: 1e7 collisions equilibrating at 0.63e6/s, 1e7 averaging at 0.35e6/s.
  const auto c = apps::estimate_run_cost(ed_run("500", "20000", "20000"));
  EXPECT_DOUBLE_EQ(c.work, 2e7);
  EXPECT_NEAR(c.seconds, 1e7 / 0.63e6 + 1e7 / 0.35e6, 1e-9);
  EXPECT_EQ(c.ranks, 1);
  EXPECT_EQ(c.time_limit_minutes, 10);  // 3 x 44 s is under the 10 min floor
  // N = 2048 averages at 0.19e6/s: 280.6 s, x 3 = 14.03 min -> 15.
  const auto big = apps::estimate_run_cost(ed_run("2048", "20000", "20000"));
  EXPECT_NEAR(big.seconds, 4.096e7 / 0.63e6 + 4.096e7 / 0.19e6, 1e-9);
  EXPECT_EQ(big.time_limit_minutes, 15);
  EXPECT_EQ(big.ranks, 1);
  // Between the two measured sizes the averaging rate lies between theirs.
  const auto mid = apps::estimate_run_cost(ed_run("1000", "0", "20000"));
  EXPECT_GT(mid.seconds, 2e7 / 0.35e6);
  EXPECT_LT(mid.seconds, 2e7 / 0.19e6);
  // Defaults are the study's lengths (2e4 + 2e4 at N = 500).
  apps::RunSpec bare{"ed", "ed", {"ed", "--phi", "0.55"}, 1, ""};
  EXPECT_DOUBLE_EQ(apps::estimate_run_cost(bare).work, 2e7);
}

TEST(CostModel, ChuteIsStepsTimesParticlesPerRank) {
  // quick geometry, defaults 80 + 60 tau after 5.2 tau of set-up, dt = t_c/50, 1,150 particles, 6.3e6/s.
  const auto one = apps::estimate_run_cost(chute_run({"--preset", "quick"}, 1));
  const double steps = (5.2 + 80 + 60) * 50 / t_c(2e5);
  EXPECT_NEAR(one.work, steps * 1150, 1e-6 * steps * 1150);
  EXPECT_NEAR(one.seconds, steps * 1150 / 6.3e6, 1e-9 * one.seconds);
  EXPECT_EQ(one.ranks, 1);
  // Two ranks: speed-up 2 / (1 + 0.1).
  const auto two = apps::estimate_run_cost(chute_run({"--preset", "quick"}, 2));
  EXPECT_EQ(two.ranks, 2);
  EXPECT_NEAR(two.seconds, one.seconds * 1.1 / 2, 1e-9 * one.seconds);
  EXPECT_DOUBLE_EQ(two.single_rank_seconds, one.seconds);
  // A ladder stage: 2 tau ramp instead of the set-up, 20 tau re-equilibration by default,
  // its own stiffness and step; narrow geometry, 2,296 particles.
  auto stage = chute_run({"--preset", "narrow", "--dt-fraction", "20", "--t-sample", "40"}, 1, "below");
  stage.args[4] = "2e8";
  const double stage_steps = (2 + 20 + 40) * 20 / t_c(2e8);
  EXPECT_NEAR(apps::estimate_run_cost(stage).work, stage_steps * 2296, 1e-6 * stage_steps * 2296);
  // Measured (docs/accuracy.md): the narrow 2e5 first stage, 120 + 40 tau, took 587 s on one rank.
  const auto first = apps::estimate_run_cost(chute_run({"--preset", "narrow", "--t-sample", "40"}, 1));
  EXPECT_NEAR(first.seconds, 587, 0.1 * 587);
  // The paper geometry is bagnold chute's default: 9,300 particles, 120 + 60 tau.
  const auto paper = apps::estimate_run_cost(chute_run({}, 1));
  EXPECT_NEAR(paper.work, (5.2 + 120 + 60) * 50 / t_c(2e5) * 9300, 1e3);
  // LIGGGHTS: 1.5x slower per particle-step.
  const auto lig = apps::estimate_run_cost(chute_run({"--engine", "liggghts"}, 1));
  EXPECT_NEAR(lig.seconds, 1.5 * paper.seconds, 1e-9 * paper.seconds);
}

TEST(CostModel, LongRunsAskForMoreRanksUpToFourTimesNp) {
  // paper geometry at 2e8, t_c/50, 1000 tau measured: ~133 h on one rank.
  auto huge = chute_run({"--preset", "paper", "--t-sample", "1000"}, 1, "below");
  huge.args[4] = "2e8";
  const auto c1 = apps::estimate_run_cost(huge);
  ASSERT_GT(c1.single_rank_seconds, 100 * 3600.0);
  EXPECT_EQ(c1.ranks, 4);  // 1 -> 2 -> 4, still over 24 h, but capped at 4 x --np
  EXPECT_NEAR(c1.seconds, c1.single_rank_seconds * (1 + 0.1 * 3) / 4, 1e-6 * c1.seconds);
  huge.ranks = 4;
  const auto c4 = apps::estimate_run_cost(huge);
  EXPECT_EQ(c4.ranks, 16);  // 4: 43 h, 8: 28 h, 16: 21 h <= 24 h
  EXPECT_LE(c4.seconds, 24 * 3600.0);
  // A run under 24 h keeps the campaign's --np.
  EXPECT_EQ(apps::estimate_run_cost(chute_run({"--preset", "paper"}, 3)).ranks, 3);
}

TEST(CostModel, TimeLimitIsThreeTimesTheEstimateInWholeMinutes) {
  const auto c = apps::estimate_run_cost(chute_run({"--preset", "paper"}, 1));
  EXPECT_EQ(c.time_limit_minutes, static_cast<int>(std::ceil(c.seconds * 3 / 60)));
  EXPECT_GE(c.time_limit_minutes * 60.0, 3 * c.seconds);
  EXPECT_EQ(apps::slurm_time(10), "00:10:00");
  EXPECT_EQ(apps::slurm_time(61), "01:01:00");
  EXPECT_EQ(apps::slurm_time(1439), "23:59:00");
  EXPECT_EQ(apps::slurm_time(1440), "1-00:00:00");
  EXPECT_EQ(apps::slurm_time(3 * 1440 + 61), "3-01:01:00");
}

// [ed] seed: one number keeps the ids of a single-seed sweep (finished runs
// are found again); a list gives one run per seed, its id naming the seed.
TEST(Preset, SeedListGivesOneRunPerSeed) {
  const auto d = temp_dir();
  auto load = [&](const std::string& seed_line) {
    std::ofstream(d / "p.toml") << "name = \"seeds\"\n[ed]\nphi = [0.55]\nn = [500]\n" << seed_line << "\n";
    return apps::load_preset((d / "p.toml").string(), 1);
  };
  const auto one = load("seed = 7");
  ASSERT_EQ(one.runs.size(), 1u);
  EXPECT_EQ(one.runs[0].id, "ed_phi0.550_n500");
  const auto three = load("seed = [1, 2, 3]");
  ASSERT_EQ(three.runs.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(three.runs[k].id, "ed_phi0.550_n500_seed" + std::to_string(k + 1));
    const auto& args = three.runs[k].args;
    const auto at = std::find(args.begin(), args.end(), "--seed");
    ASSERT_NE(at, args.end());
    EXPECT_EQ(*(at + 1), std::to_string(k + 1));
  }
  try {
    load("seed = [1, \"two\"]");
    ADD_FAILURE() << "a seed that is not a number was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("ed.seed"), std::string::npos) << e.what();
  }
  fs::remove_all(d);
}

// The wall-time estimate: list scheduling as the local runner starts runs
// (campaign_estimate.hpp), against makespans worked out by hand.
namespace {
double wall(std::vector<apps::PlannedRun> runs, int jobs) { return apps::simulate_wall_seconds(runs, jobs); }
}  // namespace

TEST(WallEstimate, IndependentRunsAndALadder) {
  // Three independent runs of 1 and a two-stage ladder a -> b of 2 + 2, in the
  // runner's order (the ladder's head first: its chain is 4).
  const std::vector<apps::PlannedRun> runs = {{"a", "", 2}, {"b", "a", 2}, {"i1", "", 1}, {"i2", "", 1}, {"i3", "", 1}};
  // One worker: one after another, the sum 2 + 2 + 1 + 1 + 1.
  EXPECT_DOUBLE_EQ(wall(runs, 1), 7);
  // Two: a on one worker (0-2), i1, i2 on the other (0-1, 1-2), then b and i3
  // start at 2: b ends at 4, the ladder's length, the bound max(chain, ceil(7/2)).
  EXPECT_DOUBLE_EQ(wall(runs, 2), 4);
  // As many workers as runs: b still waits for a, so the ladder's length.
  EXPECT_DOUBLE_EQ(wall(runs, 5), 4);
  // Three workers: still 4 (the ladder), the rest fits beside it.
  EXPECT_DOUBLE_EQ(wall(runs, 3), 4);
}

TEST(WallEstimate, OrderMattersAsInTheRunner) {
  // Shortest first on two workers: i1, i2 (0-1), i3 and a (1-2, 1-3), b (3-5):
  // the runner's greedy start in this order gives 5, not the 4 of longest first.
  const std::vector<apps::PlannedRun> runs = {{"i1", "", 1}, {"i2", "", 1}, {"i3", "", 1}, {"a", "", 2}, {"b", "a", 2}};
  EXPECT_DOUBLE_EQ(wall(runs, 2), 5);
  // A stage whose lower stage is not in the schedule (complete) starts at once.
  EXPECT_DOUBLE_EQ(wall({{"b", "a", 2}, {"i1", "", 1}}, 2), 2);
  EXPECT_DOUBLE_EQ(wall({}, 2), 0);
}

TEST(WallEstimate, CampaignEstimateRanksLaddersFirstAndSumsCpu) {
  // A ladder of two quick-geometry chutes and two ED runs: the CPU time is the
  // sum of the cost model's single-rank estimates; on 2 jobs the wall time is
  // the ladder's length (it is longer than both ED runs together).
  apps::Preset p;
  p.name = "synthetic";
  p.runs = {ed_run("500", "2000", "2000"), ed_run("500", "2000", "2000"), chute_run({"--preset", "quick"}, 1),
            chute_run({"--preset", "quick"}, 1, "chute")};
  p.runs[0].id = "ed1";
  p.runs[1].id = "ed2";
  p.runs[3].id = "stage";
  std::vector<const apps::RunSpec*> all;
  double cpu = 0;
  for (const auto& s : p.runs) {
    all.push_back(&s);
    cpu += apps::estimate_run_cost(s).single_rank_seconds;
  }
  const double ed = apps::estimate_run_cost(p.runs[0]).seconds;
  const double ladder = apps::estimate_run_cost(p.runs[2]).seconds + apps::estimate_run_cost(p.runs[3]).seconds;
  ASSERT_GT(ladder, 2 * ed);
  const auto e2 = apps::estimate_campaign(p, all, 4, 2);
  EXPECT_NEAR(e2.cpu_seconds, cpu, 1e-9 * cpu);
  EXPECT_NEAR(e2.wall_seconds, ladder, 1e-9 * ladder);
  EXPECT_EQ(e2.complete, 0u);
  // One job: everything in turn.
  EXPECT_NEAR(apps::estimate_campaign(p, all, 4, 1).wall_seconds, cpu, 1e-9 * cpu);
  // The first stage complete: the stage starts at once, beside the ED runs.
  const auto rest = apps::estimate_campaign(p, {&p.runs[0], &p.runs[1], &p.runs[3]}, 4, 2);
  EXPECT_EQ(rest.complete, 1u);
  EXPECT_NEAR(rest.wall_seconds, std::max(apps::estimate_run_cost(p.runs[3]).seconds, 2 * ed), 1e-9 * ladder);
  EXPECT_EQ(apps::estimate_words(e2).rfind("4 runs (0 complete, skipped), about ", 0), 0u) << apps::estimate_words(e2);
}

TEST(WallEstimate, ReadableUnits) {
  EXPECT_EQ(apps::cpu_words(45), "45 core-s");
  EXPECT_EQ(apps::cpu_words(720), "12 core-min");
  EXPECT_EQ(apps::cpu_words(1.2 * 3600), "1.2 core-h");
  EXPECT_EQ(apps::cpu_words(38 * 3600), "38 core-h");
  EXPECT_EQ(apps::duration_words(38.4 * 60), "38.4 min");
}

// [liggghts] start = "lammps": per (theta, kn) a LIGGGHTS run and a LAMMPS
// twin, each waiting for (after) and starting from (--state-in, added by the
// campaign) the LAMMPS chute of the same angle and k_n; a preset without that
// chute, or with own-start keys mixed in, is refused naming the key.
TEST(Preset, LiggghtsFromLammpsStateDependsOnItsSource) {
  const auto d = temp_dir();
  auto load = [&](const std::string& lig) {
    std::ofstream(d / "p.toml") << "name = \"pair\"\n[chute]\ngeometry = \"quick\"\ntheta = [23, 24]\nkn = [2e5]\n"
                                << "[liggghts]\ngeometry = \"quick\"\n" << lig << "\n";
    return apps::load_preset((d / "p.toml").string(), 1);
  };
  const auto p = load("theta = [24]\nkn = [2e5]\nstart = \"lammps\"\nt_sample = 30");
  ASSERT_EQ(p.runs.size(), 4u);
  for (const char* engine : {"liggghts", "lammps"}) {
    const std::string id = std::string("chute_") + engine + "_theta24_kn2e5_from_state";
    const auto it = std::find_if(p.runs.begin(), p.runs.end(), [&](const apps::RunSpec& s) { return s.id == id; });
    ASSERT_NE(it, p.runs.end()) << id;
    EXPECT_EQ(it->after, "chute_lammps_theta24_kn2e5");
    EXPECT_TRUE(it->from_state);
    const auto& a = it->args;
    const auto e = std::find(a.begin(), a.end(), "--engine");
    ASSERT_NE(e, a.end());
    EXPECT_EQ(*(e + 1), engine);
    EXPECT_NE(std::find(a.begin(), a.end(), "--t-sample"), a.end());
    EXPECT_EQ(std::find(a.begin(), a.end(), "--restart-in"), a.end());
    // Its deck is the from-state deck of its engine.
    const auto h5 = d / (id + ".h5");
    write_chute(h5, apps::deck_fingerprint(apps::default_from_state_deck(engine)).c_str());
    EXPECT_FALSE(apps::chute_deck_changed(h5.string(), *it));
    write_chute(h5, apps::deck_fingerprint(apps::default_chute_deck(engine)).c_str());
    EXPECT_TRUE(apps::chute_deck_changed(h5.string(), *it));
  }
  auto refused = [&](const std::string& lig, const std::string& needle) {
    try {
      load(lig);
      ADD_FAILURE() << "accepted: " << lig;
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  refused("theta = [25]\nkn = [2e5]\nstart = \"lammps\"", "no LAMMPS chute at theta = 25 and k_n = 200000");
  refused("theta = [24]\nkn = [2e5]\nt_sample = 30", "liggghts.t_sample");
  refused("theta = [24]\nkn = [2e5]\nstart = \"other\"", "liggghts.start must be one of lammps|own");
  // Own start keeps its run and id.
  const auto own = load("theta = [24]\nkn = [2e5]");
  ASSERT_EQ(own.runs.size(), 3u);
  EXPECT_EQ(own.runs[2].id, "chute_liggghts_theta24_kn2e5");
  EXPECT_TRUE(own.runs[2].after.empty());
  fs::remove_all(d);
}
