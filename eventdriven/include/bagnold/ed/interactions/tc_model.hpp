#pragma once
// The TC model (Luding & McNamara, Granular Matter 1, 113 (1998)): a
// collision of a sphere that collided less than t_c ago is elastic and
// smooth, as a DE contact of duration t_c cannot dissipate twice in one
// contact time. t_c = 0 switches it off.
#include "bagnold/ed/interactions/collision_rule.hpp"

namespace bagnold::ed {

struct TcModel {
  double tc = 0.0;
  // last_i, last_j: the times of the two spheres' previous collisions
  // (-kNever for none, or for a partner that has no memory: a frozen sphere, a wall).
  bool elastic(double now, double last_i, double last_j) const {
    return tc > 0.0 && (now - last_i < tc || now - last_j < tc);
  }
  Restitution restitution(const Restitution& e, bool elastic_by_tc) const {
    return elastic_by_tc ? Restitution{1.0, -1.0} : e;
  }
};

}  // namespace bagnold::ed
