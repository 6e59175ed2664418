#include "register_styles.h"

#include <map>
#include <string>

#include "bagnold_silbert.h"
#include "compute_bagnold_coord.h"
#include "compute_bagnold_forceratio.h"
#include "fix_bagnold_slab.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"

using namespace LAMMPS_NS;

namespace {

// LIGGGHTS 3.8 keeps its style maps non-public (Input::command_map is
// protected, Modify::compute_map and fix_map are private) and offers no
// registration call. An explicit template instantiation may name private
// members ([temp.explicit]: access is not checked there), which yields
// member pointers to the maps without touching LIGGGHTS' headers or layout.
using CommandMap = std::map<std::string, void (*)(LAMMPS *, int, char **)>;
using ComputeMap = std::map<std::string, Compute *(*)(LAMMPS *, int, int, char **)>;
using FixMap = std::map<std::string, Fix *(*)(LAMMPS *, int, char **)>;

template <class Tag> struct MemberOf {
  static typename Tag::type pointer;
};
template <class Tag> typename Tag::type MemberOf<Tag>::pointer;

template <class Tag, typename Tag::type Member> struct Expose {
  Expose() { MemberOf<Tag>::pointer = Member; }
  static Expose instance;
};
template <class Tag, typename Tag::type Member> Expose<Tag, Member> Expose<Tag, Member>::instance;

struct CommandMapTag {
  using type = CommandMap *Input::*;
};
struct ComputeMapTag {
  using type = ComputeMap *Modify::*;
};
struct FixMapTag {
  using type = FixMap *Modify::*;
};
template struct Expose<CommandMapTag, &Input::command_map>;
template struct Expose<ComputeMapTag, &Modify::compute_map>;
template struct Expose<FixMapTag, &Modify::fix_map>;

CommandMap &command_map(LAMMPS *lmp)
{
  return *(lmp->input->*MemberOf<CommandMapTag>::pointer);
}
ComputeMap &compute_map(LAMMPS *lmp)
{
  return *(lmp->modify->*MemberOf<ComputeMapTag>::pointer);
}
FixMap &fix_map(LAMMPS *lmp)
{
  return *(lmp->modify->*MemberOf<FixMapTag>::pointer);
}

// LIGGGHTS' creator signatures (modify.h, input.h): a compute gets iarg by
// value and passes it on by reference; a command is created and run at once.
template <class T> Compute *create_compute(LAMMPS *lmp, int iarg, int narg, char **arg)
{
  return new T(lmp, iarg, narg, arg);
}
template <class T> Fix *create_fix(LAMMPS *lmp, int narg, char **arg)
{
  return new T(lmp, narg, arg);
}
template <class T> void run_command(LAMMPS *lmp, int narg, char **arg)
{
  T cmd(lmp);
  cmd.command(narg, arg);
}

}    // namespace

void LAMMPS_NS::bagnold_register_styles(LAMMPS *lmp)
{
  command_map(lmp)["bagnold/silbert"] = &run_command<BagnoldSilbert>;
  command_map(lmp)["bagnold/register"] = &run_command<BagnoldRegister>;
  compute_map(lmp)["bagnold/coord"] = &create_compute<ComputeBagnoldCoord>;
  compute_map(lmp)["bagnold/forceratio"] = &create_compute<ComputeBagnoldForceRatio>;
  fix_map(lmp)["bagnold/slab"] = &create_fix<FixBagnoldSlab>;
}
