#include "compute_bagnold_contact_base.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "liggghts_adapter.h"
#include "parse_args.h"

using namespace LAMMPS_NS;
namespace bd = bagnold::diagnostics;

ComputeBagnoldContactBase::ComputeBagnoldContactBase(LAMMPS *lmp, int &iarg, int narg, char **arg) :
    Compute(lmp, iarg, narg, arg), style_name(std::string("compute ") + arg[2])
{
  comm_reverse = 3;
}

bool ComputeBagnoldContactBase::parse_range_keyword(int &iarg, int narg, char **arg)
{
  const std::string key = arg[iarg];
  if (key != "ylo" && key != "yhi") return false;
  if (iarg + 1 >= narg) BagnoldArgs::fail(lmp, style_name, "keyword " + key + " needs a value (a y coordinate)");
  const double v = BagnoldArgs::number(lmp, style_name, key, arg[iarg + 1]);
  if (key == "ylo") range.lo = v;
  else range.hi = v;
  if (!(range.lo < range.hi))
    BagnoldArgs::fail(lmp, style_name,
                      BagnoldAdapter::format("ylo = %g must be below yhi = %g", range.lo, range.hi));
  iarg += 2;
  return true;
}

void ComputeBagnoldContactBase::init()
{
  BagnoldAdapter::require_granular(lmp, style_name);
}

void ComputeBagnoldContactBase::tally_contacts()
{
  BagnoldAdapter::gather_particles(lmp, groupbit, false, particles);
  BagnoldAdapter::gather_contacts(lmp, contacts);
  const int nall = atom->nlocal + atom->nghost;
  tallies.assign(static_cast<std::size_t>(nall), bd::ContactTally{});
  bd::tally_contacts(contacts, tallies);
  if (force->newton_pair) comm->reverse_comm_compute(this);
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
