// ed::CoolingRun, what `bagnold ed --shear 0 --en < 1` runs: homogeneous
// cooling of smooth spheres from elastic equilibrium. Haff's law
// (Haff, J. Fluid Mech. 134, 401 (1983)) dT/dt = -zeta T^{3/2} with the Enskog
// rate zeta = 8 (1 - e_n^2) phi g_c / sqrt(pi) (d = m = 1; derivation in
// docs/ed.md "Homogeneous cooling"; Brilliantov & Poeschel, "Kinetic theory of
// granular gases" (2004)) and the Carnahan-Starling contact value
// g_CS = (1 - phi/2)/(1 - phi)^3 (J. Chem. Phys. 51, 635 (1969)).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "bagnold/ed/cooling.hpp"
#include "bagnold/ed/error.hpp"

namespace ed = bagnold::ed;

namespace {
double g_cs(double phi) { return (1 - phi / 2) / std::pow(1 - phi, 3); }

ed::CoolingSummary cool(const ed::CoolingConfig& c) {
  ed::CoolingRun run(c);
  while (!run.advance(1u << 20)) {
  }
  return run.summary();
}
}  // namespace

TEST(CoolingRun, HaffRateMatchesEnskogWithCarnahanStarling) {
  ed::CoolingConfig c;  // N = 500, phi = 0.40, e_n = 0.9, smooth, 100 + 10 collisions per particle
  c.seed = 1;
  const auto s = cool(c);
  ASSERT_EQ(s.status, bagnold::schema::Status::complete);
  EXPECT_EQ(s.overlaps, 0u);
  EXPECT_TRUE(s.homogeneous);
  const double enskog = 8 * (1 - c.en * c.en) * c.phi * g_cs(c.phi) / std::sqrt(M_PI);
  EXPECT_NEAR(s.zeta_enskog_per_gc * g_cs(c.phi), enskog, 1e-12 * enskog);
  // 5000 collisions: the segments' spread gives ~2 %; the test must be able to fail.
  ASSERT_LT(s.zeta.error / s.zeta.mean, 0.03);
  // 3 standard errors. Measured over 12 seeds (N = 500) the mean ratio is
  // 1.000 +- 0.008 at phi = 0.40; at N = 2000 it is ~0.98 (docs/ed.md).
  EXPECT_NEAR(s.zeta.mean / enskog, 1.0, 3 * s.zeta.error / enskog)
      << "zeta = " << s.zeta.mean << " +- " << s.zeta.error << ", Enskog (g_CS) " << enskog;
  std::printf("phi %.2f e_n %.2f: zeta %.4f +- %.4f, Enskog(g_CS) %.4f, ratio %.4f +- %.4f; g_c(collisions) %.4f +- %.4f\n",
              c.phi, c.en, s.zeta.mean, s.zeta.error, enskog, s.zeta.mean / enskog, s.zeta.error / enskog,
              s.gc_collision.mean, s.gc_collision.error);
}

TEST(CoolingRun, RateIsTheHaffFitThroughTheEndpointsAndTheCountsAddUp) {
  ed::CoolingConfig c;
  c.phi = 0.25;
  c.seed = 3;
  c.cool = 8;
  c.segments = 8;
  const auto s = cool(c);
  ASSERT_EQ(s.status, bagnold::schema::Status::complete);
  EXPECT_EQ(s.collisions, static_cast<std::uint64_t>(c.cool * static_cast<double>(c.n)));
  EXPECT_EQ(s.segments_done, c.segments);
  // The duration-weighted mean of the segments' rates telescopes to the
  // endpoints: zeta = 2 (T_end^-1/2 - T0^-1/2) / t.
  const double endpoints = 2 * (1 / std::sqrt(s.T_end) - 1 / std::sqrt(s.T0)) / s.time;
  EXPECT_NEAR(s.zeta.mean, endpoints, 1e-12 * endpoints);
  EXPECT_NEAR(s.t0, 2 / (s.zeta.mean * std::sqrt(s.T0)), 1e-12 * s.t0);
  // Haff's curve through both ends follows the whole series: T fluctuates by
  // the collisions' own noise (~1 % for 500 spheres) about it.
  EXPECT_LT(s.haff_max_deviation, 0.04);
  double collisions = 0;
  for (std::size_t k = 0; k < s.segment_table.size(); k += 7) collisions += s.segment_table[k + 4];
  EXPECT_EQ(collisions, static_cast<double>(s.collisions));
  // Smooth spheres: spins never change (the sums may differ in the last bits).
  EXPECT_NEAR(s.Trot_end, s.Trot0, 1e-12 * s.Trot0);
}

TEST(CoolingRun, RefusesRulesThatDoNotCoolAndCoolingsThatWouldCluster) {
  ed::CoolingConfig c;
  c.en = 1.0;
  c.et = -1.0;
  EXPECT_THROW(ed::check_cooling_config(c), ed::InvalidInput);
  c.et = 1.0;
  EXPECT_THROW(ed::check_cooling_config(c), ed::InvalidInput);
  c.et = 0.5;  // tangential dissipation alone cools
  EXPECT_NO_THROW(ed::check_cooling_config(c));
  c.en = 0.9;
  c.cool = ed::kMaxCoolingCollisions * 2;
  try {
    ed::check_cooling_config(c);
    FAIL() << "a cooling of 400 collisions per particle was accepted";
  } catch (const ed::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("cooling = 400"), std::string::npos) << e.what();
  }
}
