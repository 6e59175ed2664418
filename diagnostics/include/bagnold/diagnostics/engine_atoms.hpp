#pragma once
// Particles from an engine's per-atom arrays. LAMMPS and LIGGGHTS share the
// names of class Atom's arrays (x, v, radius, rmass, mask), so one template
// serves both adapters without an engine header here.
#include <cstddef>
#include <vector>

#include "bagnold/diagnostics/particles.hpp"

namespace bagnold::diagnostics {

// The first n atoms (owned first, then ghosts); selected = in the group of groupbit.
template <class EngineAtom>
void particles_from_atoms(const EngineAtom& atom, int n, int groupbit, std::vector<Particle>& out) {
  out.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    Particle& p = out[static_cast<std::size_t>(i)];
    for (int a = 0; a < 3; ++a) {
      p.x[a] = atom.x[i][a];
      p.v[a] = atom.v[i][a];
    }
    p.radius = atom.radius[i];
    p.mass = atom.rmass[i];
    p.selected = (atom.mask[i] & groupbit) != 0;
  }
}

}  // namespace bagnold::diagnostics
