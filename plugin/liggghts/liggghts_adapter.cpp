#include "liggghts_adapter.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>

#include "atom.h"
#include "comm.h"
#include "compute_pair_gran_local.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "lammps.h"
#include "neigh_list.h"
#include "pair.h"
#include "pair_gran.h"
#include "update.h"

using namespace LAMMPS_NS;
namespace bd = bagnold::diagnostics;

namespace {

// Receives pair gran's per-contact callbacks. It is a ComputePairGranLocal
// only because that is the type pair gran calls back; it is never added to
// Modify, has no output and is registered with the pair only for the
// duration of one gather_contacts() call, so a user's own
// compute pair/gran/local is unaffected (and detected).
class ContactCollector : public ComputePairGranLocal {
 public:
  ContactCollector(LAMMPS *lmp, int &iarg, int narg, char **arg) : ComputePairGranLocal(lmp, iarg, narg, arg) {}

  void add_pair(int i, int j, double fx, double fy, double fz, double, double, double, double *,
                const double *const) override
  {
    double **x = atom->x;
    double **v = atom->v;
    const double *radius = atom->radius;
    bd::Contact c;
    c.i = i;
    c.j = j;
    double rsq = 0.0, approach = 0.0;
    for (int a = 0; a < 3; ++a) {
      c.branch[a] = x[i][a] - x[j][a];
      rsq += c.branch[a] * c.branch[a];
      approach -= (v[i][a] - v[j][a]) * c.branch[a];
    }
    const double r = std::sqrt(rsq);
    c.overlap = radius[i] + radius[j] - r;
    if (r > 0.0) c.overlap_rate = approach / r;
    c.force = {fx, fy, fz};
    c.tally_i = true;
    c.tally_j = force->newton_pair != 0 || j < atom->nlocal;
    if (out != nullptr && c.overlap > 0.0) out->push_back(c);
  }
  void pair_finalize() override {}
  void init() override {}

  int history_values() const { return dnum; }
  std::vector<bd::Contact> *out = nullptr;
};

std::map<LAMMPS *, std::unique_ptr<ContactCollector>> &collectors()
{
  static std::map<LAMMPS *, std::unique_ptr<ContactCollector>> m;
  return m;
}

ContactCollector *collector_for(LAMMPS *lmp)
{
  auto &m = collectors();
  auto it = m.find(lmp);
  if (it != m.end()) return it->second.get();
  // ComputePairGranLocal refuses construction after the first run (it would
  // need an occasional neighbor list built before); the collector reuses the
  // pair's own list, so it is constructed as if at step 0.
  const bigint step = lmp->update->ntimestep;
  lmp->update->ntimestep = 0;
  char id[] = "bagnold_contacts";
  char group[] = "all";
  char style[] = "bagnold/contacts";
  char pos[] = "force";
  char *arg[] = {id, group, style, pos};
  int iarg = 0;
  auto c = std::make_unique<ContactCollector>(lmp, iarg, 4, arg);
  lmp->update->ntimestep = step;
  ContactCollector *raw = c.get();
  m[lmp] = std::move(c);
  return raw;
}

PairGran *granular_pair(LAMMPS *lmp)
{
  if (lmp->force->pair == nullptr) return nullptr;
  return dynamic_cast<PairGran *>(lmp->force->pair_match("gran", 0));
}

}    // namespace

void BagnoldAdapter::require_granular(LAMMPS *lmp, const std::string &who)
{
  Atom *atom = lmp->atom;
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag)
    lmp->error->all(FLERR, format("%s requires atom style sphere (radius, rmass, omega)", who.c_str()).c_str());
  if (granular_pair(lmp) == nullptr)
    lmp->error->all(FLERR, format("%s requires pair style gran (model hooke/stiffness tangential history, "
                                  "set up by bagnold/silbert); found %s",
                                  who.c_str(), lmp->force->pair_style ? lmp->force->pair_style : "none")
                               .c_str());
}

void BagnoldAdapter::fail(LAMMPS *lmp, const std::string &message)
{
  lmp->error->all(FLERR, message.c_str());
  std::abort();    // error->all does not return (LIGGGHTS is built without exceptions)
}

void BagnoldAdapter::warn(LAMMPS *lmp, const std::string &message)
{
  lmp->error->warning(FLERR, message.c_str());
}

void BagnoldAdapter::log(LAMMPS *lmp, const std::string &message)
{
  if (lmp->screen) fputs(message.c_str(), lmp->screen);
  if (lmp->logfile) fputs(message.c_str(), lmp->logfile);
}

void BagnoldAdapter::gather_contacts(LAMMPS *lmp, std::vector<bd::Contact> &out)
{
  out.clear();
  PairGran *pair = granular_pair(lmp);
  if (pair == nullptr || pair->list == nullptr) return;
  ContactCollector *collector = collector_for(lmp);
  if (pair->cpl() != nullptr && pair->cpl() != collector)
    lmp->error->all(FLERR, "bagnold/ styles cannot run beside a compute pair/gran/local: pair gran accepts only "
                           "one per-contact listener (remove the compute pair/gran/local)");
  int dnum = 0;
  if (pair->cpl() == nullptr) pair->register_compute_pair_local(collector, dnum);
  collector->out = &out;
  pair->compute_pgl(0, 0);
  collector->out = nullptr;
  pair->unregister_compute_pair_local(collector);
}

void BagnoldAdapter::release(LAMMPS *lmp)
{
  collectors().erase(lmp);
}

void BagnoldAdapter::reverse_comm(LAMMPS *lmp, Compute *compute)
{
  lmp->comm->reverse_comm_compute(compute);
}
