// Sheared rough inelastic spheres: Bagnold scaling (shared/SPEC.md: hard
// spheres have no time scale but 1/gammadot, so B_ij = sigma_ij/gammadot^2 and
// T/gammadot^2 are independent of gammadot): runs at gammadot = 1 and 3 with
// different seeds agree within 3 combined standard errors.
#include <gtest/gtest.h>

#include <cmath>

#include "bagnold/ed/run.hpp"

namespace ed = bagnold::ed;

namespace {
ed::RunSummary sheared(double shear, std::uint64_t seed) {
  ed::RunConfig c;
  c.n = 500;
  c.phi = 0.5;
  c.en = 0.9;
  c.et = 0.9;
  c.shear = shear;
  c.seed = seed;
  c.equilibrate = 300;
  c.average = 1500;
  c.blocks = 15;
  ed::Run run(c);
  while (!run.advance(1u << 22)) {
  }
  return run.summary();
}

void expect_same(const char* what, const ed::Estimate& a, const ed::Estimate& b) {
  const double sigma = std::sqrt(a.error * a.error + b.error * b.error);
  EXPECT_LT(std::abs(a.mean - b.mean), 3 * sigma)
      << what << ": " << a.mean << " +- " << a.error << " vs " << b.mean << " +- " << b.error;
  EXPECT_LT(sigma, 0.05 * std::abs(a.mean)) << what << ": errors too large for a meaningful test";
}
}  // namespace

TEST(Shear, BagnoldScalingGammadotOneAndThree) {
  const auto a = sheared(1.0, 31), b = sheared(3.0, 32);
  ASSERT_EQ(a.status, bagnold::schema::Status::complete);
  ASSERT_EQ(b.status, bagnold::schema::Status::complete);
  EXPECT_EQ(a.overlaps + b.overlaps, 0);
  expect_same("T", a.T, b.T);
  expect_same("B_xx", a.Bxx, b.Bxx);
  expect_same("B_yy", a.Byy, b.Byy);
  expect_same("B_zz", a.Bzz, b.Bzz);
  expect_same("B_xy", a.Bxy, b.Bxy);
  // Sign conventions (SPEC): compression-positive normal, B_xy > 0.
  EXPECT_GT(a.Byy.mean, 0);
  EXPECT_GT(a.Bxy.mean, 0);
}

// B_xx/B_yy from the blocks' ratios: the same ratio as B_xx/B_yy to within its
// error, and a smaller error than B_xx_err and B_yy_err propagated as if
// independent, because both normal stresses come from the same collisions
// (var(X/Y)/R^2 = var X/X^2 + var Y/Y^2 - 2 cov/(XY), cov > 0). Bagnold
// scaling: the ratio is the same at gammadot = 1 and 3.
TEST(Shear, NormalStressRatioKeepsTheCorrelation) {
  const auto a = sheared(1.0, 31), b = sheared(3.0, 32);
  for (const auto* s : {&a, &b}) {
    const double r = s->Bxx.mean / s->Byy.mean;
    const double independent = r * std::hypot(s->Bxx.error / s->Bxx.mean, s->Byy.error / s->Byy.mean);
    EXPECT_LT(std::abs(s->Bxx_over_Byy.mean - r), 3 * s->Bxx_over_Byy.error);
    // Measured 3.4x smaller at phi = 0.52 (docs/ed.md). Each of the three
    // errors carries its own AR(1) factor (schema::block_estimate), estimated
    // from 15 blocks and scattering by ~30 %: the test asks only for smaller.
    EXPECT_LT(s->Bxx_over_Byy.error, independent) << s->Bxx_over_Byy.error << " vs " << independent;
  }
  expect_same("B_xx/B_yy", a.Bxx_over_Byy, b.Bxx_over_Byy);
}
