#include "bagnold_silbert.h"

#include <cmath>
#include <exception>
#include <string>

#include "bagnold/diagnostics/verlet_collision.hpp"
#include "bagnold/theory/contact.hpp"
#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_neigh_history.h"
#include "fmt/format.h"
#include "force.h"
#include "input.h"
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

// LAMMPS' gran/hooke/history refuses xmu > 1e4; at 1e4 the Coulomb cap
// never acts in these flows (|F_t|/|F_n| = O(1)), so 1e4 is "no Coulomb limit".
constexpr double kMaxXmu = 1.0e4;

struct SilbertArgs {
  double kn = -1.0;
  double en = -1.0;
  double et = -2.0;    // default: = en
  double kt_ratio = 2.0 / 7.0;
  double dt_fraction = 50.0;
  bool calibrated = false;
  bool limit_damping = false;
  double xmu = kMaxXmu;
  bool set_timestep = true;
  double warn_fraction = 25.0;
  double mass = 1.0;
};

double parse_ratio(LAMMPS *lmp, const std::string &text)
{
  const auto slash = text.find('/');
  if (slash == std::string::npos) return utils::numeric(FLERR, text.c_str(), false, lmp);
  const double num = utils::numeric(FLERR, text.substr(0, slash).c_str(), false, lmp);
  const double den = utils::numeric(FLERR, text.substr(slash + 1).c_str(), false, lmp);
  if (den == 0.0) lmp->error->all(FLERR, "bagnold/silbert: kt_ratio {} divides by zero", text);
  return num / den;
}

bool parse_yes_no(LAMMPS *lmp, const std::string &key, const std::string &val)
{
  if (val == "yes" || val == "on" || val == "true" || val == "1") return true;
  if (val == "no" || val == "off" || val == "false" || val == "0") return false;
  lmp->error->all(FLERR, "bagnold/silbert: {} = {} must be yes or no", key, val);
  return false;
}

SilbertArgs parse(LAMMPS *lmp, int narg, char **arg)
{
  SilbertArgs a;
  Error *error = lmp->error;
  for (int iarg = 0; iarg < narg; iarg += 2) {
    const std::string key = arg[iarg];
    if (iarg + 1 >= narg) error->all(FLERR, "bagnold/silbert: keyword {} needs a value", key);
    const std::string val = arg[iarg + 1];
    if (key == "kn") {
      a.kn = utils::numeric(FLERR, val.c_str(), false, lmp);
      if (!(a.kn > 0.0)) error->all(FLERR, "bagnold/silbert: kn = {} must be > 0", val);
    } else if (key == "en") {
      a.en = utils::numeric(FLERR, val.c_str(), false, lmp);
      if (!(a.en > 0.0 && a.en <= 1.0)) error->all(FLERR, "bagnold/silbert: en = {} must be in (0, 1]", val);
    } else if (key == "et") {
      a.et = utils::numeric(FLERR, val.c_str(), false, lmp);
      if (!(a.et >= -1.0 && a.et <= 1.0)) error->all(FLERR, "bagnold/silbert: et = {} must be in [-1, 1]", val);
    } else if (key == "kt_ratio") {
      a.kt_ratio = parse_ratio(lmp, val);
      if (!(a.kt_ratio >= 0.0)) error->all(FLERR, "bagnold/silbert: kt_ratio = {} must be >= 0", val);
    } else if (key == "dt_fraction") {
      a.dt_fraction = utils::numeric(FLERR, val.c_str(), false, lmp);
      if (!(a.dt_fraction >= 1.0))
        error->all(FLERR, "bagnold/silbert: dt_fraction = {} must be >= 1 (dt = t_c / dt_fraction)", val);
    } else if (key == "calibrated") {
      a.calibrated = parse_yes_no(lmp, key, val);
    } else if (key == "limit_damping") {
      a.limit_damping = parse_yes_no(lmp, key, val);
    } else if (key == "xmu") {
      a.xmu = utils::numeric(FLERR, val.c_str(), false, lmp);
      if (!(a.xmu > 0.0 && a.xmu <= kMaxXmu))
        error->all(FLERR, "bagnold/silbert: xmu = {} must be in (0, 1e4] (1e4: no Coulomb limit)", val);
    } else if (key == "timestep") {
      a.set_timestep = parse_yes_no(lmp, key, val);
    } else if (key == "warn_fraction") {
      a.warn_fraction = utils::numeric(FLERR, val.c_str(), false, lmp);
      if (!(a.warn_fraction >= 1.0)) error->all(FLERR, "bagnold/silbert: warn_fraction = {} must be >= 1", val);
    } else if (key == "mass") {
      a.mass = utils::numeric(FLERR, val.c_str(), false, lmp);
      if (!(a.mass > 0.0)) error->all(FLERR, "bagnold/silbert: mass = {} must be > 0", val);
    } else {
      error->all(FLERR,
                 "bagnold/silbert: unknown keyword {} (valid: kn en et kt_ratio dt_fraction calibrated "
                 "limit_damping xmu timestep warn_fraction mass)",
                 key);
    }
  }
  if (a.kn < 0.0) error->all(FLERR, "bagnold/silbert: missing required keyword kn (normal stiffness, > 0)");
  if (a.en < 0.0) error->all(FLERR, "bagnold/silbert: missing required keyword en (normal restitution, (0,1])");
  if (a.et < -1.5) a.et = a.en;
  if (a.calibrated && a.mass != 1.0)
    error->all(FLERR, "bagnold/silbert: calibrated yes assumes mass 1 (reduced units); got mass {}", a.mass);
  return a;
}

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
  const SilbertArgs a = parse(lmp, narg, arg);

  bagnold::theory::SpringDashpot exact{};
  try {
    exact = bagnold::theory::silbert_contact(a.kn, a.en, a.et, a.kt_ratio, a.mass);
  } catch (std::exception &e) {
    error->all(FLERR, "bagnold/silbert: {}", e.what());
  }
  const double dt = a.set_timestep ? bagnold::theory::recommended_timestep(exact.t_c, a.dt_fraction) : update->dt;

  bd::DampedContact used{exact.kn, exact.kt, exact.gamma_n, exact.gamma_t, a.limit_damping};
  if (a.calibrated) {
    try {
      used = bd::calibrate_damping(used, dt, a.en, a.et);
    } catch (std::exception &e) {
      error->all(FLERR, "bagnold/silbert: calibrated: {}", e.what());
    }
  }
  const double t_c = bagnold::theory::contact_duration(used.kn, used.gamma_n, a.mass);
  const auto achieved = bd::verlet_collision_mean(used, dt, 0.5235987755982988);
  const auto head_on = bd::verlet_collision_mean(used, dt, 0.0);

  if (comm->me == 0) {
    utils::logmesg(lmp,
                   "bagnold/silbert: k_n = {:.6g}, k_t = {:.6g}, gamma_n = {:.8g}, gamma_t = {:.8g}{}\n"
                   "  t_c = {:.6g}, dt = {:.6g} = t_c/{:.4g}{}\n"
                   "  target e_n = {}, e_t = {}; velocity Verlet at this dt gives e_n = {:.5f}, e_t = {:.5f}\n",
                   used.kn, used.kt, used.gamma_n, used.gamma_t,
                   a.calibrated ? " (calibrated for this dt)" : " (exact-integration damping)", t_c, dt,
                   t_c / dt, a.set_timestep ? "" : " (timestep not changed)", a.en, a.et, head_on.en,
                   achieved.et);
  }
  if (dt > t_c / a.warn_fraction && comm->me == 0)
    error->warning(FLERR, "bagnold/silbert: dt = {:.6g} exceeds t_c/{:g} = {:.6g}: contacts are under-resolved",
                   dt, a.warn_fraction, t_c / a.warn_fraction);

  const long rescaled = rescale_shear_history(lmp, used.kt);
  if (rescaled > 0 && comm->me == 0)
    utils::logmesg(lmp, "bagnold/silbert: rescaled the tangential history of {} contacts on rank 0 to k_t = {:.6g}\n",
                   rescaled, used.kt);
  // arg[] points into the input buffer that input->one() reuses: all parsed above.
  input->one(fmt::format("pair_style gran/hooke/history {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} 1{}", used.kn,
                         used.kt, used.gamma_n, used.gamma_t, a.xmu, a.limit_damping ? " limit_damping" : ""));
  input->one("pair_coeff * *");
  if (a.set_timestep) input->one(fmt::format("timestep {:.17g}", dt));
  input->one(fmt::format("variable bagnold_tc equal {:.17g}", t_c));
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
