#include "compute_bagnold_coord.h"

#include <mpi.h>

#include "error.h"
#include "update.h"
#include "utils.h"

using namespace LAMMPS_NS;
namespace bd = bagnold::diagnostics;

ComputeBagnoldCoord::ComputeBagnoldCoord(LAMMPS *lmp, int narg, char **arg) :
    ComputeBagnoldContactBase(lmp, narg, arg)
{
  int iarg = 3;
  while (iarg < narg) {
    if (parse_range_keyword(iarg, narg, arg)) continue;
    const std::string key = arg[iarg];
    if (key == "zmax") {
      if (iarg + 1 >= narg) error->all(FLERR, "{}: keyword zmax needs a value (integer >= 1)", style_name);
      zmax = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (zmax < 1 || zmax > 100) error->all(FLERR, "{}: zmax = {} must be in [1, 100]", style_name, zmax);
      iarg += 2;
    } else {
      error->all(FLERR, "{}: unknown keyword {} (valid: ylo yhi zmax)", style_name, key);
    }
  }
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 2 + zmax + 1;
  extscalar = 0;
  extvector = 0;
  values.assign(size_vector, 0.0);
  vector = values.data();
}

double ComputeBagnoldCoord::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  if (invoked_vector != update->ntimestep) compute_vector();
  scalar = values[0];
  return scalar;
}

void ComputeBagnoldCoord::compute_vector()
{
  invoked_vector = update->ntimestep;
  tally_contacts();
  bd::CoordinationSums local = bd::coordination(particles, tallies, range, zmax);
  std::vector<double> buf;
  buf.push_back(local.particles);
  buf.push_back(local.contacts);
  buf.insert(buf.end(), local.histogram.begin(), local.histogram.end());
  std::vector<double> all(buf.size());
  MPI_Allreduce(buf.data(), all.data(), static_cast<int>(buf.size()), MPI_DOUBLE, MPI_SUM, world);
  bd::CoordinationSums global(zmax);
  global.particles = all[0];
  global.contacts = all[1];
  for (int z = 0; z <= zmax; ++z) global.histogram[z] = all[2 + z];
  // An empty selection gives Z = 0 rather than NaN so thermo output stays readable.
  values[0] = global.particles > 0 ? global.mean() : 0.0;
  values[1] = global.particles;
  const auto p = global.distribution();
  for (int z = 0; z <= zmax; ++z) values[2 + z] = p[z];
}
