#include "bagnold_silbert.h"

#include <cmath>
#include <string>

#include "bagnold/diagnostics/silbert_setup.hpp"
#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_neigh_history.h"
#include "fmt/format.h"
#include "force.h"
#include "input.h"
#include "lammps_adapter.h"
#include "lammps.h"
#include "modify.h"
#include "neigh_list.h"
#include "pair.h"
#include "variable.h"
#include "register_styles.h"
#include "update.h"
#include "utils.h"

using namespace LAMMPS_NS;
namespace bd = bagnold::diagnostics;

namespace {

// Stiffness continuation: re-issuing bagnold/silbert under existing contacts
// changes k_t, and gran/hooke/history keeps each sticking contact's tangential
// displacement s, so F_t = k_t s would jump by k_t,new/k_t,old at every ramp
// stage and store energy the flow never had (measured: a 2e5 -> 2e6 ramp
// dilated the quick chute to phi 0.47). Rescale s by k_t,old/k_t,new so every
// tangential force is continuous. The previous k_t is the variable bagnold_kt
// this command sets. Returns the number of partner entries rescaled on this
// rank (each contact appears at both its atoms with newton off).
// Between runs the history lives in FixNeighHistory's per-atom partner arrays
// (post_run copies it there; the next setup's post_neighbor copies it back), which
// are protected: reach them through pointers to members, the standard idiom.
struct HistoryAccess : FixNeighHistory {
  static int *FixNeighHistory::*npartner_member() { return &HistoryAccess::npartner; }
  static double **FixNeighHistory::*valuepartner_member() { return &HistoryAccess::valuepartner; }
  static int FixNeighHistory::*dnum_member() { return &HistoryAccess::dnum; }
};

long rescale_shear_history(LAMMPS *lmp, double kt_new)
{
  if (!lmp->force->pair || !lmp->force->pair_style ||
      std::string(lmp->force->pair_style) != "gran/hooke/history")
    return 0;
  const int ivar = lmp->input->variable->find("bagnold_kt");
  if (ivar < 0) return 0;
  const double kt_old = lmp->input->variable->compute_equal(ivar);
  if (!(kt_old > 0.0) || kt_new == kt_old) return 0;
  FixNeighHistory *history = nullptr;
  for (int i = 0; i < lmp->modify->nfix; i++)
    if (std::string(lmp->modify->fix[i]->style) == "NEIGH_HISTORY")
      history = dynamic_cast<FixNeighHistory *>(lmp->modify->fix[i]);
  if (!history) return 0;
  const double ratio = kt_old / kt_new;
  constexpr int kShearValues = 3;  // gran/hooke/history stores the shear vector
  long rescaled = 0;
  // Per-atom partner copy (what the next run restores from).
  int *npartner = history->*HistoryAccess::npartner_member();
  double **valuepartner = history->*HistoryAccess::valuepartner_member();
  const int dnum = history->*HistoryAccess::dnum_member();
  if (npartner && valuepartner && dnum >= kShearValues) {
    for (int i = 0; i < lmp->atom->nlocal; i++)
      for (int k = 0; k < npartner[i]; k++) {
        for (int m = 0; m < kShearValues; m++) valuepartner[i][dnum * k + m] *= ratio;
        ++rescaled;
      }
  }
  // Per-neighbor copy (used directly if the next run does not rebuild lists).
  NeighList *list = lmp->force->pair->list;
  if (!list || !history->firstvalue || !history->firstflag) return rescaled;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    int *touch = history->firstflag[i];
    double *shear = history->firstvalue[i];
    if (!touch || !shear) continue;
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      if (!touch[jj]) continue;
      for (int k = 0; k < kShearValues; k++) shear[kShearValues * jj + k] *= ratio;
    }
  }
  return rescaled;
}

}    // namespace

void BagnoldSilbert::command(int narg, char **arg)
{
  bagnold_register_styles(lmp);
  if (!domain->box_exist)
    error->all(FLERR, "bagnold/silbert must come after the simulation box is defined (it issues pair_coeff)");
  const auto a =
      BagnoldAdapter::parse_or_error(lmp, [&] { return bd::parse_silbert_args(BagnoldAdapter::words(0, narg, arg)); });
  const auto setup = BagnoldAdapter::parse_or_error(lmp, [&] { return bd::silbert_setup(a, update->dt); });
  const bd::DampedContact &used = setup.contact;
  const double dt = setup.dt;
  if (comm->me == 0) {
    utils::logmesg(lmp, bd::silbert_report(a, setup));
    const std::string warning = bd::silbert_dt_warning(a, setup);
    if (!warning.empty()) error->warning(FLERR, warning);
  }

  const long rescaled = rescale_shear_history(lmp, used.kt);
  if (rescaled > 0 && comm->me == 0)
    utils::logmesg(lmp, "bagnold/silbert: rescaled the tangential history of {} contacts on rank 0 to k_t = {:.6g}\n",
                   rescaled, used.kt);
  // arg[] points into the input buffer that input->one() reuses: all parsed above.
  input->one(fmt::format("pair_style gran/hooke/history {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} 1{}", used.kn,
                         used.kt, used.gamma_n, used.gamma_t, a.xmu, a.limit_damping ? " limit_damping" : ""));
  input->one("pair_coeff * *");
  if (a.set_timestep) input->one(fmt::format("timestep {:.17g}", dt));
  input->one(fmt::format("variable bagnold_tc equal {:.17g}", setup.t_c));
  input->one(fmt::format("variable bagnold_dt equal {:.17g}", dt));
  input->one(fmt::format("variable bagnold_gamma_n equal {:.17g}", used.gamma_n));
  input->one(fmt::format("variable bagnold_gamma_t equal {:.17g}", used.gamma_t));
  input->one(fmt::format("variable bagnold_kt equal {:.17g}", used.kt));
}

void BagnoldRegister::command(int narg, char ** /*arg*/)
{
  if (narg != 0) error->all(FLERR, "bagnold/register takes no arguments (got {})", narg);
  bagnold_register_styles(lmp);
}
