#include "compute_bagnold_forceratio.h"

#include "update.h"

using namespace LAMMPS_NS;
namespace bd = bagnold::diagnostics;

void ComputeBagnoldForceRatio::compute_vector()
{
  invoked_vector = update->ntimestep;
  tally_contacts();
  const auto local = bd::force_ratio(particles, tallies, settings.range);
  set_values(bd::force_ratio_vector(bd::force_ratio_from_buffer(sum_over_ranks(bd::to_buffer(local)))));
}
