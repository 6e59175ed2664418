// DE extremes through bagnold-lmp (numbers in docs/accuracy.md,
// "DE: the extremes"):
//  - binary collisions (tests/plugin/decks/collision.lmp) with e_t = -1
//    (smooth: bagnold/silbert sets k_t = gamma_t = 0, so no tangential force
//    at all) and e_t = +1 (perfectly rough: reachable only for e_n = 1, where
//    the undamped tangential spring's half period equals t_c; refused with a
//    clear message for e_n < 1);
//  - the quick chute (inputs/lammps/chute.lmp, 10 x 5 x 20 d, k_n = 2e5)
//    below repose (19 deg: status no-flow, B null, nothing NaN) and above the
//    steady range (28 deg: status accelerating, u_x rising);
//  - k_n = 2e8 at dt = t_c/50 over > 1e6 steps on a 5 x 5 x 6 d chute
//    segment: no lost atom, no NaN, no particle launched, and the
//    translational kinetic energy below the bound energy conservation sets.
// The chute cases are labelled lammps;slow (about a minute each on one
// free core); the collisions take seconds.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bagnold/diagnostics/verlet_collision.hpp"
#include "bagnold/theory/contact.hpp"
#include "collision_measure.hpp"
#include "lmp_runner.hpp"

namespace bd = bagnold::diagnostics;
using bagnold::test::run_lmp;

namespace {

constexpr double kPi = 3.14159265358979323846;
using Measured = bagnold::test::MeasuredCollision;

Measured collide(double kn, double en, double et, double angle, double phase, std::string* output = nullptr) {
  const auto run = run_lmp(std::string(BAGNOLD_DECKS) + "/collision.lmp",
                           {{"kn", std::to_string(kn)},
                            {"en", std::to_string(en)},
                            {"et", std::to_string(et)},
                            {"angle", std::to_string(angle)},
                            {"speed", "1.0"},
                            {"phase", std::to_string(phase)}});
  if (output != nullptr) *output = run.output;
  EXPECT_EQ(run.exit_code, 0) << run.output;
  if (run.exit_code != 0) return {std::nan(""), std::nan(""), std::nan("")};
  return bagnold::test::measure_collision(bagnold::test::read_text(run.dir + "/collision_after.txt"), angle, 1.0);
}

}  // namespace

// e_t = -1: bagnold/silbert sets k_t = gamma_t = 0 (theory::silbert_contact),
// so no tangential force acts: the spins stay exactly zero, and the
// tangential contact-point velocity is unchanged (e_t = -1) up to the turn of
// the line of centres during the contact, which the LAMMPS-sequence model
// reproduces to round-off (same check as test_collision.cpp: 1e-7). Against
// -1 itself: the turn is ~ v t_c / d (5e-3 at k_n = 2e5), which moves the
// measured e_t by its square times the angle factors: measured |e_t + 1| =
// 3.1e-6 at 30 deg and 9.2e-6 at 60 deg at 2e5, < 1e-7 at 2e8
// (docs/accuracy.md): tolerance 1e-4 (the square of the turn, 2.5e-5, x 4).
TEST(DeExtremes, SmoothSpheresKeepTheirTangentialVelocity) {
  for (double kn : {2e5, 2e8}) {
    const auto exact = bagnold::theory::silbert_contact(kn, 0.9, -1.0);
    ASSERT_EQ(exact.kt, 0.0);
    ASSERT_EQ(exact.gamma_t, 0.0);
    const bd::DampedContact model{exact.kn, 0.0, exact.gamma_n, 0.0, false};
    for (double angle : {30.0, 60.0}) {
      const auto m = collide(kn, 0.9, -1.0, angle, 0.375);
      const auto expect = bd::verlet_collision(model, exact.t_c / 50, angle * kPi / 180, 1.0, 0.375);
      EXPECT_EQ(m.max_spin, 0.0) << "kn " << kn << " angle " << angle;
      EXPECT_NEAR(m.et, expect.et, 1e-7) << "kn " << kn << " angle " << angle;
      EXPECT_NEAR(m.en, expect.en, 1e-7) << "kn " << kn << " angle " << angle;
      EXPECT_NEAR(m.et, -1.0, 1e-4) << "kn " << kn << " angle " << angle;
      EXPECT_NEAR(m.en, 0.9, 2e-3) << "kn " << kn << " angle " << angle;
      std::printf("TABLE smooth kn=%g angle=%g e_n=%.6f e_t=%.7f spin=%g\n", kn, angle, m.en, m.et, m.max_spin);
    }
  }
}

// e_t = +1 with e_n = 0.9: a tangential dashpot can at best give
// e_t,max = -cos(pi w_t / w_d) < 1 (the damped normal contact outlasts the
// undamped tangential half period), so bagnold/silbert refuses it and names
// the reachable range. With e_n = 1 (gamma_n = 0) the periods coincide and
// e_t = +1 is exact: the tangential contact-point velocity is reversed. The
// tolerances are those of test_collision.cpp for plain damping (2e-3): at
// k_n = 2e5 the turning of the line of centres during the contact gives
// e_t = 1.0015 (30 deg; the same at t_c/1000, so not the time step) and
// e_n = 0.9985 (60 deg), at 2e8 both within 5e-5 of 1 (docs/accuracy.md).
TEST(DeExtremes, PerfectlyRoughSpheresReverseTheirTangentialVelocity) {
  {
    const auto run = run_lmp(std::string(BAGNOLD_DECKS) + "/collision.lmp",
                             {{"en", "0.9"}, {"et", "1"}, {"angle", "30"}});
    EXPECT_NE(run.exit_code, 0);
    EXPECT_NE(run.output.find("cannot be reached"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("e_t = -1 for smooth spheres"), std::string::npos) << run.output;
  }
  for (double kn : {2e5, 2e8}) {
    const auto exact = bagnold::theory::silbert_contact(kn, 1.0, 1.0);
    ASSERT_EQ(exact.gamma_t, 0.0);
    const bd::DampedContact model{exact.kn, exact.kt, exact.gamma_n, exact.gamma_t, false};
    for (double angle : {30.0, 60.0}) {
      const auto m = collide(kn, 1.0, 1.0, angle, 0.375);
      const auto expect = bd::verlet_collision(model, exact.t_c / 50, angle * kPi / 180, 1.0, 0.375);
      EXPECT_NEAR(m.et, expect.et, 1e-7) << "kn " << kn << " angle " << angle;
      EXPECT_NEAR(m.en, expect.en, 1e-7) << "kn " << kn << " angle " << angle;
      EXPECT_NEAR(m.et, 1.0, 2e-3) << "kn " << kn << " angle " << angle;
      EXPECT_NEAR(m.en, 1.0, 2e-3) << "kn " << kn << " angle " << angle;
      EXPECT_GT(m.max_spin, 0.1);
      std::printf("TABLE rough kn=%g angle=%g e_n=%.6f e_t=%.6f spin=%g\n", kn, angle, m.en, m.et, m.max_spin);
    }
  }
}

namespace {

struct ThermoRow {
  double step, time, atoms, ke, vflow, ytop;
};

// Thermo lines of chute.lmp's equilibration run (columns step time atoms ke
// c_vflow c_ytopc, after the header "Step Time Atoms KinEng c_vflow c_ytopc").
std::vector<ThermoRow> equilibration_rows(const std::string& output) {
  std::istringstream lines(output);
  std::string line;
  std::vector<ThermoRow> rows;
  bool in_block = false;
  while (std::getline(lines, line)) {
    std::istringstream w(line);
    std::vector<std::string> words;
    for (std::string s; w >> s;) words.push_back(s);
    if (words.size() == 6 && words[0] == "Step" && words[4] == "c_vflow") {
      in_block = true;
      rows.clear();
      continue;
    }
    if (!in_block) continue;
    if (words.size() != 6) {
      if (!rows.empty()) in_block = false;
      continue;
    }
    ThermoRow r{};
    try {
      r = {std::stod(words[0]), std::stod(words[1]), std::stod(words[2]),
           std::stod(words[3]), std::stod(words[4]), std::stod(words[5])};
    } catch (...) {
      in_block = false;
      continue;
    }
    rows.push_back(r);
  }
  return rows;
}

std::vector<std::pair<std::string, std::string>> quick_chute(double theta) {
  return {{"theta", std::to_string(theta)}, {"kn", "2e5"}, {"Lx", "10"}, {"Lz", "5"}, {"H", "20"},
          {"exclude", "5"}, {"t_equil", "40"}, {"t_sample", "30"}, {"block_tau", "3"}, {"thermo_tau", "2"}};
}

double num(const nlohmann::json& j) { return j.is_number() ? j.get<double>() : std::nan(""); }

}  // namespace

// 19 deg is below the repose angle of this base (~20 deg, shared/SPEC.md):
// the layer started from the deck's u_s estimate must stop (measured: mean
// u_x 0.2 at 22 tau, < 1e-3 from 34 tau). Status no-flow means the bulk
// gammadot is below 1e-3 / tau (fix bagnold/slab); B is then null in the
// JSON (before that fix it was P / (3e-8)^2 = 1e16), everything else finite.
TEST(DeExtremes, ChuteBelowReposeStops) {
  const auto run = run_lmp(std::string(BAGNOLD_INPUTS) + "/lammps/chute.lmp", quick_chute(19));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto j = nlohmann::json::parse(bagnold::test::read_text(run.dir + "/chute.json"));
  std::printf("TABLE theta=19 status=%s phi=%.4f gammadot=%.3g ux=%.3g Z=%.3f fr=%.3f\n",
              j["status"].get<std::string>().c_str(), num(j["phi"]["mean"]), num(j["gammadot"]["mean"]),
              num(j["ux"]["mean"]), num(j["Z"]["mean"]), num(j["force_ratio"]["mean"]));
  EXPECT_EQ(j["status"], "no-flow") << j.dump(1);
  EXPECT_LT(std::fabs(num(j["gammadot"]["mean"])), 1e-3);
  for (const char* key : {"Bxx", "Byy", "Bzz", "Bxy"}) EXPECT_TRUE(j[key]["mean"].is_null()) << key << " = " << j[key];
  for (const char* key : {"phi", "ux", "gammadot", "stress_ratio", "Z", "force_ratio"})
    EXPECT_TRUE(std::isfinite(num(j[key]["mean"]))) << key << " = " << j[key];
  EXPECT_GT(num(j["phi"]["mean"]), 0.5);  // a packed, resting layer
  EXPECT_GT(num(j["Z"]["mean"]), 3.0);   // enduring contacts (a flowing quick chute at 24 deg has Z ~ 1)
  // Static equilibrium of a layer on an incline: -P_xy/P_yy = tan(theta) with
  // no gammadot involved (measured 0.3434 +- 0.0001 against tan 19 = 0.3443;
  // block errors of a resting layer are not independent, so the tolerance is
  // the 1 % to which the flowing quick chute meets the same balance).
  EXPECT_NEAR(num(j["stress_ratio"]["mean"]) / std::tan(19 * kPi / 180), 1.0, 0.01);
  const auto rows = equilibration_rows(run.output);
  ASSERT_FALSE(rows.empty());
  for (const auto& r : rows) EXPECT_TRUE(std::isfinite(r.ke) && std::isfinite(r.vflow));
}

// 28 deg is above the steady range of the dense flow (21-25 deg): started
// from the steady 24 deg profile (u_s = 3, chute.lmp's u_surface), the layer
// keeps speeding up through a 5 + 30 tau run. Status accelerating = a trend
// of the block means of the bulk u_x beyond 3 of its standard errors that
// changes u_x by more than 2 % over the run (fix bagnold/slab); the trend
// must be upwards. (From the deck's own start, u_s = 20.5 extrapolated, the
// 28 deg layer instead sits in a dilute, nearly steady state, phi 0.47 and
// mean u_x ~ 15.5 for 75 tau, flagged accelerating only by a 3 % downward
// drift: docs/accuracy.md.)
TEST(DeExtremes, ChuteAboveSteadyRangeAccelerates) {
  auto vars = quick_chute(28);
  for (auto& [name, value] : vars)
    if (name == "t_equil") value = "5";
  vars.emplace_back("u_surface", "3");
  const auto run = run_lmp(std::string(BAGNOLD_INPUTS) + "/lammps/chute.lmp", vars);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto j = nlohmann::json::parse(bagnold::test::read_text(run.dir + "/chute.json"));
  const double slope = num(j["ux_trend_per_block"]["slope"]), slope_err = num(j["ux_trend_per_block"]["err"]);
  std::printf("TABLE theta=28 status=%s phi=%.4f gammadot=%.4g ux=%.4g trend=%.4g+-%.2g ratio=%.4f+-%.4f Z=%.3f\n",
              j["status"].get<std::string>().c_str(), num(j["phi"]["mean"]), num(j["gammadot"]["mean"]),
              num(j["ux"]["mean"]), slope, slope_err, num(j["stress_ratio"]["mean"]), num(j["stress_ratio"]["err"]),
              num(j["Z"]["mean"]));
  EXPECT_EQ(j["status"], "accelerating") << j.dump(1);
  EXPECT_GT(slope, 3 * slope_err);
  for (const char* key : {"phi", "ux", "gammadot", "Bxx", "Byy", "Bxy", "stress_ratio", "Z", "force_ratio"})
    EXPECT_TRUE(std::isfinite(num(j[key]["mean"]))) << key << " = " << j[key];
  // An accelerating layer has a residual acceleration a: the bulk stress
  // ratio falls below tan(theta) (B_xy/B_yy = tan(theta) (1 - a/(g sin theta))).
  EXPECT_LT(num(j["stress_ratio"]["mean"]), std::tan(28 * kPi / 180));
  const auto rows = equilibration_rows(run.output);
  ASSERT_GE(rows.size(), 2u);
  EXPECT_GT(rows.back().vflow, rows.front().vflow);
}

// k_n = 2e8 at dt = t_c/50 (3.1e-6 tau) on a 5 x 5 x 6 d chute segment at 24
// deg: the equilibration alone is 3.2 tau = 1.03e6 steps. Checked: exit 0,
// the atom count never changes (thermo_modify lost ignore would hide a lost
// atom), KE and u_x finite at every thermo line, no particle above the
// inserted layer's top (none launched), and the translational KE bounded by
// energy conservation: KE(t) <= KE(0) + work of gravity + the potential
// energy the loose layer can release by compacting, i.e. per flowing particle
// g sin(theta) integral of <v_x> dt + g cos(theta) (0.6 + H_inserted)
// (the layer's centre of mass cannot fall below the base). A numerical
// instability at this stiffness multiplies KE by orders of magnitude.
TEST(DeExtremes, StiffChuteIsStableOverAMillionSteps) {
  const double theta = 24, H = 6, base_cut = 2.0;
  const auto run = run_lmp(std::string(BAGNOLD_INPUTS) + "/lammps/chute.lmp",
                           {{"theta", "24"}, {"kn", "2e8"}, {"Lx", "5"}, {"Lz", "5"}, {"H", "6"},
                            {"exclude", "1"}, {"t_equil", "3.2"}, {"t_sample", "0.4"}, {"block_tau", "0.1"},
                            {"thermo_tau", "0.1"}});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("k_n = 2e+08"), std::string::npos) << "the measurement must run at k_n = 2e8";
  const auto rows = equilibration_rows(run.output);
  ASSERT_GE(rows.size(), 30u) << run.output;
  EXPECT_GE(rows.back().step - rows.front().step, 1e6);
  const double n_flow = std::round(0.57 * 5 * 5 * H / (kPi / 6));
  const double h_inserted = H * 0.57 / 0.40;
  const double g_sin = std::sin(theta * kPi / 180), g_cos = std::cos(theta * kPi / 180);
  double work_x = 0, ke_max = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto& r = rows[k];
    ASSERT_TRUE(std::isfinite(r.ke) && std::isfinite(r.vflow) && std::isfinite(r.ytop)) << "t = " << r.time;
    EXPECT_EQ(r.atoms, rows.front().atoms) << "t = " << r.time;
    EXPECT_LT(r.ytop, base_cut + 0.6 + h_inserted + 1.0) << "t = " << r.time;
    if (k > 0) work_x += g_sin * 0.5 * (r.vflow + rows[k - 1].vflow) * (r.time - rows[k - 1].time);
    const double bound = rows.front().ke + n_flow * (std::max(work_x, 0.0) + g_cos * (0.6 + h_inserted));
    EXPECT_LT(r.ke, bound) << "t = " << r.time;
    ke_max = std::max(ke_max, r.ke);
  }
  const auto j = nlohmann::json::parse(bagnold::test::read_text(run.dir + "/chute.json"));
  std::printf("TABLE kn=2e8 steps=%.0f atoms=%.0f ke0=%.4g ke_max=%.4g ke_end=%.4g vflow_end=%.4g ytop_max_allowed=%.3g "
              "status=%s phi=%.4f Z=%.3f\n",
              rows.back().step - rows.front().step, rows.front().atoms, rows.front().ke, ke_max, rows.back().ke,
              rows.back().vflow, base_cut + 0.6 + h_inserted + 1.0, j["status"].get<std::string>().c_str(),
              num(j["phi"]["mean"]), num(j["Z"]["mean"]));
  EXPECT_TRUE(std::isfinite(num(j["phi"]["mean"])));
  EXPECT_TRUE(std::isfinite(num(j["Z"]["mean"])));
}
