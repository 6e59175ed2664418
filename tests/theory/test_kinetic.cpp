// Kinetic-theory Bagnold coefficients (Kumaran, J. Fluid Mech. 561, 2006;
// Table I as corrected in shared/SPEC.md).
#include <gtest/gtest.h>

#include <cmath>

#include "bagnold/theory/error.hpp"
#include "bagnold/theory/kinetic.hpp"
#include "bagnold/theory/pair_distribution.hpp"

namespace t = bagnold::theory;

// SPEC reference row, printed to 4 significant figures: tolerance is half a
// unit in the last printed digit.
TEST(Kinetic, ReferenceRowAtPhi056Torquato) {
  const auto b = t::bagnold_coefficients(0.56, t::gc_torquato(0.56), 0.9, 0.9);
  EXPECT_NEAR(b.T, 0.6316, 0.00005);
  EXPECT_NEAR(b.Byy, 19.63, 0.005);
  EXPECT_NEAR(b.Bzz, 16.94, 0.005);
  EXPECT_NEAR(b.Bxy, 8.689, 0.0005);
  EXPECT_DOUBLE_EQ(b.Bxx, b.Byy);
}

// Closed forms at one point, recomputed by hand from Table I: guards against
// a transposed coefficient that the reference row alone might hide.
TEST(Kinetic, TableFunctionsAtOnePoint) {
  const double phi = 0.5, chi = 4.0;
  EXPECT_NEAR(t::pressure_phi(phi, chi, 0.9), (3.0 / t::kPi) * (1.0 + 2.0 * 1.9 * 0.5 * 4.0), 1e-12);
  EXPECT_NEAR(t::viscosity_phi(phi, chi), 0.195 / 4 + 0.892 * 0.5 + 3.112 * 0.25 * 4, 1e-12);
  EXPECT_NEAR(t::dissipation_phi(phi, chi, 0.9, 0.9), 144.0 / std::pow(t::kPi, 1.5) * 0.25 * 4 * 2, 1e-12);
  EXPECT_NEAR(t::conductivity_phi(phi, chi), 1.014 / 4 + 5.015 * 0.5 + 19.27 * 0.25 * 4, 1e-12);
  EXPECT_NEAR(t::b_xx_phi(phi, chi), 0.04094 / 4 + 0.00433 / 8 - 0.191 * 0.5 - 1.05, 1e-12);
  EXPECT_NEAR(t::b_zz_phi(phi, chi), 0.0300698 / 4 + 0.00132835 / 8 + 0.0212626 * 0.5 - 0.280498, 1e-12);
}

// SPEC: dense limit T -> 0.602, B_xy/B_yy -> 0.446 (3 significant figures).
TEST(Kinetic, DenseLimitAsymptotes) {
  const auto d = t::dense_limit(0.9, 0.9);
  EXPECT_NEAR(d.T, 0.602, 0.0005);
  EXPECT_NEAR(d.Bxy_over_Byy, 0.446, 0.0005);
  // The finite-chi coefficients approach it: relative gap ~ O(1/chi).
  const auto b = t::bagnold_coefficients(0.6, 1e6, 0.9, 0.9);
  EXPECT_NEAR(b.T, d.T, 1e-5);
  EXPECT_NEAR(b.Bxy / b.Byy, d.Bxy_over_Byy, 1e-5);
}

TEST(Kinetic, BzzBelowByyEverywhere) {
  for (double phi = 0.30; phi < 0.64; phi += 0.0025) {
    const auto b = t::bagnold_coefficients(phi, t::gc_torquato(phi), 0.9, 0.9);
    EXPECT_LT(b.Bzz, b.Byy) << "phi = " << phi;
  }
}

// As e_n -> 1 at fixed a_t: B_yy ~ 1/eps^2 and B_xy ~ 1/eps (B_xy = mu^1.5/(D eps^2)^0.5).
TEST(Kinetic, NearlyElasticScaling) {
  const double phi = 0.55, chi = t::gc_torquato(phi);
  double prev = 0, prev_xy = 0;
  for (double eps2 : {1e-2, 1e-3, 1e-4}) {
    const double en = 1 - eps2, et = 1 - eps2;  // a_t = 1 held fixed
    const auto b = t::bagnold_coefficients(phi, chi, en, et);
    const double scaled = eps2 * b.Byy;
    const double scaled_xy = std::sqrt(eps2) * b.Bxy;
    if (prev > 0) {
      EXPECT_NEAR(scaled / prev, 1.0, 0.02);  // the -b_xx term is O(eps^2) of p T
      EXPECT_NEAR(scaled_xy / prev_xy, 1.0, 1e-12);  // exact: D eps^2 ∝ eps^2 at fixed a_t
    }
    prev = scaled;
    prev_xy = scaled_xy;
  }
}

TEST(Kinetic, SingularAndOutOfRangeInputsThrow) {
  EXPECT_THROW(t::bagnold_coefficients(0.55, 10, 1.0, 0.9), t::InvalidInput);
  EXPECT_THROW(t::bagnold_coefficients(0.64, 10, 0.9, 0.9), t::InvalidInput);
  EXPECT_THROW(t::bagnold_coefficients(0.0, 10, 0.9, 0.9), t::InvalidInput);
  EXPECT_THROW(t::bagnold_coefficients(0.55, 0.0, 0.9, 0.9), t::InvalidInput);
  EXPECT_THROW(t::bagnold_coefficients(0.55, NAN, 0.9, 0.9), t::InvalidInput);
  EXPECT_THROW(t::bagnold_coefficients(0.55, 10, 0.9, 1.5), t::InvalidInput);
  EXPECT_THROW(t::bagnold_coefficients(0.55, 10, 0.0, 0.9), t::InvalidInput);
  try {
    t::bagnold_coefficients(0.55, 10, 1.0, 0.9);
  } catch (const t::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("e_n = 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("0 < e_n < 1"), std::string::npos) << e.what();
  }
}

// Closed forms for the sensitivities: in the dense limit every B ~ chi
// (d ln B/d ln chi -> 1) and T is chi-independent; B_xy = mu^1.5/(D eps^2)^0.5
// with D eps^2 ∝ eps^2 (1 + a_t) = (1-e_n) + (1-e_t), so at e_n = e_t
// d ln B_xy / d ln(1-e_n) = -1/4 exactly, and likewise for 1 - e_t.
TEST(Kinetic, SensitivitiesMatchClosedForms) {
  const auto dense = t::sensitivities(0.6, 1e7, 0.9, 0.9);
  EXPECT_NEAR(dense.to_gc.Bxy, 1.0, 1e-5);
  EXPECT_NEAR(dense.to_gc.Byy, 1.0, 1e-5);
  EXPECT_NEAR(dense.to_gc.T, 0.0, 1e-5);
  const auto s = t::sensitivities(0.55, t::gc_torquato(0.55), 0.9, 0.9);
  EXPECT_NEAR(s.to_one_minus_en.Bxy, -0.5 * 0.5, 1e-6);
  EXPECT_NEAR(s.to_one_minus_et.Bxy, -0.5 * 0.5, 1e-6);
  // T ∝ 1/((1-e_n) + (1-e_t)): the two exponents add up to -1.
  EXPECT_NEAR(s.to_one_minus_en.T + s.to_one_minus_et.T, -1.0, 1e-6);
  EXPECT_THROW(t::sensitivities(0.64, 10, 0.9, 0.9), t::InvalidInput);
  // At e_t = 1 the derivative is finite, not NaN.
  const auto rough = t::sensitivities(0.55, 20, 0.9, 1.0);
  EXPECT_TRUE(std::isfinite(rough.to_one_minus_et.Bxy));
}
