#ifndef LMP_COMPUTE_BAGNOLD_FORCERATIO_H
#define LMP_COMPUTE_BAGNOLD_FORCERATIO_H

#include "compute_bagnold_contact_base.h"

namespace LAMMPS_NS {

// compute ID group bagnold/forceratio [ylo Y] [yhi Y]
// Mean over group particles (ylo <= y < yhi) of |F|_2nd / |F|_max of their
// contact forces (0 with fewer than two contacts), and the mean over those
// with >= 2 contacts: scalar = the first; vector = both, particles, particles
// with Z >= 2. docs/styles/compute_bagnold_forceratio.md
class ComputeBagnoldForceRatio : public ComputeBagnoldContactBase {
 public:
  template <class... EngineArgs>
  ComputeBagnoldForceRatio(class LAMMPS *lmp, EngineArgs &&...engine_args) :
      ComputeBagnoldContactBase(false, lmp, engine_args...)
  {
    declare_vector(4);
  }
  void compute_vector() override;
};

}    // namespace LAMMPS_NS

#endif
