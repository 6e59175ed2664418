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
#include "lmp_runner.hpp"

namespace bd = bagnold::diagnostics;
using bagnold::test::run_lmp;

namespace {

constexpr double kPi = 3.14159265358979323846;
using V = std::array<double, 3>;
V sub(V a, V b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(V a, V b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V cross(V a, V b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
V scale(double s, V a) { return {s * a[0], s * a[1], s * a[2]}; }

struct Measured {
  double en, et;
};

// From the final dump: extrapolate the free flight back to the instant of
// separation, take the contact normal there, and compare the contact-point
// velocity with the initial one (body 1 at speed v along -x, body 2 at rest).
Measured measure(const std::string& dump, double angle_deg, double speed) {
  std::istringstream in(dump);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("ITEM: ATOMS", 0) == 0) break;
  double a[2][10];
  for (auto& row : a)
    for (double& v : row) in >> v;
  // rows sorted by id: row 0 = atom 1 (the target, at rest initially), row 1 = atom 2 (projectile)
  const V x1{a[1][1], a[1][2], a[1][3]}, v1{a[1][4], a[1][5], a[1][6]}, w1{a[1][7], a[1][8], a[1][9]};
  const V x2{a[0][1], a[0][2], a[0][3]}, v2{a[0][4], a[0][5], a[0][6]}, w2{a[0][7], a[0][8], a[0][9]};
  const V r0 = sub(x1, x2), g = sub(v1, v2);
  const double A = dot(g, g), B = 2 * dot(r0, g), C = dot(r0, r0) - 1.0;
  const double t = (-B + std::sqrt(B * B - 4 * A * C)) / (2 * A) > (-B - std::sqrt(B * B - 4 * A * C)) / (2 * A)
                       ? (-B + std::sqrt(B * B - 4 * A * C)) / (2 * A)
                       : (-B - std::sqrt(B * B - 4 * A * C)) / (2 * A);
  V r{r0[0] + t * g[0], r0[1] + t * g[1], r0[2] + t * g[2]};
  const V n = scale(1 / std::sqrt(dot(r, r)), r);
  const V gc = sub(g, cross(scale(0.5, V{w1[0] + w2[0], w1[1] + w2[1], w1[2] + w2[2]}), n));
  const double ang = angle_deg * kPi / 180;
  const V n_in{std::cos(ang), std::sin(ang), 0}, g_in{-speed, 0, 0};
  Measured m{};
  m.en = -dot(gc, n) / dot(g_in, n_in);
  const V gt_in = sub(g_in, scale(dot(g_in, n_in), n_in));
  const V gt_out = sub(gc, scale(dot(gc, n), n));
  m.et = dot(gt_in, gt_in) > 0 ? -dot(gt_out, gt_in) / dot(gt_in, gt_in) : std::nan("");
  return m;
}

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
    const auto m = measure(bagnold::test::read_text(run.dir + "/collision_after.txt"), c.angle, c.speed);
    const auto expect = bd::verlet_collision(model, dt, c.angle * kPi / 180, c.speed, phase);
    EXPECT_NEAR(m.en, expect.en, 1e-7) << "phase " << phase;
    if (c.angle > 0) EXPECT_NEAR(m.et, expect.et, 1e-7) << "phase " << phase;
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
  if (c.angle > 0) EXPECT_NEAR(uniform.et, 0.9, tol);
}

INSTANTIATE_TEST_SUITE_P(
    TwoSpheres, Collision,
    ::testing::Values(Case{2e5, false, 0, 1}, Case{2e5, false, 30, 1}, Case{2e5, false, 60, 1},
                      Case{2e5, true, 0, 1}, Case{2e5, true, 30, 1}, Case{2e5, true, 45, 1},
                      Case{2e5, true, 60, 1}, Case{2e5, true, 30, 0.3}, Case{2e5, true, 30, 3},
                      Case{2e8, false, 0, 1}, Case{2e8, false, 30, 1}, Case{2e8, false, 60, 1},
                      Case{2e8, true, 0, 1}, Case{2e8, true, 30, 1}, Case{2e8, true, 60, 1}));
