#ifndef LMP_BAGNOLD_ADAPTER_H
#define LMP_BAGNOLD_ADAPTER_H

// What the engine-generic styles in plugin/styles/ need from an engine: each
// adapter (plugin/lammps/lammps_adapter.cpp for LAMMPS, plugin/liggghts/
// liggghts_adapter.cpp for LIGGGHTS 3.8) implements the "engine" functions
// below against its own headers; the rest (bagnold_adapter.cpp) is compiled
// once per engine from the same source. Both engines name their namespace
// LAMMPS_NS and share the names of Atom's, Compute's and Fix's members that
// the shared code uses, so this header includes no engine header at all.
// Everything measured is computed by the core (bagnold::diagnostics).

#include <string>
#include <vector>

#include "bagnold/diagnostics/particles.hpp"
#include "bagnold/diagnostics/style_args.hpp"

namespace LAMMPS_NS {
class Compute;
class LAMMPS;

namespace BagnoldAdapter {

// ---- engine: implemented by each adapter ----

// error->all(message) on every rank; does not return.
[[noreturn]] void fail(LAMMPS *lmp, const std::string &message);
// error->warning(message) (call on rank 0).
void warn(LAMMPS *lmp, const std::string &message);
// The message on screen and in the log (call on rank 0).
void log(LAMMPS *lmp, const std::string &message);
// fail() unless the pair style is the engine's granular pair with the
// contact forces gather_contacts() reads, and the atom style has radius,
// rmass and omega. `who` names the calling style.
void require_granular(LAMMPS *lmp, const std::string &who);
// Every touching pair (r < R_i + R_j) of the granular pair's own neighbor
// list, once per process, with the force on i from j as the pair evaluates
// it (LAMMPS: pair->single() with the stored shear history; LIGGGHTS: pair
// gran's compute_pgl), the damping terms and overlap_rate at the current
// velocities: end-of-step for owned atoms; for ghosts the ones communicated
// at the start of the step (the half-step velocity; both engines' granular
// pairs require comm_modify vel yes). tally_j is false for a ghost j when
// newton_pair is off (its owner lists the same pair).
void gather_contacts(LAMMPS *lmp, std::vector<bagnold::diagnostics::Contact> &out);
// Reverse communication of `compute` (its pack/unpack_reverse_comm): ghost
// values summed into their owners. The call's name depends on the version.
void reverse_comm(LAMMPS *lmp, Compute *compute);

// ---- engine-generic: bagnold_adapter.cpp ----

// fail() unless the box is orthogonal.
void require_orthogonal(LAMMPS *lmp, const std::string &who);
// fail() on every rank unless rank 0 can write `file` atomically (its folder
// exists and takes a new file), so that a style refuses at its definition,
// not after the run that would fill the file.
void require_writable(LAMMPS *lmp, const std::string &who, const std::string &file);
// Owned atoms first (atom->nlocal of them), then ghosts when with_ghosts;
// selected = in the group given by groupbit.
void gather_particles(LAMMPS *lmp, int groupbit, bool with_ghosts,
                      std::vector<bagnold::diagnostics::Particle> &out);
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

// The value of equal-style variable `name`; false (value untouched) if no
// such variable exists or it is not equal-style.
bool equal_variable(LAMMPS *lmp, const std::string &name, double &value);

// argv[first..narg) as strings.
std::vector<std::string> words(int first, int narg, char **arg);
// A compute's own arguments (after "ID group style") from the engine's
// compute-constructor arguments: (narg, arg) in LAMMPS; (iarg, narg, arg) in
// LIGGGHTS, which passes the index of the first one and expects it advanced
// past what the style consumed (all of them).
std::vector<std::string> compute_arguments(int narg, char **arg);
std::vector<std::string> compute_arguments(int &iarg, int narg, char **arg);

// parse() (one of the core's parse_*_args), or fail() with its message.
template <class Parse> auto parse_or_fail(LAMMPS *lmp, Parse parse) -> decltype(parse())
{
  try {
    return parse();
  } catch (const bagnold::diagnostics::ArgumentError &e) {
    fail(lmp, e.what());
  }
}

}    // namespace BagnoldAdapter
}    // namespace LAMMPS_NS

#endif
