#include "register_styles.h"

#include "bagnold_silbert.h"
#include "compute_bagnold_coord.h"
#include "compute_bagnold_forceratio.h"
#include "fix_bagnold_slab.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"

using namespace LAMMPS_NS;

namespace {

template <class T> Compute *create_compute(LAMMPS *lmp, int narg, char **arg)
{
  return new T(lmp, narg, arg);
}
template <class T> Fix *create_fix(LAMMPS *lmp, int narg, char **arg)
{
  return new T(lmp, narg, arg);
}
template <class T> Command *create_command(LAMMPS *lmp)
{
  return new T(lmp);
}

}    // namespace

void LAMMPS_NS::bagnold_register_styles(LAMMPS *lmp)
{
  (*lmp->input->command_map)["bagnold/silbert"] = &create_command<BagnoldSilbert>;
  (*lmp->input->command_map)["bagnold/register"] = &create_command<BagnoldRegister>;
  (*lmp->modify->compute_map)["bagnold/coord"] = &create_compute<ComputeBagnoldCoord>;
  (*lmp->modify->compute_map)["bagnold/forceratio"] = &create_compute<ComputeBagnoldForceRatio>;
  (*lmp->modify->fix_map)["bagnold/slab"] = &create_fix<FixBagnoldSlab>;
}
