#include "bagnold/diagnostics/slab_output.hpp"

#include <cmath>

namespace bagnold::diagnostics {

int flow_status_code(Status s) {
  switch (s) {
    case Status::steady: return 0;
    case Status::no_flow: return 1;
    case Status::accelerating: return 2;
    case Status::no_steady_state: return 3;
    default: return -1;
  }
}

YRange slab_bulk_range(const SlabGrid& grid, bool bulk_given, const YRange& bulk, double exclude,
                       const std::vector<SlabProfile>& profile) {
  if (bulk_given) return bulk;
  const double surface = free_surface(profile);
  YRange r;
  r.lo = grid.y_lo + exclude;
  r.hi = std::isfinite(surface) ? surface - exclude : grid.y_hi - exclude;
  return r;
}

std::vector<double> slab_bulk_vector(const SlabAverager& averager, const std::vector<SlabProfile>& profile) {
  const auto s = averager.summary();
  const double samples = static_cast<double>(averager.samples());
  const double status = static_cast<double>(flow_status_code(s.status));
  if (averager.blocks() == 0) {
    // No completed block: point values from the running mean, flagged
    // no-steady-state (3). A value not computed yet (nothing sampled, or no
    // shear to divide by) is 0, LAMMPS' convention for thermo output, never
    // NaN; the status element says the values are not measured.
    const auto b = bulk_values(profile, averager.bulk());
    const double too_few = static_cast<double>(flow_status_code(Status::no_steady_state));
    std::vector<double> v = {b.phi, b.ux, b.gammadot, b.bxx, b.byy, b.bzz, b.bxy, b.stress_ratio, samples, too_few};
    for (double& x : v)
      if (!std::isfinite(x)) x = 0.0;
    return v;
  }
  return {s.phi.mean, s.ux.mean,  s.gammadot.mean, s.bxx.mean,          s.byy.mean,
          s.bzz.mean, s.bxy.mean, s.stress_ratio.mean, samples, status};
}

double slab_profile_column(const SlabProfile& slab, int j) {
  const auto& f = slab.fields;
  switch (j) {
    case 0: return slab.y;
    case 1: return f.phi;
    case 2: return f.density;
    case 3: return f.u[0];
    case 4: return f.u[1];
    case 5: return f.u[2];
    case 6: return slab.gammadot;
    case 19: return slab.bxx;
    case 20: return slab.byy;
    case 21: return slab.bzz;
    case 22: return slab.bxy;
    default: break;
  }
  if (j >= 7 && j < 13) return f.p_kin[j - 7];
  return f.p_con[j - 13];
}

}  // namespace bagnold::diagnostics
