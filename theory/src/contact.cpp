#include "bagnold/theory/contact.hpp"

#include <cmath>
#include <sstream>

#include "bagnold/theory/error.hpp"
#include "bagnold/theory/kinetic.hpp"

namespace bagnold::theory {

namespace {

double effective_mass(double mass) {
  require(std::isfinite(mass) && mass > 0.0, "mass", mass, "mass > 0");
  return 0.5 * mass;
}

void check_stiffness(const char* name, double k, bool allow_zero) {
  require(std::isfinite(k) && (allow_zero ? k >= 0.0 : k > 0.0), name, k,
          allow_zero ? "k >= 0 (force per unit overlap, mg/d)" : "k > 0 (force per unit overlap, mg/d)");
}

// Velocity ratio s'(t)/s'(0) of s'' + 2 beta s' + w0^2 s = 0 with s(0) = 0.
double velocity_ratio(double beta, double w0, double t) {
  const double disc = w0 * w0 - beta * beta;
  if (disc > 0.0) {
    const double wd = std::sqrt(disc);
    return std::exp(-beta * t) * (std::cos(wd * t) - beta / wd * std::sin(wd * t));
  }
  if (disc < 0.0) {
    // Written with decaying exponentials only: stable for strong damping.
    const double r = std::sqrt(-disc);
    const double slow = std::exp(-(beta - r) * t);
    const double fast = std::exp(-(beta + r) * t);
    return 0.5 * (slow + fast) - 0.5 * beta / r * (slow - fast);
  }
  return std::exp(-beta * t) * (1.0 - beta * t);
}

constexpr double kTangentialMassRatio = 2.0 / 7.0;  // m_t / m_eff for solid spheres

}  // namespace

double normal_damping(double kn, double en, double mass) {
  check_stiffness("k_n", kn, false);
  require(std::isfinite(en) && en > 0.0 && en <= 1.0, "e_n", en, "0 < e_n <= 1");
  const double meff = effective_mass(mass);
  const double l = std::log(en);
  return 2.0 * std::fabs(l) * std::sqrt(kn / meff) / std::sqrt(kPi * kPi + l * l);
}

double normal_restitution(double kn, double gamma_n, double mass) {
  check_stiffness("k_n", kn, false);
  const double meff = effective_mass(mass);
  const double critical = 2.0 * std::sqrt(kn / meff);
  require(std::isfinite(gamma_n) && gamma_n >= 0.0 && gamma_n < critical, "gamma_n", gamma_n,
          "0 <= gamma_n < 2 sqrt(k_n/m_eff) (underdamped)");
  const double wd = std::sqrt(kn / meff - 0.25 * gamma_n * gamma_n);
  return std::exp(-0.5 * kPi * gamma_n / wd);
}

double contact_duration(double kn, double gamma_n, double mass) {
  check_stiffness("k_n", kn, false);
  const double meff = effective_mass(mass);
  const double w2 = kn / meff - 0.25 * gamma_n * gamma_n;
  require(std::isfinite(gamma_n) && gamma_n >= 0.0 && w2 > 0.0, "gamma_n", gamma_n,
          "0 <= gamma_n < 2 sqrt(k_n/m_eff) (underdamped)");
  return kPi / std::sqrt(w2);
}

double tangential_restitution(double kn, double kt, double gamma_n, double gamma_t, double mass) {
  check_stiffness("k_t", kt, true);
  require(std::isfinite(gamma_t) && gamma_t >= 0.0, "gamma_t", gamma_t, "gamma_t >= 0");
  const double t_c = contact_duration(kn, gamma_n, mass);
  const double meff = effective_mass(mass);
  const double mt = kTangentialMassRatio * meff;
  const double beta = 0.5 * gamma_t * meff / mt;
  const double w0 = std::sqrt(kt / mt);
  return -velocity_ratio(beta, w0, t_c);
}

double tangential_damping(double kn, double kt, double gamma_n, double et, double mass) {
  require(std::isfinite(et) && et >= -1.0 && et <= 1.0, "e_t", et, "-1 <= e_t <= 1");
  check_stiffness("k_t", kt, true);
  if (kt == 0.0) {
    if (et == -1.0) return 0.0;
    throw InvalidInput("k_t = 0 (smooth contact) only gives e_t = -1; got e_t = " + std::to_string(et));
  }
  // Equal normal and tangential dynamics: the exact closed form.
  if (std::fabs(kt - kTangentialMassRatio * kn) <= 1e-14 * kn &&
      std::fabs(et - normal_restitution(kn, gamma_n, mass)) <= 1e-14)
    return kTangentialMassRatio * gamma_n;
  const double e_max = tangential_restitution(kn, kt, gamma_n, 0.0, mass);
  if (!(et > 0.0 && et <= e_max)) {
    std::ostringstream s;
    s << "e_t = " << et << " cannot be reached with k_t = " << kt << " (k_t/k_n = " << kt / kn << "): ";
    if (e_max > 0.0) {
      s << "a tangential dashpot gives 0 < e_t <= " << e_max;
    } else {
      // A stiff k_t (e.g. k_t = k_n) reverses the undamped rebound, e_max < 0,
      // and damping does not bring e_t down monotonically from it: the range
      // is scanned over the damping, from none to overdamped.
      double lo = e_max, hi = e_max;
      const double scale = 2.0 * std::sqrt(kt / (kTangentialMassRatio * 0.5 * mass));
      for (int k = 1; k <= 4000; ++k) {
        const double e = tangential_restitution(kn, kt, gamma_n, scale * 50.0 * k / 4000.0, mass);
        lo = std::min(lo, e);
        hi = std::max(hi, e);
      }
      s << "a tangential dashpot gives " << lo << " <= e_t <= " << hi << " (scanned over gamma_t; the undamped "
        << "rebound is reversed, e_t = " << e_max << "), and this set-up solves for 0 < e_t <= e_t(gamma_t = 0) only";
    }
    s << "; use e_t = -1 for smooth spheres or another k_t/k_n (2/7 gives e_t = e_n)";
    throw InvalidInput(s.str());
  }
  if (et == e_max) return 0.0;
  // e_t falls monotonically with gamma_t from e_max towards 0: bracket, then bisect.
  double lo = 0.0;
  double hi = gamma_n > 0.0 ? gamma_n : std::sqrt(kn);
  while (tangential_restitution(kn, kt, gamma_n, hi, mass) > et) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (tangential_restitution(kn, kt, gamma_n, mid, mass) > et ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

SpringDashpot silbert_contact(double kn, double en, double et, double kt_ratio, double mass) {
  require(std::isfinite(kt_ratio) && kt_ratio > 0.0, "k_t/k_n", kt_ratio, "k_t/k_n > 0");
  SpringDashpot c{};
  c.kn = kn;
  c.en = en;
  c.et = et;
  c.gamma_n = normal_damping(kn, en, mass);
  c.t_c = contact_duration(kn, c.gamma_n, mass);
  if (et == -1.0) {
    c.kt = 0.0;
    c.gamma_t = 0.0;
  } else {
    c.kt = kt_ratio * kn;
    c.gamma_t = tangential_damping(kn, c.kt, c.gamma_n, et, mass);
  }
  return c;
}

double recommended_timestep(double t_c, double fraction) {
  require(std::isfinite(t_c) && t_c > 0.0, "t_c", t_c, "t_c > 0");
  require(std::isfinite(fraction) && fraction >= 1.0, "t_c/dt", fraction, "t_c/dt >= 1");
  return t_c / fraction;
}

double crossover_stiffness(double nu_c, double en, double mass) {
  require(std::isfinite(nu_c) && nu_c > 0.0, "collision frequency nu_c", nu_c, "nu_c > 0 (per tau)");
  require(std::isfinite(en) && en > 0.0 && en <= 1.0, "e_n", en, "0 < e_n <= 1");
  const double l = std::log(en);
  return effective_mass(mass) * (kPi * kPi + l * l) * nu_c * nu_c;
}

double young_contact_time(double kn, double gamma_n, double window, double mass) {
  require(std::isfinite(window) && window > 0.0, "window", window, "window > 0 (a time, tau)");
  const double w = kPi / contact_duration(kn, gamma_n, mass);
  return std::atan(w * window / (1.0 + 0.5 * gamma_n * window)) / w;
}

}  // namespace bagnold::theory
