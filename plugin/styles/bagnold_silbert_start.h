#ifndef LMP_BAGNOLD_SILBERT_START_H
#define LMP_BAGNOLD_SILBERT_START_H

// The engine-generic first half of the bagnold/silbert command: check the
// box, parse the arguments, compute the contact and time step (core
// silbert_setup), print the set-up report (with the engine's note) and warn
// when dt is too large. Each engine's command then configures its own
// granular pair from the result.

#include <string>

#include "bagnold/diagnostics/silbert_setup.hpp"

namespace LAMMPS_NS {
class LAMMPS;

struct BagnoldSilbertStart {
  bagnold::diagnostics::SilbertArgs args;
  bagnold::diagnostics::SilbertSetup setup;
};

// engine_note: appended to the report ("" for none; ends with a newline).
BagnoldSilbertStart bagnold_silbert_start(LAMMPS *lmp, int narg, char **arg, const std::string &engine_note);

}    // namespace LAMMPS_NS

#endif
