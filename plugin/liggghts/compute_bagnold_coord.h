#ifndef LMP_COMPUTE_BAGNOLD_COORD_H
#define LMP_COMPUTE_BAGNOLD_COORD_H

#include "compute_bagnold_contact_base.h"

namespace LAMMPS_NS {

// compute ID group bagnold/coord [ylo Y] [yhi Y] [zmax N]
// Same style, arguments and output as in LAMMPS (docs/styles/compute_bagnold_coord.md):
// scalar = mean Z; vector = Z, particles counted, P(0) ... P(zmax).
class ComputeBagnoldCoord : public ComputeBagnoldContactBase {
 public:
  ComputeBagnoldCoord(class LAMMPS *lmp, int &iarg, int narg, char **arg);
  void compute_vector() override;
};

}    // namespace LAMMPS_NS

#endif
