// The helpers `bagnold chute --engine liggghts` uses (apps/src/chute_liggghts.hpp).
#include <gtest/gtest.h>

#include <set>

#include "chute_liggghts.hpp"

using namespace bagnold::apps;

TEST(ChuteLiggghts, PrimeSeedsAboveTenThousand) {
  EXPECT_EQ(prime_seed_above(0), 10007);
  EXPECT_EQ(prime_seed_above(10007), 10009);
  EXPECT_EQ(prime_seed_above(52390), 52391);
}

TEST(ChuteLiggghts, VarsPassThroughExceptSeed) {
  const DeckVars lammps = {{"theta", "24"}, {"kn", "200000"}, {"seed", "52391"}, {"out", "/tmp/x.json"}};
  const DeckVars lig = liggghts_chute_vars(lammps);
  std::set<std::string> seeds;
  bool theta = false, out = false;
  for (const auto& [k, v] : lig) {
    EXPECT_NE(k, "seed");
    if (k.rfind("seed_", 0) == 0) {
      const long s = std::stol(v);
      EXPECT_GT(s, 10000);
      EXPECT_EQ(prime_seed_above(s - 1), s) << k << " = " << v << " is not prime";
      seeds.insert(v);
    }
    theta = theta || (k == "theta" && v == "24");
    out = out || (k == "out" && v == "/tmp/x.json");
  }
  EXPECT_EQ(seeds.size(), 5u);  // seed_base, seed_flow, seed_vel, seed_vel_y, seed_vel_z, all distinct
  EXPECT_TRUE(seeds.count("52391"));
  EXPECT_TRUE(theta && out);
}

TEST(ChuteLiggghts, EngineDefaults) {
  const ChuteEngine e = liggghts_engine("/x/bagnold-liggghts", "");
  EXPECT_EQ(e.name, "liggghts");
  EXPECT_EQ(e.executable, "/x/bagnold-liggghts");
  EXPECT_NE(e.deck.find("liggghts/chute.liggghts"), std::string::npos);
}
