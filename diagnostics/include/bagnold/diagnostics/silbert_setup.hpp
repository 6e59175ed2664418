#pragma once
// What bagnold/silbert computes before it configures an engine's granular
// pair: the spring-dashpot from k_n, e_n, e_t (bagnold::theory, exact
// damping), the time step, optionally the damping calibrated for velocity
// Verlet at that step, and the restitution velocity Verlet achieves. Shared by
// the LAMMPS and LIGGGHTS adapters, which differ only in the commands they issue.
#include <string>

#include "bagnold/diagnostics/style_args.hpp"
#include "bagnold/diagnostics/verlet_collision.hpp"

namespace bagnold::diagnostics {

struct SilbertSetup {
  DampedContact contact;   // what the pair gets
  double dt = 0.0;         // time step (issued when args.set_timestep)
  double t_c = 0.0;        // contact duration of `contact`
  Restitution head_on{};   // velocity Verlet at dt, normal impact
  Restitution oblique{};   // ... at 30 degrees (its e_t)
};

// current_dt: the engine's time step, used when args.set_timestep is false.
// Throws ArgumentError("bagnold/silbert", ...) when no contact fits.
SilbertSetup silbert_setup(const SilbertArgs& args, double current_dt);

// The set-up report both engines print (three lines, ending in a newline).
std::string silbert_report(const SilbertArgs& args, const SilbertSetup& setup);

// The warning when dt > t_c / warn_fraction, or "" when dt is fine.
std::string silbert_dt_warning(const SilbertArgs& args, const SilbertSetup& setup);

}  // namespace bagnold::diagnostics
