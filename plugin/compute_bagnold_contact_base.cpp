#include "compute_bagnold_contact_base.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "lammps_adapter.h"
#include "utils.h"

using namespace LAMMPS_NS;
namespace bd = bagnold::diagnostics;

ComputeBagnoldContactBase::ComputeBagnoldContactBase(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), style_name(std::string("compute ") + arg[2])
{
  comm_reverse = 3;
}

bool ComputeBagnoldContactBase::parse_range_keyword(int &iarg, int narg, char **arg)
{
  const std::string key = arg[iarg];
  if (key != "ylo" && key != "yhi") return false;
  if (iarg + 1 >= narg) error->all(FLERR, "{}: keyword {} needs a value (a y coordinate)", style_name, key);
  const double v = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
  if (key == "ylo") range.lo = v;
  else range.hi = v;
  if (!(range.lo < range.hi))
    error->all(FLERR, "{}: ylo = {} must be below yhi = {}", style_name, range.lo, range.hi);
  iarg += 2;
  return true;
}

void ComputeBagnoldContactBase::init()
{
  BagnoldAdapter::require_granular(lmp, style_name);
}

void ComputeBagnoldContactBase::tally_contacts()
{
  // The merged tallies cover every atom whatever the group or range, so
  // coord and forceratio computes sampling the same step share them.
  static BagnoldAdapter::StepKey shared_key;
  static std::vector<bd::ContactTally> shared_tallies;
  BagnoldAdapter::gather_particles(lmp, groupbit, false, particles);
  const auto key = BagnoldAdapter::step_key(lmp);
  if (key == shared_key) {
    tallies = shared_tallies;
    return;
  }
  const auto &step_contacts = BagnoldAdapter::step_contacts(lmp);
  const int nall = atom->nlocal + atom->nghost;
  tallies.assign(nall, bd::ContactTally{});
  bd::tally_contacts(step_contacts, tallies);
  if (force->newton_pair) comm->reverse_comm_compute(this);
  shared_tallies = tallies;
  shared_key = key;
}

int ComputeBagnoldContactBase::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; ++i) {
    buf[m++] = tallies[i].count;
    buf[m++] = tallies[i].f_max;
    buf[m++] = tallies[i].f_second;
  }
  return m;
}

void ComputeBagnoldContactBase::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int k = 0; k < n; ++k) {
    bd::ContactTally t;
    t.count = static_cast<int>(buf[m++]);
    t.f_max = buf[m++];
    t.f_second = buf[m++];
    tallies[list[k]].merge(t);
  }
}
