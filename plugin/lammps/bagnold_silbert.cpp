#include "bagnold_silbert.h"

#include <cmath>
#include <string>

#include "atom.h"
#include "bagnold/diagnostics/silbert_setup.hpp"
#include "bagnold_silbert_start.h"
#include "comm.h"
#include "error.h"
#include "fix_neigh_history.h"
#include "fmt/format.h"
#include "force.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "neigh_list.h"
#include "pair.h"
#include "pair_gran_hooke_history.h"
#include "register_styles.h"
#include "utils.h"

using namespace LAMMPS_NS;
namespace bd = bagnold::diagnostics;

namespace {

// Stiffness continuation: re-issuing bagnold/silbert under existing contacts
// changes k_t, and gran/hooke/history keeps each sticking contact's tangential
// displacement s, so F_t = k_t s would jump by k_t,new/k_t,old at every ramp
// stage and store energy the flow never had (measured: a 2e5 -> 2e6 ramp
// dilated the quick chute to phi 0.47). Rescale s by k_t,old/k_t,new so every
// tangential force is continuous; k_t,old is the pair's own (also after
// read_restart, which restores the pair's coefficients). Returns the number of
// partner entries rescaled on this rank (each contact appears at both its
// atoms with newton off).
// The history lives in one of three places: between runs in FixNeighHistory's
// per-atom partner arrays (post_run copies it there; the next setup's
// post_neighbor copies it back) and its per-neighbor arrays; after
// read_restart and before the first run, when no history fix exists yet, in
// the atoms' restart data (atom->extra), which the history fix unpacks when
// the pair's init_style creates it. All of these are protected members:
// reach them through pointers to members, the standard idiom.
struct HistoryAccess : FixNeighHistory {
  static int *FixNeighHistory::*npartner_member() { return &HistoryAccess::npartner; }
  static double **FixNeighHistory::*valuepartner_member() { return &HistoryAccess::valuepartner; }
  static int FixNeighHistory::*dnum_member() { return &HistoryAccess::dnum; }
};
struct PairAccess : PairGranHookeHistory {
  static double PairGranHookeHistory::*kt_member() { return &PairAccess::kt; }
  static int Pair::*instance_member() { return &PairAccess::instance_me; }
  static int PairGranHookeHistory::*size_history_member() { return &PairAccess::size_history; }
};
struct RestartAccess : Modify {
  static char **Modify::*global_ids() { return &RestartAccess::id_restart_global; }
  static char **Modify::*global_styles() { return &RestartAccess::style_restart_global; }
  static int *Modify::*global_used() { return &RestartAccess::used_restart_global; }
  static char **Modify::*peratom_ids() { return &RestartAccess::id_restart_peratom; }
  static char **Modify::*peratom_styles() { return &RestartAccess::style_restart_peratom; }
  static int *Modify::*peratom_index() { return &RestartAccess::index_restart_peratom; }
  static int *Modify::*peratom_used() { return &RestartAccess::used_restart_peratom; }
};

constexpr int kShearValues = 3;    // gran/hooke/history stores the shear vector

PairGranHookeHistory *hooke_history_pair(LAMMPS *lmp)
{
  if (!lmp->force->pair || !lmp->force->pair_style || std::string(lmp->force->pair_style) != "gran/hooke/history")
    return nullptr;
  return dynamic_cast<PairGranHookeHistory *>(lmp->force->pair);
}

FixNeighHistory *history_fix(LAMMPS *lmp)
{
  for (int i = 0; i < lmp->modify->nfix; i++)
    if (std::string(lmp->modify->fix[i]->style) == "NEIGH_HISTORY")
      return dynamic_cast<FixNeighHistory *>(lmp->modify->fix[i]);
  return nullptr;
}

// The unused NEIGH_HISTORY entry of the restart's per-atom fix data, or -1.
int pending_restart_history(LAMMPS *lmp)
{
  Modify *modify = lmp->modify;
  char **styles = modify->*RestartAccess::peratom_styles();
  int *used = modify->*RestartAccess::peratom_used();
  for (int i = 0; i < modify->nfix_restart_peratom; i++)
    if (!used[i] && std::string(styles[i]) == "NEIGH_HISTORY") return i;
  return -1;
}

// pair gran/hooke/history names its history fix NEIGH_HISTORY_HH<n>, n = the
// pair object's instance number: a count of every pair object the process has
// created (Pair::instance_total). A restart's history is re-assigned only to a
// fix of the same ID (Modify::add_fix), so a process that created its gran
// pair as, say, its second pair object (instance 1) cannot read the history a
// process wrote whose gran pair was its first (NEIGH_HISTORY_HH0): LAMMPS
// then reports "Unused restart file ... fix info" and every live contact
// restarts with zero tangential displacement. Before the history fix exists,
// rename the restart's entries to this pair's ID so the history is restored.
// Returns the renamed ID ("" if nothing was renamed).
std::string adopt_restart_history(LAMMPS *lmp, PairGranHookeHistory *pair)
{
  if (!pair || history_fix(lmp)) return "";
  const int k = pending_restart_history(lmp);
  if (k < 0) return "";
  const std::string wanted = "NEIGH_HISTORY_HH" + std::to_string(pair->*PairAccess::instance_member());
  Modify *modify = lmp->modify;
  auto rename = [&](char **ids, int i) {
    if (wanted == ids[i]) return false;
    delete[] ids[i];
    ids[i] = utils::strdup(wanted);
    return true;
  };
  const std::string old = (modify->*RestartAccess::peratom_ids())[k];
  if (!rename(modify->*RestartAccess::peratom_ids(), k)) return "";
  char **gids = modify->*RestartAccess::global_ids();
  char **gstyles = modify->*RestartAccess::global_styles();
  int *gused = modify->*RestartAccess::global_used();
  for (int i = 0; i < modify->nfix_restart_global; i++)
    if (!gused[i] && old == gids[i] && std::string(gstyles[i]) == "NEIGH_HISTORY") rename(gids, i);
  return old;
}

long rescale_shear_history(LAMMPS *lmp, PairGranHookeHistory *pair, double kt_new)
{
  if (!pair) return 0;
  const double kt_old = pair->*PairAccess::kt_member() * lmp->force->nktv2p;
  if (!(kt_old > 0.0) || kt_new == kt_old) return 0;
  const double ratio = kt_old / kt_new;
  long rescaled = 0;
  FixNeighHistory *history = history_fix(lmp);
  if (!history) {
    // After read_restart: the history is still the atoms' restart data, laid
    // out by FixNeighHistory::pack_restart as [length, npartner, (tag, dnum
    // values) x npartner] in the k-th block of atom->extra[i] (blocks are
    // skipped by their leading length, as in unpack_restart).
    const int k = pending_restart_history(lmp);
    if (k < 0 || !lmp->atom->extra) return 0;
    const int nth = (lmp->modify->*RestartAccess::peratom_index())[k];
    const int dnum = pair->*PairAccess::size_history_member();
    for (int i = 0; i < lmp->atom->nlocal; i++) {
      double *extra = lmp->atom->extra[i];
      int m = 0;
      for (int b = 0; b < nth; b++) m += static_cast<int>(extra[m]);
      m++;
      const int npartner = static_cast<int>(extra[m++]);
      for (int n = 0; n < npartner; n++) {
        m++;    // partner tag
        for (int v = 0; v < kShearValues; v++) extra[m + v] *= ratio;
        m += dnum;
        ++rescaled;
      }
    }
    return rescaled;
  }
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
  NeighList *list = pair->list;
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
  const auto start = bagnold_silbert_start(lmp, narg, arg, "");
  const bd::SilbertArgs &a = start.args;
  const bd::SilbertSetup &setup = start.setup;
  const bd::DampedContact &used = setup.contact;
  const double dt = setup.dt;

  PairGranHookeHistory *pair = hooke_history_pair(lmp);
  const std::string adopted = adopt_restart_history(lmp, pair);
  if (!adopted.empty() && comm->me == 0)
    utils::logmesg(lmp, "bagnold/silbert: the restart's shear history {} is assigned to this pair's history fix\n",
                   adopted);
  const long rescaled = rescale_shear_history(lmp, pair, used.kt);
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
