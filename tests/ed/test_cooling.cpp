// Homogeneous cooling state (no shear, periodic box).
// Smooth inelastic spheres: Haff's law T(t) = T0/(1 + t/t0)^2 with the Enskog
// cooling rate, t0 = 6 / ((1 - e_n^2) nu0), nu0 = 4 n d^2 g_c sqrt(pi T0/m)
// (Haff, J. Fluid Mech. 134, 401 (1983); Brilliantov & Poeschel, "Kinetic
// theory of granular gases", 2004). Rough spheres: the ratio T_rot/T_tr tends
// to the constant of Huthmann & Zippelius (PRE 56, R6275 (1997)) / Luding et
// al. (PRE 58, 3416 (1998)): with q = 2/5, eta = q (1 + e_t)/(2 (1 + q)),
// A = (1 - e_n^2)/4 + eta (1 - eta), B = eta^2/q, C = (eta/q)(1 - eta/q),
// and equal fractional decay rates of E_tr = (3/2) T_tr and E_rot = (3/2) T_rot
// (per-collision Maxwellian averages <dE_tr> = 4(-A T_tr + B T_rot),
// <dE_rot> = 4(B T_tr - C T_rot), derived in docs/ed.md) give
// B R^2 + (C - A) R - B = 0.
#include <gtest/gtest.h>

#include <cmath>

#include "bagnold/ed/engine.hpp"
#include "bagnold/ed/initial_state.hpp"
#include "bagnold/ed/measurements/measurements.hpp"

namespace ed = bagnold::ed;
using ed::Vec3;

namespace {

double g_cs(double phi) { return (1 - phi / 2) / std::pow(1 - phi, 3); }

// An equilibrated elastic state (to start cooling from equilibrium structure).
std::vector<ed::ParticleState> equilibrated(std::size_t n, double phi, std::uint64_t seed, Vec3& box) {
  box = ed::box_for(n, phi);
  ed::Random rng(seed);
  const auto pos = ed::random_packing(n, box, rng);
  ed::EngineConfig c;
  c.box = box;
  c.restitution = {1.0, -1.0};
  ed::Engine e(c, ed::thermal_state(pos, box, 1.0, 0.0, rng));
  e.run(50 * n);
  std::vector<ed::ParticleState> s(n);
  for (std::size_t i = 0; i < n; ++i) s[i] = {e.position(i), e.velocity(i), e.spin(i)};
  return s;
}

double closed_form_ratio(double en, double et) {
  const double q = 0.4, eta = q * (1 + et) / (2 * (1 + q));
  const double A = (1 - en * en) / 4 + eta * (1 - eta), B = eta * eta / q, C = eta / q * (1 - eta / q);
  return ((A - C) + std::sqrt((A - C) * (A - C) + 4 * B * B)) / (2 * B);
}

}  // namespace

TEST(Cooling, HaffLawWithEnskogRate) {
  const std::size_t n = 1000;
  const double phi = 0.15, en = 0.95;
  Vec3 box;
  const auto s0 = equilibrated(n, phi, 21, box);
  ed::EngineConfig c;
  c.box = box;
  c.restitution = {en, -1.0};
  ed::Engine e(c, s0);
  auto temperature = [&] { return ed::sample_kinetic(e).temperature(); };
  const double T0 = temperature();
  const double density = static_cast<double>(n) / e.volume();
  const double nu0 = 4 * density * g_cs(phi) * std::sqrt(M_PI * T0);
  const double t0 = 6.0 / ((1 - en * en) * nu0);
  // Up to t = 1.5 t0 (T falls ~6x), well before clustering at this size.
  for (double f : {0.25, 0.5, 1.0, 1.5}) {
    ASSERT_TRUE(e.run(~0ull, f * t0));
    const double haff = T0 / std::pow(1 + f * t0 / t0, 2);
    // N = 1000: T fluctuates by ~sqrt(2/(3N)) = 2.6 % of itself between
    // independent states, but its decay is a sum over many collisions; 3 %.
    EXPECT_NEAR(temperature() / haff, 1.0, 0.03) << "t/t0 = " << f;
  }
}

TEST(Cooling, RoughSpheresTemperatureRatioTendsToHuthmannZippelius) {
  // e_n close to 1 so that the ratio settles (a few collisions per particle,
  // set by the tangential restitution) long before the cooling gas develops
  // the velocity correlations and clusters that spoil a homogeneous state.
  // Dilute (phi = 0.05): the HZ theory is a Boltzmann (uncorrelated) one; at
  // phi = 0.15 the measured ratio is already ~5 % lower.
  const std::size_t n = 4000;
  const double phi = 0.05, en = 0.98;
  for (double et : {0.0, 0.5, 0.9}) {
    Vec3 box;
    const auto s0 = equilibrated(n, phi, 22, box);
    ed::EngineConfig c;
    c.box = box;
    c.restitution = {en, et};
    ed::Engine e(c, s0);
    // Relax for 10 collisions per particle, then average the ratio up to 30.
    e.run(10 * n);
    double sum = 0;
    int samples = 0;
    for (int k = 1; k <= 40; ++k) {
      e.run(10 * n + k * n / 2);
      const auto ks = ed::sample_kinetic(e);
      sum += ks.spin_energy / (3.0 * n) / ks.temperature();
      ++samples;
    }
    const double ratio = sum / samples, expected = closed_form_ratio(en, et);
    // One sample fluctuates by ~1.5 % at N = 4000; the Maxwellian (HZ) theory
    // itself is within ~1-2 % of the Sonine result (Santos, Kremer & dos
    // Santos, Phys. Fluids 23, 030604 (2011)). Tolerance 4 %.
    EXPECT_NEAR(ratio / expected, 1.0, 0.04) << "e_t = " << et << ": T_rot/T_tr = " << ratio << ", HZ " << expected;
  }
}
