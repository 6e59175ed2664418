#ifndef LMP_COMPUTE_BAGNOLD_COORD_H
#define LMP_COMPUTE_BAGNOLD_COORD_H

#include "compute_bagnold_contact_base.h"

namespace LAMMPS_NS {

// compute ID group bagnold/coord [ylo Y] [yhi Y] [zmax N]
// Mean contacts per group particle with ylo <= y < yhi (contacts with any
// particle count), and P(Z): scalar = mean Z; vector = Z, particles counted,
// P(0) ... P(zmax). docs/styles/compute_bagnold_coord.md
class ComputeBagnoldCoord : public ComputeBagnoldContactBase {
 public:
  template <class... EngineArgs>
  ComputeBagnoldCoord(class LAMMPS *lmp, EngineArgs &&...engine_args) :
      ComputeBagnoldContactBase(true, lmp, engine_args...)
  {
    declare_vector(2 + settings.zmax + 1);
  }
  void compute_vector() override;
};

}    // namespace LAMMPS_NS

#endif
