#ifndef LMP_BAGNOLD_REGISTER_STYLES_H
#define LMP_BAGNOLD_REGISTER_STYLES_H

namespace LAMMPS_NS {
class LAMMPS;

// Inserts the bagnold/ styles into this instance's style maps: commands
// into input->command_map (which survives `clear`), computes and fixes into
// modify->compute_map / fix_map (rebuilt by `clear`). Every bagnold/ command
// calls this again, so after `clear` the first `bagnold/silbert` (or the
// no-op `bagnold/register`) makes the computes and fixes known again.
void bagnold_register_styles(LAMMPS *lmp);

}    // namespace LAMMPS_NS

#endif
