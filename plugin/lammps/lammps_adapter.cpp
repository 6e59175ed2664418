// The LAMMPS half of BagnoldAdapter (styles/bagnold_adapter.h): errors and
// messages, the granular pair check, the contacts of the granular pair's own
// half neighbor list, and reverse communication. It is compiled against each
// LAMMPS tree the styles are built for; the calls whose names differ between
// those versions are chosen here by BAGNOLD_LAMMPS_DATE (the tree's version,
// YYYYMMDD, set by plugin/lammps/CMakeLists.txt).
#include <cmath>

#include "atom.h"
#include "bagnold_adapter.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "lammps.h"
#include "neigh_list.h"
#include "pair.h"
#include "utils.h"

#ifndef BAGNOLD_LAMMPS_DATE
#error "BAGNOLD_LAMMPS_DATE (the LAMMPS version compiled against, YYYYMMDD) is set by plugin/lammps/CMakeLists.txt"
#endif

using namespace LAMMPS_NS;
namespace bd = bagnold::diagnostics;

void BagnoldAdapter::reverse_comm(LAMMPS *lmp, Compute *compute)
{
  // LAMMPS 24 Mar 2022 renamed Comm::reverse_comm_compute(Compute *) to the
  // overload reverse_comm(Compute *) (lammps/lammps pull request 3148).
#if BAGNOLD_LAMMPS_DATE >= 20220324
  lmp->comm->reverse_comm(compute);
#else
  lmp->comm->reverse_comm_compute(compute);
#endif
}

void BagnoldAdapter::fail(LAMMPS *lmp, const std::string &message)
{
  lmp->error->all(FLERR, message);
}

void BagnoldAdapter::warn(LAMMPS *lmp, const std::string &message)
{
  lmp->error->warning(FLERR, message);
}

void BagnoldAdapter::log(LAMMPS *lmp, const std::string &message)
{
  utils::logmesg(lmp, message);
}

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

// Force from pair->single() (normal + tangential, with the stored shear
// history: exact for the forces of the last force evaluation except that the
// damping term uses the current, end-of-step velocities); single() finds the
// history only for pairs of the pair's own list, which is the list read here.
void BagnoldAdapter::gather_contacts(LAMMPS *lmp, std::vector<bd::Contact> &out)
{
  out.clear();
  Pair *pair = lmp->force->pair;
  NeighList *list = pair->list;
  if (list == nullptr) return;
  Atom *atom = lmp->atom;
  double **x = atom->x;
  double **v = atom->v;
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
      const double r = std::sqrt(rsq);
      c.overlap = radsum - r;
      if (r > 0.0)
        c.overlap_rate = -((v[i][0] - v[j][0]) * del[0] + (v[i][1] - v[j][1]) * del[1] +
                           (v[i][2] - v[j][2]) * del[2]) / r;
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
