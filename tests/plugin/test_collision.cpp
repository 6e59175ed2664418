// Two-sphere collisions through bagnold-lmp (tests/plugin/decks/collision.lmp):
// measured e_n, e_t against (1) the LAMMPS-sequence model of
// bagnold::diagnostics::verlet_collision at the same contact phase, which must
// agree to round-off (it is the same arithmetic), and (2) the targets.
//
// Tolerances against the targets, from the model (docs/accuracy.md):
//  - plain damping: velocity Verlet at dt = t_c/50 shifts e_n by -0.01..-0.12 %
//    depending on the contact phase and impact angle, e_t by up to +0.15 %:
//    |e - 0.9| < 2e-3.
//  - calibrated: exact (1e-6) at the calibration points (head-on e_n, 30 deg
//    e_t, speed 1); elsewhere the turning of the contact normal during the
//    contact (angle ~ v_t t_c / d, ∝ v k_n^-1/2: 1e-3 rad at k_n = 2e5 and
//    speed 1) is a property of the contact model, not of the time step:
//    k_n = 2e8: 1e-4 everywhere; k_n = 2e5: 1e-3 up to 45 deg and speed 1,
//    3e-3 beyond (60 deg, speed 3).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "bagnold/diagnostics/verlet_collision.hpp"
#include "bagnold/theory/contact.hpp"
#include "collision_measure.hpp"
#include "lmp_runner.hpp"

namespace bd = bagnold::diagnostics;
using bagnold::test::run_lmp;

namespace {

constexpr double kPi = 3.14159265358979323846;
using bagnold::test::measure_collision;

struct Case {
  double kn;
  bool calibrated;
  double angle;
  double speed;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << "kn=" << c.kn << (c.calibrated ? " calibrated" : " plain") << " angle=" << c.angle << " speed=" << c.speed;
}

class Collision : public ::testing::TestWithParam<Case> {};

}  // namespace

TEST_P(Collision, RestitutionMatchesModelAndTarget) {
  const Case c = GetParam();
  const auto exact = bagnold::theory::silbert_contact(c.kn, 0.9, 0.9);
  const double dt = exact.t_c / 50;
  bd::DampedContact model{exact.kn, exact.kt, exact.gamma_n, exact.gamma_t, false};
  if (c.calibrated) model = bd::calibrate_damping(model, dt, 0.9, 0.9);

  const double phases[] = {0.125, 0.375, 0.625, 0.875};
  double en_sum = 0, et_sum = 0;
  for (double phase : phases) {
    const auto run = run_lmp(std::string(BAGNOLD_DECKS) + "/collision.lmp",
                             {{"kn", std::to_string(c.kn)},
                              {"angle", std::to_string(c.angle)},
                              {"speed", std::to_string(c.speed)},
                              {"phase", std::to_string(phase)},
                              {"calibrated", c.calibrated ? "yes" : "no"}});
    ASSERT_EQ(run.exit_code, 0) << run.output;
    const auto m = measure_collision(bagnold::test::read_text(run.dir + "/collision_after.txt"), c.angle, c.speed);
    const auto expect = bd::verlet_collision(model, dt, c.angle * kPi / 180, c.speed, phase);
    EXPECT_NEAR(m.en, expect.en, 1e-7) << "phase " << phase;
    if (c.angle > 0) {
      EXPECT_NEAR(m.et, expect.et, 1e-7) << "phase " << phase;
    }
    en_sum += m.en;
    et_sum += m.et;
  }
  // LAMMPS equals the model phase by phase (checked above), so the uniform
  // average over contact phases -- what a flow samples -- is the model's.
  // (The contact lasts 49 steps for phases within ~0.07 of a step boundary
  // and 50 otherwise: e_n = 0.9036 vs 0.8997 at dt = t_c/50, the 0.9036
  // quoted in the issue is that 49-step window.)
  const auto uniform = bd::verlet_collision_mean(model, dt, c.angle * kPi / 180, c.speed, 64);
  std::printf("TABLE kn=%g mode=%s angle=%g speed=%g lammps4: e_n=%.5f e_t=%.5f uniform: e_n=%.5f e_t=%.5f\n", c.kn,
              c.calibrated ? "calibrated" : "plain", c.angle, c.speed, en_sum / 4,
              c.angle > 0 ? et_sum / 4 : std::nan(""), uniform.en, c.angle > 0 ? uniform.et : std::nan(""));
  double tol = 2e-3;  // plain
  if (c.calibrated) {
    const bool gentle = c.angle <= 45 && c.speed <= 1.0;
    tol = c.kn >= 2e8 ? 1e-4 : (gentle ? 1e-3 : 3e-3);
  }
  EXPECT_NEAR(uniform.en, 0.9, tol);
  if (c.angle > 0) {
    EXPECT_NEAR(uniform.et, 0.9, tol);
  }
}

INSTANTIATE_TEST_SUITE_P(
    TwoSpheres, Collision,
    ::testing::Values(Case{2e5, false, 0, 1}, Case{2e5, false, 30, 1}, Case{2e5, false, 60, 1},
                      Case{2e5, true, 0, 1}, Case{2e5, true, 30, 1}, Case{2e5, true, 45, 1},
                      Case{2e5, true, 60, 1}, Case{2e5, true, 30, 0.3}, Case{2e5, true, 30, 3},
                      Case{2e8, false, 0, 1}, Case{2e8, false, 30, 1}, Case{2e8, false, 60, 1},
                      Case{2e8, true, 0, 1}, Case{2e8, true, 30, 1}, Case{2e8, true, 60, 1}));
