#include "lammps_adapter.h"

#include <cmath>

#include "bagnold/diagnostics/engine_atoms.hpp"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "lammps.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"
#include "pair.h"
#include "utils.h"

using namespace LAMMPS_NS;
namespace bd = bagnold::diagnostics;

void BagnoldAdapter::require_granular(LAMMPS *lmp, const std::string &who)
{
  if (!lmp->atom->radius_flag || !lmp->atom->rmass_flag || !lmp->atom->omega_flag)
    lmp->error->all(FLERR, "{} requires atom style sphere (radius, rmass, omega)", who);
  Pair *pair = lmp->force->pair;
  if (pair == nullptr || !utils::strmatch(lmp->force->pair_style, "^gran/"))
    lmp->error->all(FLERR, "{} requires pair style gran/hooke/history (or another gran/* style); found {}",
                    who, pair ? lmp->force->pair_style : "none");
  if (!pair->single_enable)
    lmp->error->all(FLERR, "{}: pair style {} has no single() to evaluate contact forces", who,
                    lmp->force->pair_style);
}

void BagnoldAdapter::require_orthogonal(LAMMPS *lmp, const std::string &who)
{
  if (lmp->domain->triclinic) lmp->error->all(FLERR, "{} requires an orthogonal simulation box", who);
}

void BagnoldAdapter::gather_particles(LAMMPS *lmp, int groupbit, bool with_ghosts,
                                      std::vector<bd::Particle> &out)
{
  const int n = lmp->atom->nlocal + (with_ghosts ? lmp->atom->nghost : 0);
  bd::particles_from_atoms(*lmp->atom, n, groupbit, out);
}

std::vector<std::string> BagnoldAdapter::words(int first, int narg, char **arg)
{
  return first < narg ? std::vector<std::string>(arg + first, arg + narg) : std::vector<std::string>();
}

void BagnoldAdapter::gather_contacts(LAMMPS *lmp, std::vector<bd::Contact> &out)
{
  out.clear();
  Pair *pair = lmp->force->pair;
  NeighList *list = pair->list;
  if (list == nullptr) return;
  Atom *atom = lmp->atom;
  double **x = atom->x;
  const double *radius = atom->radius;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const bool newton = lmp->force->newton_pair != 0;

  for (int ii = 0; ii < list->inum; ++ii) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    const int jnum = list->numneigh[i];
    for (int jj = 0; jj < jnum; ++jj) {
      const int j = jlist[jj] & NEIGHMASK;
      const double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
      const double rsq = del[0] * del[0] + del[1] * del[1] + del[2] * del[2];
      const double radsum = radius[i] + radius[j];
      if (rsq >= radsum * radsum) continue;
      double fpair = 0.0;
      pair->single(i, j, type[i], type[j], rsq, 1.0, 1.0, fpair);
      bd::Contact c;
      c.i = i;
      c.j = j;
      c.overlap = radsum - std::sqrt(rsq);
      for (int a = 0; a < 3; ++a) {
        c.force[a] = del[a] * fpair + pair->svector[a];
        c.branch[a] = del[a];
      }
      c.tally_i = true;
      c.tally_j = newton || j < nlocal;
      out.push_back(c);
    }
  }
}

BagnoldAdapter::StepKey BagnoldAdapter::step_key(LAMMPS *lmp)
{
  StepKey k;
  k.lmp = lmp;
  k.step = lmp->update->ntimestep;
  k.lastcall = lmp->neighbor->lastcall;
  k.nlocal = lmp->atom->nlocal;
  k.nghost = lmp->atom->nghost;
  return k;
}

const std::vector<bd::Contact> &BagnoldAdapter::step_contacts(LAMMPS *lmp)
{
  static StepKey key;
  static std::vector<bd::Contact> contacts;
  const StepKey now = step_key(lmp);
  if (!(now == key)) {
    gather_contacts(lmp, contacts);
    key = now;
  }
  return contacts;
}
