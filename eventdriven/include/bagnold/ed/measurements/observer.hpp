#pragma once
// Observers see every collision; each keeps its own accumulators, so adding a
// measurement never touches the engine (shared/STYLE.md).
#include <cstddef>

#include "bagnold/ed/core/vec3.hpp"

namespace bagnold::ed {

struct CollisionRecord {
  double time;
  std::size_t i, j;
  Vec3 separation;  // r_i - r_j at contact (Lees–Edwards image of j), |.| = d
  Vec3 normal;      // separation / |separation|
  Vec3 impulse;     // momentum given to i (j receives -impulse)
  double energy_loss;  // kinetic energy (translational + rotational) dissipated, >= 0
  bool elastic_by_tc;  // the TC model made this collision elastic
};

class CollisionObserver {
 public:
  virtual ~CollisionObserver() = default;
  virtual void on_collision(const CollisionRecord& c) = 0;
};

}  // namespace bagnold::ed
