#pragma once
// Enskog collision rate of hard spheres <-> contact value g_c (SPEC.md).
// Reduced units d = m = 1; T per component. n = 6 phi / pi.
//   per unit volume:  nu_V = 2 n^2 d^2 g_c sqrt(pi T / m)
//   per particle:     nu_p = 2 nu_V / n = 4 n d^2 g_c sqrt(pi T / m)

namespace bagnold::theory {

double number_density(double phi);
double collision_rate_per_particle(double phi, double gc, double T);
double collision_rate_per_volume(double phi, double gc, double T);
// Inverse of collision_rate_per_particle; nu_p >= 0, T > 0.
double gc_from_collision_rate(double phi, double nu_per_particle, double T);

}  // namespace bagnold::theory
