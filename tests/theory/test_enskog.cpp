// Enskog collision rate (SPEC: nu_V = 2 n^2 d^2 g_c sqrt(pi T/m), per particle 4 n d^2 g_c sqrt(pi T/m)).
#include <gtest/gtest.h>

#include <cmath>

#include "bagnold/theory/enskog.hpp"
#include "bagnold/theory/error.hpp"
#include "bagnold/theory/kinetic.hpp"

namespace t = bagnold::theory;

TEST(Enskog, ClosedFormAndVolumeRate) {
  const double phi = 0.3, gc = 2.0, T = 1.5;
  const double n = 6 * phi / t::kPi;
  EXPECT_NEAR(t::collision_rate_per_particle(phi, gc, T), 4 * n * gc * std::sqrt(t::kPi * T), 1e-12);
  EXPECT_NEAR(t::collision_rate_per_volume(phi, gc, T), 2 * n * n * gc * std::sqrt(t::kPi * T), 1e-12);
}

TEST(Enskog, RoundTripGcCollisionRate) {
  for (double phi : {0.05, 0.3, 0.55})
    for (double gc : {1.0, 7.5, 80.0})
      for (double T : {1e-3, 0.6, 30.0}) {
        const double nu = t::collision_rate_per_particle(phi, gc, T);
        EXPECT_NEAR(t::gc_from_collision_rate(phi, nu, T) / gc, 1.0, 1e-13);
      }
}

TEST(Enskog, BadInputsThrow) {
  EXPECT_THROW(t::collision_rate_per_particle(0.3, 2, 0.0), t::InvalidInput);
  EXPECT_THROW(t::collision_rate_per_particle(1.2, 2, 1.0), t::InvalidInput);
  EXPECT_THROW(t::gc_from_collision_rate(0.3, -1, 1.0), t::InvalidInput);
  EXPECT_THROW(t::gc_from_collision_rate(0.3, NAN, 1.0), t::InvalidInput);
}
