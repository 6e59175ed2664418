// fix bagnold/shear's arithmetic (diagnostics/shear.hpp) on hand-built
// particles and contacts: the kinetic stress about the measured profile, its
// degree-of-freedom correction, the contact virial, contact lifetimes, the
// transient test and the argument refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "bagnold/diagnostics/shear.hpp"
#include "bagnold/diagnostics/style_args.hpp"

namespace bd = bagnold::diagnostics;

namespace {

// N particles of unit mass, y uniform in [0, L), velocity = drift + gammadot y
// in x plus Gaussian noise of variance T in each component.
std::vector<bd::Particle> sheared_gas(int n, double L, double gammadot, double drift, double T, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> pos(0.0, L);
  std::normal_distribution<double> noise(0.0, std::sqrt(T));
  std::vector<bd::Particle> p(static_cast<std::size_t>(n));
  for (auto& q : p) {
    q.x = {pos(rng), pos(rng), pos(rng)};
    q.v = {drift + gammadot * q.x[1] + noise(rng), noise(rng), noise(rng)};
  }
  return p;
}

}  // namespace

// The SPEC's requirement: under remap v the whole profile drifts, and T is
// taken about the measured profile. A uniform drift added to the same
// particles leaves T and the kinetic stress unchanged (to round-off), and the
// drift is reported; T about the nominal profile (v_x - gammadot y) would be
// higher by drift^2 / 3.
TEST(Shear, ProfileDriftDoesNotEnterTemperatureOrStress) {
  const double L = 8, V = L * L * L, T = 0.7;
  const auto still = sheared_gas(500, L, 1.0, 0.0, T, 7);
  const auto drifting = sheared_gas(500, L, 1.0, 2.5, T, 7);
  const auto a = bd::reduce_shear(bd::sample_shear(still, still.size(), {}), V);
  const auto b = bd::reduce_shear(bd::sample_shear(drifting, drifting.size(), {}), V);
  EXPECT_NEAR(a.T, b.T, 1e-9 * a.T);
  for (int c = 0; c < 6; ++c) EXPECT_NEAR(a.kinetic[c], b.kinetic[c], 1e-9 * std::fabs(a.kinetic[0])) << c;
  EXPECT_NEAR(b.drift - a.drift, 2.5, 1e-9);
  EXPECT_NEAR(b.slope, a.slope, 1e-9);
  // The nominal profile's T for comparison: it does see the drift.
  double nominal = 0;
  for (const auto& p : drifting)
    nominal += (p.v[0] - p.x[1]) * (p.v[0] - p.x[1]) + p.v[1] * p.v[1] + p.v[2] * p.v[2];
  nominal /= 3.0 * static_cast<double>(drifting.size());
  EXPECT_GT(nominal - b.T, 0.5 * 2.5 * 2.5 / 3.0);
}

// The degrees of freedom the fit takes (2 from x, 1 from y and z): without
// the N/(N-p) factors T of N = 10 would be 13 % low on average. 20,000
// independent samples give T's mean to 0.2 % (its standard error, from the
// chi-square variance 2 T^2 / (3 N) per sample); the test allows 4 of them.
TEST(Shear, TemperatureIsUnbiasedAfterTheFit) {
  const int n = 10, samples = 20000;
  const double T = 0.5, L = 6;
  double sum = 0;
  for (int k = 0; k < samples; ++k) {
    const auto p = sheared_gas(n, L, 1.3, -0.4, T, 1000u + static_cast<unsigned>(k));
    sum += bd::reduce_shear(bd::sample_shear(p, p.size(), {}), L * L * L).T;
  }
  const double mean = sum / samples;
  const double err = T * std::sqrt(2.0 / (3.0 * n) / samples) * 1.3;  // 1.3: the corrected sums' larger spread
  EXPECT_NEAR(mean, T, 4 * err);
  EXPECT_GT(std::fabs(mean * (n - 2.0) / n - T), 8 * err) << "the test would not see a missing correction";
}

// The shear rate is measured, not assumed: the fit recovers the slope.
TEST(Shear, MeasuredShearRateIsTheProfileSlope) {
  const auto p = sheared_gas(4000, 10, 0.8, 0.3, 0.01, 3);
  const auto s = bd::reduce_shear(bd::sample_shear(p, p.size(), {}), 1000);
  EXPECT_NEAR(s.slope, 0.8, 0.01);
}

// Contact virial: half of r (x) F at each tallied end; a contact whose far
// end belongs to another process (tally_j false) gives half; unselected
// particles add nothing kinetic.
TEST(Shear, ContactVirialCountsTalliedEnds) {
  std::vector<bd::Particle> p(4);
  for (auto& q : p) q.v = {0, 0, 0};
  p[3].selected = false;
  p[3].v = {100, 0, 0};
  bd::Contact c1;
  c1.branch = {0.9, 0.1, 0.0};
  c1.force = {2.0, 0.5, 0.0};
  bd::Contact c2 = c1;
  c2.tally_j = false;
  const double V = 10;
  const auto s = bd::reduce_shear(bd::sample_shear(p, p.size(), {c1, c2}), V);
  EXPECT_NEAR(s.contact[0], 1.5 * 0.9 * 2.0 / V, 1e-12);  // xx
  EXPECT_NEAR(s.contact[3], 1.5 * 0.9 * 0.5 / V, 1e-12);  // xy: branch x, force y
  EXPECT_NEAR(s.contact[1], 1.5 * 0.1 * 0.5 / V, 1e-12);  // yy
  EXPECT_EQ(s.particles, 3.0);
  EXPECT_NEAR(s.kinetic[0], 0.0, 1e-12);
}

// A contact seen at steps 10..14 ended at 15: lifetime 5 steps; one present
// at the first sample has no known birth and is not counted; births count
// every new pair once, duplicates (two ranks listing a pair) included once.
TEST(Shear, LifetimesFromConsecutiveSamples) {
  bd::LifetimeTracker t;
  const auto a = bd::pair_key(3, 7), b = bd::pair_key(9, 2), c = bd::pair_key(1, 4);
  EXPECT_EQ(bd::pair_key(7, 3), a);
  t.update({a}, 9);
  for (long long s = 10; s < 15; ++s) t.update({a, b, b}, s);
  t.update({c}, 15);
  t.update({}, 18);
  ASSERT_EQ(t.lifetimes().size(), 2u);
  EXPECT_EQ(t.lifetimes()[0], 5);  // b: 10 -> 15
  EXPECT_EQ(t.lifetimes()[1], 3);  // c: 15 -> 18
  EXPECT_EQ(t.births(), 2u);       // b and c; a was there at the start
}

// The transient test: stationary noise keeps every block; a relaxation over
// the first quarter is cut, within a block or two of its end; a series that
// trends all along is not steady.
TEST(Shear, TransientIsCutWhereTheTrendEnds) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> flat(40), relax(40), ramp(40);
  for (int i = 0; i < 40; ++i) {
    flat[static_cast<std::size_t>(i)] = 50 + noise(rng);
    relax[static_cast<std::size_t>(i)] = 50 + (i < 10 ? 3.0 * (10 - i) : 0.0) + noise(rng);
    ramp[static_cast<std::size_t>(i)] = 50 + 0.5 * i + noise(rng);
  }
  auto cut = bd::find_transient(flat, flat);
  EXPECT_TRUE(cut.steady);
  EXPECT_EQ(cut.first_block, 0u);
  cut = bd::find_transient(relax, flat);
  EXPECT_TRUE(cut.steady) << "cut at " << cut.first_block;
  EXPECT_GE(cut.first_block, 6u);
  EXPECT_LE(cut.first_block, 12u);
  cut = bd::find_transient(ramp, flat);
  EXPECT_FALSE(cut.steady);
  cut = bd::find_transient(std::vector<double>(5, 1.0), std::vector<double>(5, 1.0));
  EXPECT_FALSE(cut.steady) << "fewer blocks than the test needs";
}

TEST(Shear, BadArgumentsNameTheValueAndRange) {
  auto message = [](const std::vector<std::string>& args) {
    try {
      (void)bd::parse_shear_fix_args("fix bagnold/shear", args);
    } catch (const bd::ArgumentError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message({"0", "gammadot", "1"}).find("Nevery = 0 must be >= 1"), std::string::npos);
  EXPECT_NE(message({"1", "gammadot", "-1"}).find("gammadot = -1 must be > 0"), std::string::npos);
  EXPECT_NE(message({"1", "gammadot", "1", "block", "0"}).find("block = 0 must be >= 1"), std::string::npos);
  EXPECT_NE(message({"1", "gammadot", "1", "colour", "red"}).find("unknown keyword colour"), std::string::npos);
  EXPECT_NE(message({"1", "rate", "1"}).find("expected: Nevery gammadot G"), std::string::npos);
  EXPECT_NE(message({"1", "gammadot", "1", "file"}).find("keyword file needs a value"), std::string::npos);
  const auto ok = bd::parse_shear_fix_args("fix bagnold/shear", {"2", "gammadot", "0.5", "block", "100", "lifetimes", "no"});
  EXPECT_EQ(ok.nevery, 2);
  EXPECT_EQ(ok.block, 100);
  EXPECT_FALSE(ok.lifetimes);
}
