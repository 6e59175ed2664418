#ifndef LMP_COMPUTE_BAGNOLD_FORCERATIO_H
#define LMP_COMPUTE_BAGNOLD_FORCERATIO_H

#include "compute_bagnold_contact_base.h"

namespace LAMMPS_NS {

// compute ID group bagnold/forceratio [ylo Y] [yhi Y]
// Same style, arguments and output as in LAMMPS (docs/styles/compute_bagnold_forceratio.md):
// scalar = mean |F|_2nd/|F|_max; vector = that, mean over Z >= 2, particles, particles with Z >= 2.
class ComputeBagnoldForceRatio : public ComputeBagnoldContactBase {
 public:
  ComputeBagnoldForceRatio(class LAMMPS *lmp, int &iarg, int narg, char **arg);
  void compute_vector() override;
};

}    // namespace LAMMPS_NS

#endif
