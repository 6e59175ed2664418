// The rough-sphere collision rule on single pairs (shared/SPEC.md "ED model";
// Walton & Braun 1986 / Lun 1991 rough-sphere model): post-collision normal and
// tangential contact velocities are exactly -e_n and -e_t times the incoming
// ones; momentum and angular momentum about the contact point are conserved;
// kinetic energy is conserved for e_n = 1, e_t = +-1.
#include <gtest/gtest.h>

#include "bagnold/ed/interactions/collision_rule.hpp"
#include "bagnold/ed/initial_state.hpp"

namespace ed = bagnold::ed;
using ed::Vec3;

namespace {

Vec3 random_unit(ed::Random& r) {
  Vec3 n{r.normal(), r.normal(), r.normal()};
  return n * (1.0 / ed::norm(n));
}

Vec3 contact_velocity(const Vec3& vi, const Vec3& wi, const Vec3& vj, const Vec3& wj, const Vec3& n) {
  return vi - vj - 0.5 * ed::cross(wi + wj, n);
}

double energy(const Vec3& vi, const Vec3& wi, const Vec3& vj, const Vec3& wj) {
  return 0.5 * (ed::norm2(vi) + ed::norm2(vj)) + 0.5 * ed::kMomentOfInertia * (ed::norm2(wi) + ed::norm2(wj));
}

}  // namespace

TEST(CollisionRule, ContactVelocitiesScaleExactlyByRestitution) {
  ed::Random rng(7);
  for (double en : {1.0, 0.9, 0.5, 0.01})
    for (double et : {-1.0, -0.3, 0.0, 0.9, 1.0})
      for (int trial = 0; trial < 200; ++trial) {
        const Vec3 n = random_unit(rng);
        Vec3 vi{rng.normal(), rng.normal(), rng.normal()}, vj{rng.normal(), rng.normal(), rng.normal()};
        Vec3 wi{3 * rng.normal(), 3 * rng.normal(), 3 * rng.normal()}, wj{3 * rng.normal(), 3 * rng.normal(), 3 * rng.normal()};
        // Make the pair approach: g.n < 0.
        if (ed::dot(vi - vj, n) > 0) std::swap(vi, vj);
        const Vec3 g = contact_velocity(vi, wi, vj, wj, n);
        const double gn = ed::dot(g, n);
        const Vec3 gt = g - gn * n;
        ed::apply_collision(n, {en, et}, vi, wi, vj, wj);
        const Vec3 g2 = contact_velocity(vi, wi, vj, wj, n);
        const double gn2 = ed::dot(g2, n);
        const Vec3 gt2 = g2 - gn2 * n;
        const double scale = ed::norm(g) + 1.0;
        EXPECT_NEAR(gn2, -en * gn, 1e-13 * scale);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(gt2[k], -et * gt[k], 1e-13 * scale);
      }
}

TEST(CollisionRule, ConservesMomentumAndAngularMomentumAboutContact) {
  ed::Random rng(8);
  for (int trial = 0; trial < 1000; ++trial) {
    const Vec3 n = random_unit(rng);
    const Vec3 ri = 0.5 * n, rj = -0.5 * n;  // contact point at the origin
    Vec3 vi{rng.normal(), rng.normal(), rng.normal()}, vj{rng.normal(), rng.normal(), rng.normal()};
    Vec3 wi{rng.normal(), rng.normal(), rng.normal()}, wj{rng.normal(), rng.normal(), rng.normal()};
    const Vec3 p0 = vi + vj;
    const Vec3 Li0 = ed::cross(ri, vi) + ed::kMomentOfInertia * wi;
    const Vec3 Lj0 = ed::cross(rj, vj) + ed::kMomentOfInertia * wj;
    ed::apply_collision(n, {0.7, 0.4}, vi, wi, vj, wj);
    const Vec3 p1 = vi + vj;
    // Each sphere's angular momentum about the contact point is conserved
    // separately (the impulse acts at that point).
    const Vec3 Li1 = ed::cross(ri, vi) + ed::kMomentOfInertia * wi;
    const Vec3 Lj1 = ed::cross(rj, vj) + ed::kMomentOfInertia * wj;
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(p1[k], p0[k], 1e-14 * 10);
      EXPECT_NEAR(Li1[k], Li0[k], 1e-14 * 10);
      EXPECT_NEAR(Lj1[k], Lj0[k], 1e-14 * 10);
    }
  }
}

TEST(CollisionRule, ElasticSmoothAndPerfectlyRoughConserveEnergy) {
  ed::Random rng(9);
  for (double et : {-1.0, 1.0})
    for (int trial = 0; trial < 1000; ++trial) {
      const Vec3 n = random_unit(rng);
      Vec3 vi{rng.normal(), rng.normal(), rng.normal()}, vj{rng.normal(), rng.normal(), rng.normal()};
      Vec3 wi{rng.normal(), rng.normal(), rng.normal()}, wj{rng.normal(), rng.normal(), rng.normal()};
      const double e0 = energy(vi, wi, vj, wj);
      ed::apply_collision(n, {1.0, et}, vi, wi, vj, wj);
      EXPECT_NEAR(energy(vi, wi, vj, wj), e0, 1e-14 * e0 * 10);
    }
}

TEST(CollisionRule, InelasticLossMatchesContactVelocityFormula) {
  // For identical spheres the loss is (m/4)(1 - e_n^2) g_n^2 + (m/4)(q/(1+q))(1 - e_t^2) |g_t|^2,
  // q = 2/5 (e.g. Luding et al., PRE 58, 3416 (1998)).
  ed::Random rng(10);
  for (int trial = 0; trial < 1000; ++trial) {
    const Vec3 n = random_unit(rng);
    Vec3 vi{rng.normal(), rng.normal(), rng.normal()}, vj{rng.normal(), rng.normal(), rng.normal()};
    Vec3 wi{rng.normal(), rng.normal(), rng.normal()}, wj{rng.normal(), rng.normal(), rng.normal()};
    const Vec3 g = contact_velocity(vi, wi, vj, wj, n);
    const double gn = ed::dot(g, n);
    const double gt2 = ed::norm2(g - gn * n);
    const double en = 0.8, et = 0.3;
    const double e0 = energy(vi, wi, vj, wj);
    ed::apply_collision(n, {en, et}, vi, wi, vj, wj);
    const double expected = 0.25 * (1 - en * en) * gn * gn + 0.25 * (2.0 / 7.0) * (1 - et * et) * gt2;
    EXPECT_NEAR(e0 - energy(vi, wi, vj, wj), expected, 1e-13 * (1 + e0));
  }
}
