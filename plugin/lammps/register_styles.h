#ifndef LMP_BAGNOLD_REGISTER_STYLES_H
#define LMP_BAGNOLD_REGISTER_STYLES_H

#include <vector>

namespace LAMMPS_NS {
class LAMMPS;
class Command;
class Compute;
class Fix;

// One style this project adds, with LAMMPS' creator signature for its kind
// (Input::CommandCreator, Modify::ComputeCreator, Modify::FixCreator); the
// creator of the other kinds is null. One table serves bagnold-lmp's direct
// registration and the loadable plugin (lammps_plugin.cpp).
struct BagnoldStyle {
  enum Kind { command, compute, fix } kind;
  const char *name;
  const char *info;    // one line, shown by `plugin load`
  Command *(*create_command)(LAMMPS *);
  Compute *(*create_compute)(LAMMPS *, int, char **);
  Fix *(*create_fix)(LAMMPS *, int, char **);
};
const std::vector<BagnoldStyle> &bagnold_styles();
// "command", "compute" or "fix": the style names of LAMMPS' plugin interface.
const char *bagnold_style_kind(BagnoldStyle::Kind kind);

// Inserts the bagnold/ styles into this instance's style maps: commands
// into input->command_map (which survives `clear`), computes and fixes into
// modify->compute_map / fix_map (rebuilt by `clear`). Every bagnold/ command
// calls this again, so after `clear` the first `bagnold/silbert` (or the
// no-op `bagnold/register`) makes the computes and fixes known again.
// Does nothing once bagnold_styles_loaded_as_plugin() was called: then
// LAMMPS' plugin registry owns the entries (its `clear` unloads every plugin,
// and a style the user unloaded must stay unloaded).
void bagnold_register_styles(LAMMPS *lmp);
void bagnold_styles_loaded_as_plugin();

}    // namespace LAMMPS_NS

#endif
