// Cross-route comparison and report on hand-built result files whose
// expected ratios are computed here independently from the theory library.
#include <gtest/gtest.h>

#include <regex>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <tuple>

#include "temp_dir_test.hpp"
#include "bagnold/analysis/report.hpp"
#include "bagnold/analysis/rulers.hpp"
#include "bagnold/analysis/result_file.hpp"
#include "bagnold/analysis/seeds.hpp"
#include "bagnold/analysis/statistics.hpp"
#include "bagnold/analysis/study.hpp"
#include "bagnold/theory/contact.hpp"
#include "bagnold/theory/kinetic.hpp"
#include "bagnold/theory/pair_distribution.hpp"

namespace a = bagnold::analysis;
namespace fs = std::filesystem;

namespace {

void write_ed(const fs::path& dir, double phi, double gc, double scale, bagnold::schema::Status status = bagnold::schema::Status::complete) {
  const auto th = bagnold::theory::bagnold_coefficients(phi, gc, 0.9, 0.9);
  a::ResultWriter w((dir / ("ed_" + std::to_string(phi) + ".h5")).string(), "ed");
  w.set_status(status);
  w.parameter("phi", phi);
  w.parameter("n", std::int64_t{500});
  w.parameter("en", 0.9);
  w.parameter("et", 0.9);
  // "Measured" values: theory times a known factor, so theory/ED = 1/scale.
  w.summary("Bxx", th.Bxx * scale);
  w.summary("Bxx_err", 0.01 * th.Bxx);
  w.summary("Byy", th.Byy * scale);
  w.summary("Byy_err", 0.01 * th.Byy);
  w.summary("Bzz", th.Bzz * scale);
  w.summary("Bzz_err", 0.01 * th.Bzz);
  w.summary("Bxy", th.Bxy * scale);
  w.summary("Bxy_err", 0.01 * th.Bxy);
  w.summary("gc_collision", gc);
  w.summary("gc_rdf", gc * 1.05);
  w.summary("gc_rdf_err", 0.5);
  w.summary("Q6", 0.02);
  w.commit();
}

// write_ed's run with ED's collision rate per particle per 1/gammadot added.
void write_ed_with_rate(const fs::path& dir, double phi, double gc, double rate) {
  write_ed(dir, phi, gc, 1.0);
  const auto path = (dir / ("ed_" + std::to_string(phi) + ".h5")).string();
  const a::ResultFile r = a::ResultFile::read(path);
  a::ResultWriter w(path, "ed");
  w.set_status(bagnold::schema::Status::complete);
  for (const auto& [k, v] : r.parameters()) w.parameter(k, v);
  for (const auto& [k, v] : r.summary()) w.summary(k, v);
  w.summary("collision_rate", rate);
  w.summary("collision_rate_err", 0.0);
  w.commit();
}

void write_chute(const fs::path& dir, const char* engine, double theta, double kn, double phi, double byy,
                 double Z, double fr, double tan_check = 1.0, double kn_start = 0,
                 bagnold::schema::Status status = bagnold::schema::Status::steady) {
  a::ResultWriter w((dir / (std::string("chute_") + engine + std::to_string(theta) + "_" + std::to_string(kn) + "_" +
                            std::to_string(kn_start) + ".h5")).string(), "chute");
  w.set_status(status);
  w.parameter("engine", std::string(engine));
  w.parameter("theta", theta);
  w.parameter("kn", kn);
  if (kn_start > 0) w.parameter("kn_start", kn_start);
  w.summary("phi", phi);
  w.summary("Byy", byy);
  w.summary("Byy_err", 0.02 * byy);
  w.summary("Bxx", byy);
  w.summary("Bxx_err", 0.02 * byy);
  w.summary("Bzz", 0.9 * byy);
  w.summary("Bzz_err", 0.02 * byy);
  const double t = std::tan(theta * M_PI / 180);
  w.summary("Bxy", t * byy);
  w.summary("Bxy_err", 0.02 * t * byy);
  w.summary("Z", Z);
  w.summary("Z_err", 0.01);
  w.summary("force_ratio", fr);
  w.summary("force_ratio_err", 0.005);
  w.summary("tan_theta_check", tan_check);
  w.summary("tan_theta_check_err", 0.03);
  w.commit();
}

// load_study refuses the folder with a message holding `needle`.
void expect_refused(const fs::path& dir, const std::string& needle) {
  try {
    a::load_study(dir.string());
    ADD_FAILURE() << "accepted; expected an error with: " << needle;
  } catch (const a::ResultFileError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

using StudyTest = bagnold::testing::TempDirTest;

}  // namespace

// A folder holding only an engine cross-check's pair (chutes from a state)
// is a study: bagnold report reads it (its LIGGGHTS/LAMMPS table); an empty
// folder is not.
TEST_F(StudyTest, APairFromOneStateIsAStudy) {
  EXPECT_FALSE(a::holds_runs(a::load_study(dir.string())));
  {
    a::ResultWriter w((dir / "lig_from_state.h5").string(), "chute");
    w.set_status(bagnold::schema::Status::steady);
    w.parameter("engine", std::string("liggghts"));
    w.parameter("theta", 24.0);
    w.parameter("kn", 2e5);
    w.parameter("state_in_fingerprint", std::string("0123456789abcdef"));
    w.summary("phi", 0.56);
    w.commit();
  }
  const auto s = a::load_study(dir.string());
  EXPECT_TRUE(s.chute.empty());
  EXPECT_EQ(s.from_state.size(), 1u);
  EXPECT_TRUE(a::holds_runs(s));
}

TEST_F(StudyTest, TheoryOverEdRatiosAndVerdicts) {
  write_ed(dir, 0.54, 60.0, 1.2);
  write_ed(dir, 0.56, 150.0, 1.2);
  write_ed(dir, 0.58, 400.0, 1.0, bagnold::schema::Status::collapsed);  // not used in comparisons
  const auto s = a::load_study(dir.string());
  ASSERT_EQ(s.ed.size(), 3u);
  int n = 0;
  for (const auto& g : a::agreements(s)) {
    if (g.comparison != "theory/ED") continue;
    ++n;
    EXPECT_NEAR(g.ratio.mean, 1 / 1.2, 1e-12) << g.at << " " << g.quantity;
    // The ED error includes the seed scatter: the block error times the measured factor.
    EXPECT_NEAR(g.ratio.error, a::scatter_factor(500) * 0.01 / 1.2 / 1.2, 1e-9);
  }
  EXPECT_EQ(n, 8);
  const auto claims = a::verdicts(s);
  auto find = [&](const std::string& needle) {
    for (const auto& c : claims)
      if (c.statement.find(needle) != std::string::npos) return c;
    ADD_FAILURE() << "no claim " << needle;
    return claims.front();
  };
  // theory/ED = 0.833: 17 % off, within both 40 % (normal) and 20 % (shear).
  EXPECT_EQ(find("theory with the measured g_c").verdict, a::Verdict::held);
  // g_c/Torquato: 60/8.54 = 7.0 < 10: not held.
  EXPECT_EQ(find("10-100x").verdict, a::Verdict::not_held);
  EXPECT_EQ(find("Z < 1").verdict, a::Verdict::not_measured);
}

TEST_F(StudyTest, DeOverEdInterpolatesAndLiggghtsPairs) {
  write_ed(dir, 0.54, 60.0, 1.0);
  write_ed(dir, 0.56, 150.0, 1.0);
  const auto lo = bagnold::theory::bagnold_coefficients(0.54, 60.0, 0.9, 0.9);
  const auto hi = bagnold::theory::bagnold_coefficients(0.56, 150.0, 0.9, 0.9);
  const double ed_at_055 = std::exp(0.5 * (std::log(lo.Byy) + std::log(hi.Byy)));
  write_chute(dir, "lammps", 24, 2e5, 0.55, 2 * ed_at_055, 1.5, 0.2);
  write_chute(dir, "liggghts", 24, 2e5, 0.55, 2.2 * ed_at_055, 1.5, 0.2);
  write_chute(dir, "lammps", 24, 2e8, 0.55, ed_at_055, 0.5, 0.05);
  const auto s = a::load_study(dir.string());
  bool de = false, lg = false;
  for (const auto& g : a::agreements(s)) {
    if (g.comparison == "DE/ED" && g.quantity == "Byy" && g.at.find("kn=2e+05") != std::string::npos) {
      EXPECT_NEAR(g.ratio.mean, 2.0, 1e-9);
      de = true;
    }
    if (g.comparison == "LIGGGHTS/LAMMPS" && g.quantity == "Byy") {
      EXPECT_NEAR(g.ratio.mean, 1.1, 1e-12);
      lg = true;
    }
  }
  EXPECT_TRUE(de);
  EXPECT_TRUE(lg);
  const auto claims = a::verdicts(s);
  auto find = [&](const std::string& needle) {
    for (const auto& c : claims)
      if (c.statement.find(needle) != std::string::npos) return c;
    ADD_FAILURE() << "no claim " << needle;
    return claims.front();
  };
  const auto z = find("Z < 1 at k_n = 2e8");
  EXPECT_EQ(z.verdict, a::Verdict::held) << z.evidence;  // Z = 0.5 < 1 at 2e8, 24 deg
  // Force ratio 0.2 at 2e5, but the claim says "even at 21 deg" and the only
  // chute is at 24 deg: not measured, never held.
  const auto fr = find("force ratio");
  EXPECT_EQ(fr.verdict, a::Verdict::not_measured) << fr.evidence;
  EXPECT_NE(fr.evidence.find("no 21 deg run"), std::string::npos) << fr.evidence;
  EXPECT_NE(fr.statement.find("k_t = 2/7 k_n"), std::string::npos) << fr.statement;
  // B(2e8)/B(2e5) = 0.5 for every component: a 50 % change, not held.
  const auto change = find("change by less than 20 %");
  EXPECT_EQ(change.verdict, a::Verdict::not_held) << change.evidence;
  EXPECT_NE(change.evidence.find("Byy 0.5+-"), std::string::npos) << change.evidence;
}

// A run continued from a softer stiffness is compared with the direct run at
// the same (theta, kn) (the error continuation introduces), and is
// never the LAMMPS partner of a LIGGGHTS run.
TEST_F(StudyTest, ContinuedRunIsComparedWithTheDirectOne) {
  write_chute(dir, "lammps", 24, 2e6, 0.56, 100, 0.4, 0.05);
  write_chute(dir, "lammps", 24, 2e6, 0.55, 90, 0.44, 0.05, 1.0, 2e5);
  write_chute(dir, "liggghts", 24, 2e6, 0.56, 110, 0.4, 0.05);
  const auto s = a::load_study(dir.string());
  int continued = 0, liggghts = 0;
  for (const auto& g : a::agreements(s)) {
    if (g.comparison == "continued/direct") {
      ++continued;
      EXPECT_NE(g.at.find("from kn=2e+05"), std::string::npos) << g.at;
      if (g.quantity == "Byy") {
        EXPECT_NEAR(g.ratio.mean, 0.9, 1e-12);
      }
      if (g.quantity == "Z") {
        EXPECT_NEAR(g.ratio.mean, 1.1, 1e-12);
      }
    }
    if (g.comparison == "LIGGGHTS/LAMMPS" && g.quantity == "Byy") {
      EXPECT_NEAR(g.ratio.mean, 1.1, 1e-12);  // against the direct run only
      ++liggghts;
    }
  }
  EXPECT_EQ(continued, 6);  // Bxx, Byy, Bzz, Bxy, Z, phi
  EXPECT_EQ(liggghts, 1);
}

// SPEC: no B_ij is believed before B_xy/B_yy = tan(theta) holds in the bulk.
TEST_F(StudyTest, SteadyChuteFailingTheTanThetaCheckIsNotCompared) {
  write_ed(dir, 0.54, 60.0, 1.0);
  write_ed(dir, 0.56, 150.0, 1.0);
  write_chute(dir, "lammps", 24, 2e5, 0.55, 30, 1.5, 0.2, 0.96);  // 0.96 +- 0.03: within 3 sigma
  write_chute(dir, "lammps", 24, 2e6, 0.55, 30, 0.5, 0.1, 0.57);  // 0.57 +- 0.03: rejected
  const auto s = a::load_study(dir.string());
  int de = 0;
  for (const auto& g : a::agreements(s))
    if (g.comparison == "DE/ED") {
      ++de;
      EXPECT_NE(g.at.find("kn=2e+05"), std::string::npos) << g.at;
    }
  EXPECT_EQ(de, 4);
  for (const auto& c : s.chute) {
    EXPECT_EQ(c.believed(), c.kn < 1e6) << c.file;
    if (!c.believed()) {
      // SPEC's steady test: the force balance misses max(3 sigma, 1 %), so the chute is transient.
      EXPECT_NE(c.rejection().find("status transient: force balance"), std::string::npos) << c.rejection();
    }
  }
  // The tan(theta) verdict still sees (and fails on) the rejected run.
  EXPECT_EQ(a::verdicts(s).back().verdict, a::Verdict::not_held);
}

TEST_F(StudyTest, ReportWritesEveryFileAndFigures) {
  write_ed(dir, 0.55, 90.0, 1.1);
  write_chute(dir, "lammps", 22, 2e5, 0.56, 30, 2.0, 0.21);
  a::ReportOptions o;
  o.dir = dir.string();
  // The drawer sees the finished summary.h5 and the report lists what it drew
  // (bagnold's python drawer is tested in apps_tests, Figures.*).
  std::string drawn_from;
  o.draw_figures = [&](const std::string& h5, const std::string& out, std::vector<std::string>& figures) {
    drawn_from = a::ResultFile::read(h5).kind();
    figures.push_back((fs::path(out) / "fig_test.png").string());
    return std::string();
  };
  const auto files = a::write_report(o);
  EXPECT_TRUE(fs::exists(files.summary_csv));
  EXPECT_TRUE(fs::exists(files.report_md));
  EXPECT_EQ(a::ResultFile::read(files.summary_h5).kind(), "summary");
  EXPECT_EQ(drawn_from, "summary");
  EXPECT_EQ(files.figure_warning, "");
  ASSERT_EQ(files.figures.size(), 1u);
  std::ifstream md(files.report_md);
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("theory/ED"), std::string::npos);
  EXPECT_NE(text.find("not measured"), std::string::npos);
  // The agreement table gives deviations in percent with their errors.
  EXPECT_NE(text.find("in percent"), std::string::npos);
  EXPECT_TRUE(std::regex_search(text, std::regex(R"(\| theory/ED \| phi=0\.55 N=500 \| [+-][0-9]+\.[0-9] ± [0-9]+\.[0-9] % \|)")))
      << text;
  // Re-running over the same folder ignores summary.h5 and gives the same study.
  EXPECT_EQ(a::load_study(dir.string()).ed.size(), 1u);
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST_F(StudyTest, ForeignFileInFolderIsNamed) {
  write_ed(dir, 0.55, 90.0, 1.1);
  std::ofstream(dir / "junk.h5") << "garbage";
  try {
    a::load_study(dir.string());
    FAIL();
  } catch (const a::ResultFileError& e) {
    EXPECT_NE(std::string(e.what()).find("junk.h5"), std::string::npos);
  }
}

// Bonferroni: two-sided normal quantiles at 0.05/k (Abramowitz & Stegun
// table 26.1: z(0.975) = 1.959964, z(0.995) = 2.575829, z(0.9975) = 2.807034).
TEST(FamilywiseBand, NormalQuantilesOfTheBonferroniLevel) {
  EXPECT_NEAR(a::familywise_z(1), 1.959964, 1e-6);
  EXPECT_NEAR(a::familywise_z(5), 2.575829, 1e-6);
  EXPECT_NEAR(a::familywise_z(10), 2.807034, 1e-6);
  EXPECT_NEAR(a::familywise_z(1, 0.3173105), 1.0, 1e-6);  // one sigma
  EXPECT_THROW(a::familywise_z(0), std::invalid_argument);
  EXPECT_THROW(a::familywise_z(3, 0.0), std::invalid_argument);
  EXPECT_THROW(a::familywise_z(3, 1.0), std::invalid_argument);
}

// Five correct runs, one 2.2 sigma out (errors 0.03): a fixed 2 sigma per run
// would call the claim not held; the family-wise band (2.58 sigma for 5 runs)
// holds it, and a 3 sigma deviation still fails it.
TEST_F(StudyTest, TanThetaVerdictUsesTheFamilywiseBand) {
  const double thetas[] = {21, 22, 23, 24, 25};
  for (double dev : {0.066, 0.09}) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (double t : thetas) write_chute(dir, "lammps", t, 2e5, 0.55, 30, 1.5, 0.2, t == 23 ? 1.0 + dev : 1.0);
    const auto claims = a::verdicts(a::load_study(dir.string()));
    const auto& c = claims.back();
    ASSERT_NE(c.statement.find("tan(theta)"), std::string::npos) << c.statement;
    EXPECT_EQ(c.verdict, dev < 0.07 ? a::Verdict::held : a::Verdict::not_held) << dev << ": " << c.evidence;
    EXPECT_NE(c.evidence.find("band 2.58 sigma over 5 runs"), std::string::npos) << c.evidence;
  }
}

// B_xx and B_yy of one ED run come from the same collisions: their errors are
// correlated, and the run's block ratio Bxx_over_Byy carries the error that
// says so. 1.02 with independent 1 % errors is 1.4 sigma (held); the same
// ratio with its block error 0.005 is 4 sigma (not held). A file without
// the key (older runs) falls back to the independent propagation.
TEST_F(StudyTest, NormalStressRatioUsesTheRunsOwnBlockError) {
  for (double ratio_err : {0.0 /* key absent */, 0.005}) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    a::ResultWriter w((dir / "ed_ratio.h5").string(), "ed");
    w.set_status(bagnold::schema::Status::complete);
    w.parameter("phi", 0.55);
    w.parameter("n", std::int64_t{500});
    w.parameter("en", 0.9);
    w.parameter("et", 0.9);
    const double byy = 50.0, bxx = 1.02 * byy;
    for (const auto& [k, v] : {std::pair{"Bxx", bxx}, std::pair{"Byy", byy}, std::pair{"Bzz", 0.85 * byy},
                               std::pair{"Bxy", 0.45 * byy}}) {
      w.summary(k, v);
      w.summary(std::string(k) + "_err", 0.01 * v);
    }
    if (ratio_err > 0) {
      w.summary("Bxx_over_Byy", bxx / byy);
      w.summary("Bxx_over_Byy_err", ratio_err);
    }
    w.summary("gc_collision", 40.0);
    w.summary("Q6", 0.02);
    w.commit();
    const auto claims = a::verdicts(a::load_study(dir.string()));
    const auto c = std::find_if(claims.begin(), claims.end(),
                                [](const a::Claim& x) { return x.statement.find("B_xx = B_yy") != std::string::npos; });
    ASSERT_NE(c, claims.end());
    EXPECT_EQ(c->verdict, ratio_err > 0 ? a::Verdict::not_held : a::Verdict::held) << ratio_err << ": " << c->evidence;
  }
}

// The stiff-end rows: the binary-collision estimate Z ~ nu_c t_c with nu_c
// from ED at the chute's phi (ED's rate per 1/gammadot times the chute's
// gammadot, interpolated in ln between the bracketing ED runs), the crossover
// stiffness t_c nu_c = 1 (theory::crossover_stiffness), and DE/ED slab by
// slab: each bulk slab's B against ED at that slab's phi. Expected values are
// computed here from the closed forms.
TEST_F(StudyTest, StiffnessRowsFromEdRateAndSlabs) {
  write_ed_with_rate(dir, 0.54, 60.0, 150.0);
  write_ed_with_rate(dir, 0.56, 150.0, 250.0);
  const auto lo = bagnold::theory::bagnold_coefficients(0.54, 60.0, 0.9, 0.9);
  const auto hi = bagnold::theory::bagnold_coefficients(0.56, 150.0, 0.9, 0.9);
  auto ed_byy = [&](double phi) {
    const double w = (phi - 0.54) / 0.02;
    return std::exp((1 - w) * std::log(lo.Byy) + w * std::log(hi.Byy));
  };
  auto ed_bxy = [&](double phi) {
    const double w = (phi - 0.54) / 0.02;
    return std::exp((1 - w) * std::log(lo.Bxy) + w * std::log(hi.Bxy));
  };
  auto ed_bzz = [&](double phi) {
    const double w = (phi - 0.54) / 0.02;
    return std::exp((1 - w) * std::log(lo.Bzz) + w * std::log(hi.Bzz));
  };
  {
    const double byy = ed_byy(0.55);
    a::ResultWriter w((dir / "chute_stiff.h5").string(), "chute");
    w.set_status(bagnold::schema::Status::steady);
    w.parameter("engine", std::string("lammps"));
    w.parameter("theta", 24.0);
    w.parameter("kn", 2e8);
    w.parameter("en", 0.9);
    w.parameter("et", 0.9);
    w.parameter("preset", std::string("narrow"));
    w.summary("phi", 0.55);
    w.summary("phi_err", 0.001);
    w.summary("gammadot", 0.3);
    for (const char* k : {"Bxx", "Byy", "Bzz"}) {
      w.summary(k, 1.1 * byy);
      w.summary(std::string(k) + "_err", 0.05 * byy);
    }
    w.summary("Bxy", 1.1 * ed_bxy(0.55));
    w.summary("Bxy_err", 0.05 * ed_bxy(0.55));
    w.summary("Z", 0.01);
    w.summary("Z_err", 0.001);
    w.summary("tan_theta_check", 1.0);
    w.summary("tan_theta_check_err", 0.01);
    w.summary("bulk_lo", 12.0);
    w.summary("bulk_hi", 15.0);
    // Slabs at y = 11.5 (outside the bulk), 12.5, 13.5, 14.5 with phi 0.548-0.552,
    // gammadot 0.3 and stresses P = 1.1 B_ED(phi) gammadot^2 (compression-positive;
    // P_xy = -B_xy gammadot^2).
    std::vector<double> rows;
    const double phis[] = {0.53, 0.548, 0.55, 0.552};
    const double g2 = 0.3 * 0.3;
    for (int k = 0; k < 4; ++k) {
      const double pyy = 1.1 * ed_byy(phis[k]) * g2, pzz = 1.1 * ed_bzz(phis[k]) * g2;
      const double pxy = 1.1 * ed_bxy(phis[k]) * g2;
      rows.insert(rows.end(), {11.5 + k, phis[k], 0.3, 0.0, pyy, 0.0, pyy, 0.0, pzz, 0.0, -pxy});
    }
    w.matrix("profile", 4, 11, rows, "y,phi,gammadot,Pkin_xx,Pcon_xx,Pkin_yy,Pcon_yy,Pkin_zz,Pcon_zz,Pkin_xy,Pcon_xy");
    w.commit();
  }
  const auto s = a::load_study(dir.string());
  const auto rows = a::stiffness_rows(s);
  ASSERT_EQ(rows.size(), 1u);
  const auto& r = rows[0];
  ASSERT_EQ(r.run->bulk_slabs.size(), 3u);
  EXPECT_NEAR(r.phi_spread, 0.004, 1e-12);
  const double rate = std::exp(0.5 * (std::log(150.0) + std::log(250.0)));
  const double tc = bagnold::theory::silbert_contact(2e8, 0.9, 0.9).t_c;
  EXPECT_NEAR(r.t_c, tc, 1e-15);
  EXPECT_NEAR(r.nu_ed.mean, rate * 0.3, 1e-9);
  EXPECT_NEAR(r.Z_binary_ed.mean, rate * 0.3 * tc, 1e-12);
  EXPECT_NEAR(r.kn_crossover_ed, bagnold::theory::crossover_stiffness(rate * 0.3, 0.9), 1e-6);
  EXPECT_TRUE(std::isnan(r.nu_chute.mean));  // the run did not measure its own rate
  EXPECT_NEAR(r.de_over_ed_slabs.yy.mean, 1.1, 1e-9);
  EXPECT_NEAR(r.de_over_ed_slabs.xy.mean, 1.1, 1e-9);
  EXPECT_NEAR(r.de_over_ed_slabs.xx.mean, 1.1, 1e-9);
  EXPECT_NEAR(r.de_over_ed_slabs.zz.mean, 1.1, 1e-9);
  EXPECT_NEAR(r.de_over_ed.yy.mean, 1.1, 1e-9);
  // The chute's phi error enters through the ED slope: d ln B / d phi = ln(hi/lo)/0.02.
  const double slope = std::log(hi.Byy / lo.Byy) / 0.02;
  const double ed_rel = a::scatter_factor(500) * std::hypot(0.5 * 0.01 * lo.Byy / lo.Byy, 0.5 * 0.01);
  const double expected_rel = std::hypot(0.05 / 1.1, std::hypot(ed_rel, slope * 0.001));
  EXPECT_NEAR(r.de_over_ed.yy.error / r.de_over_ed.yy.mean, expected_rel, 1e-9);

  // The same chute with its bulk mean phi above the ED sweep (0.54-0.56)
  // while its slabs are inside it: the slab comparison stands, theory (which
  // needs ED's g_c at the bulk phi) is not measured, and nothing throws.
  {
    a::ResultWriter w((dir / "chute_stiff.h5").string(), "chute");
    w.set_status(bagnold::schema::Status::steady);
    for (const auto& [k, v] : std::vector<std::pair<const char*, double>>{{"theta", 24.0}, {"kn", 2e8}, {"en", 0.9}, {"et", 0.9}})
      w.parameter(k, v);
    w.parameter("engine", std::string("lammps"));
    w.parameter("preset", std::string("narrow"));
    for (const auto& [k, v] : std::vector<std::pair<const char*, double>>{
             {"phi", 0.565}, {"phi_err", 0.001}, {"gammadot", 0.3}, {"Z", 0.01}, {"Z_err", 0.001},
             {"tan_theta_check", 1.0}, {"tan_theta_check_err", 0.01}, {"bulk_lo", 12.0}, {"bulk_hi", 15.0}})
      w.summary(k, v);
    for (const char* k : {"Bxx", "Byy", "Bzz", "Bxy"}) {
      w.summary(k, 1.0);
      w.summary(std::string(k) + "_err", 0.05);
    }
    std::vector<double> profile;
    const double phis[] = {0.53, 0.548, 0.55, 0.552};
    for (int k = 0; k < 4; ++k) {
      const double byy = 1.1 * ed_byy(phis[k]) * 0.09, bzz = 1.1 * ed_bzz(phis[k]) * 0.09, bxy = 1.1 * ed_bxy(phis[k]) * 0.09;
      profile.insert(profile.end(), {11.5 + k, phis[k], 0.3, 0.0, byy, 0.0, byy, 0.0, bzz, 0.0, -bxy});
    }
    w.matrix("profile", 4, 11, profile, "y,phi,gammadot,Pkin_xx,Pcon_xx,Pkin_yy,Pcon_yy,Pkin_zz,Pcon_zz,Pkin_xy,Pcon_xy");
    w.commit();
  }
  const auto outside = a::load_study(dir.string());
  std::vector<a::Claim> claims;
  ASSERT_NO_THROW(claims = a::verdicts(outside));
  bool found = false;
  for (const auto& c : claims)
    if (c.statement.rfind("DE (k_n = 2e5 and 2e8) and ED agree", 0) == 0) {
      found = true;
      EXPECT_NE(c.evidence.find("DE/ED Byy 1.1"), std::string::npos) << c.evidence;
      EXPECT_NE(c.evidence.find("theory/DE not measured (bulk phi 0.565 outside the ED sweep)"), std::string::npos)
          << c.evidence;
    }
  EXPECT_TRUE(found);
}

// The Z vs k_n figure shows every LAMMPS chute that measured Z, the ones that
// are not steady flagged; the verdicts' rows are the believed chutes only.
TEST_F(StudyTest, StiffnessRowsWithUnbelievedChutesFlagThem) {
  write_chute(dir, "lammps", 24, 2e5, 0.56, 100, 1.3, 0.25);
  write_chute(dir, "lammps", 21, 2e8, 0.58, 1e5, 1.8, 0.37, 1.0, 2e7, bagnold::schema::Status::accelerating);
  write_chute(dir, "lammps", 23, 2e6, 0.57, 400, 0.8, 0.14, 1.5);  // steady, B_xy/B_yy 50 % off tan(theta)
  write_chute(dir, "liggghts", 24, 2e5, 0.56, 100, 1.3, 0.25, 1.0, 0, bagnold::schema::Status::accelerating);
  {
    a::ResultWriter w((dir / "chute_failed.h5").string(), "chute");  // no Z: nothing to draw
    w.set_status(bagnold::schema::Status::failed);
    w.parameter("engine", std::string("lammps"));
    w.parameter("theta", 25.0);
    w.parameter("kn", 2e8);
    w.commit();
  }
  const auto s = a::load_study(dir.string());
  const auto believed = a::stiffness_rows(s);
  ASSERT_EQ(believed.size(), 1u);
  EXPECT_EQ(believed[0].run->theta, 24.0);
  EXPECT_TRUE(believed[0].believed);
  auto all = a::stiffness_rows(s, true);
  std::sort(all.begin(), all.end(), [](const auto& x, const auto& y) { return x.run->theta < y.run->theta; });
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0].run->theta, 21.0);
  EXPECT_FALSE(all[0].believed);
  EXPECT_DOUBLE_EQ(all[0].run->Z.mean, 1.8);
  EXPECT_EQ(all[1].run->theta, 23.0);
  EXPECT_FALSE(all[1].believed);
  EXPECT_TRUE(all[2].believed);
  // The claim at 21 deg stays not measured, and says what the unsteady run read.
  const auto claims = a::verdicts(s);
  const auto c = std::find_if(claims.begin(), claims.end(),
                              [](const a::Claim& x) { return x.statement.rfind("at theta = 21 deg", 0) == 0; });
  ASSERT_NE(c, claims.end());
  EXPECT_EQ(c->verdict, a::Verdict::not_measured);
  EXPECT_NE(c->evidence.find("(not steady: theta=21: Z=1.8"), std::string::npos) << c->evidence;
  EXPECT_NE(c->evidence.find("status accelerating"), std::string::npos) << c->evidence;
}

// The crossover t_c nu_c = 1 (theory::crossover_stiffness): with ED's rate at
// the chute's phi where ED covers it, with the chute's own rate of new
// contacts where it does not (the dense 21 deg chutes lie above ED's sweep).
TEST_F(StudyTest, CrossoverUsesTheChutesOwnRateOutsideTheEdSweep) {
  write_ed_with_rate(dir, 0.54, 60.0, 150.0);
  write_ed_with_rate(dir, 0.56, 60.0, 250.0);
  auto chute = [&](double theta, double kn, double phi, double gammadot, double nu) {
    a::ResultWriter w((dir / ("chute_" + std::to_string(theta) + ".h5")).string(), "chute");
    w.set_status(bagnold::schema::Status::steady);
    w.parameter("engine", std::string("lammps"));
    for (const auto& [k, v] : std::vector<std::pair<const char*, double>>{{"theta", theta}, {"kn", kn}, {"en", 0.9}, {"et", 0.9}})
      w.parameter(k, v);
    for (const auto& [k, v] : std::vector<std::pair<const char*, double>>{
             {"phi", phi}, {"phi_err", 0.001}, {"gammadot", gammadot}, {"Z", 0.5}, {"Z_err", 0.01},
             {"collision_rate", nu}, {"collision_rate_err", 0.1 * nu}, {"tan_theta_check", 1.0},
             {"tan_theta_check_err", 0.01}})
      w.summary(k, v);
    const double t = std::tan(theta * M_PI / 180);
    for (const auto& [k, v] : std::vector<std::pair<const char*, double>>{{"Bxx", 100}, {"Byy", 100}, {"Bzz", 90}, {"Bxy", 100 * t}}) {
      w.summary(k, v);
      w.summary(std::string(k) + "_err", 2.0);
    }
    w.commit();
  };
  chute(25, 2e8, 0.55, 0.5, 40.0);   // inside the ED sweep: ED's rate decides
  chute(21, 2e7, 0.585, 0.02, 3.0);  // above it: the chute's own rate
  const auto s = a::load_study(dir.string());
  const double nu_ed25 = std::exp(0.5 * (std::log(150.0) + std::log(250.0))) * 0.5;
  const double k25 = bagnold::theory::crossover_stiffness(nu_ed25, 0.9);
  const double k21 = bagnold::theory::crossover_stiffness(3.0, 0.9);
  for (const auto& r : a::stiffness_rows(s)) {
    if (r.run->theta == 21.0) {
      EXPECT_TRUE(std::isnan(r.kn_crossover_ed));
      EXPECT_NEAR(r.kn_crossover_chute, k21, 1e-6 * k21);
    } else {
      EXPECT_NEAR(r.kn_crossover_ed, k25, 1e-6 * k25);
      EXPECT_NEAR(r.kn_crossover_chute, bagnold::theory::crossover_stiffness(40.0, 0.9), 1.0);
    }
  }
  const auto claims = a::verdicts(s);
  const auto c = std::find_if(claims.begin(), claims.end(), [](const a::Claim& x) {
    return x.statement.rfind("binary-collision crossover", 0) == 0;
  });
  ASSERT_NE(c, claims.end());
  auto g3 = [](double v) {  // the report's 3 significant digits (ostream default notation)
    std::ostringstream o;
    o.precision(3);
    o << v;
    return o.str();
  };
  EXPECT_NE(c->evidence.find("theta=25: k_n* = " + g3(k25) + " (ED rate"), std::string::npos) << c->evidence;
  EXPECT_NE(c->evidence.find("theta=21: k_n* = " + g3(k21) + " (the chute's rate"), std::string::npos)
      << c->evidence;
  const bool both_within_3 = k25 / 1.5e4 < 3 && 1.5e4 / k25 < 3 && k21 / 2e6 < 3 && 2e6 / k21 < 3;
  EXPECT_EQ(c->verdict, both_within_3 ? a::Verdict::held : a::Verdict::not_held) << c->evidence;
}

// A study refuses what would make its report wrong: two files of one run
// (counted twice), an infinite number, a result file that is not a run.
TEST_F(StudyTest, RefusesDuplicatesInfinitiesAndForeignKinds) {
  write_ed(dir, 0.55, 40.0, 1.0);
  fs::copy_file(dir / ("ed_" + std::to_string(0.55) + ".h5"), dir / "copy_of_the_same_run.h5");
  expect_refused(dir, "the same run (kind and parameters) as");  // a run counted twice
  fs::remove(dir / "copy_of_the_same_run.h5");
  {
    a::ResultWriter w((dir / "infinite.h5").string(), "chute");
    w.set_status(bagnold::schema::Status::steady);
    w.parameter("theta", 24.0);
    w.parameter("kn", 2e5);
    w.summary("Byy", std::numeric_limits<double>::infinity());
    w.commit();
  }
  expect_refused(dir, "infinite.h5: summary 'Byy' is infinite");  // an infinity is never a result
  fs::remove(dir / "infinite.h5");
  {
    a::ResultWriter w((dir / "other.h5").string(), "summary");
    w.set_status(bagnold::schema::Status::complete);
    w.commit();
  }
  expect_refused(dir, "of kind 'summary', not a run");  // a summary.h5 is not a run
}

// Like for like (study.hpp): each believed LAMMPS chute against the ED chute
// of the same angle; a steady but unbelieved ED chute is a reference marked
// as such and enters no verdict; a believed one makes the verdict.
TEST_F(StudyTest, LikeForLikeComparesTheEdChuteOfTheSameAngle) {
  write_chute(dir, "lammps", 24, 2e5, 0.560, 180, 1.3, 0.2);
  write_chute(dir, "lammps", 24, 2e8, 0.566, 150, 0.05, 0.1);
  write_chute(dir, "ed", 24, 2e8, 0.568, 120, 0.04, 0.0, 0.85);  // accelerating: (B_xy/B_yy)/tan = 0.85 +- 0.03
  auto s = a::load_study(dir.string());
  auto rows = a::like_for_like(s);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_FALSE(rows[0].ed_believed);
  auto find = [](const std::vector<a::Claim>& claims) {
    for (const auto& c : claims)
      if (c.statement.rfind("like for like", 0) == 0) return c;
    return a::Claim{};
  };
  EXPECT_EQ(find(a::verdicts(s)).verdict, a::Verdict::not_measured);
  // Now a believed ED chute at the same angle: DE/ED B (every component) = 180/160 and 150/160.
  write_chute(dir, "ed", 24, 2e10, 0.567, 160, 0.004, 0.0, 1.0);
  s = a::load_study(dir.string());
  rows = a::like_for_like(s);
  ASSERT_EQ(rows.size(), 2u);
  for (const auto& r : rows) {
    EXPECT_TRUE(r.ed_believed);
    EXPECT_DOUBLE_EQ(r.ed->kn, 2e10);
    EXPECT_NEAR(r.byy.mean, r.de->Byy.mean / 160, 1e-12);
    EXPECT_NEAR(r.byy.error, r.byy.mean * std::sqrt(2.0) * 0.02, 1e-12);  // two 2 % errors
    EXPECT_NEAR(r.dphi.mean, r.de->phi.mean - 0.567, 1e-12);
  }
  const auto claim = find(a::verdicts(s));
  EXPECT_EQ(claim.verdict, a::Verdict::held) << claim.evidence;  // +12.5 % and -6 %: within 20 % and 40 %
  // A second start of the same chute, believed but farther from tan theta
  // (0.95 +- 0.03 against the first's 1.00): the first stays the reference;
  // when the first reads 0.93 instead, the second (0.95) takes its place.
  write_chute(dir, "ed", 24, 2e10, 0.560, 100, 0.004, 0.0, 0.95, 1.0);
  const auto second = a::load_study(dir.string());
  for (const auto& r : a::like_for_like(second)) EXPECT_DOUBLE_EQ(r.ed->Byy.mean, 160);
  write_chute(dir, "ed", 24, 2e10, 0.567, 160, 0.004, 0.0, 0.93);
  const auto first_farther = a::load_study(dir.string());
  for (const auto& r : a::like_for_like(first_farther)) EXPECT_DOUBLE_EQ(r.ed->Byy.mean, 100);
  write_chute(dir, "ed", 24, 2e10, 0.567, 160, 0.004, 0.0, 1.0);  // back as it was
  write_chute(dir, "ed", 24, 2e10, 0.560, 100, 0.004, 0.0, 0.85, 1.0);  // the second, no longer believed
  write_chute(dir, "lammps", 24, 2e5, 0.560, 200, 1.3, 0.2);  // +25 %: B_xy beyond 20 %
  EXPECT_EQ(find(a::verdicts(a::load_study(dir.string()))).verdict, a::Verdict::not_held);
}

namespace {

// A DE chute started from the state file with the given fingerprint
// (--state-in): B_yy, B_xy, Z and phi with the errors 1, 0.5, 0.01, 0.001.
void write_state_run(const fs::path& dir, const char* engine, const std::string& state, double byy, double bxy,
                     double z, double phi, double t_sample = 60) {
  a::ResultWriter w((dir / (std::string("chute_") + engine + "_" + state + "_from_state.h5")).string(), "chute");
  w.set_status(bagnold::schema::Status::steady);
  w.parameter("engine", std::string(engine));
  w.parameter("theta", 24.0);
  w.parameter("kn", 2e5);
  w.parameter("preset", std::string("quick"));
  w.parameter("state_in", "/somewhere/" + state + ".restart");
  w.parameter("state_in_fingerprint", state);
  for (const auto& [k, v, e] : {std::tuple{"Byy", byy, 1.0}, std::tuple{"Bxx", byy, 1.0}, std::tuple{"Bzz", byy, 1.0},
                                std::tuple{"Bxy", bxy, 0.5}, std::tuple{"Z", z, 0.01}, std::tuple{"phi", phi, 0.001}}) {
    w.summary(k, v);
    w.summary(std::string(k) + "_err", e);
  }
  w.summary("tan_theta_check", 1.0);
  w.summary("tan_theta_check_err", 0.01);
  w.summary("time_sampled", t_sample);
  w.commit();
}

// A copy, so that engine_claim(a::verdicts(s)) outlives its temporary vector.
a::Claim engine_claim(const std::vector<a::Claim>& claims) {
  const auto it = std::find_if(claims.begin(), claims.end(), [](const a::Claim& c) {
    return c.statement.find("LIGGGHTS and LAMMPS agree from one state") != std::string::npos;
  });
  if (it == claims.end()) throw std::runtime_error("no engine claim");
  return *it;
}

}  // namespace

// The engine cross-check pairs a LIGGGHTS and a LAMMPS run of the same state
// file only, and holds when every difference of B_yy, B_xy, Z and phi lies
// within the 95 % family-wise band over those 4 differences (2.50 combined
// errors): Z differing by 0.03 (2.1 combined errors, sqrt 2 x 0.01) holds,
// by 0.04 (2.8) does not. The state runs stay out of every other comparison.
TEST_F(StudyTest, EnginesFromOneStateAreJudgedOnTheirCombinedErrors) {
  const double z = a::familywise_z(4);
  EXPECT_NEAR(z, 2.498, 1e-3);
  for (double dz : {0.03, 0.04}) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    write_chute(dir, "lammps", 24, 2e5, 0.55, 30, 0.5, 0.2);  // the source run, on its own
    write_state_run(dir, "liggghts", "aaaa", 30, 13.4, 0.5 + dz, 0.550);
    write_state_run(dir, "lammps", "aaaa", 31, 13.8, 0.5, 0.551);
    // Another state's LAMMPS run is no partner, however far off.
    write_state_run(dir, "lammps", "bbbb", 60, 30, 1.5, 0.6);
    const auto s = a::load_study(dir.string());
    ASSERT_EQ(s.chute.size(), 1u);
    ASSERT_EQ(s.from_state.size(), 3u);
    const auto rows = a::engine_rows(s);
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0].lammps->state_fingerprint, "aaaa");
    EXPECT_NEAR(rows[0].byy.mean, -1.0, 1e-12);
    EXPECT_NEAR(rows[0].byy.error, std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(rows[0].z.mean, dz, 1e-12);
    EXPECT_EQ(rows[0].worst, "Z");
    EXPECT_NEAR(rows[0].worst_sigma, dz / (0.01 * std::sqrt(2.0)), 1e-9);
    const auto& c = engine_claim(a::verdicts(s));
    EXPECT_EQ(c.verdict, dz < 0.035 ? a::Verdict::held : a::Verdict::not_held) << c.evidence;
    EXPECT_NE(c.statement.find("2.5 combined errors"), std::string::npos) << c.statement;
    // No LIGGGHTS/LAMMPS own-base row, no DE/ED or tan-theta use of the state runs.
    for (const auto& g : a::agreements(s)) EXPECT_EQ(g.comparison.find("LIGGGHTS"), std::string::npos) << g.at;
  }
  // Different sampled intervals are not one measurement of one state.
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_state_run(dir, "liggghts", "aaaa", 30, 13.4, 0.5, 0.550, 60);
  write_state_run(dir, "lammps", "aaaa", 30, 13.4, 0.5, 0.550, 30);
  const auto s = a::load_study(dir.string());
  EXPECT_TRUE(a::engine_rows(s).empty());
  EXPECT_EQ(engine_claim(a::verdicts(s)).verdict, a::Verdict::not_measured);
  // The report names both unpaired runs rather than drop them.
  a::ReportOptions o;
  o.dir = dir.string();
  o.figures = false;
  const auto files = a::write_report(o);
  std::ifstream in(files.report_md);
  const std::string md((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(md.find("## LIGGGHTS against LAMMPS from one state"), std::string::npos);
  EXPECT_NE(md.find("without a partner of the other engine (same state, chute and interval): "
                    "chute_lammps_aaaa_from_state.h5 (steady), chute_liggghts_aaaa_from_state.h5 (steady)"),
            std::string::npos)
      << md;
}
