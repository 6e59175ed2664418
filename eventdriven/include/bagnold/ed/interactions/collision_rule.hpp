#pragma once
// Instantaneous collision of two identical rough spheres (shared/SPEC.md, "ED
// model"): diameter d = 1, mass m = 1, moment of inertia I = m d^2 / 10.
// Contact normal n points from j to i; the relative contact velocity is
//   g = v_i - v_j - (d/2) (w_i + w_j) x n.
// After the collision (g.n)' = -e_n (g.n) and g_t' = -e_t g_t, which fixes the
// impulse J on i (and -J on j):
//   J = -(1 + e_n)/2 (g.n) n - (1 + e_t)/2 * q/(1 + q) g_t,   q = 4 I/(m d^2) = 2/5.
// Momentum and angular momentum about the contact point are conserved exactly;
// kinetic energy is conserved for e_n = 1 and e_t = +-1.
#include "bagnold/ed/core/vec3.hpp"

namespace bagnold::ed {

inline constexpr double kMomentOfInertia = 0.1;  // I / (m d^2), solid sphere

struct Restitution {
  double en = 1.0;   // normal, (0, 1]
  double et = -1.0;  // tangential, [-1, 1]; -1 smooth, +1 perfectly rough
};

// Checks 0 < e_n <= 1 and -1 <= e_t <= 1; throws InvalidInput naming the bad value and range.
void check_restitution(double en, double et);

// The impulse on i for a collision with normal n (from j to i, |n| = 1),
// relative velocity dv = v_i - v_j and spins w_i, w_j. (In Lees–Edwards
// boundaries dv already includes the image's velocity shift.)
inline Vec3 collision_impulse(const Vec3& n, const Restitution& e, const Vec3& dv, const Vec3& wi,
                              const Vec3& wj) {
  constexpr double a = 0.5;                                   // radius
  constexpr double q = kMomentOfInertia / (a * a);            // I/(m a^2) = 0.4
  constexpr double tangential_factor = 0.5 * q / (1.0 + q);   // = 1/7
  const Vec3 g = dv - a * cross(wi + wj, n);
  const double gn = dot(g, n);
  const Vec3 gt = g - gn * n;
  return (-(1.0 + e.en) * 0.5 * gn) * n - ((1.0 + e.et) * tangential_factor) * gt;
}

// Spin change of both spheres for impulse J on i (the torques of J at -n/2 on i
// and of -J at +n/2 on j are equal).
inline Vec3 spin_change(const Vec3& n, const Vec3& J) {
  return (-0.5 / kMomentOfInertia) * cross(n, J);
}

// A pair collision as the engines process it: the impulse J on i for the
// relative velocity dv (which may differ from v_i - v_j by an image's
// velocity shift), applied to (v_i, w_i, v_j, w_j); returns the kinetic
// energy (translational + rotational) it dissipates.
inline double collide_pair(const Vec3& n, const Restitution& e, const Vec3& dv, Vec3& vi, Vec3& wi, Vec3& vj,
                           Vec3& wj, Vec3& J) {
  J = collision_impulse(n, e, dv, wi, wj);
  const Vec3 dw = spin_change(n, J);
  const Vec3 dv_after = dv + 2.0 * J;
  const double energy_loss = 0.25 * (norm2(dv) - norm2(dv_after)) +
                             0.5 * kMomentOfInertia * (norm2(wi) + norm2(wj) - norm2(wi + dw) - norm2(wj + dw));
  vi += J;
  vj -= J;
  wi += dw;
  wj += dw;
  return energy_loss;
}

// Applies the collision to (v_i, w_i, v_j, w_j). Returns the impulse on i.
inline Vec3 apply_collision(const Vec3& n, const Restitution& e, Vec3& vi, Vec3& wi, Vec3& vj,
                            Vec3& wj) {
  const Vec3 J = collision_impulse(n, e, vi - vj, wi, wj);
  vi += J;
  vj -= J;
  const Vec3 dw = spin_change(n, J);
  wi += dw;
  wj += dw;
  return J;
}

}  // namespace bagnold::ed
