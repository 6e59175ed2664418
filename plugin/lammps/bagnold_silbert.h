#ifndef LMP_BAGNOLD_SILBERT_H
#define LMP_BAGNOLD_SILBERT_H

#include "command.h"

namespace LAMMPS_NS {

// bagnold/silbert kn K en E [et E] [kt_ratio R] [dt_fraction F] [calibrated yes|no]
//                 [limit_damping yes|no] [xmu X] [timestep yes|no] [warn_fraction W] [mass M]
// Sets up pair gran/hooke/history for the Silbert et al. (2001) contact with
// the exact damping for the target restitution (docs/styles/bagnold_silbert.md).
class BagnoldSilbert : public Command {
 public:
  BagnoldSilbert(class LAMMPS *lmp) : Command(lmp) {}
  void command(int narg, char **arg) override;
};

// bagnold/register: no arguments; makes the bagnold/ computes and fixes known
// again after `clear` (bagnold/silbert does the same).
class BagnoldRegister : public Command {
 public:
  BagnoldRegister(class LAMMPS *lmp) : Command(lmp) {}
  void command(int narg, char **arg) override;
};

}    // namespace LAMMPS_NS

#endif
