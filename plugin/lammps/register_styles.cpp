#include "register_styles.h"

#include "bagnold_silbert.h"
#include "compute_bagnold_coord.h"
#include "compute_bagnold_forceratio.h"
#include "fix_bagnold_shear.h"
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

bool loaded_as_plugin = false;

}    // namespace

const std::vector<BagnoldStyle> &LAMMPS_NS::bagnold_styles()
{
  static const std::vector<BagnoldStyle> styles = {
      {BagnoldStyle::command, "bagnold/silbert", "bagnold/silbert: Silbert contact for gran/hooke/history",
       &create_command<BagnoldSilbert>, nullptr, nullptr},
      {BagnoldStyle::command, "bagnold/register", "bagnold/register: re-register bagnold/ styles after clear",
       &create_command<BagnoldRegister>, nullptr, nullptr},
      {BagnoldStyle::compute, "bagnold/coord", "compute bagnold/coord: coordination number and P(Z)", nullptr,
       &create_compute<ComputeBagnoldCoord>, nullptr},
      {BagnoldStyle::compute, "bagnold/forceratio", "compute bagnold/forceratio: |F|_2nd / |F|_max", nullptr,
       &create_compute<ComputeBagnoldForceRatio>, nullptr},
      {BagnoldStyle::fix, "bagnold/slab", "fix bagnold/slab: Bagnold-stress slab profiles", nullptr, nullptr,
       &create_fix<FixBagnoldSlab>},
      {BagnoldStyle::fix, "bagnold/shear", "fix bagnold/shear: stress of homogeneous Lees-Edwards shear", nullptr,
       nullptr, &create_fix<FixBagnoldShear>},
  };
  return styles;
}

const char *LAMMPS_NS::bagnold_style_kind(BagnoldStyle::Kind kind)
{
  switch (kind) {
    case BagnoldStyle::command: return "command";
    case BagnoldStyle::compute: return "compute";
    case BagnoldStyle::fix: return "fix";
  }
  return "";
}

void LAMMPS_NS::bagnold_styles_loaded_as_plugin()
{
  loaded_as_plugin = true;
}

void LAMMPS_NS::bagnold_register_styles(LAMMPS *lmp)
{
  if (loaded_as_plugin) return;
  for (const auto &s : bagnold_styles()) {
    switch (s.kind) {
      case BagnoldStyle::command: (*lmp->input->command_map)[s.name] = s.create_command; break;
      case BagnoldStyle::compute: (*lmp->modify->compute_map)[s.name] = s.create_compute; break;
      case BagnoldStyle::fix: (*lmp->modify->fix_map)[s.name] = s.create_fix; break;
    }
  }
}
