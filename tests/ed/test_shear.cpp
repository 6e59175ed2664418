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
  EXPECT_LT(std::abs(a.value - b.value), 3 * sigma)
      << what << ": " << a.value << " +- " << a.error << " vs " << b.value << " +- " << b.error;
  EXPECT_LT(sigma, 0.05 * std::abs(a.value)) << what << ": errors too large for a meaningful test";
}
}  // namespace

TEST(Shear, BagnoldScalingGammadotOneAndThree) {
  const auto a = sheared(1.0, 31), b = sheared(3.0, 32);
  ASSERT_EQ(a.status, "complete");
  ASSERT_EQ(b.status, "complete");
  EXPECT_EQ(a.overlaps + b.overlaps, 0u);
  expect_same("T", a.T, b.T);
  expect_same("B_xx", a.Bxx, b.Bxx);
  expect_same("B_yy", a.Byy, b.Byy);
  expect_same("B_zz", a.Bzz, b.Bzz);
  expect_same("B_xy", a.Bxy, b.Bxy);
  // Sign conventions (SPEC): compression-positive normal, B_xy > 0.
  EXPECT_GT(a.Byy.value, 0);
  EXPECT_GT(a.Bxy.value, 0);
}
