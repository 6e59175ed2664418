// Contact value of the pair distribution: Carnahan–Starling and Torquato
// (J. Chem. Phys. 103, 1995), with SPEC's corrected continuity at phi_f.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "bagnold/theory/error.hpp"
#include "bagnold/theory/pair_distribution.hpp"

namespace t = bagnold::theory;

TEST(PairDistribution, CarnahanStarlingClosedForm) {
  EXPECT_DOUBLE_EQ(t::gc_carnahan_starling(0.0), 1.0);
  EXPECT_NEAR(t::gc_carnahan_starling(0.3), 0.85 / (0.7 * 0.7 * 0.7), 1e-14);
}

TEST(PairDistribution, TorquatoContinuousAtFreezing) {
  const double below = t::gc_torquato(t::kPhiFreezing - 1e-9);
  const double above = t::gc_torquato(t::kPhiFreezing + 1e-9);
  // Slope ~ 60 near phi_f: a 2e-9 step moves g by ~1.2e-7.
  EXPECT_NEAR(below, above, 1e-6);
  EXPECT_NEAR(t::gc_torquato(0.49), 0.755 / (0.51 * 0.51 * 0.51), 1e-12);
}

TEST(PairDistribution, TorquatoDivergesAtRandomClosePacking) {
  EXPECT_GT(t::gc_torquato(0.63999), 8e4);  // 5.69 * 0.15 / 1e-5
  EXPECT_THROW(t::gc_torquato(0.64), t::InvalidInput);
  EXPECT_THROW(t::gc_torquato(0.7), t::InvalidInput);
  EXPECT_THROW(t::gc_torquato(-0.1), t::InvalidInput);
}

class TableFile : public ::testing::Test {
 protected:
  // One file per test and process: ctest -j runs the tests of this fixture at once.
  std::string path = ::testing::TempDir() + "gc_table_test_" + std::to_string(::getpid()) + "_" +
                     ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".txt";
  void write(const std::string& text) { std::ofstream(path) << text; }
  void TearDown() override { std::remove(path.c_str()); }
};

TEST_F(TableFile, InterpolatesAndRefusesToExtrapolate) {
  write("phi,gc\n# measured\n0.52, 20\n0.56 40\n");
  const auto m = t::TabulatedModel::from_file(path);
  EXPECT_DOUBLE_EQ(m(0.52), 20.0);
  EXPECT_DOUBLE_EQ(m(0.54), 30.0);
  EXPECT_DOUBLE_EQ(m(0.56), 40.0);
  EXPECT_THROW(m(0.51), t::InvalidInput);
  EXPECT_THROW(m(0.57), t::InvalidInput);
}

TEST_F(TableFile, BadTablesNameTheLine) {
  write("0.52 20\n0.50 30\n");
  EXPECT_THROW(t::TabulatedModel::from_file(path), t::InvalidInput);
  write("0.52 20\n0.55 abc\n");
  try {
    t::TabulatedModel::from_file(path);
    FAIL() << "no throw";
  } catch (const t::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find(":2:"), std::string::npos) << e.what();
  }
  write("0.52 20 3\n");
  EXPECT_THROW(t::TabulatedModel::from_file(path), t::InvalidInput);
  write("0.52 20\n");
  EXPECT_THROW(t::TabulatedModel::from_file(path), t::InvalidInput);
  EXPECT_THROW(t::TabulatedModel::from_file(path + ".missing"), t::InvalidInput);
}

TEST(PairDistribution, ModelFromSpec) {
  EXPECT_DOUBLE_EQ((*t::make_contact_value_model("torquato"))(0.3), t::gc_carnahan_starling(0.3));
  EXPECT_DOUBLE_EQ((*t::make_contact_value_model("25.5"))(0.55), 25.5);
  EXPECT_THROW(t::make_contact_value_model("-3"), t::InvalidInput);
  EXPECT_THROW(t::make_contact_value_model("no-such-file"), t::InvalidInput);
  EXPECT_THROW(t::make_contact_value_model(""), t::InvalidInput);
}
