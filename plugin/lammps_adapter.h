#ifndef LMP_BAGNOLD_LAMMPS_ADAPTER_H
#define LMP_BAGNOLD_LAMMPS_ADAPTER_H

// The LAMMPS side of the engine-independent diagnostics: turns LAMMPS'
// atoms and the granular pair's own neighbor list into the particles and
// contacts of bagnold::diagnostics. Everything measured is computed there.

#include <string>
#include <vector>

#include "bagnold/diagnostics/particles.hpp"
#include "bagnold/diagnostics/style_args.hpp"
#include "error.h"
#include "lammps.h"

namespace LAMMPS_NS {

namespace BagnoldAdapter {

// parse() (one of the core's parse_*_args), or error->all with its message.
template <class Parse> auto parse_or_error(LAMMPS *lmp, Parse parse) -> decltype(parse())
{
  try {
    return parse();
  } catch (const bagnold::diagnostics::ArgumentError &e) {
    lmp->error->all(FLERR, std::string(e.what()));    // the [[noreturn]] overload
  }
}

// argv[first..narg) as strings.
std::vector<std::string> words(int first, int narg, char **arg);

// error->all unless the pair style is a gran/* style with single() and the
// atom style has radius, rmass and omega. `who` names the calling style.
void require_granular(LAMMPS *lmp, const std::string &who);
// error->all unless the box is orthogonal.
void require_orthogonal(LAMMPS *lmp, const std::string &who);

// Owned atoms first (atom->nlocal of them), then ghosts when with_ghosts;
// selected = in the group given by groupbit.
void gather_particles(LAMMPS *lmp, int groupbit, bool with_ghosts,
                      std::vector<bagnold::diagnostics::Particle> &out);

// Every touching pair (r < R_i + R_j) of the pair style's half neighbor
// list, once per process; force from pair->single() (normal + tangential,
// with the stored shear history: exact for the forces of the last force
// evaluation except that the damping term uses the current, end-of-step
// velocities). tally_j is false for a ghost j when newton_pair is off (its
// owner lists the same pair).
void gather_contacts(LAMMPS *lmp, std::vector<bagnold::diagnostics::Contact> &out);

// gather_contacts() evaluated at most once per timestep: fix bagnold/slab,
// compute bagnold/coord and compute bagnold/forceratio sampling the same
// step share one evaluation. The cache is keyed on this LAMMPS instance, the
// timestep, the last neighbor-list build and the atom counts.
const std::vector<bagnold::diagnostics::Contact> &step_contacts(LAMMPS *lmp);

// Key of the current step for such caches.
struct StepKey {
  const LAMMPS *lmp = nullptr;
  long long step = -1, lastcall = -1;
  int nlocal = -1, nghost = -1;
  bool operator==(const StepKey &o) const
  {
    return lmp == o.lmp && step == o.step && lastcall == o.lastcall && nlocal == o.nlocal && nghost == o.nghost;
  }
};
StepKey step_key(LAMMPS *lmp);

}    // namespace BagnoldAdapter
}    // namespace LAMMPS_NS

#endif
