// The event-driven chute engine (eventdriven/chute_engine.hpp): the quartic
// contact with a frozen sphere against brute force, a sphere bouncing on a
// frozen sphere against the closed form of a ball bouncing with restitution
// e under gravity, the TC model on that bounce, energy conservation of an
// elastic smooth chute, the engine's invariants and a bitwise resume.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstring>
#include <memory>
#include <random>
#include <vector>

#include "bagnold/ed/chute_engine.hpp"
#include "bagnold/ed/chute_start.hpp"
#include "bagnold/ed/dynamics/gravity.hpp"

namespace bagnold::ed {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The first t in [0, t_max] where f(t) = |d + u t + a t^2/2|^2 - 1 falls
// through 0, by a fine scan and bisection (the reference: slow, obvious).
// A 6 x 4 x 8 chute of the deck's own start with a TC duration of 1e-3: the
// checkpoint tests' engine.
std::unique_ptr<ChuteEngine> small_tc_chute() {
  ChuteStartConfig sc;
  sc.geometry = {6, 4, 8};
  sc.seed = 9;
  const ChuteStart start = chute_start(sc);
  ChuteConfig c;
  c.restitution = {0.9, 0.9};
  c.tc = 1e-3;
  c.box = {6, start.height, 4};
  return std::make_unique<ChuteEngine>(c, start.spheres);
}

double brute_force_contact(const Vec3& d, const Vec3& u, const Vec3& a, double t_max, int steps) {
  auto f = [&](double t) { return norm2(d + u * t + (0.5 * t * t) * a) - 1.0; };
  double prev = f(0.0);
  if (prev <= 0.0 && dot(d, u) < 0.0) return 0.0;
  for (int k = 1; k <= steps; ++k) {
    const double t = t_max * k / steps;
    const double ft = f(t);
    if (prev > 0.0 && ft <= 0.0) {
      double lo = t_max * (k - 1) / steps, hi = t;
      for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + hi);
        (f(mid) > 0.0 ? lo : hi) = mid;
      }
      return lo;
    }
    prev = ft;
  }
  return kNever;
}

TEST(FrozenContact, AgreesWithBruteForceOnRandomParabolas) {
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  int hits = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const double th = (0.5 * (U(gen) + 1.0)) * 0.5 * kPi;
    const Vec3 a{std::sin(th), -std::cos(th), 0.0};
    Vec3 d{U(gen), U(gen), U(gen)};
    d = d * ((1.0 + 0.8 * (0.5 * (U(gen) + 1.0))) / norm(d));  // 1 < |d| < 1.8
    const Vec3 u{2 * U(gen), 2 * U(gen), 2 * U(gen)};
    const double t_max = 0.05 + 2.0 * (0.5 * (U(gen) + 1.0));
    const double ours = frozen_contact_time(d, u, a, t_max);
    const double ref = brute_force_contact(d, u, a, t_max, 20000);
    // The scan can only miss contacts shallower than its step resolves; ours must find every one it finds.
    if (ref != kNever) {
      ++hits;
      ASSERT_NEAR(ours, ref, 1e-9) << "trial " << trial;
    } else if (ours != kNever) {
      // A contact the scan missed: it must be real (f <= 0 just after it) and grazing.
      const double t = ours + 1e-9;
      EXPECT_LE(norm2(d + u * t + (0.5 * t * t) * a) - 1.0, 1e-6) << "trial " << trial;
    }
  }
  EXPECT_GT(hits, 500);
}

TEST(FrozenContact, FindsAGrazingContactAScanWouldMiss) {
  // A sphere dropped past the side of a frozen one: its centre passes
  // within 1 - 1e-10 of the frozen centre, for ~1e-5 tau only.
  const Vec3 a{0, -1, 0};
  const double miss = 1.0 - 1e-10;
  // Horizontal flight at the height of the frozen centre: at t = 1, r = (miss, 0, 0) exactly with v = (0, -1, 0)?
  // Use a = 0 along the pass: x(t) = miss, y(t) = 1 - t^2/2 passes y = 0 at t = sqrt(2).
  const Vec3 d{miss, 1.0, 0.0};
  const Vec3 u{0, 0, 0};
  const double t = frozen_contact_time(d, u, a, 3.0);
  ASSERT_NE(t, kNever);
  const double t_center = std::sqrt(2.0);
  EXPECT_NEAR(t, t_center, 2e-5);
  EXPECT_EQ(brute_force_contact(d, u, a, 3.0, 1000), kNever);  // the scan steps over it
}

TEST(FrozenContact, TouchingAndApproachingIsNow) {
  EXPECT_EQ(frozen_contact_time({0, 1.0, 0}, {0, -1, 0}, {0, -1, 0}, 1.0), 0.0);
  // Touching and separating: the next contact is the return after the bounce apex.
  const double t = frozen_contact_time({0, 1.0, 0}, {0, 2, 0}, {0, -1, 0}, 10.0);
  EXPECT_NEAR(t, 4.0, 1e-12);
}

// A sphere resting on a frozen one, overlapping by round-off (1e-13) and
// rising by less than that (v^2/2g = 5e-17) before gravity turns it back:
// it meets the frozen sphere at its apex (t = v/g), never passes into it.
TEST(FrozenContact, ARestingSphereThatTurnsBackWhileTouchingCollides) {
  const Vec3 a{0, -1, 0};
  const double t = frozen_contact_time({0, 1.0 - 1e-13, 0}, {0, 1e-8, 0}, a, 1.0);
  EXPECT_NEAR(t, 1e-8, 1e-12);
  // Touching and separating fast enough to leave contact: the next contact is the return.
  EXPECT_NEAR(frozen_contact_time({0, 1.0 - 1e-13, 0}, {0, 0.1, 0}, a, 1.0), 0.2, 1e-9);
}

struct Recorder : CollisionObserver {
  std::vector<CollisionRecord> hits;
  void on_collision(const CollisionRecord& c) override { hits.push_back(c); }
};

// A ball dropped from rest at height h above its contact point bounces with
// speed e^k sqrt(2 g h) after the k-th bounce: contacts at
// t_1 = sqrt(2h/g), t_{k+1} = t_k + 2 e^k sqrt(2h/g), apex heights e^(2k) h.
TEST(ChuteBounce, SphereOnAFrozenSphereFollowsTheClosedForm) {
  ChuteConfig c;
  c.theta = 0.0;
  c.restitution = {0.8, -1.0};
  c.box = {4, 12, 4};
  c.floor = false;
  const double h = 3.0;
  std::vector<ChuteSphere> s = {{{2, 1, 2}, {}, {}, true}, {{2, 2.0 + h, 2}, {}, {}, false}};
  ChuteEngine e(c, s);
  Recorder rec;
  e.add_observer(&rec);
  const double e_n = c.restitution.en;
  double t_contact = std::sqrt(2 * h);
  for (int k = 0; k < 8; ++k) {
    ASSERT_TRUE(e.run(k + 1));
    ASSERT_EQ(rec.hits.size(), static_cast<std::size_t>(k + 1));
    EXPECT_NEAR(rec.hits[k].time, t_contact, 1e-11 * (1 + t_contact)) << "bounce " << k;
    const double speed_after = std::pow(e_n, k + 1) * std::sqrt(2 * h);
    EXPECT_NEAR(e.velocity(1).y, speed_after, 1e-10) << "bounce " << k;
    // On the parabola: at the apex, height e^(2(k+1)) h above contact.
    const double apex_time = t_contact + speed_after;
    ASSERT_TRUE(e.run(~std::uint64_t(0), apex_time));
    ASSERT_EQ(rec.hits.size(), static_cast<std::size_t>(k + 1));
    EXPECT_NEAR(e.position(1).y - 2.0, std::pow(e_n, 2 * (k + 1)) * h, 1e-10) << "apex " << k;
    t_contact += 2 * speed_after;
  }
  EXPECT_TRUE(e.validate_state().ok()) << e.validate_state().describe();
}

// TC model (shared/SPEC.md): a collision within t_c of the sphere's previous
// one is elastic. The bounce intervals 2 e^k v_1 shrink until one is below
// t_c; from then on every bounce is elastic and repeats that interval.
TEST(ChuteBounce, TcModelMakesTheBounceElasticOnceItsIntervalIsBelowTc) {
  ChuteConfig c;
  c.theta = 0.0;
  c.restitution = {0.5, -1.0};
  c.tc = 0.05;
  c.box = {4, 12, 4};
  c.floor = false;
  const double h = 2.0, v1 = std::sqrt(2 * h);
  std::vector<ChuteSphere> s = {{{2, 1, 2}, {}, {}, true}, {{2, 2.0 + h, 2}, {}, {}, false}};
  ChuteEngine e(c, s);
  ASSERT_TRUE(e.run(60));
  // Contact m >= 2 follows a flight of 2 e^(m-1) v1 (all before it
  // inelastic) and is elastic when that is < t_c; the first has no previous
  // contact. Inelastic: the first, and every m >= 2 with 2 e^(m-1) v1 >= t_c.
  int inelastic = 1;
  while (2 * std::pow(0.5, inelastic) * v1 >= c.tc) ++inelastic;
  EXPECT_EQ(e.tc_collisions(), 60u - static_cast<unsigned>(inelastic));
  // From then on the speed at contact stays e^(inelastic) v1.
  ASSERT_TRUE(e.run(61));
  EXPECT_NEAR(std::fabs(e.velocity(1).y), std::pow(0.5, inelastic) * v1, 1e-9);
  EXPECT_TRUE(e.validate_state().ok()) << e.validate_state().describe();
}

// An elastic smooth chute (e_n = 1, e_t = -1; the frozen base reflects
// elastically too) conserves kinetic plus potential energy exactly: over 1e6
// events the round-off of ~1e6 updates, each ~1e-16 relative, may move it by
// ~1e-13 relative at random, 1e-10 if every update erred the same way.
TEST(ChuteEngine, ElasticSmoothChuteConservesEnergyOver1e6Events) {
  ChuteStartConfig sc;
  sc.geometry = {6, 4, 8};
  sc.theta = 24;
  sc.seed = 3;
  const ChuteStart start = chute_start(sc);
  ChuteConfig c;
  c.theta = 24;
  c.restitution = {1.0, -1.0};
  c.box = {6, start.height, 4};
  ChuteEngine e(c, start.spheres);
  const double e0 = e.energy();
  while (e.events() < 1000000) ASSERT_TRUE(e.run(e.collisions() + 10000));
  EXPECT_NEAR(e.energy(), e0, 1e-10 * std::fabs(e0));
  const auto rep = e.validate_state(1e-9, true);
  EXPECT_TRUE(rep.ok()) << rep.describe();
  EXPECT_GT(e.base_collisions(), 0u);
}

// An inelastic rough chute with the TC model keeps every invariant: no
// overlap, every pair's contact not before its spheres' pending events.
TEST(ChuteEngine, InelasticChuteKeepsItsInvariants) {
  ChuteStartConfig sc;
  sc.geometry = {6, 4, 8};
  sc.theta = 24;
  sc.seed = 5;
  const ChuteStart start = chute_start(sc);
  ChuteConfig c;
  c.theta = 24;
  c.restitution = {0.9, 0.9};
  c.tc = 1.57e-4;
  c.box = {6, start.height, 4};
  ChuteEngine e(c, start.spheres);
  for (int k = 0; k < 10; ++k) {
    ASSERT_TRUE(e.run(e.collisions() + 30000)) << e.collapse_reason();
    const auto rep = e.validate_state(1e-9, true);
    ASSERT_TRUE(rep.ok()) << "after " << e.collisions() << " collisions: " << rep.describe();
  }
  EXPECT_EQ(e.overlaps_at_contact(), 0u);
}

TEST(ChuteEngine, ResumedEngineIsBitwiseTheUninterruptedOne) {
  auto owned = small_tc_chute();
  ChuteEngine& a = *owned;
  ASSERT_TRUE(a.run(50000));
  BinaryWriter w;
  a.save(w);
  BinaryReader r(w.bytes());
  auto b = ChuteEngine::load(r);
  ASSERT_TRUE(a.run(150000));
  ASSERT_TRUE(b->run(150000));
  ASSERT_EQ(a.time(), b->time());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Vec3 pa = a.position(i), pb = b->position(i), va = a.velocity(i), vb = b->velocity(i);
    for (int k = 0; k < 3; ++k) {
      ASSERT_EQ(pa[k], pb[k]) << "sphere " << i;
      ASSERT_EQ(va[k], vb[k]) << "sphere " << i;
      ASSERT_EQ(a.spin(i)[k], b->spin(i)[k]) << "sphere " << i;
    }
  }
}

// A checkpoint whose sphere count is corrupt is refused from the bytes that
// follow it, before the spheres are allocated (found by fuzzing
// ed_chute_checkpoint: a count of ~1e7 spheres in a 52 kB file took 2 GB).
TEST(ChuteEngine, CorruptSphereCountIsRefusedBeforeAllocating) {
  auto owned = small_tc_chute();
  ChuteEngine& a = *owned;
  BinaryWriter w;
  a.save(w);
  std::string bytes = w.bytes();
  const std::uint64_t huge = std::uint64_t(1) << 30;
  std::memcpy(bytes.data() + sizeof(ChuteConfig), &huge, sizeof huge);
  BinaryReader r(bytes);
  try {
    ChuteEngine::load(r);
    FAIL() << "a count of 2^30 spheres in " << bytes.size() << " bytes was accepted";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("sphere count 1073741824 needs more than the"), std::string::npos) << e.what();
  }
}

// The parameters are stored as ChuteConfig's bytes: a floor flag that is
// neither 0 nor 1 is refused (reading it as a bool would be undefined; found
// by fuzz_ed_chute_checkpoint under UBSan, corpus/ed_chute_checkpoint/
// finding-ubsan-floor-flag).
TEST(ChuteEngine, CorruptFloorFlagIsRefused) {
  auto owned = small_tc_chute();
  BinaryWriter w;
  owned->save(w);
  std::string bytes = w.bytes();
  bytes[offsetof(ChuteConfig, floor)] = 17;
  BinaryReader r(bytes);
  try {
    ChuteEngine::load(r);
    FAIL() << "a floor flag of 17 was accepted";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("the floor flag is byte 17 (valid: 0 or 1)"), std::string::npos) << e.what();
  }
}

TEST(ChuteEngine, RefusesBadParameters) {
  ChuteConfig c;
  c.theta = 95;
  std::vector<ChuteSphere> s = {{{1, 1, 1}, {}, {}, false}};
  EXPECT_THROW(ChuteEngine(c, s), InvalidInput);
  c.theta = 24;
  c.box = {2, 10, 5};
  EXPECT_THROW(ChuteEngine(c, s), InvalidInput);
  c.box = {5, 10, 5};
  s[0].frozen = true;
  EXPECT_THROW(ChuteEngine(c, s), InvalidInput);  // nothing flows
}

// Each side within its range, but 1e12 cells (24 TB of cell lists): refused
// before the grid is allocated.
TEST(ChuteEngine, RefusesABoxOfTooManyCells) {
  ChuteConfig c;
  c.box = {1e6, 1e6, 3};
  const std::vector<ChuteSphere> s = {{{1, 1, 1}, {}, {}, false}};
  try {
    ChuteEngine engine(c, s);
    FAIL() << "a chute box of 3e12 cells was accepted";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("chute box 1e+06 x 1e+06 x 3 d needs 3e+12 cells"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace bagnold::ed
