// Observers on hand-made inputs: Steinhardt Q6 of the 12 FCC bond directions
// is 0.57452 (Steinhardt, Nelson & Ronchetti, PRB 28, 784 (1983)), of
// isotropic normals ~ 1/sqrt(samples); the in-layer q6 of a hexagonal layer is
// 1; the exponential contact fit recovers a known g_c from exact bin averages.
#include <gtest/gtest.h>

#include <cmath>

#include "bagnold/ed/initial_state.hpp"
#include "bagnold/ed/measurements.hpp"

namespace ed = bagnold::ed;
using ed::Vec3;

namespace {
void feed(ed::CollisionAccumulator& acc, const Vec3& n) {
  ed::CollisionRecord c{};
  c.normal = n;
  c.separation = n;
  acc.on_collision(c);
}
}  // namespace

TEST(OrderParameters, FccBondsGiveSteinhardtValue) {
  ed::CollisionAccumulator acc;
  const double s = 1.0 / std::sqrt(2.0);
  for (int a = 0; a < 3; ++a)
    for (int sa : {-1, 1})
      for (int sb : {-1, 1}) {
        Vec3 n;
        n[a] = sa * s;
        n[(a + 1) % 3] = sb * s;
        feed(acc, n);
      }
  EXPECT_NEAR(acc.Q6(), 0.57452, 5e-5);
}

TEST(OrderParameters, IsotropicNormalsGiveNearZero) {
  ed::CollisionAccumulator acc;
  ed::Random rng(3);
  const int samples = 100000;
  for (int k = 0; k < samples; ++k) {
    Vec3 n{rng.normal(), rng.normal(), rng.normal()};
    feed(acc, n * (1.0 / ed::norm(n)));
  }
  // The floor for random unit vectors is ~ 1/sqrt(samples) = 0.003.
  EXPECT_LT(acc.Q6(), 0.01);
  EXPECT_LT(acc.q6(), 0.02);  // ~ 1/sqrt(in-layer samples ~ 25 000)
}

TEST(OrderParameters, HexagonalLayerGivesInPlaneOne) {
  ed::CollisionAccumulator acc;
  for (int k = 0; k < 6; ++k) {
    const double phi = 0.3 + k * M_PI / 3.0;
    feed(acc, {std::cos(phi), 0.0, std::sin(phi)});
  }
  EXPECT_NEAR(acc.q6(), 1.0, 1e-12);
}

TEST(ContactFit, RecoversExponentialContactValue) {
  // Exact bin averages of g = 1 + 30 exp(-(r-1)/0.02) would not be a pure
  // exponential; a pure one must come back exactly.
  const double gc = 30.0, lambda = 0.02, w = 1.0 / 30.0;
  std::vector<double> g(60), counts(60, 1e6);
  for (int k = 0; k < 60; ++k)
    g[k] = gc * lambda / w * (std::exp(-k * w / lambda) - std::exp(-(k + 1) * w / lambda));
  const auto fit = ed::contact_value(g, counts, 4);
  EXPECT_NEAR(fit.value, gc, 1e-9 * gc);
  EXPECT_NEAR(fit.decay_length, lambda, 1e-9);
}
