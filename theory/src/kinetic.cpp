#include "bagnold/theory/kinetic.hpp"

#include <cmath>
#include <cstdio>

#include "bagnold/theory/error.hpp"
#include "bagnold/theory/pair_distribution.hpp"

namespace bagnold::theory {

void require(bool ok, const char* name, double value, const char* valid_range) {
  if (ok) return;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s = %.10g is outside the valid range %s", name, value, valid_range);
  throw InvalidInput(buf);
}

void check_volume_fraction(double phi) {
  require(std::isfinite(phi) && phi > 0.0 && phi < kPhiRandomClose, "phi", phi,
          "0 < phi < 0.64 (random close packing, where g_c diverges)");
}

void check_restitution(double en, double et) {
  require(std::isfinite(en) && en > 0.0 && en < 1.0, "e_n", en,
          "0 < e_n < 1 (the theory is singular at e_n = 1: every B ~ 1/(1 - e_n))");
  require(std::isfinite(et) && et >= -1.0 && et <= 1.0, "e_t", et, "-1 <= e_t <= 1");
}

void check_contact_value(double chi) {
  require(std::isfinite(chi) && chi > 0.0, "g_c", chi, "0 < g_c < infinity");
}

double pressure_phi(double phi, double chi, double en) {
  return (6.0 * phi / kPi) * (1.0 + 2.0 * (1.0 + en) * phi * chi);
}

double viscosity_phi(double phi, double chi) {
  return 0.195 / chi + 0.892 * phi + 3.112 * phi * phi * chi;
}

double dissipation_phi(double phi, double chi, double en, double et) {
  const double a_t = (1.0 - et) / (1.0 - en);
  return (144.0 / std::pow(kPi, 1.5)) * phi * phi * chi * (1.0 + a_t);
}

double conductivity_phi(double phi, double chi) {
  return 1.014 / chi + 5.015 * phi + 19.27 * phi * phi * chi;
}

double b_xx_phi(double phi, double chi) {
  return 0.04094 / chi + 0.00433 / (phi * chi * chi) - 0.191 * phi - 1.05 * phi * phi * chi;
}

double b_zz_phi(double phi, double chi) {
  return 0.0300698 / chi + 0.00132835 / (phi * chi * chi) + 0.0212626 * phi -
         0.280498 * phi * phi * chi;
}

BagnoldCoefficients bagnold_coefficients(double phi, double chi, double en, double et) {
  check_volume_fraction(phi);
  check_contact_value(chi);
  check_restitution(en, et);
  const double eps2 = 1.0 - en;
  const double p = pressure_phi(phi, chi, en);
  const double mu = viscosity_phi(phi, chi);
  const double diss = dissipation_phi(phi, chi, en, et) * eps2;
  const double T = mu / diss;
  BagnoldCoefficients b{};
  b.T = T;
  b.Bxx = p * T - b_xx_phi(phi, chi);
  b.Byy = b.Bxx;
  b.Bzz = p * T - b_zz_phi(phi, chi);
  b.Bxy = std::pow(mu, 1.5) / std::sqrt(diss);
  return b;
}

namespace {
BagnoldCoefficients log_derivative(const BagnoldCoefficients& hi, const BagnoldCoefficients& lo, double dlnx) {
  auto d = [&](double a, double b) { return (std::log(a) - std::log(b)) / dlnx; };
  return {d(hi.T, lo.T), d(hi.Bxx, lo.Bxx), d(hi.Byy, lo.Byy), d(hi.Bzz, lo.Bzz), d(hi.Bxy, lo.Bxy)};
}
}  // namespace

Sensitivity sensitivities(double phi, double chi, double en, double et) {
  bagnold_coefficients(phi, chi, en, et);  // validates the point itself
  const double h = 1e-4;
  const double up = std::exp(h), down = std::exp(-h);
  Sensitivity s{};
  s.to_gc = log_derivative(bagnold_coefficients(phi, chi * up, en, et),
                           bagnold_coefficients(phi, chi * down, en, et), 2 * h);
  const double eps_n = 1.0 - en;
  // 1 - e_n * e^{+h} may leave (0, 1): fall back to a one-sided step.
  if (eps_n * up < 1.0)
    s.to_one_minus_en = log_derivative(bagnold_coefficients(phi, chi, 1 - eps_n * up, et),
                                       bagnold_coefficients(phi, chi, 1 - eps_n * down, et), 2 * h);
  else
    s.to_one_minus_en = log_derivative(bagnold_coefficients(phi, chi, en, et),
                                       bagnold_coefficients(phi, chi, 1 - eps_n * down, et), h);
  const double eps_t = 1.0 - et;
  if (eps_t == 0.0) {
    // a_t = 0: B depends on e_t through (1 + a_t); report d/d ln(1 - e_t) at a tiny offset.
    const double small = 1e-6;
    s.to_one_minus_et = log_derivative(bagnold_coefficients(phi, chi, en, 1 - small * up),
                                       bagnold_coefficients(phi, chi, en, 1 - small * down), 2 * h);
  } else if (eps_t * up <= 2.0) {
    s.to_one_minus_et = log_derivative(bagnold_coefficients(phi, chi, en, 1 - eps_t * up),
                                       bagnold_coefficients(phi, chi, en, 1 - eps_t * down), 2 * h);
  } else {
    s.to_one_minus_et = log_derivative(bagnold_coefficients(phi, chi, en, et),
                                       bagnold_coefficients(phi, chi, en, 1 - eps_t * down), h);
  }
  return s;
}

DenseLimit dense_limit(double en, double et) {
  check_restitution(en, et);
  // Leading order in chi: mu ~ 3.112 phi^2 chi, D eps^2 ~ c_D phi^2 chi,
  // p ~ (6/pi) 2 (1+e_n) phi^2 chi, b_xx ~ -1.05 phi^2 chi.
  const double eps2 = 1.0 - en;
  const double a_t = (1.0 - et) / (1.0 - en);
  const double c_mu = 3.112;
  const double c_d = (144.0 / std::pow(kPi, 1.5)) * (1.0 + a_t) * eps2;
  const double T = c_mu / c_d;
  const double bxy = std::pow(c_mu, 1.5) / std::sqrt(c_d);
  const double byy = (6.0 / kPi) * 2.0 * (1.0 + en) * T + 1.05;
  return {T, bxy / byy};
}

}  // namespace bagnold::theory
