#include "bagnold/theory/enskog.hpp"

#include <cmath>

#include "bagnold/theory/error.hpp"
#include "bagnold/theory/kinetic.hpp"

namespace bagnold::theory {

namespace {
void check_phi_T(double phi, double T) {
  require(std::isfinite(phi) && phi > 0.0 && phi < 1.0, "phi", phi, "0 < phi < 1");
  require(std::isfinite(T) && T > 0.0, "T", T, "T > 0");
}
}  // namespace

double number_density(double phi) { return 6.0 * phi / kPi; }

double collision_rate_per_particle(double phi, double gc, double T) {
  check_phi_T(phi, T);
  check_contact_value(gc);
  return 4.0 * number_density(phi) * gc * std::sqrt(kPi * T);
}

double collision_rate_per_volume(double phi, double gc, double T) {
  return 0.5 * number_density(phi) * collision_rate_per_particle(phi, gc, T);
}

double gc_from_collision_rate(double phi, double nu_per_particle, double T) {
  check_phi_T(phi, T);
  require(std::isfinite(nu_per_particle) && nu_per_particle >= 0.0, "collision rate per particle",
          nu_per_particle, ">= 0");
  return nu_per_particle / (4.0 * number_density(phi) * std::sqrt(kPi * T));
}

}  // namespace bagnold::theory
