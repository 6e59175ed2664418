#include "compute_bagnold_forceratio.h"

#include <mpi.h>

#include "parse_args.h"
#include "update.h"

using namespace LAMMPS_NS;
namespace bd = bagnold::diagnostics;

ComputeBagnoldForceRatio::ComputeBagnoldForceRatio(LAMMPS *lmp, int &iarg, int narg, char **arg) :
    ComputeBagnoldContactBase(lmp, iarg, narg, arg)
{
  while (iarg < narg) {
    if (parse_range_keyword(iarg, narg, arg)) continue;
    BagnoldArgs::fail(lmp, style_name, std::string("unknown keyword ") + arg[iarg] + " (valid: ylo yhi)");
  }
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 4;
  extscalar = 0;
  extvector = 0;
  values.assign(4, 0.0);
  vector = values.data();
}

double ComputeBagnoldForceRatio::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  if (invoked_vector != update->ntimestep) compute_vector();
  scalar = values[0];
  return scalar;
}

void ComputeBagnoldForceRatio::compute_vector()
{
  invoked_vector = update->ntimestep;
  tally_contacts();
  const bd::ForceRatioSums local = bd::force_ratio(particles, tallies, range);
  double buf[4] = {local.particles, local.sum_ratio, local.multi, local.sum_ratio_multi};
  double all[4];
  MPI_Allreduce(buf, all, 4, MPI_DOUBLE, MPI_SUM, world);
  bd::ForceRatioSums global;
  global.particles = all[0];
  global.sum_ratio = all[1];
  global.multi = all[2];
  global.sum_ratio_multi = all[3];
  values[0] = global.particles > 0 ? global.mean() : 0.0;
  values[1] = global.multi > 0 ? global.mean_multi() : 0.0;
  values[2] = global.particles;
  values[3] = global.multi;
}
