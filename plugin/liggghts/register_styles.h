#ifndef LMP_BAGNOLD_REGISTER_STYLES_H
#define LMP_BAGNOLD_REGISTER_STYLES_H

namespace LAMMPS_NS {
class LAMMPS;

// Inserts the bagnold/ styles into this LIGGGHTS instance's style maps, as
// on the LAMMPS side: commands into input->command_map (which survives
// `clear`), computes and fixes into modify->compute_map / fix_map (rebuilt
// by `clear`; the first bagnold/silbert or bagnold/register after it
// registers them again).
void bagnold_register_styles(LAMMPS *lmp);

}    // namespace LAMMPS_NS

#endif
