#pragma once
// Engine-independent input of the diagnostics: particles and contacts as an
// engine adapter (LAMMPS, LIGGGHTS) or a unit test hands them over. No engine
// headers here. Reduced units: d = m = g = 1 (see shared/SPEC.md).
//
// Axes: x flow, y gradient (slabs are normal to y), z vorticity.
// Symmetric tensors are stored as xx, yy, zz, xy, xz, yz (LAMMPS order).
#include <array>
#include <vector>

namespace bagnold::diagnostics {

using Vec3 = std::array<double, 3>;
using Sym6 = std::array<double, 6>;

struct Particle {
  Vec3 x{};              // position
  Vec3 v{};              // velocity
  double radius = 0.5;
  double mass = 1.0;
  bool selected = true;  // in the measured group (flowing particles); base particles: false
};

// One contact (overlap > 0) between particles i and j, listed once.
// force: force on i exerted by j (normal + tangential); branch: x_i - x_j;
// overlap_rate: d(overlap)/dt = -(v_i - v_j).branch/|branch|, > 0 while the
// particles approach (compute bagnold/coord's collision rate reads it).
// tally_i / tally_j: whether this caller owns the per-particle contribution
// to i / j (an MPI adapter sets false for a ghost whose owner sees the
// same contact; unit tests leave both true).
struct Contact {
  int i = 0;
  int j = 0;
  double overlap = 0.0;
  double overlap_rate = 0.0;
  Vec3 force{};
  Vec3 branch{};
  bool tally_i = true;
  bool tally_j = true;
};

// y interval [lo, hi) selecting "bulk" particles; the default selects all.
struct YRange {
  double lo = -1e300;
  double hi = 1e300;
  bool contains(double y) const { return y >= lo && y < hi; }
};

double norm(const Vec3& a);

}  // namespace bagnold::diagnostics
