#include "compute_bagnold_coord.h"

#include "update.h"

using namespace LAMMPS_NS;
namespace bd = bagnold::diagnostics;

void ComputeBagnoldCoord::compute_vector()
{
  invoked_vector = update->ntimestep;
  tally_contacts();
  const auto local = bd::coordination(particles, tallies, settings.range, static_cast<std::size_t>(settings.zmax));
  set_values(bd::coordination_vector(bd::coordination_from_buffer(sum_over_ranks(bd::to_buffer(local)))));
}
