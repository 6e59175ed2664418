#include "compute_bagnold_coord.h"

#include <mpi.h>

#include "parse_args.h"
#include "update.h"

using namespace LAMMPS_NS;
namespace bd = bagnold::diagnostics;

ComputeBagnoldCoord::ComputeBagnoldCoord(LAMMPS *lmp, int &iarg, int narg, char **arg) :
    ComputeBagnoldContactBase(lmp, iarg, narg, arg)
{
  while (iarg < narg) {
    if (parse_range_keyword(iarg, narg, arg)) continue;
    const std::string key = arg[iarg];
    if (key == "zmax") {
      if (iarg + 1 >= narg) BagnoldArgs::fail(lmp, style_name, "keyword zmax needs a value (integer >= 1)");
      zmax = BagnoldArgs::integer(lmp, style_name, "zmax", arg[iarg + 1]);
      if (zmax < 1 || zmax > 100)
        BagnoldArgs::fail(lmp, style_name, std::string("zmax = ") + arg[iarg + 1] + " must be in [1, 100]");
      iarg += 2;
    } else {
      BagnoldArgs::fail(lmp, style_name, "unknown keyword " + key + " (valid: ylo yhi zmax)");
    }
  }
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 2 + zmax + 1;
  extscalar = 0;
  extvector = 0;
  values.assign(static_cast<std::size_t>(size_vector), 0.0);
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
  const bd::CoordinationSums local = bd::coordination(particles, tallies, range, static_cast<std::size_t>(zmax));
  std::vector<double> buf;
  buf.push_back(local.particles);
  buf.push_back(local.contacts);
  buf.insert(buf.end(), local.histogram.begin(), local.histogram.end());
  std::vector<double> all(buf.size());
  MPI_Allreduce(buf.data(), all.data(), static_cast<int>(buf.size()), MPI_DOUBLE, MPI_SUM, world);
  bd::CoordinationSums global(static_cast<std::size_t>(zmax));
  global.particles = all[0];
  global.contacts = all[1];
  for (int z = 0; z <= zmax; ++z) global.histogram[z] = all[2 + z];
  // An empty selection gives Z = 0 rather than NaN so thermo output stays readable.
  values[0] = global.particles > 0 ? global.mean() : 0.0;
  values[1] = global.particles;
  const auto p = global.distribution();
  for (int z = 0; z <= zmax; ++z) values[2 + z] = p[z];
}
