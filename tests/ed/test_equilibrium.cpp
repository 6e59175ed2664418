// Elastic smooth hard spheres in equilibrium: the compressibility factor
// Z = p/(nT) = 1 + 4 phi g_c against Carnahan & Starling (J. Chem. Phys. 51,
// 635 (1969)), Z_CS = (1 + phi + phi^2 - phi^3)/(1 - phi)^3, within 1 %
// (shared/SPEC.md), and the collision rate against Enskog,
// nu = 4 n d^2 g_c sqrt(pi T/m) with the CS contact value
// g_CS = (1 - phi/2)/(1 - phi)^3. The g(r) contact extrapolation is checked
// against g_CS too.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "bagnold/ed/run.hpp"

namespace ed = bagnold::ed;

namespace {
double g_cs(double phi) { return (1 - phi / 2) / std::pow(1 - phi, 3); }
}  // namespace

class Equilibrium : public ::testing::TestWithParam<double> {};

TEST_P(Equilibrium, CarnahanStarlingPressureAndEnskogCollisionRate) {
  const double phi = GetParam();
  ed::RunConfig c;
  c.n = 500;
  c.phi = phi;
  c.en = 1.0;
  c.et = -1.0;
  c.shear = 0.0;
  c.seed = 11;
  c.equilibrate = 100;
  c.average = 1500;
  c.blocks = 20;
  ed::Run run(c);
  while (!run.advance(1u << 22)) {
  }
  const auto s = run.summary();
  ASSERT_EQ(s.status, bagnold::schema::Status::complete);
  EXPECT_EQ(s.overlaps, 0);
  const double z_cs = 1 + 4 * phi * g_cs(phi);
  // The test can fail: the statistical error must be well below the 1 % band.
  ASSERT_LT(s.Z.error / z_cs, 0.003) << "run too short for a 1 % test";
  EXPECT_NEAR(s.Z.mean / z_cs, 1.0, 0.01) << "Z = " << s.Z.mean << " +- " << s.Z.error << ", CS " << z_cs;
  EXPECT_NEAR(s.gc_collision.mean / g_cs(phi), 1.0, 0.01)
      << "g_c(collisions) = " << s.gc_collision.mean << " +- " << s.gc_collision.error << ", CS " << g_cs(phi);
  // g(r) from 60 bins of width d/30: the exponential contact fit is good to a few %.
  EXPECT_NEAR(s.gc_rdf.mean / g_cs(phi), 1.0, 0.04)
      << "g_c(rdf) = " << s.gc_rdf.mean << " +- " << s.gc_rdf.error << ", CS " << g_cs(phi);
  // In equilibrium velocities are independent of positions (canonical
  // ensemble) and Maxwellian, so pairs at contact (r < 1.001 d) approach with
  // the mean inward speed sqrt(T/pi) the Enskog rate assumes, and half of them
  // approach. Bin 0 alone (what the summary reports): 3 block errors.
  ASSERT_LT(s.contact_speed_ratio.error, 0.1);
  EXPECT_NEAR(s.contact_speed_ratio.mean, 1.0, 3 * s.contact_speed_ratio.error);
  EXPECT_NEAR(s.contact_approaching.mean, 0.5, 3 * s.contact_approaching.error);
  EXPECT_NEAR(s.gc_flux.mean / g_cs(phi), 1.0, 0.01 + 3 * s.gc_flux.error / g_cs(phi)) << s.gc_flux.mean;
  // All 50 fine bins (r < 1.05 d, ~3e4 approaching pairs): the approaching
  // pairs' mean |g_n| is the half-normal mean 2 sqrt(T/pi) (relative spread
  // 0.76 per pair: 3 sigma ~ 1.5 %, hence 2 %), the approaching fraction 1/2.
  double speed = 0, fraction = 0;
  for (std::size_t b = 0; b < s.rdf_fine_approach_speed.size(); ++b) {
    speed += s.rdf_fine_approach_speed[b];
    fraction += s.rdf_fine_approaching[b];
  }
  speed /= static_cast<double>(s.rdf_fine_approach_speed.size());
  fraction /= static_cast<double>(s.rdf_fine_approaching.size());
  EXPECT_NEAR(speed / (2 * std::sqrt(s.T.mean / M_PI)), 1.0, 0.02) << speed;
  EXPECT_NEAR(fraction, 0.5, 0.01);
  std::printf("phi %.2f: g_CS %.4f  gc_collision %.4f +- %.4f  gc_rdf %.4f +- %.4f  gc_rdf_fine %.4f +- %.4f  quadratic %.4f +- %.4f  "
              "gc_flux %.4f +- %.4f  speed ratio %.4f +- %.4f  approaching %.4f +- %.4f\n",
              phi, g_cs(phi), s.gc_collision.mean, s.gc_collision.error, s.gc_rdf.mean, s.gc_rdf.error,
              s.gc_rdf_fine.mean, s.gc_rdf_fine.error, s.gc_rdf_quadratic.mean, s.gc_rdf_quadratic.error, s.gc_flux.mean, s.gc_flux.error, s.contact_speed_ratio.mean,
              s.contact_speed_ratio.error, s.contact_approaching.mean, s.contact_approaching.error);
  // The quadratic-log fit through the same 60 bins follows the curvature of
  // ln g next to contact: CS within 1 % plus 3 of its errors.
  EXPECT_NEAR(s.gc_rdf_quadratic.mean / g_cs(phi), 1.0, 0.01 + 3 * s.gc_rdf_quadratic.error / g_cs(phi));
  // Elastic: equipartition is untouched and T stays at its initial value 1.
  EXPECT_NEAR(s.T.mean, 1.0, 0.01);
}

INSTANTIATE_TEST_SUITE_P(Phi, Equilibrium, ::testing::Values(0.25, 0.45));
