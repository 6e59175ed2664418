// Campaign bookkeeping that needs no simulation: a chute result from another
// version of its deck is stale (re-run), not finished work.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "bagnold/analysis/result_file.hpp"
#include "campaign.hpp"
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
  w.set_status(a::status::steady);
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
