#include "compute_bagnold_contact_base.h"

#include <mpi.h>

#include <cmath>

#include "atom.h"
#include "comm.h"
#include "force.h"
#include "update.h"

using namespace LAMMPS_NS;
namespace bd = bagnold::diagnostics;

void ComputeBagnoldContactBase::parse(const std::vector<std::string> &args, bool coord)
{
  style_name = std::string("compute ") + style;
  settings = BagnoldAdapter::parse_or_fail(
      lmp, [&] { return bd::parse_contact_compute_args(style_name, args, coord); });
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

void ComputeBagnoldContactBase::tally_contacts(double young_window)
{
  // The merged tallies cover every atom whatever the group or range, so
  // coord and forceratio computes sampling the same step share them; their
  // young counts hold for one window, so a coord compute with another window
  // tallies again.
  static BagnoldAdapter::StepKey shared_key;
  static double shared_window = std::nan("");
  static std::vector<bd::ContactTally> shared_tallies;
  BagnoldAdapter::gather_particles(lmp, groupbit, false, particles);
  const auto key = BagnoldAdapter::step_key(lmp);
  if (key == shared_key && (std::isnan(young_window) || young_window == shared_window)) {
    tallies = shared_tallies;
    return;
  }
  const auto &step_contacts = BagnoldAdapter::step_contacts(lmp);
  const int nall = atom->nlocal + atom->nghost;
  tallies.assign(static_cast<std::size_t>(nall), bd::ContactTally{});
  bd::tally_contacts(step_contacts, tallies, young_window);
  if (force->newton_pair) BagnoldAdapter::reverse_comm(lmp, this);
  shared_tallies = tallies;
  shared_key = key;
  shared_window = young_window;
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
