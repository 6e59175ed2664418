#ifndef LMP_BAGNOLD_SILBERT_H
#define LMP_BAGNOLD_SILBERT_H

#include "pointers.h"

namespace LAMMPS_NS {

// bagnold/silbert kn K en E [et E] [kt_ratio R] [dt_fraction F] [calibrated yes|no]
//                 [limit_damping yes|no] [xmu X] [timestep yes|no] [warn_fraction W] [mass M]
// Same command and arguments as in LAMMPS (docs/styles/bagnold_silbert.md).
// In LIGGGHTS it sets up pair gran with model hooke/stiffness, tangential
// history, absolute_damping off (damping per unit m_eff, as in LAMMPS'
// gran/hooke/history) and the per-type-pair fix property/global values kn,
// kt, gamman, gammat, coefficientFriction (IDs bagnold_kn ... bagnold_xmu).
// limit_damping yes maps to limitForce on. docs/liggghts.md lists what differs.
class BagnoldSilbert : protected Pointers {
 public:
  BagnoldSilbert(class LAMMPS *lmp) : Pointers(lmp) {}
  void command(int narg, char **arg);
};

// bagnold/register: no arguments; makes the bagnold/ computes and fixes known
// again after `clear` (bagnold/silbert does the same).
class BagnoldRegister : protected Pointers {
 public:
  BagnoldRegister(class LAMMPS *lmp) : Pointers(lmp) {}
  void command(int narg, char **arg);
};

}    // namespace LAMMPS_NS

#endif
