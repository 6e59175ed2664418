#include "compute_bagnold_contact_base.h"

#include <mpi.h>

#include "atom.h"
#include "comm.h"
#include "force.h"
#include "update.h"

using namespace LAMMPS_NS;
namespace bd = bagnold::diagnostics;

void ComputeBagnoldContactBase::parse(const std::vector<std::string> &args, bool with_zmax)
{
  style_name = std::string("compute ") + style;
  settings = BagnoldAdapter::parse_or_fail(
      lmp, [&] { return bd::parse_contact_compute_args(style_name, args, with_zmax); });
  comm_reverse = bd::kTallyValues;
}

void ComputeBagnoldContactBase::declare_vector(int size)
{
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = size;
  extscalar = 0;
  extvector = 0;
  values.assign(static_cast<std::size_t>(size), 0.0);
  vector = values.data();
}

void ComputeBagnoldContactBase::init()
{
  BagnoldAdapter::require_granular(lmp, style_name);
}

double ComputeBagnoldContactBase::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  if (invoked_vector != update->ntimestep) compute_vector();
  scalar = values[0];
  return scalar;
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
  tallies.assign(static_cast<std::size_t>(nall), bd::ContactTally{});
  bd::tally_contacts(step_contacts, tallies);
  if (force->newton_pair) comm->reverse_comm_compute(this);
  shared_tallies = tallies;
  shared_key = key;
}

int ComputeBagnoldContactBase::pack_reverse_comm(int n, int first, double *buf)
{
  return bd::pack_tallies(tallies, first, n, buf);
}

void ComputeBagnoldContactBase::unpack_reverse_comm(int n, int *list, double *buf)
{
  bd::unpack_tallies(tallies, n, list, buf);
}

std::vector<double> ComputeBagnoldContactBase::sum_over_ranks(const std::vector<double> &local) const
{
  std::vector<double> all(local.size());
  MPI_Allreduce(local.data(), all.data(), static_cast<int>(local.size()), MPI_DOUBLE, MPI_SUM, world);
  return all;
}

void ComputeBagnoldContactBase::set_values(const std::vector<double> &v)
{
  values.assign(v.begin(), v.end());
  vector = values.data();
}
