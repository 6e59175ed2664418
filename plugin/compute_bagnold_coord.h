#ifndef LMP_COMPUTE_BAGNOLD_COORD_H
#define LMP_COMPUTE_BAGNOLD_COORD_H

#include "compute_bagnold_contact_base.h"

namespace LAMMPS_NS {

// compute ID group bagnold/coord [ylo Y] [yhi Y] [zmax N]
// Mean contacts per group particle with ylo <= y < yhi (contacts with any
// particle count), and P(Z). docs/styles/compute_bagnold_coord.md
class ComputeBagnoldCoord : public ComputeBagnoldContactBase {
 public:
  ComputeBagnoldCoord(class LAMMPS *lmp, int narg, char **arg);
  void compute_vector() override;
};

}    // namespace LAMMPS_NS

#endif
