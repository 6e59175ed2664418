// mu(I) and phi(I) (analysis/rheology.hpp): the inertial number and friction
// coefficient from known Bagnold coefficients, the fits on synthetic data of
// known parameters, the equal-I interpolation in ED, and what the report
// says when there are too few points.
//
// Definitions (shared/SPEC.md, "Inertial number and mu(I)"): I = gammadot d /
// sqrt(P / rho_p), P = sigma_yy, rho_p = 6/pi for m = d = 1; mu(I) = mu_s +
// (mu_2 - mu_s)/(1 + I_0/I) (Jop, Forterre & Pouliquen, Nature 441, 727,
// 2006); phi(I) = phi_c - b I (GDR MiDi, Eur. Phys. J. E 14, 341, 2004; da
// Cruz et al., Phys. Rev. E 72, 021309, 2005).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "temp_dir_test.hpp"
#include "bagnold/analysis/report.hpp"
#include "bagnold/analysis/rulers.hpp"
#include "bagnold/analysis/result_file.hpp"
#include "bagnold/analysis/rheology.hpp"
#include "bagnold/analysis/seeds.hpp"
#include "bagnold/analysis/study.hpp"
#include "bagnold/theory/contact.hpp"

namespace a = bagnold::analysis;
namespace fs = std::filesystem;
using bagnold::schema::Estimate;
using bagnold::schema::Status;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Jop, Forterre & Pouliquen (2006), glass beads: mu_s = tan 20.9 deg,
// mu_2 = tan 32.76 deg, I_0 = 0.279.
const double kMuS = std::tan(20.9 * kPi / 180), kMu2 = std::tan(32.76 * kPi / 180), kI0 = 0.279;

std::vector<double> log_spaced(double lo, double hi, int n) {
  std::vector<double> v;
  for (int k = 0; k < n; ++k) v.push_back(lo * std::pow(hi / lo, double(k) / (n - 1)));
  return v;
}

// Standard deviation of the pulls (estimate - truth) / error over many
// synthetic data sets: 1 when the computed errors are right. With R sets
// the sample SD of a unit normal scatters by 1/sqrt(2R): R = 400 gives 0.035,
// and the band 0.8-1.2 is ~6 of those (the chi^2/dof > 1 scaling lowers
// the pulls' SD by a few per cent by design).
struct Pulls {
  std::vector<double> v;
  double sd() const {
    double m = 0, q = 0;
    for (double x : v) m += x;
    m /= double(v.size());
    for (double x : v) q += (x - m) * (x - m);
    return std::sqrt(q / double(v.size() - 1));
  }
  double mean() const {
    double m = 0;
    for (double x : v) m += x;
    return m / double(v.size());
  }
};

void write_ed(const fs::path& dir, double phi, double byy, double bxy, double rel_err, std::int64_t n = 500) {
  a::ResultWriter w((dir / ("ed_" + std::to_string(phi) + "_" + std::to_string(n) + ".h5")).string(), "ed");
  w.set_status(Status::complete);
  w.parameter("phi", phi);
  w.parameter("n", n);
  w.parameter("en", 0.9);
  w.parameter("et", 0.9);
  for (const auto& [k, v] : {std::pair{"Bxx", byy}, std::pair{"Byy", byy}, std::pair{"Bzz", 0.85 * byy},
                             std::pair{"Bxy", bxy}}) {
    w.summary(k, v);
    w.summary(std::string(k) + "_err", rel_err * v);
  }
  w.summary("gc_collision", 40.0);
  w.summary("Q6", 0.02);
  w.commit();
}

void write_chute(const fs::path& dir, double theta, double kn, double phi, double byy, double byy_err,
                 Status status = Status::steady) {
  a::ResultWriter w((dir / ("chute_" + std::to_string(theta) + "_" + std::to_string(kn) + ".h5")).string(), "chute");
  w.set_status(status);
  w.parameter("engine", std::string("lammps"));
  w.parameter("preset", std::string("narrow"));
  w.parameter("theta", theta);
  w.parameter("kn", kn);
  const double t = std::tan(theta * kPi / 180);
  for (const auto& [k, v] : std::vector<std::pair<const char*, double>>{
           {"phi", phi}, {"phi_err", 0.001}, {"gammadot", 0.3}, {"Byy", byy}, {"Byy_err", byy_err},
           {"Bxx", byy}, {"Bxx_err", byy_err}, {"Bzz", 0.9 * byy}, {"Bzz_err", byy_err},
           {"Bxy", 1.01 * t * byy}, {"Bxy_err", t * byy_err}, {"stress_ratio", 1.01 * t},
           {"stress_ratio_err", 0.004}, {"tan_theta_check", 1.01}, {"tan_theta_check_err", 0.01}})
    w.summary(k, v);
  w.commit();
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

using RheologyStudyTest = bagnold::testing::TempDirTest;

}  // namespace

// I = gammadot d / sqrt(P / rho_p) with P = B_yy gammadot^2 and rho_p = 6/pi
// (SPEC), computed here from a shear rate and a stress, against
// sqrt(rho_p / B_yy); its error by the delta method is half B_yy's relative
// error. mu = B_xy/B_yy with independent errors.
TEST(Rheology, InertialNumberAndFrictionFromKnownB) {
  const Estimate Byy{50.0, 1.0}, Bxy{22.0, 0.5};
  const double gammadot = 0.3, P = Byy.mean * gammadot * gammadot, rho_p = 1.0 / (kPi / 6.0);
  const Estimate I = a::inertial_number(Byy);
  EXPECT_NEAR(I.mean, gammadot / std::sqrt(P / rho_p), 1e-15);
  EXPECT_NEAR(I.mean, 0.195441004761, 1e-11);
  EXPECT_NEAR(I.error, I.mean * 0.5 * 1.0 / 50.0, 1e-15);
  const Estimate mu = a::friction_coefficient(Bxy, Byy);
  EXPECT_DOUBLE_EQ(mu.mean, 0.44);
  EXPECT_NEAR(mu.error, 0.44 * std::hypot(1.0 / 50.0, 0.5 / 22.0), 1e-15);
  // No flow (B_yy not positive or not measured): no number.
  EXPECT_TRUE(std::isnan(a::inertial_number({0.0, 1.0}).mean));
  EXPECT_TRUE(std::isnan(a::inertial_number({NAN, NAN}).mean));
  EXPECT_TRUE(std::isnan(a::friction_coefficient({1.0, 0.1}, {NAN, NAN}).mean));
}

// Jop et al.'s parameters from data with errors in mu only (as ED gives
// them, in size): every parameter within 3 of its computed errors in one
// set, and over 400 sets the pulls have mean ~0 and SD ~1.
TEST(Rheology, MuOfIFitRecoversKnownParametersWithinTheirErrors) {
  const auto Is = log_spaced(0.01, 2.0, 12);
  const double sigma = 0.004;
  std::mt19937 rng(20061);
  std::normal_distribution<double> noise(0.0, 1.0);
  Pulls pulls[3];
  const double truth[3] = {kMuS, kMu2, kI0};
  for (int set = 0; set < 400; ++set) {
    std::vector<a::DataPoint> pts;
    for (double I : Is) pts.push_back({{I, 0.0}, {a::mu_of_I(I, kMuS, kMu2, kI0) + sigma * noise(rng), sigma}});
    const a::Fit f = a::fit_mu_of_I(pts);
    ASSERT_TRUE(f.ok) << f.reason;
    ASSERT_EQ(f.names, (std::vector<std::string>{"mu_s", "mu_2", "I_0"}));
    EXPECT_EQ(f.dof, 9);
    for (int k = 0; k < 3; ++k) {
      ASSERT_GT(f.params[k].error, 0.0);
      pulls[k].v.push_back((f.params[k].mean - truth[k]) / f.params[k].error);
      if (set == 0) {
        EXPECT_NEAR(f.params[k].mean, truth[k], 3 * f.params[k].error) << f.names[k];
      }
    }
  }
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(pulls[k].mean(), 0.0, 0.2) << k;  // 0.05 expected scatter of the mean; a nonlinear bias is allowed 0.2
    EXPECT_GT(pulls[k].sd(), 0.8) << k;
    EXPECT_LT(pulls[k].sd(), 1.2) << k;
  }
}

// A chute's mu = tan(theta) is exact and its I carries the error: the fit
// weights by the effective variance f'(I)^2 sigma_I^2 (Orear 1982). Data
// with noise in I only recover the parameters with pulls of SD ~1.
TEST(Rheology, MuOfIFitWithErrorsInIOnly) {
  const auto Is = log_spaced(0.02, 2.0, 10);
  std::mt19937 rng(441727);
  std::normal_distribution<double> noise(0.0, 1.0);
  Pulls pulls[3];
  const double truth[3] = {kMuS, kMu2, kI0};
  for (int set = 0; set < 400; ++set) {
    std::vector<a::DataPoint> pts;
    for (double I : Is) {
      const double sI = 0.01 * I;  // 1 % in I, i.e. 2 % in B_yy
      pts.push_back({{I + sI * noise(rng), sI}, {a::mu_of_I(I, kMuS, kMu2, kI0), 0.0}});
    }
    const a::Fit f = a::fit_mu_of_I(pts);
    ASSERT_TRUE(f.ok) << f.reason;
    for (int k = 0; k < 3; ++k) pulls[k].v.push_back((f.params[k].mean - truth[k]) / f.params[k].error);
  }
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(pulls[k].mean(), 0.0, 0.2) << k;
    EXPECT_GT(pulls[k].sd(), 0.8) << k;
    EXPECT_LT(pulls[k].sd(), 1.2) << k;
  }
}

// phi(I) = phi_c - b I with errors on both coordinates (a chute's phi and
// I): phi_c = 0.60, b = 0.33 recovered with pulls of SD ~1; two points are
// fitted exactly (no degree of freedom, no error scaling).
TEST(Rheology, PhiOfIFitRecoversKnownParametersWithinTheirErrors) {
  const double phi_c = 0.60, b = 0.33;
  std::mt19937 rng(2004);
  std::normal_distribution<double> noise(0.0, 1.0);
  Pulls pulls[2];
  for (int set = 0; set < 400; ++set) {
    std::vector<a::DataPoint> pts;
    for (double I : {0.01, 0.03, 0.06, 0.1, 0.15, 0.2, 0.3}) {
      const double sI = 0.02 * I, sphi = 0.001;
      pts.push_back({{I + sI * noise(rng), sI}, {phi_c - b * I + sphi * noise(rng), sphi}});
    }
    const a::Fit f = a::fit_phi_of_I(pts);
    ASSERT_TRUE(f.ok) << f.reason;
    ASSERT_EQ(f.names, (std::vector<std::string>{"phi_c", "b"}));
    pulls[0].v.push_back((f.params[0].mean - phi_c) / f.params[0].error);
    pulls[1].v.push_back((f.params[1].mean - b) / f.params[1].error);
    if (set == 0) {
      EXPECT_NEAR(f.params[0].mean, phi_c, 3 * f.params[0].error);
      EXPECT_NEAR(f.params[1].mean, b, 3 * f.params[1].error);
    }
  }
  for (auto& p : pulls) {
    EXPECT_NEAR(p.mean(), 0.0, 0.2);
    EXPECT_GT(p.sd(), 0.8);
    EXPECT_LT(p.sd(), 1.2);
  }
  const a::Fit two = a::fit_phi_of_I({{{0.1, 0.0}, {0.567, 0.001}}, {{0.3, 0.0}, {0.501, 0.001}}});
  ASSERT_TRUE(two.ok);
  EXPECT_EQ(two.dof, 0);
  EXPECT_NEAR(two.params[1].mean, 0.33, 1e-12);
  EXPECT_NEAR(two.params[0].mean, 0.6, 1e-12);
  // Errors from the two points alone: sigma_b = sqrt(2) 0.001 / 0.2.
  EXPECT_NEAR(two.params[1].error, std::sqrt(2.0) * 0.001 / 0.2, 1e-12);
}

// Points that share their degrees of freedom (DataPoint::share; correlated
// slabs of one chute): the same points and errors give the same parameters
// and chi^2, but chi^2/dof counts the shares. Four points on a line with
// scatter: chi^2 / (4 - 2) scales the errors; at share 0.75 each the dof is
// 3 - 2 = 1 and the scale grows by sqrt(2).
TEST(Rheology, SharedDegreesOfFreedomScaleTheErrors) {
  std::vector<a::DataPoint> pts;
  const double dy[4] = {0.003, -0.003, -0.003, 0.003};
  for (int k = 0; k < 4; ++k) pts.push_back({{0.1 + 0.05 * k, 0.0}, {0.6 - 0.33 * (0.1 + 0.05 * k) + dy[k], 0.001}});
  const a::Fit plain = a::fit_phi_of_I(pts);
  for (auto& p : pts) p.share = 0.75;
  const a::Fit shared = a::fit_phi_of_I(pts);
  ASSERT_TRUE(plain.ok && shared.ok);
  EXPECT_EQ(plain.dof, 2.0);
  EXPECT_EQ(shared.dof, 1.0);
  EXPECT_EQ(shared.chi2, plain.chi2);
  EXPECT_GT(plain.chi2 / plain.dof, 1.0);  // the scatter is 3 sigma: errors are scaled
  EXPECT_NEAR(shared.error_scale, std::sqrt(2.0) * plain.error_scale, 1e-12);
  EXPECT_NEAR(shared.params[1].error, std::sqrt(2.0) * plain.params[1].error, 1e-12);
  // Fewer independent points than parameters: no scale, and the note says why.
  for (auto& p : pts) p.share = 0.25;
  const a::Fit few = a::fit_phi_of_I(pts);
  EXPECT_EQ(few.dof, -1.0);
  EXPECT_EQ(few.error_scale, 1.0);
  EXPECT_NE(few.note.find("fewer independent points than parameters"), std::string::npos) << few.note;
  // Eighteen slabs of 1/6 each (three chutes of six) are 3 points to the dof
  // tests, not the 2.9999999999999991 their sum rounds to: dof 1, errors scaled.
  std::vector<a::DataPoint> slabs;
  for (int k = 0; k < 18; ++k) {
    const double I = 0.1 + 0.01 * k;
    slabs.push_back({{I, 0.0}, {0.6 - 0.33 * I + (k % 2 ? 0.003 : -0.003), 0.001}, 1.0 / 6});
  }
  const a::Fit sixths = a::fit_phi_of_I(slabs);
  ASSERT_TRUE(sixths.ok);
  EXPECT_EQ(sixths.dof, 1.0);
  EXPECT_GT(sixths.error_scale, 1.0);
}

// Too few points give no number, with the reason; so does a set whose I_0
// the data cannot fix (mu linear in I: the best I_0 runs off to infinity).
TEST(Rheology, NotEnoughPointsGivesNoNumber) {
  const a::Fit mu2 = a::fit_mu_of_I({{{0.1, 0.01}, {0.4, 0.0}}, {{0.2, 0.01}, {0.45, 0.0}}});
  EXPECT_FALSE(mu2.ok);
  EXPECT_EQ(mu2.reason, "not enough points (2; mu(I) needs 3)");
  ASSERT_EQ(mu2.params.size(), 3u);
  for (const auto& p : mu2.params) EXPECT_TRUE(std::isnan(p.mean));
  const a::Fit same_I = a::fit_mu_of_I(
      {{{0.1, 0.01}, {0.4, 0.0}}, {{0.1, 0.01}, {0.41, 0.0}}, {{0.2, 0.01}, {0.45, 0.0}}});
  EXPECT_FALSE(same_I.ok);
  EXPECT_EQ(same_I.reason, "not enough points (fewer than 3 values of I)");
  const a::Fit phi1 = a::fit_phi_of_I({{{0.1, 0.01}, {0.56, 0.001}}});
  EXPECT_FALSE(phi1.ok);
  EXPECT_EQ(phi1.reason, "not enough points (1; phi(I) needs 2)");
  EXPECT_FALSE(a::fit_phi_of_I({}).ok);
  std::vector<a::DataPoint> linear;
  for (double I : {0.01, 0.02, 0.04, 0.08}) linear.push_back({{I, 0.0}, {0.38 + 0.5 * I, 0.001}});
  const a::Fit lin = a::fit_mu_of_I(linear);
  EXPECT_FALSE(lin.ok);
  EXPECT_NE(lin.reason.find("I_0 not constrained"), std::string::npos) << lin.reason;
}

// Linear interpolation in x between the bracketing points (given in any
// order), never beyond them; the error carries the points' y errors and
// the x errors through the slope.
TEST(Rheology, InterpolationInIBetweenBracketingPointsOnly) {
  const std::vector<a::DataPoint> curve = {
      {{0.30, 0.003}, {0.47, 0.002}}, {{0.10, 0.001}, {0.42, 0.004}}, {{0.20, 0.002}, {0.45, 0.002}}};
  const Estimate x{0.125, 0.0025};
  const Estimate y = a::interpolate_in_x(curve, x);
  const double w = 0.25, slope = (0.45 - 0.42) / 0.1;
  EXPECT_NEAR(y.mean, 0.75 * 0.42 + 0.25 * 0.45, 1e-15);
  const double ey2 = std::pow(0.75 * 0.004, 2) + std::pow(w * 0.002, 2);
  const double ex2 = std::pow(0.0025, 2) + std::pow(0.75 * 0.001, 2) + std::pow(w * 0.002, 2);
  EXPECT_NEAR(y.error, std::sqrt(ey2 + slope * slope * ex2), 1e-15);
  EXPECT_NEAR(a::interpolate_in_x(curve, {0.3, 0.0}).mean, 0.47, 1e-15);  // the end point itself
  EXPECT_TRUE(std::isnan(a::interpolate_in_x(curve, {0.0999, 0.0}).mean));
  EXPECT_TRUE(std::isnan(a::interpolate_in_x(curve, {0.31, 0.0}).mean));
  EXPECT_TRUE(std::isnan(a::interpolate_in_x({curve[0]}, {0.3, 0.0}).mean));
}

// The study: ED states of known B give I and mu per state; a chute inside
// ED's I range is compared with ED interpolated in I at its own I, one
// outside is "outside ED range"; the equal-I verdict needs 2e5 and 2e8.
TEST_F(RheologyStudyTest, EqualIComparisonAndVerdict) {
  // ED: I = sqrt(rho_p/B_yy) = 0.1954 (B_yy 50) and 0.1235 (B_yy 125).
  write_ed(dir, 0.55, 50.0, 22.5, 0.01);
  write_ed(dir, 0.57, 125.0, 53.75, 0.01);
  // A chute halfway in I between them (B_yy from the I wanted) at 2e8, one
  // far below ED's range at 2e5.
  const double I_ed55 = std::sqrt(a::kParticleDensity / 50.0), I_ed57 = std::sqrt(a::kParticleDensity / 125.0);
  const double I_mid = 0.5 * (I_ed55 + I_ed57), byy_mid = a::kParticleDensity / (I_mid * I_mid);
  write_chute(dir, 25, 2e8, 0.556, byy_mid, 0.02 * byy_mid);
  write_chute(dir, 22, 2e5, 0.577, 1250, 90);
  const auto s = a::load_study(dir.string());

  const auto points = a::rheology_points(s);
  int ed = 0, theory = 0, de = 0;
  for (const auto& p : points) {
    if (p.route == a::Route::ed) {
      ++ed;
      const double byy = p.phi.mean < 0.56 ? 50.0 : 125.0;
      EXPECT_NEAR(p.I.mean, std::sqrt(a::kParticleDensity / byy), 1e-14);
      EXPECT_NEAR(p.mu.mean, 0.45 - (p.phi.mean < 0.56 ? 0.0 : 0.02), 1e-14);
      // The ED error includes the seed-scatter factor (seeds.hpp).
      EXPECT_NEAR(p.I.error, p.I.mean * 0.5 * 0.01 * a::scatter_factor(500), 1e-14);
    }
    if (p.route == a::Route::theory) ++theory;
    if (p.route == a::Route::de) {
      ++de;
      // A chute's mu is its measured stress ratio, 1 % above tan theta here, with its error (SPEC: never tan theta).
      EXPECT_NEAR(p.mu.mean, 1.01 * std::tan(p.theta * kPi / 180), 1e-12);
      EXPECT_EQ(p.mu.error, 0.004);
      EXPECT_NEAR(p.stress_ratio.mean, 1.01 * std::tan(p.theta * kPi / 180), 1e-12);
    }
  }
  EXPECT_EQ(ed, 2);
  EXPECT_EQ(theory, 2);
  EXPECT_EQ(de, 2);

  const auto rows = a::equal_i_rows(s);
  ASSERT_EQ(rows.size(), 2u);
  for (const auto& r : rows) {
    if (r.run->kn == 2e8) {
      ASSERT_TRUE(r.inside);
      EXPECT_NEAR(r.I.mean, I_mid, 1e-12);
      EXPECT_NEAR(r.mu_ed.mean, 0.5 * (0.45 + 0.43), 1e-12);
      EXPECT_NEAR(r.phi_ed.mean, 0.56, 1e-12);
      EXPECT_NEAR(r.mu_ratio.mean, 1.01 * std::tan(25 * kPi / 180) / 0.44, 1e-12);
      EXPECT_NEAR(r.phi_diff.mean, -0.004, 1e-12);
      EXPECT_NEAR(r.phi_tolerance, std::log(1.4) / (std::log(125.0 / 50.0) / 0.02), 1e-12);
    } else {
      EXPECT_FALSE(r.inside);
      EXPECT_TRUE(std::isnan(r.mu_ed.mean));
    }
  }
  // Only the 2e8 chute lies inside ED's I range: not measured, never held.
  auto claim = [&]() {
    for (const auto& c : a::verdicts(a::load_study(dir.string())))
      if (c.statement.find("equal inertial number") != std::string::npos) return c;
    ADD_FAILURE() << "no equal-I claim";
    return a::Claim{};
  };
  const auto c1 = claim();
  EXPECT_EQ(c1.verdict, a::Verdict::not_measured) << c1.evidence;
  EXPECT_NE(c1.evidence.find("outside ED range: theta=22 kn=2e+05"), std::string::npos) << c1.evidence;
  EXPECT_NE(c1.evidence.find("no 2e5 chute inside ED's I range"), std::string::npos) << c1.evidence;
  // A 2e5 chute at ED's own I and phi (the end of ED's range): mu 1.3 %
  // above (tan 24.5 / 0.45) and phi equal: held, both 2e5 and 2e8 measured.
  write_chute(dir, 24.5, 2e5, 0.55, 50.0, 1.0);
  const auto c2 = claim();
  EXPECT_EQ(c2.verdict, a::Verdict::held) << c2.evidence;
  // The same chute 0.01 denser than ED at its I: beyond the tolerance
  // (ln 1.4 / 45.8 = 0.0073): not held.
  fs::remove(dir / ("chute_" + std::to_string(24.5) + "_" + std::to_string(2e5) + ".h5"));
  write_chute(dir, 24.5, 2e5, 0.56, 50.0, 1.0);
  const auto c3 = claim();
  EXPECT_EQ(c3.verdict, a::Verdict::not_held) << c3.evidence;
  EXPECT_NE(c3.evidence.find("phi off"), std::string::npos) << c3.evidence;
}

// No ED at all: the claim is not measured, and the report writes the
// section with "not enough points" where a route has too few points and
// "outside ED range" for the chutes.
TEST_F(RheologyStudyTest, ReportSaysNotEnoughPointsAndOutsideEdRange) {
  write_chute(dir, 24, 2e5, 0.565, 210, 4.5);
  write_chute(dir, 25, 2e5, 0.555, 96, 1.7);
  write_ed(dir, 0.52, 21.8, 10.2, 0.01);
  write_ed(dir, 0.54, 36.2, 16.5, 0.01);
  a::ReportOptions o;
  o.dir = dir.string();
  o.figures = false;
  const auto files = a::write_report(o);
  const std::string md = read(files.report_md);
  EXPECT_NE(md.find("## Inertial number: mu(I) and phi(I)"), std::string::npos);
  EXPECT_NE(md.find("rho_p = 6/pi"), std::string::npos);
  EXPECT_NE(md.find("I = sqrt(rho_p / B_yy)"), std::string::npos);
  // Two chutes at 2e5: a phi(I) fit, no mu(I) fit; two ED states likewise.
  EXPECT_NE(md.find("| DE lammps narrow k_n = 2e+05 | 0.0954-0.141 | 2 | not enough points | — | — | — |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("mu(I): not enough points (2; mu(I) needs 3)"), std::string::npos);
  EXPECT_NE(md.find("outside ED range"), std::string::npos);
  EXPECT_NE(md.find("no no-flow run on disk"), std::string::npos);
  for (const auto& c : a::verdicts(a::load_study(dir.string())))
    if (c.statement.find("equal inertial number") != std::string::npos) {
      EXPECT_EQ(c.verdict, a::Verdict::not_measured);
    }
  // summary.csv: the new columns at the end, a chute's mu = tan(theta).
  const std::string csv = read(files.summary_csv);
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_NE(header.find(",seeds,error_factor,I,I_err,mu,mu_err,stress_ratio,stress_ratio_err"), std::string::npos)
      << header;
}

// The equal-I ruler's k_n -> infinity limit (equal_i_limit): a weighted line
// in each chute's own t_c gammadot. Closed form: for equal errors sigma at
// x_i, the intercept's error is sigma sqrt(sum x^2 / (n sum x^2 - (sum x)^2)).
TEST(EqualILimit, InterceptOfALineInTcGammadotWithItsClosedFormError) {
  namespace th = bagnold::theory;
  std::vector<a::ChuteRun> runs(6);
  const double kns[] = {2e6, 2e7, 2e8, 6.3e7, 2e5, 2e8};
  for (std::size_t i = 0; i < runs.size(); ++i) {
    runs[i].engine = "lammps";
    runs[i].kn = kns[i];
    runs[i].en = 0.9;
    runs[i].gammadot = {0.5, 0.01};
  }
  runs[5].engine = "ed";  // an ED chute is no DE point of the limit
  const double sigma = 0.01, a0 = 1.02, slope = 30.0, phi0 = -0.004, phi_slope = 2.0;
  std::vector<a::EqualIRow> rows;
  std::vector<double> xs;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    a::EqualIRow r;
    r.run = &runs[i];
    r.inside = true;
    const double x = th::contact_duration(kns[i], th::normal_damping(kns[i], 0.9)) * 0.5;
    r.mu_ratio = {a0 + slope * x, sigma};
    r.phi_diff = {phi0 + phi_slope * x, 0.001};
    rows.push_back(r);
    if (runs[i].engine == "lammps" && x <= a::kEqualIMaxTcGd) xs.push_back(x);
  }
  a::EqualIRow outside;
  outside.run = &runs[0];
  outside.inside = false;  // beyond ED's I range: never fitted
  outside.mu_ratio = {5.0, 0.01};
  rows.push_back(outside);
  const a::EqualILimit l = a::equal_i_limit(rows);
  ASSERT_EQ(xs.size(), 4u);  // 2e6, 2e7, 2e8, 6.3e7; 2e5 (t_c gammadot ~3.6e-3) is beyond the range
  EXPECT_EQ(l.beyond, 1);
  ASSERT_TRUE(l.mu_ratio.ok && l.phi_diff.ok);
  EXPECT_EQ(l.mu_ratio.points, 4);
  double sx = 0, sxx = 0;
  for (double x : xs) sx += x, sxx += x * x;
  const double n = static_cast<double>(xs.size());
  EXPECT_NEAR(l.mu_ratio.intercept.mean, a0, 1e-9);
  EXPECT_NEAR(l.mu_ratio.slope.mean, slope, 1e-6);
  EXPECT_NEAR(l.mu_ratio.intercept.error, sigma * std::sqrt(sxx / (n * sxx - sx * sx)), 1e-12);
  EXPECT_NEAR(l.phi_diff.intercept.mean, phi0, 1e-12);
  EXPECT_NEAR(l.mu_ratio.chi2_dof, 0.0, 1e-12);  // exact points
  // Two chutes in range make no line: not measured, never a two-point guess.
  rows.erase(rows.begin() + 1, rows.begin() + 3);
  EXPECT_FALSE(a::equal_i_limit(rows).mu_ratio.ok);
}

// Two starts (starts.hpp, shared/SPEC.md "Steady chutes"): runs of one flow
// from two starts meet when B_yy, phi and mu agree within the family-wise
// band (z(3) = 2.39 for one group: 3 quantities); 3 combined errors apart they
// are two branches; a start still transient is listed, not compared.
TEST(TwoStarts, MeetWithinTheBandOrShowTwoBranches) {
  auto run = [](const std::string& start, double ux, double byy, double phi, double mu, Status st) {
    a::ChuteRun r;
    r.engine = "lammps", r.preset = "narrow", r.theta = 24, r.kn = 2e8, r.en = r.et = 0.9;
    r.start = start, r.window = 5, r.flow_tau = 190, r.status = st;
    r.ux = {ux, 0.05}, r.Byy = {byy, 1.0}, r.phi = {phi, 0.0005}, r.stress_ratio = {mu, 0.002};
    return r;
  };
  a::Study s;
  s.chute.push_back(run("u_surface 18", 12.1, 57.0, 0.5514, 0.4452, Status::steady));
  s.chute.push_back(run("restart r (k_n 2e8)", 12.0, 58.0, 0.5519, 0.4450, Status::steady));
  // B_yy 1.4 combined errors apart (1.0 and 1.0 each), phi 0.7: they meet.
  auto g = a::start_groups(s);
  ASSERT_EQ(g.size(), 1u);
  EXPECT_TRUE(g[0].compared);
  EXPECT_NEAR(g[0].z, 2.394, 1e-3);
  EXPECT_TRUE(g[0].meet);
  EXPECT_EQ(a::claim_two_starts(s).verdict, a::Verdict::held);
  // The slow start at B_yy 108 (the 24 deg DE chains of studies/steady): two branches.
  s.chute[1] = run("restart r (k_n 2e8)", 8.7, 108.0, 0.5625, 0.4450, Status::steady);
  g = a::start_groups(s);
  EXPECT_FALSE(g[0].meet);
  EXPECT_EQ(g[0].runs.front()->ux.mean, 8.7);  // slowest first
  EXPECT_NEAR(g[0].byy.mean, 57.0 / 108.0 - 1, 1e-12);
  EXPECT_EQ(a::claim_two_starts(s).verdict, a::Verdict::not_held);
  // One start transient: listed, not compared, not measured.
  s.chute[1].status = Status::transient;
  g = a::start_groups(s);
  EXPECT_FALSE(g[0].compared);
  EXPECT_EQ(a::claim_two_starts(s).verdict, a::Verdict::not_measured);
  // A run without a start (not --until-steady) is in no group.
  s.chute[1].start.clear();
  EXPECT_TRUE(a::start_groups(s).empty());
}

// A steady DE chute at 2e8 whose profile carries its slabs' errors: slabs
// at y = 1.5 (outside the bulk 2-8) and 2.5 ... 7.5, each with mu_DE = 1.05
// mu_ED(I_k) and phi_DE = phi_ED(I_k) - 0.003 for ED linear in I between
// (I55: mu 0.45, phi 0.55) and (I57: mu 0.43, phi 0.57); slab errors mu
// 0.004 + 0.001 k, phi 0.002, B_yy 2 %; the bulk's phi error phi_err_bulk.
void write_slab_chute(const fs::path& file, double theta, double I55, double I57, double phi_err_bulk,
                      bool bulk_byy = true) {
  auto mu_ed = [&](double I) { return 0.43 + (I - I57) / (I55 - I57) * 0.02; };
  auto phi_ed = [&](double I) { return 0.57 - (I - I57) / (I55 - I57) * 0.02; };
  const double t = std::tan(theta * kPi / 180);
  a::ResultWriter w(file.string(), "chute");
  w.set_status(Status::steady);
  w.parameter("engine", std::string("lammps"));
  w.parameter("preset", std::string("narrow"));
  w.parameter("theta", theta);
  w.parameter("kn", 2e8);
  const double byy_bulk = a::kParticleDensity / std::pow(0.5 * (I55 + I57), 2);
  if (bulk_byy) w.summary("Byy", byy_bulk);
  for (const auto& [k, v] : std::vector<std::pair<const char*, double>>{
           {"phi", 0.56}, {"phi_err", phi_err_bulk}, {"gammadot", 0.3}, {"Byy_err", 0.03 * byy_bulk},
           {"Bxx", byy_bulk}, {"Bxx_err", 0.03 * byy_bulk}, {"Bzz", byy_bulk}, {"Bzz_err", 0.03 * byy_bulk},
           {"Bxy", t * byy_bulk}, {"Bxy_err", 0.03 * t * byy_bulk}, {"stress_ratio", t}, {"stress_ratio_err", 0.001},
           {"tan_theta_check", 1.0}, {"tan_theta_check_err", 0.002}, {"bulk_lo", 2.0}, {"bulk_hi", 8.0}})
    w.summary(k, v);
  // Slabs at y = 1.5 (outside the bulk) and 2.5 ... 7.5, gammadot 0.3.
  const std::string cols = "y,phi,gammadot,Pkin_xx,Pcon_xx,Pkin_yy,Pcon_yy,Pkin_zz,Pcon_zz,Pkin_xy,Pcon_xy,Byy,mu,mu_err,phi_err,Byy_err";
  std::vector<double> rows;
  for (int k = 0; k < 7; ++k) {
    const double y = 1.5 + k, I = I57 + (I55 - I57) * (0.1 + 0.12 * k), byy = a::kParticleDensity / (I * I);
    const double pyy = byy * 0.09, mu = 1.05 * mu_ed(I);
    for (double v : {y, phi_ed(I) - 0.003, 0.3, 0.0, pyy, 0.0, pyy, 0.0, pyy, 0.0, -mu * pyy, byy, mu,
                     0.004 + 0.001 * k, 0.002, 0.02 * byy})
      rows.push_back(v);
  }
  w.matrix("profile", 7, 16, rows, cols);
  w.commit();
}

// The local rheology slab by slab: a chute whose profile carries its slabs'
// block errors enters the fits one slab at a time and is compared with ED at
// each slab's own I. Built so that every bulk slab has mu_DE = 1.05
// mu_ED(I_k) and phi_DE = phi_ED(I_k) - 0.003 (ED linear in I between its
// two states): the slab-by-slab ratio is 1.05 and the phi offset -0.003
// exactly, with chi^2 0, so their errors are the weighted means' plain ones
// 1/sqrt(sum 1/err_k^2), floored at the chute's own bulk errors (and the
// bulk row's where the bulk is inside ED's range). A slab outside the
// bulk is not read; a chute without the slabs' errors keeps its bulk point.
TEST_F(RheologyStudyTest, LocalRheologySlabBySlab) {
  write_ed(dir, 0.55, 50.0, 22.5, 0.01);
  write_ed(dir, 0.57, 125.0, 53.75, 0.01);
  const double I55 = std::sqrt(a::kParticleDensity / 50.0), I57 = std::sqrt(a::kParticleDensity / 125.0);
  auto mu_ed = [&](double I) { return 0.43 + (I - I57) / (I55 - I57) * 0.02; };
  const double theta = 24, t = std::tan(theta * kPi / 180);
  write_chute(dir, 22, 2e5, 0.577, 1250, 90);  // no profile: its bulk point only
  write_slab_chute(dir / "chute_local.h5", theta, I55, I57, 0.001);
  const auto s = a::load_study(dir.string());
  const auto local = a::local_points(s);
  ASSERT_EQ(local.size(), 6u);  // y = 2.5 ... 7.5
  double w_sum = 0, chi2 = 0;
  for (std::size_t k = 0; k < local.size(); ++k) {
    const auto& p = local[k];
    const double I = I57 + (I55 - I57) * (0.1 + 0.12 * (k + 1));
    EXPECT_EQ(p.slab_y, 2.5 + k);
    EXPECT_NEAR(p.I.mean, I, 1e-12);
    EXPECT_NEAR(p.I.error, 0.5 * 0.02 * I, 1e-12);  // dI/I = dB_yy / (2 B_yy)
    EXPECT_NEAR(p.mu.mean, 1.05 * mu_ed(I), 1e-12);
    EXPECT_EQ(p.phi.error, 0.002);
    const double err = 0.004 + 0.001 * (k + 1);
    EXPECT_EQ(p.mu.error, err);
    chi2 += std::pow((p.mu.mean - t) / err, 2);
    // The ratio's error: mu's and ED's (interpolated) relative errors in quadrature.
    const Estimate r = a::ratio(p.mu, a::interpolate_in_x({{{I55, I55 * 0.005 * a::scatter_factor(500)}, a::ed_mu(s.ed[0])},
                                                           {{I57, I57 * 0.005 * a::scatter_factor(500)}, a::ed_mu(s.ed[1])}},
                                                          p.I));
    EXPECT_NEAR(r.mean, 1.05, 1e-9);
    w_sum += 1 / (r.error * r.error);
  }
  // The fits read this chute slab by slab and the other by its bulk point.
  int de = 0, slabs = 0;
  for (const auto& p : a::fit_points(s))
    if (p.route == a::Route::de) ++de, slabs += std::isfinite(p.slab_y);
  EXPECT_EQ(de, 7);
  EXPECT_EQ(slabs, 6);
  int fits_2e8 = 0;
  for (const auto& f : a::rheology_fits(a::fit_points(s)))
    if (f.route == a::Route::de && f.kn == 2e8) {
      ++fits_2e8;
      EXPECT_EQ(f.local_chutes, 1);
      EXPECT_EQ(f.runs, 1);
      // Six slabs of one angle make no curve: a fit needs as many runs as parameters.
      EXPECT_FALSE(f.mu.ok);
      EXPECT_NE(f.mu.reason.find("not enough runs (1, 1 of them slab by slab; mu(I) needs 3)"), std::string::npos)
          << f.mu.reason;
      EXPECT_FALSE(f.phi.ok);
    }
  EXPECT_EQ(fits_2e8, 1);
  // The slabs' weight in the fits. mu: the bulk's error 0.001 is below what
  // six independent slabs give (1/sqrt(sum 1/err_k^2) = 0.0028), so the slabs
  // keep their errors and count one each. phi: the bulk's 0.001 is above the
  // independent 0.002/sqrt(6) = 0.00082, so each slab's error grows by
  // f = sqrt(0.001^2 * 6 / 0.002^2) and together the six weigh as the bulk
  // point (sum 1/err'^2 = 1/0.001^2), each counting 1/f^2 of a point. I: its
  // bulk error 1.5 % of I against 1 % per slab.
  const double f2_phi = 0.001 * 0.001 * 6 / (0.002 * 0.002);
  const double I_bulk = std::sqrt(a::kParticleDensity / (a::kParticleDensity / std::pow(0.5 * (I55 + I57), 2)));
  double inv_I = 0;
  for (const auto& p : local) inv_I += 1 / (p.I.error * p.I.error);
  const double f2_I = std::max(1.0, std::pow(0.015 * I_bulk, 2) * inv_I);
  EXPECT_GT(f2_I, 1.0);
  double weight_phi = 0, weight_I = 0, shares_phi = 0, shares_mu = 0;
  for (const auto& p : a::fit_points(s))
    if (std::isfinite(p.slab_y)) {
      EXPECT_EQ(p.mu.error, 0.004 + 0.001 * (p.slab_y - 1.5));
      EXPECT_EQ(p.share_mu, 1.0);
      EXPECT_NEAR(p.phi.error, 0.002 * std::sqrt(f2_phi), 1e-15);
      EXPECT_NEAR(p.share_phi, 1 / f2_phi, 1e-12);
      weight_phi += 1 / (p.phi.error * p.phi.error);
      weight_I += 1 / (p.I.error * p.I.error);
      shares_phi += p.share_phi, shares_mu += p.share_mu;
    }
  EXPECT_NEAR(weight_phi, 1 / (0.001 * 0.001), 1e-6 / (0.001 * 0.001));
  EXPECT_NEAR(weight_I, 1 / std::pow(0.015 * I_bulk, 2), 1e-9 / std::pow(0.015 * I_bulk, 2));
  EXPECT_NEAR(shares_phi, 6 / f2_phi, 1e-12);
  EXPECT_EQ(shares_mu, 6.0);

  const auto rows = a::slab_equal_i_rows(s);
  ASSERT_EQ(rows.size(), 1u);
  const auto& r = rows[0];
  EXPECT_EQ(r.slabs, 6);
  EXPECT_EQ(r.inside, 6);
  EXPECT_NEAR(r.balance_chi2, chi2, 1e-9 * chi2);
  EXPECT_NEAR(r.mu_ratio.mean, 1.05, 1e-9);
  double bulk_err = 0;
  for (const auto& b : a::equal_i_rows(s))
    if (b.run == r.run) bulk_err = b.mu_ratio.error;
  EXPECT_NEAR(r.mu_ratio.error, std::max(1 / std::sqrt(w_sum), bulk_err), 1e-9);
  EXPECT_NEAR(r.phi_diff.mean, -0.003, 1e-9);
  // The report prints the section with the chute's row.
  const auto files = a::write_report({dir.string(), false});
  const std::string md = read(files.report_md);
  EXPECT_NE(md.find("### Local rheology slab by slab"), std::string::npos);
  EXPECT_NE(md.find("1 chute slab by slab"), std::string::npos);
}

// The slabs' share of the fits' degrees of freedom (analysis/src/rheology.cpp
// fit_points). A chute whose bulk phi (0.003) is known worse than each of
// its slabs' (0.002) counts as the one point its bulk is: each of its six
// slabs' errors grows by f = sqrt(0.003^2 * 6 / 0.002^2) so that together
// they weigh 1/0.003^2, and each counts 1/6 of a point, not 1/f^2 (their
// shares would sum to 0.44). A chute whose bulk has no I (no B_yy) weighs
// its slabs as one slab: errors times sqrt(6), shares 1/6.
TEST_F(RheologyStudyTest, SlabsOfAChuteCountAtLeastItsBulkPoint) {
  write_ed(dir, 0.55, 50.0, 22.5, 0.01);
  write_ed(dir, 0.57, 125.0, 53.75, 0.01);
  const double I55 = std::sqrt(a::kParticleDensity / 50.0), I57 = std::sqrt(a::kParticleDensity / 125.0);
  write_slab_chute(dir / "chute_worse_bulk.h5", 24, I55, I57, 0.003);
  write_slab_chute(dir / "chute_no_bulk.h5", 25, I55, I57, 0.001, false);
  const auto s = a::load_study(dir.string());
  std::map<double, int> slabs;
  std::map<double, double> weight, shares;
  int bulk_points = 0;
  for (const auto& p : a::fit_points(s)) {
    if (p.route != a::Route::de) continue;
    if (!std::isfinite(p.slab_y)) {
      ++bulk_points;
      continue;
    }
    const double theta = p.chute->theta;
    ++slabs[theta];
    weight[theta] += 1 / (p.phi.error * p.phi.error);
    shares[theta] += p.share_phi;
    if (theta == 24) {
      EXPECT_NEAR(p.phi.error, 0.002 * std::sqrt(0.003 * 0.003 * 6 / (0.002 * 0.002)), 1e-15);
    } else {
      EXPECT_NEAR(p.phi.error, 0.002 * std::sqrt(6.0), 1e-15);
      EXPECT_NEAR(p.mu.error, (0.004 + 0.001 * (p.slab_y - 1.5)) * std::sqrt(6.0), 1e-15);
    }
    EXPECT_NEAR(p.share_phi, 1.0 / 6, 1e-15);
    EXPECT_TRUE(std::isfinite(p.share_mu) && p.share_mu > 0) << p.share_mu;
  }
  EXPECT_EQ(bulk_points, 0);  // both chutes enter slab by slab
  EXPECT_EQ(slabs[24], 6);
  EXPECT_EQ(slabs[25], 6);
  EXPECT_NEAR(weight[24], 1 / (0.003 * 0.003), 1e-6 / (0.003 * 0.003));
  EXPECT_NEAR(shares[24], 1.0, 1e-12);
  EXPECT_NEAR(shares[25], 1.0, 1e-12);
  // The equal-I phi offset slab by slab: the six slabs' weighted mean (0.0012
  // in the 25 deg chute, whose bulk phi is known to 0.001) would know phi
  // better than the 24 deg chute's own bulk (0.003): floored there, at its
  // bulk row's error (0.003 and ED's in quadrature; its bulk is inside ED's range).
  double floored = 0, unfloored = 0, bulk_row = 0;
  for (const auto& r : a::slab_equal_i_rows(s)) (r.run->theta == 24 ? floored : unfloored) = r.phi_diff.error;
  for (const auto& b : a::equal_i_rows(s))
    if (b.run->theta == 24) bulk_row = b.phi_diff.error;
  EXPECT_LT(unfloored, 0.003);
  EXPECT_GE(bulk_row, 0.003);
  EXPECT_NEAR(floored, bulk_row, 1e-15);
}

// A study read from its folder and a folder run apart (bagnold report
// --with): the other folder's files join, named by their path relative to
// the study's; one run in both folders is refused, naming both files.
TEST_F(RheologyStudyTest, StudyWithAFolderRunApart) {
  const fs::path main_dir = dir / "campaign", other = dir / "steady";
  fs::create_directories(main_dir);
  fs::create_directories(other);
  write_ed(main_dir, 0.55, 50.0, 22.5, 0.01);
  write_chute(main_dir, 22, 2e8, 0.578, 300, 6);
  write_chute(other, 24, 2e8, 0.563, 100, 3);
  const auto alone = a::load_study(main_dir.string());
  EXPECT_EQ(alone.chute.size(), 1u);
  const auto both = a::load_study(main_dir.string(), {other.string()});
  ASSERT_EQ(both.chute.size(), 2u);
  EXPECT_EQ(both.ed_runs.size(), 1u);
  EXPECT_EQ(both.chute[1].file, "../steady/chute_24.000000_200000000.000000.h5");
  write_chute(other, 22, 2e8, 0.578, 300, 6);
  try {
    a::load_study(main_dir.string(), {other.string()});
    FAIL() << "one run in two folders was read twice";
  } catch (const a::ResultFileError& e) {
    EXPECT_NE(std::string(e.what()).find("the same run"), std::string::npos) << e.what();
  }
  EXPECT_THROW(a::load_study(main_dir.string(), {(dir / "absent").string()}), a::ResultFileError);
}
