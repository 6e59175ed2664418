#ifndef LMP_BAGNOLD_LIGGGHTS_ADAPTER_H
#define LMP_BAGNOLD_LIGGGHTS_ADAPTER_H

// The LIGGGHTS 3.8 side of BagnoldAdapter (plugin/styles/bagnold_adapter.h):
// LIGGGHTS' granular pair (pair gran) and its contact forces as the
// particles and contacts of bagnold::diagnostics, exactly as for LAMMPS.
// gather_contacts() asks the pair to re-evaluate its forces without updating
// the contact history (PairGran::compute_pgl, the mechanism of LIGGGHTS'
// compute pair/gran/local), from the current positions, velocities and
// stored tangential history; LIGGGHTS' pair gran requires newton_pair off.
//
// LIGGGHTS' Error has no formatting and no exceptions: messages are built
// with format() and error->all() ends the process.

#include <cstdio>
#include <string>

#include "bagnold_adapter.h"

namespace LAMMPS_NS {
namespace BagnoldAdapter {

// printf-style formatting into a std::string (LIGGGHTS has no fmt).
template <class... Args> std::string format(const char *fmt, Args... args)
{
  const int n = std::snprintf(nullptr, 0, fmt, args...);
  std::string out(n > 0 ? static_cast<std::size_t>(n) : 0, '\0');
  if (n > 0) std::snprintf(&out[0], out.size() + 1, fmt, args...);
  return out;
}

// Releases the per-instance contact collector (before `clear` or delete).
void release(LAMMPS *lmp);

}    // namespace BagnoldAdapter
}    // namespace LAMMPS_NS

#endif
