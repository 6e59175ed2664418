#pragma once
// The frozen base of the chute: spheres of infinite mass that never move or
// spin (as fix freeze keeps the DE deck's base), met by flowing spheres on
// parabolas (dynamics/gravity.hpp) and bounced by interactions/frozen_sphere.hpp.
#include <cstddef>
#include <vector>

#include "bagnold/ed/interactions/frozen_sphere.hpp"
#include "bagnold/ed/core/vec3.hpp"

namespace bagnold::ed {

// The base as the DE deck cuts it (inputs/lammps/chute.lmp, stage A): the
// spheres of a settled packing whose centres lie below y = cut.
std::vector<Vec3> cut_base(const std::vector<Vec3>& settled, double cut);

}  // namespace bagnold::ed
