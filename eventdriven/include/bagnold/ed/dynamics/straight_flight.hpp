#pragma once
// Free flight without a body force: r(t) = r + v t, v constant (the sheared
// box; Lees–Edwards shear acts only through its boundary). The flight law of
// gravity.hpp is the other; an engine picks its own at compile time.
#include "bagnold/ed/core/vec3.hpp"

namespace bagnold::ed {

struct StraightFlight {
  static Vec3 position(const Vec3& r, const Vec3& v, double dt) { return r + v * dt; }
  static Vec3 velocity(const Vec3& v, double) { return v; }
};

}  // namespace bagnold::ed
