#include "compute_bagnold_coord.h"

#include <cmath>

#include "comm.h"
#include "update.h"

using namespace LAMMPS_NS;
namespace bd = bagnold::diagnostics;

void ComputeBagnoldCoord::init()
{
  ComputeBagnoldContactBase::init();
  // Read at every run: a later bagnold/silbert (a stiffness ladder) redefines bagnold_tc.
  double t_c = 0.0;
  const bool tc_defined = BagnoldAdapter::equal_variable(lmp, "bagnold_tc", t_c);
  young_window =
      BagnoldAdapter::parse_or_fail(lmp, [&] { return bd::young_window(style_name, settings, tc_defined, t_c); });
  if (std::isnan(young_window) && !warned_unmeasured && comm->me == 0) {
    BagnoldAdapter::warn(lmp, style_name + " " + id + ": no variable bagnold_tc (set by bagnold/silbert) and no "
                                "window keyword: the collision rate is not measured (NaN)");
    warned_unmeasured = true;
  }
}

void ComputeBagnoldCoord::compute_vector()
{
  invoked_vector = update->ntimestep;
  tally_contacts(young_window);
  const auto local = bd::coordination(particles, tallies, settings.range, static_cast<std::size_t>(settings.zmax));
  set_values(bd::coordination_vector(bd::coordination_from_buffer(sum_over_ranks(bd::to_buffer(local))),
                                     young_window));
}
