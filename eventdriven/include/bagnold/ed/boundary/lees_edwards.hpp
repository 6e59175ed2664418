#pragma once
// The sheared periodic box of Lees & Edwards (J. Phys. C 5, 1921 (1972)):
// periodic in x and z; across y the image of the box above is shifted by
// +delta(t) = gammadot L_y t (mod L_x) in x and moves at +gammadot L_y
// (gammadot = 0: plain periodic). Every site that crosses the y boundary
// (a pair's separation, a sphere leaving through y, the image cells next to
// it) takes its shift from here.
#include <cmath>

#include "bagnold/ed/core/vec3.hpp"

namespace bagnold::ed {

struct LeesEdwards {
  Vec3 box;
  double shear = 0.0;

  bool sheared() const { return shear != 0.0; }
  // The relative x velocity of the images above and below, gammadot L_y.
  double boundary_speed() const { return shear * box.y; }
  // delta(t) in [0, L_x); 0 unsheared.
  double offset(double t) const { return sheared() ? std::fmod(shear * box.y * t, box.x) : 0.0; }

  // The minimum image of a separation dr (and of its relative velocity dv,
  // when given) across the boundaries, with delta from `offset()` (called
  // only when the y boundary is crossed, so a caller may pass a precomputed
  // value or compute it lazily: the same arithmetic, the same bits).
  template <class Offset>
  void minimum_image(Vec3& dr, Vec3* dv, Offset offset) const {
    if (dr.y > 0.5 * box.y) {
      dr.y -= box.y;
      if (sheared()) {
        dr.x -= offset();
        if (dv) dv->x -= boundary_speed();
      }
    } else if (dr.y < -0.5 * box.y) {
      dr.y += box.y;
      if (sheared()) {
        dr.x += offset();
        if (dv) dv->x += boundary_speed();
      }
    }
    // floor(x + 1/2) inlines; nearbyint is a libm call on baseline x86-64.
    dr.x -= box.x * std::floor(dr.x / box.x + 0.5);
    dr.z -= box.z * std::floor(dr.z / box.z + 0.5);
  }

  // A sphere re-entering through y (side +1: at the top, having left through
  // the bottom; -1: at the bottom): into the other image frame, x += side
  // delta and v_x += side gammadot L_y, x wrapped into [0, L_x). Returns the
  // x momentum the boundary gave it (per unit mass).
  double cross_y(Vec3& r, Vec3& v, double side, double delta) const {
    r.x += side * delta;
    v.x += side * boundary_speed();
    r.x -= box.x * std::floor(r.x / box.x);
    if (r.x >= box.x) r.x -= box.x;
    return side * boundary_speed();
  }
};

}  // namespace bagnold::ed
