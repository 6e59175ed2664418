#pragma once
// The chute's boundary: periodic in x (flow) and z (span), open in y above
// the base, with an optional centre-reflecting floor at y = floor_y (the DE
// deck's wall/reflect while it builds its base). The frozen base itself is
// frozen_base.hpp; the flights that meet these walls are dynamics/gravity.hpp.
#include <cmath>

#include "bagnold/ed/core/vec3.hpp"
#include "bagnold/ed/dynamics/gravity.hpp"

namespace bagnold::ed {

struct ChuteWalls {
  Vec3 box;  // L_x, height of the cell grid, L_z
  bool floor = true;
  double floor_y = 0.0;

  // The minimum image of a separation in x and z.
  void minimum_image(Vec3& dr) const {
    for (int k : {0, 2}) dr[k] -= box[k] * std::round(dr[k] / box[k]);
  }
  // When a centre at height y moving at v_y under the acceleration a_y
  // reaches the floor (kNever without one).
  double floor_time(double y, double vy, double ay) const {
    return floor ? first_rise(-0.5 * ay, -vy, floor_y - y) : kNever;
  }
  // The floor reflects the centre: smooth, normal restitution e_n only.
  static void reflect(Vec3& v, double en) {
    if (v.y < 0.0) v.y = -en * v.y;
  }
};

}  // namespace bagnold::ed
