// ED at the extremes of issue 6: e_n -> 1, strongly inelastic (e_n = 0.5,
// 0.1), phi = 0.60-0.63, smooth (e_t = -1) and perfectly rough (e_t = +1)
// spheres, all sheared. Each gives a finite result with status `complete` or
// a clear `collapsed` status, never a hang, NaN or overlap. Numbers and the
// commands behind them: docs/accuracy.md "ED extremes".
//
// Physics checked where a run completes: the energy balance of steady simple
// shear, shear work = dissipation, i.e. -sigma_xy gammadot = Gamma, which in
// Bagnold units reads `dissipation == B_xy` (exact in a steady state; e.g.
// Lun, Savage, Jeffrey & Chepurniy, J. Fluid Mech. 140, 223 (1984), eq. for
// the fluctuation energy). The collisional stress and the energy loss are
// accumulated independently, so a wrong stress, sign or a non-steady state
// (energy still growing) fails it. Tolerance: 3 block standard errors of B_xy
// (the dissipation has the same fluctuations, correlated, so this is loose but
// still ~3 % of B_xy).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "bagnold/ed/error.hpp"
#include "bagnold/ed/run.hpp"

namespace ed = bagnold::ed;

namespace {
ed::RunSummary run(double phi, double en, double et, double equilibrate, double average, double tc = 0.0,
                   std::uint64_t seed = 1) {
  ed::RunConfig c;
  c.n = 500;
  c.phi = phi;
  c.en = en;
  c.et = et;
  c.shear = 1.0;
  c.tc = tc;
  c.seed = seed;
  c.equilibrate = equilibrate;
  c.average = average;
  c.blocks = 10;
  c.rdf = false;
  ed::Run r(c);
  while (!r.advance(1u << 22)) {
  }
  return r.summary();
}

void expect_finite(const ed::RunSummary& s) {
  for (const auto* e : {&s.T, &s.Trot, &s.Bxx, &s.Byy, &s.Bzz, &s.Bxy, &s.gc_collision}) {
    EXPECT_TRUE(std::isfinite(e->mean));
    EXPECT_TRUE(std::isfinite(e->error));
  }
  EXPECT_TRUE(std::isfinite(s.dissipation));
  EXPECT_EQ(s.overlaps, 0) << "max overlap " << s.max_overlap;
}

// A complete steady run: finite, no overlap, B_xy > 0, error bars below 5 %
// (10 % for the clustered e_n = 0.1 flow) so the test is meaningful, shear
// work = dissipation within 3 sigma.
void expect_steady(const ed::RunSummary& s, const std::string& what, double max_rel_error = 0.05) {
  SCOPED_TRACE(what);
  ASSERT_EQ(s.status, bagnold::schema::Status::complete) << s.reason;
  expect_finite(s);
  EXPECT_GT(s.Bxy.mean, 0.0);
  EXPECT_GT(s.Byy.mean, 0.0);
  EXPECT_LT(s.Bxy.error, max_rel_error * s.Bxy.mean);
  EXPECT_LT(std::abs(s.dissipation - s.Bxy.mean), 3.0 * s.Bxy.error)
      << "dissipation " << s.dissipation << " vs B_xy " << s.Bxy.mean << " +- " << s.Bxy.error;
  EXPECT_EQ(s.ordered, s.Q6 > 0.05);
}
}  // namespace

// e_n = e_t -> 1: T and B grow (theory: like 1/(1-e)), the run stays exact and
// the structure tends to equilibrium: g_c from the collision rate approaches
// the equilibrium value at phi = 0.55 (Torquato 1995, SPEC: g = 9.486; the
// formula is a fit good to a few per cent, so 5 %).
TEST(EdExtremes, NearlyElasticShearIsSteadyAndTendsToEquilibriumStructure) {
  const auto a = run(0.55, 0.99, 0.99, 3000, 3000);
  const auto b = run(0.55, 0.999, 0.999, 5000, 5000);
  expect_steady(a, "e = 0.99");
  expect_steady(b, "e = 0.999");
  EXPECT_GT(b.T.mean, 5.0 * a.T.mean);
  EXPECT_GT(b.Byy.mean, 5.0 * a.Byy.mean);
  const double torquato = 9.486044834440253;
  EXPECT_NEAR(b.gc_collision.mean / torquato, 1.0, 0.05) << b.gc_collision.mean;
  EXPECT_GT(a.gc_collision.mean, b.gc_collision.mean);  // shear raises g_c above equilibrium
}

// e_n -> 1 at fixed e_t = 0.9: tangential dissipation keeps T finite.
TEST(EdExtremes, NearlyElasticNormalWithRoughDissipationIsSteady) {
  expect_steady(run(0.55, 0.999, 0.9, 2000, 2000), "e_n = 0.999, e_t = 0.9");
}

// Strongly inelastic: e_n = 0.5 still flows at phi = 0.45 and 0.55; e_n = 0.1
// collapses (status `collapsed`, reason named, finite) and the TC model
// (Luding & McNamara 1998) lets it continue.
TEST(EdExtremes, StronglyInelasticCollapsesOrContinuesWithTc) {
  expect_steady(run(0.45, 0.5, 0.9, 2000, 2000), "e_n = 0.5, phi = 0.45");
  const auto half = run(0.55, 0.5, 0.9, 2000, 2000);
  ASSERT_EQ(half.status, bagnold::schema::Status::complete) << half.reason;
  expect_finite(half);  // strongly clustered: the balance is checked at 0.45 and with TC
  for (double phi : {0.45, 0.55}) {
    SCOPED_TRACE(phi);
    const auto c = run(phi, 0.1, 0.9, 2000, 2000);
    EXPECT_EQ(c.status, bagnold::schema::Status::collapsed);
    EXPECT_NE(c.reason.find("collapse"), std::string::npos) << c.reason;
    EXPECT_TRUE(std::isfinite(c.T.mean));
    EXPECT_EQ(c.overlaps, 0);
    const auto t = run(phi, 0.1, 0.9, 2000, 2000, 1e-4);
    expect_steady(t, "e_n = 0.1 with t_c = 1e-4", 0.1);
    EXPECT_GT(t.tc_fraction, 0.05);
    EXPECT_LT(t.tc_fraction, 1.0);
  }
}

// phi = 0.60-0.62: the packing builds; without TC the sheared run jams or
// collapses (a clear status, never averaged silently); with TC it completes
// and Q6 tells whether it ordered. phi = 0.63 is refused with the range.
TEST(EdExtremes, DensestPackingsJamOrCompleteWithTcAndPhi063IsRefused) {
  for (double phi : {0.60, 0.62}) {
    SCOPED_TRACE(phi);
    const auto s = run(phi, 0.9, 0.9, 2000, 2000);
    EXPECT_EQ(s.status, bagnold::schema::Status::collapsed);
    EXPECT_TRUE(s.reason.find("jammed") != std::string::npos || s.reason.find("collapse") != std::string::npos)
        << s.reason;
    EXPECT_EQ(s.overlaps, 0);
  }
  const auto t = run(0.60, 0.9, 0.9, 2000, 2000, 1e-4);
  expect_steady(t, "phi = 0.60 with t_c = 1e-4");
  EXPECT_LT(t.gc_collision.mean, ed::kJammedContactValue);
  ed::RunConfig c;
  c.phi = 0.63;
  try {
    ed::check_run_config(c);
    ADD_FAILURE() << "phi = 0.63 accepted";
  } catch (const ed::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("phi = 0.63 is outside the valid range 0 < phi <= 0.62"), std::string::npos)
        << e.what();
  }
}

// Smooth spheres (e_t = -1) never change a spin: T_rot keeps its initial value
// exactly (every block the same). Perfectly rough (e_t = +1) spheres dissipate
// only through e_n. Both are steady with the energy balance.
TEST(EdExtremes, SmoothAndPerfectlyRoughShear) {
  const auto smooth = run(0.55, 0.9, -1.0, 2000, 2000);
  expect_steady(smooth, "e_t = -1");
  EXPECT_LT(smooth.Trot.error, 1e-12 * smooth.Trot.mean);
  const auto rough = run(0.55, 0.9, 1.0, 2000, 2000);
  expect_steady(rough, "e_t = +1");
  EXPECT_GT(rough.Trot.error, 0.0);
  // Rough spheres exchange energy with the spins (T_rot moves off its
  // initial gammadot^2), smooth ones cannot.
  EXPECT_GT(std::abs(rough.Trot.mean - 1.0), 10.0 * rough.Trot.error);
}

// Elastic spheres under shear (e_n = 1 with e_t = +1 or -1) dissipate nothing:
// no steady state exists and T grows without bound (the shear work heats the
// system). The run must say so instead of reporting averages as a result;
// nearly elastic e_n = 0.999 still balances its shear work and stays complete.
TEST(EdExtremes, ElasticShearHeatsAndIsNotASteadyState) {
  for (const double et : {1.0, -1.0}) {
    const auto s = run(0.55, 1.0, et, 500, 2000);
    SCOPED_TRACE("e_t = " + std::to_string(et));
    EXPECT_EQ(s.status, bagnold::schema::Status::no_steady_state) << s.reason;
    EXPECT_NE(s.reason.find("heating"), std::string::npos) << s.reason;
    EXPECT_LT(s.dissipation, 1e-9 * s.Bxy.mean);  // energy conserved to round-off
  }
  // T needs thousands of collisions per particle to grow to its steady ~300
  // gammadot^2 d^2 at e = 0.999 (docs/accuracy.md "ED: the extremes").
  const auto nearly = run(0.55, 0.999, 0.999, 5000, 5000);
  EXPECT_EQ(nearly.status, bagnold::schema::Status::complete) << nearly.reason;
}

// A collapse in progress (phi = 0.577, N = 500, seed 1; the study's collapse
// threshold lies between 0.57 and 0.58) was reported complete with
// B_yy = 7e4 +- 3e4 at the study's lengths. Its stress bursts break the
// energy balance long before any particle meets the collapse criterion:
// after 1e4 + 1e4 collisions per particle the dissipation is 0.56 of B_xy (and
// 0.017 after 2e4 + 2e4). Below the threshold (phi = 0.55) they balance to
// 0.2 %. At phi = 0.57 itself windows of either kind occur (0.96 over the
// study's 2e4 + 2e4, 0.28 over 1e4 + 1e4 with 10 blocks): the state there is
// intermittent, and a run is only reported complete when its window balanced.
TEST(EdExtremes, CollapseInProgressIsNotASteadyState) {
  const auto collapsing = run(0.577, 0.9, 0.9, 10000, 10000);
  EXPECT_EQ(collapsing.status, bagnold::schema::Status::no_steady_state) << collapsing.reason << " dissipation " << collapsing.dissipation
                                                  << " B_xy " << collapsing.Bxy.mean;
  EXPECT_NE(collapsing.reason.find("energy balance fails"), std::string::npos) << collapsing.reason;
  const auto steady = run(0.55, 0.9, 0.9, 5000, 5000);
  EXPECT_EQ(steady.status, bagnold::schema::Status::complete) << steady.reason;
  EXPECT_NEAR(steady.dissipation / steady.Bxy.mean, 1.0, 0.02);
}
