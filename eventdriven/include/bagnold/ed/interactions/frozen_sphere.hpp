#pragma once
// A flowing sphere meeting a frozen one (infinite mass, never moving or
// spinning, as fix freeze keeps the DE deck's base): the collision rule of
// collision_rule.hpp with m_j -> infinity and w_j = 0:
//   g = v_i - (d/2) w_i x n,
//   J = -(1 + e_n) (g.n) n - (1 + e_t) q/(1 + q) g_t,   q = 4 I/(m d^2) = 2/5,
// so that (g.n)' = -e_n (g.n) and g_t' = -e_t g_t as in a pair collision;
// the spin change of i is that of collision_rule.hpp (torque of J at -n/2).
#include "bagnold/ed/core/vec3.hpp"
#include "bagnold/ed/interactions/collision_rule.hpp"

namespace bagnold::ed {

// The impulse on a flowing sphere i (velocity v, spin w) from a frozen sphere
// or wall, with the normal n pointing from the frozen sphere to i.
inline Vec3 frozen_impulse(const Vec3& n, const Restitution& e, const Vec3& v, const Vec3& w) {
  constexpr double a = 0.5;
  constexpr double q = kMomentOfInertia / (a * a);
  constexpr double tangential_factor = q / (1.0 + q);  // 2/7
  const Vec3 g = v - a * cross(w, n);
  const double gn = dot(g, n);
  const Vec3 gt = g - gn * n;
  return (-(1.0 + e.en) * gn) * n - ((1.0 + e.et) * tangential_factor) * gt;
}

}  // namespace bagnold::ed
