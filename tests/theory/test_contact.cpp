// Linear spring-dashpot contact (Silbert et al., PRE 64, 051302, 2001).
// Closed forms for gamma_n, t_c and the SPEC table; tangential restitution of
// the sticking contact checked against a direct numerical integration.
#include <gtest/gtest.h>

#include <string>

#include <cmath>

#include "bagnold/theory/contact.hpp"
#include "bagnold/theory/error.hpp"

namespace t = bagnold::theory;

// SPEC's table, printed to 4-5 significant figures.
TEST(Contact, SpecTable) {
  struct Row { double kn, gn, gt, tc; };
  for (const Row& r : {Row{2e5, 42.40, 12.11, 4.97e-3}, Row{2e6, 134.1, 38.31, 1.57e-3},
                       Row{2e8, 1340.7, 383.1, 1.57e-4}}) {
    const auto c = t::silbert_contact(r.kn, 0.9, 0.9);
    EXPECT_NEAR(c.gamma_n / r.gn, 1.0, 5e-4) << r.kn;
    EXPECT_NEAR(c.gamma_t / r.gt, 1.0, 5e-4) << r.kn;
    EXPECT_NEAR(c.t_c / r.tc, 1.0, 2e-3) << r.kn;
    EXPECT_DOUBLE_EQ(c.kt, r.kn * 2.0 / 7.0);
  }
}

TEST(Contact, RestitutionRoundTrip) {
  for (double kn : {2e5, 2e8})
    for (double en : {0.1, 0.5, 0.9, 0.999, 1.0})
      EXPECT_NEAR(t::normal_restitution(kn, t::normal_damping(kn, en)), en, 1e-12);
}

// Integrate s'' + 2 beta s' + w0^2 s = 0 over t_c with RK4 at 1e5 steps; the
// closed form must agree to the integrator's error (~1e-12 here).
static double integrate_tangential(double kn, double kt, double gn, double gt) {
  const double meff = 0.5, mt = meff * 2.0 / 7.0;
  const double beta = 0.5 * gt * meff / mt, w2 = kt / mt;
  const double tc = t::contact_duration(kn, gn);
  const int steps = 100000;
  const double h = tc / steps;
  double s = 0, v = 1;
  auto acc = [&](double ss, double vv) { return -2 * beta * vv - w2 * ss; };
  for (int i = 0; i < steps; ++i) {
    const double k1s = v, k1v = acc(s, v);
    const double k2s = v + 0.5 * h * k1v, k2v = acc(s + 0.5 * h * k1s, v + 0.5 * h * k1v);
    const double k3s = v + 0.5 * h * k2v, k3v = acc(s + 0.5 * h * k2s, v + 0.5 * h * k2v);
    const double k4s = v + h * k3v, k4v = acc(s + h * k3s, v + h * k3v);
    s += h / 6 * (k1s + 2 * k2s + 2 * k3s + k4s);
    v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
  return -v;
}

TEST(Contact, TangentialRestitutionMatchesIntegration) {
  const double kn = 2e5, gn = t::normal_damping(kn, 0.9);
  for (double ratio : {2.0 / 7.0, 0.5, 0.1})
    for (double gt : {0.0, 5.0, 12.11, 100.0, 2000.0})
      EXPECT_NEAR(t::tangential_restitution(kn, ratio * kn, gn, gt),
                  integrate_tangential(kn, ratio * kn, gn, gt), 1e-9)
          << "kt/kn=" << ratio << " gamma_t=" << gt;
}

TEST(Contact, EqualPeriodsGiveEqualRestitution) {
  const double kn = 2e6, gn = t::normal_damping(kn, 0.9);
  EXPECT_DOUBLE_EQ(t::tangential_damping(kn, kn * 2.0 / 7.0, gn, 0.9), gn * 2.0 / 7.0);
  EXPECT_NEAR(t::tangential_restitution(kn, kn * 2.0 / 7.0, gn, gn * 2.0 / 7.0), 0.9, 1e-12);
}

TEST(Contact, TangentialDampingSolvesOtherTargets) {
  const double kn = 2e5, gn = t::normal_damping(kn, 0.9);
  for (double et : {0.05, 0.5, 0.8, 0.95}) {
    const double gt = t::tangential_damping(kn, kn * 2.0 / 7.0, gn, et);
    EXPECT_NEAR(t::tangential_restitution(kn, kn * 2.0 / 7.0, gn, gt), et, 1e-10) << et;
  }
}

TEST(Contact, SmoothAndUnreachableTangentialTargets) {
  const auto smooth = t::silbert_contact(2e5, 0.9, -1.0);
  EXPECT_EQ(smooth.kt, 0.0);
  EXPECT_EQ(smooth.gamma_t, 0.0);
  // With k_t = 2/7 k_n the undamped tangential spring reverses g_t slightly
  // less than fully, so e_t = 1 (and e_t <= 0) cannot be reached with e_n < 1.
  EXPECT_THROW(t::silbert_contact(2e5, 0.9, 1.0), t::InvalidInput);
  EXPECT_THROW(t::silbert_contact(2e5, 0.9, -0.5), t::InvalidInput);
  // Elastic normal contact: the periods match exactly and e_t = 1 is gamma_t = 0.
  const auto rough = t::silbert_contact(2e5, 1.0, 1.0);
  EXPECT_NEAR(rough.gamma_t, 0.0, 1e-9);
}

// k_t = k_n (the seed's Fig. 6): the tangential spring is faster than the
// normal contact, the undamped rebound is reversed (e_t(gamma_t = 0) =
// -0.920085), damping moves e_t up to ~0.018 (a scan over gamma_t of the
// closed form: tangential_restitution), and the message gives that range
// with its bounds in order.
TEST(Contact, StiffTangentialSpringNamesItsRangeInOrder) {
  try {
    t::silbert_contact(2e5, 0.9, 0.9, 1.0);
    ADD_FAILURE() << "e_t = 0.9 accepted with k_t = k_n";
  } catch (const t::InvalidInput& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("-0.920085 <= e_t <= 0.018"), std::string::npos) << m;
    EXPECT_EQ(m.find("0 < e_t <= -"), std::string::npos) << m;
  }
  try {
    t::silbert_contact(2e5, 0.9, 1.0);  // k_t = 2/7 k_n: the range is above 0
    ADD_FAILURE() << "e_t = 1 accepted";
  } catch (const t::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("0 < e_t <= 0."), std::string::npos) << e.what();
  }
}

TEST(Contact, TimestepAndCrossover) {
  EXPECT_DOUBLE_EQ(t::recommended_timestep(5e-3, 50), 1e-4);
  EXPECT_THROW(t::recommended_timestep(5e-3, 0.5), t::InvalidInput);
  // Round trip: at the crossover stiffness t_c nu_c = 1 exactly.
  for (double nu : {10.0, 55.0, 700.0}) {
    const double kn = t::crossover_stiffness(nu, 0.9);
    EXPECT_NEAR(t::contact_duration(kn, t::normal_damping(kn, 0.9)) * nu, 1.0, 1e-12);
  }
}

// The young-contact time of the collision-rate estimator: the elastic closed
// form atan(w W)/w, t_y -> W for short windows, and t_y -> the time of
// maximum overlap (delta' = 0: tan(w t) = 2 w / gamma_n) for long ones.
TEST(Contact, YoungContactTime) {
  const double kn = 2e5, w0 = std::sqrt(2.0 * kn);
  EXPECT_NEAR(t::young_contact_time(kn, 0.0, 1e-4) * w0, std::atan(1e-4 * w0), 1e-15);
  const double gn = t::normal_damping(kn, 0.9);
  const double tc = t::contact_duration(kn, gn), w = std::acos(-1.0) / tc;
  EXPECT_NEAR(t::young_contact_time(kn, gn, 1e-9 * tc) / (1e-9 * tc), 1.0, 1e-9);
  EXPECT_NEAR(t::young_contact_time(kn, gn, 1e9 * tc), std::atan(2.0 * w / gn) / w, 1e-9 * tc);
  EXPECT_THROW(t::young_contact_time(kn, gn, 0.0), t::InvalidInput);
  EXPECT_THROW(t::young_contact_time(kn, gn, -1e-4), t::InvalidInput);
}

TEST(Contact, BadInputsNameTheValue) {
  EXPECT_THROW(t::normal_damping(-1, 0.9), t::InvalidInput);
  EXPECT_THROW(t::normal_damping(2e5, 0.0), t::InvalidInput);
  EXPECT_THROW(t::normal_damping(2e5, 1.1), t::InvalidInput);
  EXPECT_THROW(t::silbert_contact(2e5, 0.9, 0.9, -1.0), t::InvalidInput);
  EXPECT_THROW(t::normal_restitution(2e5, 1e6), t::InvalidInput);
  try {
    t::normal_damping(-5, 0.9);
  } catch (const t::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("k_n = -5"), std::string::npos) << e.what();
  }
}
