// The LAMMPS-sequence binary collision and the calibrated damping.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "bagnold/diagnostics/silbert_setup.hpp"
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

TEST(SilbertSetup, ArgumentsDefaultsAndTheContactBothEnginesGet) {
  const auto a = bd::parse_silbert_args({"kn", "2e5", "en", "0.9"});
  EXPECT_EQ(a.et, 0.9);  // = en
  EXPECT_NEAR(a.kt_ratio, 2.0 / 7.0, 1e-16);
  EXPECT_EQ(a.xmu, 1e4);
  EXPECT_NEAR(bd::parse_silbert_args({"kn", "1", "en", "1", "kt_ratio", "1/2"}).kt_ratio, 0.5, 1e-16);
  const auto s = bd::silbert_setup(a, 123.0);
  const auto theory = bagnold::theory::silbert_contact(2e5, 0.9, 0.9);
  EXPECT_EQ(s.contact.gamma_n, theory.gamma_n);
  EXPECT_EQ(s.contact.gamma_t, theory.gamma_t);
  EXPECT_DOUBLE_EQ(s.dt, theory.t_c / 50.0);  // timestep yes: dt = t_c / dt_fraction, not the engine's
  EXPECT_EQ(bd::silbert_setup(bd::parse_silbert_args({"kn", "2e5", "en", "0.9", "timestep", "no"}), 123.0).dt, 123.0);
  EXPECT_EQ(bd::silbert_dt_warning(a, s), "");
  const auto coarse = bd::parse_silbert_args({"kn", "2e5", "en", "0.9", "dt_fraction", "10"});
  EXPECT_NE(bd::silbert_dt_warning(coarse, bd::silbert_setup(coarse, 0.0)).find("exceeds t_c/25"), std::string::npos);
  auto message = [](const std::vector<std::string>& args) {
    try {
      bd::parse_silbert_args(args);
    } catch (const bd::ArgumentError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({"en", "0.9"}), "bagnold/silbert: missing required keyword kn (normal stiffness, > 0)");
  EXPECT_EQ(message({"kn", "2e5", "en", "0.9", "et"}), "bagnold/silbert: keyword et needs a value");
  EXPECT_EQ(message({"kn", "x", "en", "0.9"}), "bagnold/silbert: kn = x is not a number");
  EXPECT_EQ(message({"kn", "2e5", "en", "0.9", "kt_ratio", "1/0"}), "bagnold/silbert: kt_ratio 1/0 divides by zero");
  EXPECT_EQ(message({"kn", "2e5", "en", "0.9", "calibrated", "yes", "mass", "2"}),
            "bagnold/silbert: calibrated yes assumes mass 1 (reduced units); got mass 2");
}

// A contact the set-up's Verlet collision cannot resolve is refused, naming dt
// and t_c. Found by fuzzing the style arguments (tests/fuzz/corpus/style_args):
// kn = 2e51 gives dt = t_c/50 ~ 4e-28, a step that moves a sphere by less than
// round-off, so the spheres never met and every set-up collision ran out its
// 1e6 steps (with calibrated yes, minutes inside `pair_style bagnold/silbert`).
TEST(SilbertSetup, UnresolvableContactIsRefused) {
  auto refused = [](const std::vector<std::string>& args, double engine_dt) {
    try {
      bd::silbert_setup(bd::parse_silbert_args(args), engine_dt);
      return std::string("accepted");
    } catch (const bd::ArgumentError& e) {
      return std::string(e.what());
    }
  };
  EXPECT_NE(refused({"kn", "2e51", "en", "0.9"}, 1e-4).find("the contact needs 1e-12 <= dt"), std::string::npos);
  // timestep no: the engine's dt 1e-7 against t_c ~ 0.1 (kn = 500): 1e6 steps a contact.
  const auto slow = refused({"kn", "500", "en", "0.9", "timestep", "no"}, 1e-7);
  EXPECT_NE(slow.find("t_c/dt <= 1e5 (timestep no"), std::string::npos) << slow;
  // Found by the same fuzzer: kn = 2e-5 (en 0.4) overlaps by 158 d at the
  // set-up's speed; the spheres passed through each other and each collision
  // ran its 1e6 steps.
  const auto soft = refused({"kn", "2e-5", "en", ".4"}, 1e-4);
  EXPECT_NE(soft.find("kn = 2e-05: spheres meeting at sqrt(g d) would overlap by 158 d"), std::string::npos) << soft;
  // The studies' stiffest contact and a soft one at the engine's dt still set up.
  EXPECT_EQ(refused({"kn", "2e10", "en", "0.9"}, 1e-4), "accepted");
  EXPECT_EQ(refused({"kn", "2e5", "en", "0.9", "timestep", "no"}, 1e-4), "accepted");
}
