// Observers on hand-made inputs: Steinhardt Q6 of the 12 FCC bond directions
// is 0.57452 (Steinhardt, Nelson & Ronchetti, PRB 28, 784 (1983)), of
// isotropic normals ~ 1/sqrt(samples); the in-layer q6 of a hexagonal layer is
// 1; the exponential contact fit recovers a known g_c from exact bin averages.
#include <gtest/gtest.h>

#include <cmath>

#include "bagnold/ed/initial_state.hpp"
#include "bagnold/ed/measurements/measurements.hpp"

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

// The quadratic-log fit: exact bin means of g = exp(c0 + c1 u + c2 u^2) come
// back to Simpson accuracy (1e-6), and so does a pure exponential (c2 = 0).
// Its error shrinks with the counts like 1/sqrt(counts).
TEST(ContactFit, QuadraticLogRecoversCurvedContactValue) {
  auto bins = [](double c0, double c1, double c2) {
    std::vector<double> g(60);
    for (int k = 0; k < 60; ++k) {  // fine trapezoid (1e5 points) as the reference bin mean
      const int n = 100000;
      double s = 0;
      for (int i = 0; i <= n; ++i) {
        const double u = k + static_cast<double>(i) / n;
        s += (i == 0 || i == n ? 0.5 : 1.0) * std::exp(c0 + c1 * u + c2 * u * u);
      }
      g[k] = s / n;
    }
    return g;
  };
  std::vector<double> counts(60, 1e6);
  for (auto [c1, c2] : {std::pair{-0.8, 0.12}, std::pair{-0.5, 0.0}, std::pair{-1.5, 0.3}}) {
    const auto g = bins(std::log(9.0), c1, c2);
    const auto fit = ed::contact_value_quadratic(g, counts, 5);
    EXPECT_NEAR(fit.value, 9.0, 1e-6 * 9.0) << c1 << " " << c2;
    EXPECT_GT(fit.error, 0.0);
    // The exponential fit is biased by the curvature (it is exact only for c2 = 0).
    if (c2 != 0.0) {
      EXPECT_GT(std::abs(ed::contact_value(g, counts, 4).value - 9.0), 0.01);
    }
  }
  const auto g = bins(std::log(9.0), -0.8, 0.12);
  const double e1 = ed::contact_value_quadratic(g, counts, 5).error;
  const double e2 = ed::contact_value_quadratic(g, std::vector<double>(60, 4e6), 5).error;
  EXPECT_NEAR(e1 / e2, 2.0, 1e-6);
}
