#include "bagnold_silbert_start.h"

#include "bagnold_adapter.h"
#include "comm.h"
#include "domain.h"
#include "lammps.h"
#include "update.h"

using namespace LAMMPS_NS;
namespace bd = bagnold::diagnostics;

BagnoldSilbertStart LAMMPS_NS::bagnold_silbert_start(LAMMPS *lmp, int narg, char **arg,
                                                     const std::string &engine_note)
{
  if (!lmp->domain->box_exist)
    BagnoldAdapter::fail(lmp, "bagnold/silbert must come after the simulation box is defined (it issues pair_coeff)");
  BagnoldSilbertStart s;
  s.args = BagnoldAdapter::parse_or_fail(
      lmp, [&] { return bd::parse_silbert_args(BagnoldAdapter::words(0, narg, arg)); });
  s.setup = BagnoldAdapter::parse_or_fail(lmp, [&] { return bd::silbert_setup(s.args, lmp->update->dt); });
  if (lmp->comm->me == 0) {
    BagnoldAdapter::log(lmp, bd::silbert_report(s.args, s.setup) + engine_note);
    const std::string warning = bd::silbert_dt_warning(s.args, s.setup);
    if (!warning.empty()) BagnoldAdapter::warn(lmp, warning);
  }
  return s;
}
