#ifndef LMP_BAGNOLD_LIGGGHTS_ADAPTER_H
#define LMP_BAGNOLD_LIGGGHTS_ADAPTER_H

// The LIGGGHTS 3.8 side of the engine-independent diagnostics: turns
// LIGGGHTS' atoms and the contact forces of its granular pair (pair gran)
// into the particles and contacts of bagnold::diagnostics. Everything
// measured is computed there, exactly as for LAMMPS (plugin/lammps_adapter.h).
//
// LIGGGHTS' Error has no formatting and no exceptions: messages are built
// with bagnold_format() and error->all() ends the process.

#include <cstdio>
#include <string>
#include <vector>

#include "bagnold/diagnostics/particles.hpp"
#include "bagnold/diagnostics/style_args.hpp"

namespace LAMMPS_NS {
class LAMMPS;

namespace BagnoldAdapter {

// printf-style formatting into a std::string (LIGGGHTS has no fmt).
template <class... Args> std::string format(const char *fmt, Args... args)
{
  const int n = std::snprintf(nullptr, 0, fmt, args...);
  std::string out(n > 0 ? static_cast<std::size_t>(n) : 0, '\0');
  if (n > 0) std::snprintf(&out[0], out.size() + 1, fmt, args...);
  return out;
}

// error->all(message); does not return (LIGGGHTS is built without exceptions).
[[noreturn]] void fail(LAMMPS *lmp, const std::string &message);

// parse() (one of the core's parse_*_args), or fail() with its message.
template <class Parse> auto parse_or_fail(LAMMPS *lmp, Parse parse) -> decltype(parse())
{
  try {
    return parse();
  } catch (const bagnold::diagnostics::ArgumentError &e) {
    fail(lmp, e.what());
  }
}

// argv[first..narg) as strings.
std::vector<std::string> words(int first, int narg, char **arg);

// error->all unless the pair style is `gran` (a PairGran with a contact
// model) and the atom style has radius, rmass and omega.
void require_granular(LAMMPS *lmp, const std::string &who);
// error->all unless the box is orthogonal.
void require_orthogonal(LAMMPS *lmp, const std::string &who);

// Owned atoms first (atom->nlocal of them), then ghosts when with_ghosts;
// selected = in the group given by groupbit.
void gather_particles(LAMMPS *lmp, int groupbit, bool with_ghosts,
                      std::vector<bagnold::diagnostics::Particle> &out);

// Every touching pair (r < R_i + R_j) of pair gran's own neighbor list, once
// per process, with the force on i exactly as the pair's contact model
// evaluates it: the pair is asked to re-evaluate its forces without updating
// the contact history (PairGran::compute_pgl, the mechanism of LIGGGHTS'
// compute pair/gran/local), from the current positions, velocities and
// stored tangential history. As in the LAMMPS adapter, the damping terms
// therefore use the end-of-step velocities. LIGGGHTS' pair gran requires
// newton_pair off, so tally_j is false for a ghost j (its owner lists the
// same pair).
void gather_contacts(LAMMPS *lmp, std::vector<bagnold::diagnostics::Contact> &out);

// Releases the per-instance contact collector (before `clear` or delete).
void release(LAMMPS *lmp);

}    // namespace BagnoldAdapter
}    // namespace LAMMPS_NS

#endif
