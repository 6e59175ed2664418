// The homogeneous-shear ruler (analysis/shear_ruler.hpp) on synthetic result
// files: DE shear points built as ED times (1 + a t_c gammadot), so the fit's
// intercept must come back as 1 (within its error) and the slope as a; the
// conditioning's phi offset is ln(ratio) over ED's d ln B_yy / d phi, which
// two ED states with a known B ratio fix; a DE set whose limit misses ED by
// 10 % fails the verdict.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include <unistd.h>

#include "bagnold/analysis/result_file.hpp"
#include "bagnold/analysis/shear_ruler.hpp"
#include "bagnold/analysis/study.hpp"
#include "bagnold/analysis/rulers.hpp"
#include "bagnold/analysis/summary_file.hpp"

namespace a = bagnold::analysis;
namespace fs = std::filesystem;

namespace {

void write_ed(const fs::path& dir, double phi, double byy) {
  a::ResultWriter w((dir / ("ed_" + std::to_string(phi) + ".h5")).string(), "ed");
  w.set_status(bagnold::schema::Status::complete);
  w.parameter("phi", phi);
  w.parameter("n", std::int64_t{500});
  w.parameter("en", 0.9);
  w.parameter("et", 0.9);
  for (const auto& [k, v] : {std::pair{"Byy", byy}, std::pair{"Bxx", byy}, std::pair{"Bzz", 0.8 * byy},
                             std::pair{"Bxy", 0.45 * byy}, std::pair{"T", 0.65}}) {
    w.summary(k, v);
    w.summary(std::string(k) + "_err", 0.005 * v);
  }
  w.commit();
}

void write_de(const fs::path& dir, double phi, double tc_gd, double byy, double mu, bool binary = true) {
  bagnold::schema::ShearSummary s;
  s.status = bagnold::schema::Status::complete;
  s.engine = "lammps";
  s.phi = phi;
  s.n = 500;
  s.en = s.et = 0.9;
  s.tc_gd = tc_gd;
  s.Byy = {byy, 0.01 * byy};
  s.Bxx = s.Byy;
  s.Bzz = {0.8 * byy, 0.008 * byy};
  s.Bxy = {mu * byy, 0.01 * mu * byy};
  s.mu = {mu, 0.005 * mu};
  s.T = {0.6, 0.006};
  s.binary = binary;
  a::ResultWriter w((dir / ("de_" + std::to_string(tc_gd) + ".h5")).string(), "shear");
  w.parameter("phi", phi);
  w.parameter("tc_gd", tc_gd);
  a::write_summary(w, s, bagnold::schema::shear_fields());
  w.commit();
}

class ShearRuler : public ::testing::Test {
 protected:
  // One folder per test and process: ctest runs the cases in parallel.
  fs::path dir = fs::temp_directory_path() /
                 ("bagnold-shear-ruler-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                  "-" + std::to_string(::getpid()));
  void SetUp() override {
    fs::remove_all(dir);
    fs::create_directories(dir);
    // ED: B_yy 50 at 0.55 and 50 e^{0.2} at 0.56: d ln B_yy / d phi = 20.
    write_ed(dir, 0.55, 50.0);
    write_ed(dir, 0.56, 50.0 * std::exp(0.2));
  }
  void TearDown() override { fs::remove_all(dir); }
};

}  // namespace

TEST_F(ShearRuler, FitReturnsTheHardLimitAndItsPhiOffset) {
  const double slope = 80.0;  // DE/ED - 1 per unit t_c gammadot
  for (double tc : {1e-3, 3e-4, 1e-4, 3e-5}) write_de(dir, 0.55, tc, 50.0 * (1 + slope * tc), 0.45 * (1 + 10 * tc));
  const auto s = a::load_study(dir.string());
  ASSERT_EQ(s.shear.size(), 4u);
  const auto rows = a::shear_comparisons(s);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_NEAR(rows.front().dlnB_dphi, 20.0, 1e-9);
  // phi offset of the stiffest-first sorted softest point: ln(1.08) / 20.
  EXPECT_NEAR(rows.front().phi_offset.mean, std::log(1.08) / 20.0, 1e-9);
  const auto limits = a::shear_limits(rows);
  ASSERT_EQ(limits.size(), 1u);
  const auto& l = limits.front();
  ASSERT_TRUE(l.byy.ok);
  EXPECT_EQ(l.byy.points, 4);
  // The points lie on the line exactly: the intercept is 1 and the slope 80 to
  // round-off, with the error the ratios' 1.1 % errors give.
  EXPECT_NEAR(l.byy.intercept.mean, 1.0, 1e-9);
  EXPECT_NEAR(l.byy.slope.mean, slope, 1e-6);
  EXPECT_GT(l.byy.intercept.error, 0.003);
  EXPECT_LT(l.byy.intercept.error, 0.02);
  EXPECT_NEAR(l.byy.chi2_dof, 0.0, 1e-12);
  const auto claim = a::claim_shear_limit(s);
  EXPECT_EQ(claim.verdict, a::Verdict::held) << claim.evidence;
  EXPECT_NE(claim.evidence.find("phi=0.55: B_yy 1"), std::string::npos) << claim.evidence;
}

// An enduring point (contacts longer than binary) inside the fit's t_c
// gammadot range is left out: on the line through the binary points the
// intercept is 1; with the enduring point 30 % high it would be ~1.1.
TEST_F(ShearRuler, EnduringPointsStayOutOfTheFit) {
  for (double tc : {3e-4, 1e-4, 3e-5}) write_de(dir, 0.55, tc, 50.0 * (1 + 80 * tc), 0.45);
  write_de(dir, 0.55, 1e-3, 50.0 * 1.3, 0.45, false);
  const auto s = a::load_study(dir.string());
  const auto limits = a::shear_limits(a::shear_comparisons(s));
  ASSERT_EQ(limits.size(), 1u);
  ASSERT_TRUE(limits.front().byy.ok);
  EXPECT_EQ(limits.front().byy.points, 3);
  EXPECT_NEAR(limits.front().byy.intercept.mean, 1.0, 1e-9);
}

TEST_F(ShearRuler, ALimitTenPercentOffIsNotHeld) {
  for (double tc : {1e-3, 3e-4, 1e-4, 3e-5}) write_de(dir, 0.55, tc, 55.0 * (1 + 80 * tc), 0.45);
  const auto s = a::load_study(dir.string());
  const auto claim = a::claim_shear_limit(s);
  EXPECT_EQ(claim.verdict, a::Verdict::not_held) << claim.evidence;
  // 10 % in B_yy is a phi offset of ln(1.1)/20 = 0.0048.
  const auto limits = a::shear_limits(a::shear_comparisons(s));
  EXPECT_NEAR(limits.front().phi_offset.mean, std::log(1.1) / 20.0, 1e-6);
}

TEST_F(ShearRuler, TooFewStiffPointsIsNotMeasured) {
  write_de(dir, 0.55, 2e-3, 60.0, 0.47);  // above the fit's t_c gammadot range
  write_de(dir, 0.55, 1e-4, 50.5, 0.45);
  const auto s = a::load_study(dir.string());
  EXPECT_EQ(a::claim_shear_limit(s).verdict, a::Verdict::not_measured);
  EXPECT_EQ(a::shear_comparisons(s).size(), 2u);
}
