#pragma once
// What fix bagnold/slab exposes to its engine (global vector, per-slab array
// columns, the bulk it averages over), computed once here so the LAMMPS and
// LIGGGHTS adapters report the same numbers by construction.
#include <vector>

#include "bagnold/diagnostics/slab.hpp"

namespace bagnold::diagnostics {

// 0 steady, 1 no-flow, 2 accelerating, 3 no-steady-state (too short to
// tell) (fix output and docs/styles); -1 for a status a chute never has.
int flow_status_code(Status s);

// The bulk: the given range, or the slabs from grid.y_lo + exclude up to the
// free surface - exclude (grid.y_hi - exclude while no surface is found).
YRange slab_bulk_range(const SlabGrid& grid, bool bulk_given, const YRange& bulk, double exclude,
                       const std::vector<SlabProfile>& profile);

// The fix's global vector: phi, u_x, gammadot, B_xx, B_yy, B_zz, B_xy,
// B_xy/B_yy, samples, status code — block means over the averager's bulk, or,
// before the first completed block, point values of the running mean.
std::vector<double> slab_bulk_vector(const SlabAverager& averager, const std::vector<SlabProfile>& profile);

// Column j of the fix's per-slab array: y, phi, density, u (3), gammadot,
// kinetic stress (6), contact stress (6), B_xx, B_yy, B_zz, B_xy.
double slab_profile_column(const SlabProfile& slab, int j);

}  // namespace bagnold::diagnostics
