// Engine invariants: validate_state() on healthy and broken states, energy
// conservation for elastic spheres, momentum bookkeeping with Lees–Edwards
// boundaries, the random packing, collapse detection, bad input.
#include <gtest/gtest.h>

#include <tuple>

#include <utility>
#include <vector>

#include <algorithm>
#include <array>
#include <cmath>

#include "bagnold/ed/engine.hpp"
#include "bagnold/ed/initial_state.hpp"
#include "bagnold/ed/measurements/measurements.hpp"
#include "bagnold/ed/run.hpp"

namespace ed = bagnold::ed;
using ed::Vec3;

namespace {

std::unique_ptr<ed::Engine> make_engine(std::size_t n, double phi, double en, double et, double shear,
                                        std::uint64_t seed, ed::QueueKind queue = ed::QueueKind::tournament_tree) {
  const Vec3 box = ed::box_for(n, phi);
  ed::Random rng(seed);
  const auto pos = ed::random_packing(n, box, rng);
  const auto state = ed::thermal_state(pos, box, 1.0, shear, rng);
  ed::EngineConfig c;
  c.shear = shear;
  c.restitution = {en, et};
  c.box = box;
  c.queue = queue;
  return std::make_unique<ed::Engine>(c, state);
}

double kinetic_energy(const ed::Engine& e) {
  double k = 0;
  for (std::size_t i = 0; i < e.size(); ++i)
    k += 0.5 * ed::norm2(e.velocity(i)) + 0.5 * ed::kMomentOfInertia * ed::norm2(e.spin(i));
  return k;
}

}  // namespace

TEST(Packing, NoOverlapsUpToPhi062) {
  for (double phi : {0.3, 0.55, 0.62}) {
    const std::size_t n = 500;
    const Vec3 box = ed::box_for(n, phi);
    ed::Random rng(42);
    const auto r = ed::random_packing(n, box, rng);
    double closest = 10;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        Vec3 d = r[i] - r[j];
        for (int k = 0; k < 3; ++k) d[k] -= box[k] * std::nearbyint(d[k] / box[k]);
        closest = std::min(closest, ed::norm(d));
      }
    EXPECT_GE(closest, 1.0) << "phi " << phi;
  }
}

TEST(Packing, PhiOutOfRangeIsRejected) {
  ed::Random rng(1);
  try {
    ed::random_packing(500, ed::box_for(500, 0.65), rng);
    FAIL() << "no error";
  } catch (const ed::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("0 < phi <= 0.62"), std::string::npos) << e.what();
  }
}

TEST(ValidateState, DetectsAPlantedOverlap) {
  const Vec3 box{8, 8, 8};
  std::vector<ed::ParticleState> s;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) s.push_back({{2.0 * i + 0.5, 2.0 * j + 0.5, 2.0 * k + 0.5}, {0.1, 0, 0}, {}});
  s[1].r = s[0].r + Vec3{0.9, 0, 0};  // overlap 0.1
  ed::EngineConfig c;
  c.box = box;
  ed::Engine e(c, s);
  const auto rep = e.validate_state();
  EXPECT_FALSE(rep.ok());
  EXPECT_EQ(rep.overlaps, 1u);
  EXPECT_NEAR(rep.max_overlap, 0.1, 1e-12);
  const auto fast = e.validate_state(1e-9, false);
  EXPECT_EQ(fast.overlaps, 1u);
}

// Elastic smooth (e_t = -1) and elastic perfectly rough (e_t = +1) spheres:
// total kinetic energy (translation + rotation) is conserved by every
// collision, so over 1e6 collisions it may only drift by round-off
// (~1e-16 per collision as a random walk: ~1e-13; bound 1e-10).
TEST(EngineElastic, EnergyConservedOverAMillionCollisions) {
  for (double et : {-1.0, 1.0}) {
    auto e = make_engine(500, 0.45, 1.0, et, 0.0, 3);
    const double e0 = kinetic_energy(*e);
    for (int chunk = 1; chunk <= 10; ++chunk) {
      ASSERT_TRUE(e->run(100000u * static_cast<unsigned>(chunk)));
      const auto rep = e->validate_state();
      ASSERT_TRUE(rep.ok()) << rep.describe();
    }
    EXPECT_EQ(e->collisions(), 1000000u);
    EXPECT_NEAR(kinetic_energy(*e) / e0, 1.0, 1e-10) << "e_t = " << et;
  }
}

// Lees–Edwards: collisions conserve momentum exactly; the only change of the
// total momentum is the x momentum handed over at the sheared boundary
// (gammadot L_y per crossing), which the engine books separately.
TEST(EngineLeesEdwards, MomentumConservedAndInvariantsHold) {
  auto e = make_engine(500, 0.5, 0.9, 0.9, 1.0, 4);
  Vec3 p0;
  for (std::size_t i = 0; i < e->size(); ++i) p0 += e->velocity(i);
  for (int chunk = 1; chunk <= 20; ++chunk) {
    ASSERT_TRUE(e->run(10000u * static_cast<unsigned>(chunk)));
    const auto rep = e->validate_state();
    ASSERT_TRUE(rep.ok()) << "after " << e->collisions() << " collisions: " << rep.describe();
  }
  Vec3 p1;
  for (std::size_t i = 0; i < e->size(); ++i) p1 += e->velocity(i);
  EXPECT_GT(std::abs(e->boundary_momentum_x()), 1.0);  // crossings did happen
  EXPECT_NEAR(p1.x - e->boundary_momentum_x(), p0.x, 1e-9);
  EXPECT_NEAR(p1.y, p0.y, 1e-9);
  EXPECT_NEAR(p1.z, p0.z, 1e-9);
  EXPECT_EQ(e->overlaps_at_contact(), 0u);
}

// The smallest box the sheared cell lists allow (6 cells along x) and a
// non-cubic box: the all-pairs prediction invariant and no overlaps.
TEST(EngineLeesEdwards, SmallestAndNonCubicBoxesKeepInvariants) {
  struct Case {
    std::size_t n;
    double phi;
    Vec3 aspect;
  };
  for (const Case& k : {Case{250, 0.55, {1, 1, 1}}, Case{1000, 0.5, {1, 1.5, 0.8}}}) {
    const Vec3 box = ed::box_for(k.n, k.phi, k.aspect);
    ed::Random rng(6);
    const auto pos = ed::random_packing(k.n, box, rng);
    ed::EngineConfig c;
    c.shear = 1.0;
    c.restitution = {0.9, 0.9};
    c.box = box;
    ed::Engine e(c, ed::thermal_state(pos, box, 1.0, 1.0, rng));
    for (int chunk = 1; chunk <= 10; ++chunk) {
      ASSERT_TRUE(e.run(5000u * static_cast<unsigned>(chunk)));
      const auto rep = e.validate_state();
      ASSERT_TRUE(rep.ok()) << "N = " << k.n << " after " << e.collisions() << ": " << rep.describe();
    }
    EXPECT_EQ(e.overlaps_at_contact(), 0u);
  }
}

// Both queues give the same event sequence (bitwise identical state).
TEST(EngineQueues, TreeAndLinearScanGiveIdenticalRuns) {
  auto a = make_engine(500, 0.55, 0.9, 0.9, 1.0, 5, ed::QueueKind::tournament_tree);
  auto b = make_engine(500, 0.55, 0.9, 0.9, 1.0, 5, ed::QueueKind::linear_scan);
  a->run(50000);
  b->run(50000);
  EXPECT_EQ(a->time(), b->time());
  for (std::size_t i = 0; i < a->size(); ++i) {
    const Vec3 ra = a->position(i), rb = b->position(i);
    ASSERT_EQ(ra.x, rb.x);
    ASSERT_EQ(ra.y, rb.y);
    ASSERT_EQ(ra.z, rb.z);
  }
}

// The candidate screen four at a time (AVX2, where the CPU has it) and two
// at a time give the same trajectory bit for bit: each vector lane does the
// scalar arithmetic exactly. Sheared rough (boundary cells with image shifts
// and interior cells without) and elastic smooth.
TEST(EngineVectors, WideAndNarrowGiveIdenticalRuns) {
  for (const auto& [en, et, shear] : {std::tuple{0.9, 0.9, 1.0}, std::tuple{1.0, -1.0, 0.0}}) {
    auto a = make_engine(500, 0.55, en, et, shear, 5, ed::QueueKind::tournament_tree);
    auto b = make_engine(500, 0.55, en, et, shear, 5, ed::QueueKind::tournament_tree);
    b->set_wide_vectors(false);
    EXPECT_FALSE(b->wide_vectors());
    a->run(50000);
    b->run(50000);
    ASSERT_EQ(a->events(), b->events());
    EXPECT_EQ(a->time(), b->time());
    for (std::size_t i = 0; i < a->size(); ++i) {
      const Vec3 ra = a->position(i), rb = b->position(i);
      ASSERT_EQ(ra.x, rb.x) << i;
      ASSERT_EQ(ra.y, rb.y) << i;
      ASSERT_EQ(ra.z, rb.z) << i;
    }
  }
}

// The three candidate gathers (cells of up to 4 members, up to 8, and the
// general loop for more, which only overlapping states reach by themselves)
// give the same trajectory bit for bit: each lists a cell's members in the
// same order. Sheared rough and elastic smooth, as above.
TEST(EngineGather, FixedAndGeneralGathersGiveIdenticalRuns) {
  for (const auto& [en, et, shear] : {std::tuple{0.9, 0.9, 1.0}, std::tuple{1.0, -1.0, 0.0}}) {
    auto a = make_engine(500, 0.55, en, et, shear, 5);
    auto b = make_engine(500, 0.55, en, et, shear, 5);
    auto c = make_engine(500, 0.55, en, et, shear, 5);
    ASSERT_LE(a->cell_capacity(), 4u);
    b->reserve_cell_capacity(6);
    c->reserve_cell_capacity(12);
    EXPECT_EQ(b->cell_capacity(), 6u);
    EXPECT_EQ(c->cell_capacity(), 12u);
    a->run(50000);
    b->run(50000);
    c->run(50000);
    ASSERT_LE(a->cell_capacity(), 4u);  // a kept the narrowest gather throughout
    ASSERT_EQ(a->events(), b->events());
    ASSERT_EQ(a->events(), c->events());
    EXPECT_EQ(a->time(), b->time());
    EXPECT_EQ(a->time(), c->time());
    for (std::size_t i = 0; i < a->size(); ++i) {
      const Vec3 ra = a->position(i), rb = b->position(i), rc = c->position(i);
      ASSERT_EQ(ra.x, rb.x) << i;
      ASSERT_EQ(ra.y, rb.y) << i;
      ASSERT_EQ(ra.z, rb.z) << i;
      ASSERT_EQ(ra.x, rc.x) << i;
      ASSERT_EQ(ra.y, rc.y) << i;
      ASSERT_EQ(ra.z, rc.z) << i;
    }
    EXPECT_TRUE(c->validate_state().ok()) << c->validate_state().describe();
  }
}

TEST(EngineCollapse, StronglyInelasticCoolingEndsAsCollapsedNotHang) {
  ed::RunConfig c;
  c.n = 500;
  c.phi = 0.4;
  c.en = 0.05;
  c.et = -1.0;
  c.shear = 0.0;
  c.equilibrate = 0;
  c.average = 2000;
  c.blocks = 4;
  c.rdf = false;
  ed::Run run(c);
  while (!run.advance(100000)) {
  }
  const auto s = run.summary();
  EXPECT_EQ(s.status, bagnold::schema::Status::collapsed);
  EXPECT_NE(s.reason.find("collapse"), std::string::npos) << s.reason;
  // An estimate only from completed blocks: none is NaN ("not measured"), never a number.
  EXPECT_TRUE(s.blocks > 0 ? std::isfinite(s.T.mean) : std::isnan(s.T.mean)) << s.blocks;
}

TEST(RunConfig, BadInputNamesValueAndRange) {
  auto message = [](ed::RunConfig c) {
    try {
      ed::check_run_config(c);
    } catch (const ed::InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::vector<std::pair<void (*)(ed::RunConfig&), const char*>> cases = {
      {[](ed::RunConfig& c) { c.phi = 0.7; }, "phi = 0.7 is outside the valid range 0 < phi <= 0.62"},
      {[](ed::RunConfig& c) { c.en = 0; }, "e_n = 0 is outside"},
      {[](ed::RunConfig& c) { c.et = 1.5; }, "e_t = 1.5 is outside the valid range -1 <= e_t <= 1"},
      {[](ed::RunConfig& c) { c.n = 50; }, "too small"},
      {[](ed::RunConfig& c) { c.shear = -1; }, "shear rate = -1"},
  };
  for (const auto& [bad, expected] : cases) {
    ed::RunConfig c;
    bad(c);
    EXPECT_NE(message(c).find(expected), std::string::npos) << message(c);
  }
}

// TC model (Luding & McNamara 1998): a collision less than t_c after either
// partner's previous one is elastic and smooth. With t_c longer than the run
// every particle's second and later collisions conserve energy exactly.
TEST(EngineTc, CollisionsWithinTcAreElastic) {
  const std::size_t n = 500;
  const Vec3 box = ed::box_for(n, 0.3);
  ed::Random rng(12);
  const auto pos = ed::random_packing(n, box, rng);
  ed::EngineConfig c;
  c.box = box;
  c.restitution = {0.5, 0.0};
  c.tc = 1e6;
  ed::Engine e(c, ed::thermal_state(pos, box, 1.0, 0.0, rng));
  ed::CollisionAccumulator acc;
  e.add_observer(&acc);
  ASSERT_TRUE(e.run(20000));
  const double e1 = kinetic_energy(e);
  const auto first = acc.collisions() - acc.tc_collisions();  // at most one per particle pair start
  EXPECT_LE(first, n);
  ASSERT_TRUE(e.run(120000));
  EXPECT_NEAR(kinetic_energy(e) / e1, 1.0, 1e-11);
  EXPECT_EQ(acc.collisions() - acc.tc_collisions(), first);
}

// The g(r) fast path (positions once, one Lees–Edwards offset) gives exactly
// the pair separations of separation(i, j), across the sheared boundary too.
TEST(EngineSeparation, BatchMinimumImageIsBitwiseEqualToSeparation) {
  auto e = make_engine(500, 0.55, 0.9, 0.9, 1.0, 7);
  e->run(20000);
  const auto pos = e->positions();
  const double offset = e->lees_edwards_offset();
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < e->size(); ++i)
    for (std::size_t j = 0; j < e->size(); ++j) {
      if (i == j) continue;
      const Vec3 a = e->minimum_image(pos[i] - pos[j], offset), b = e->separation(i, j);
      if (!(a.x == b.x && a.y == b.y && a.z == b.z)) ++mismatches;
    }
  EXPECT_EQ(mismatches, 0u);
  EXPECT_TRUE(e->validate_state().ok());
}
