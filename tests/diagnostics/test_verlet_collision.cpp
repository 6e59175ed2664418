// The LAMMPS-sequence binary collision and the calibrated damping.
#include <gtest/gtest.h>

#include <cmath>

#include "bagnold/diagnostics/verlet_collision.hpp"
#include "bagnold/theory/contact.hpp"

namespace bd = bagnold::diagnostics;

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
bd::DampedContact exact(double kn) {
  const auto c = bagnold::theory::silbert_contact(kn, 0.9, 0.9);
  return {c.kn, c.kt, c.gamma_n, c.gamma_t, false};
}
double t_c(double kn) { return bagnold::theory::silbert_contact(kn, 0.9, 0.9).t_c; }
}  // namespace

TEST(VerletCollision, FineStepRecoversExactRestitution) {
  // dt = t_c/2000: the integration error O(dt/t_c) is below 1e-4. Slow
  // impact (0.01): the geometric effect of an oblique contact (the normal
  // turns by ~ v_t t_c / d during the contact, 1e-3 at k_n = 2e5 and speed 1,
  // shifting e_t by +1.4e-3) is then negligible.
  for (double kn : {2e5, 2e8}) {
    const auto r = bd::verlet_collision_mean(exact(kn), t_c(kn) / 2000, 30 * kDeg, 0.01, 4);
    EXPECT_NEAR(r.en, 0.9, 1e-4) << kn;
    EXPECT_NEAR(r.et, 0.9, 2e-4) << kn;
  }
}

TEST(VerletCollision, PlainDampingAtFiftyStepsIsOffByAFewTenthsOfAPercent) {
  // Measured in LAMMPS (tests/plugin): at dt = t_c/50 the exact-integration
  // damping gives e_n = 0.8996-0.8998 for generic contact phases (0.9036 for
  // the special phase where the contact starts exactly on a step).
  const auto r = bd::verlet_collision_mean(exact(2e5), t_c(2e5) / 50, 0.0);
  EXPECT_NEAR(r.en, 0.8999, 5e-4);
  EXPECT_GT(std::fabs(r.en - 0.9), 1e-5);
  EXPECT_NEAR(r.steps, 50.0, 1.0);
}

TEST(VerletCollision, CalibrationHitsTargetsAtItsDt) {
  for (double kn : {2e5, 2e8}) {
    const double dt = t_c(kn) / 50;
    const auto cal = bd::calibrate_damping(exact(kn), dt, 0.9, 0.9);
    const auto head_on = bd::verlet_collision_mean(cal, dt, 0.0);
    const auto oblique = bd::verlet_collision_mean(cal, dt, 30 * kDeg);
    EXPECT_NEAR(head_on.en, 0.9, 1e-6) << kn;
    EXPECT_NEAR(oblique.et, 0.9, 1e-6) << kn;
  }
}

TEST(VerletCollision, LimitDampingRaisesRestitution) {
  // No attractive normal force: the contact ends later, e_n rises by ~0.2 %.
  auto c = exact(2e5);
  const double dt = t_c(2e5) / 50;
  const double plain = bd::verlet_collision_mean(c, dt, 0.0).en;
  c.limit_damping = true;
  const double limited = bd::verlet_collision_mean(c, dt, 0.0).en;
  EXPECT_GT(limited - plain, 1e-3);
  EXPECT_LT(limited - plain, 4e-3);
}

TEST(VerletCollision, UnreachableTargetThrows) {
  EXPECT_THROW(bd::calibrate_damping(exact(2e5), t_c(2e5) / 50, 0.0, 0.9), std::invalid_argument);
}
