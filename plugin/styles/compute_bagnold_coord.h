#ifndef LMP_COMPUTE_BAGNOLD_COORD_H
#define LMP_COMPUTE_BAGNOLD_COORD_H

#include <limits>

#include "compute_bagnold_contact_base.h"

namespace LAMMPS_NS {

// compute ID group bagnold/coord [ylo Y] [yhi Y] [zmax N] [window W]
// Mean contacts per group particle with ylo <= y < yhi (contacts with any
// particle count), P(Z) and the collision rate from the young contacts:
// scalar = mean Z; vector = Z, particles counted, P(0) ... P(zmax), young
// contacts per particle, collision rate. docs/styles/compute_bagnold_coord.md
class ComputeBagnoldCoord : public ComputeBagnoldContactBase {
 public:
  template <class... EngineArgs>
  ComputeBagnoldCoord(class LAMMPS *lmp, EngineArgs &&...engine_args) :
      ComputeBagnoldContactBase(true, lmp, engine_args...)
  {
    declare_vector(bagnold::diagnostics::coordination_vector_size(settings.zmax));
  }
  void init() override;
  void compute_vector() override;

 private:
  // NaN: no window (no window keyword, no bagnold_tc), rate not measured.
  double young_window = std::numeric_limits<double>::quiet_NaN();
  bool warned_unmeasured = false;
};

}    // namespace LAMMPS_NS

#endif
