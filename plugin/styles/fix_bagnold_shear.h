#ifndef LMP_FIX_BAGNOLD_SHEAR_H
#define LMP_FIX_BAGNOLD_SHEAR_H

#include <string>
#include <vector>

#include "bagnold/diagnostics/shear.hpp"
#include "fix.h"

namespace LAMMPS_NS {

// fix ID group bagnold/shear Nevery gammadot G [block N] [coord c-ID] [lifetimes yes|no] [file path.json]
// Homogeneous simple shear in a Lees-Edwards box (fix deform xy erate G remap v):
// the stress tensor every Nevery steps (kinetic about the measured profile +
// contact virial), T, the measured shear rate and the profile's drift, Z and
// the collision rate of a compute bagnold/coord, contact lifetimes; block
// errors and the transient in the JSON file. docs/styles/fix_bagnold_shear.md
class FixBagnoldShear : public Fix {
 public:
  FixBagnoldShear(class LAMMPS *lmp, int narg, char **arg);
  int setmask() override;
  void init() override;
  void end_of_step() override;
  void post_run() override;
  double compute_vector(int i) override;

 private:
  std::string style_name;
  bagnold::diagnostics::ShearRecorder recorder;
  bagnold::diagnostics::LifetimeTracker lifetimes;
  std::vector<bagnold::diagnostics::Particle> particles;
  bool rate_checked = false;
  long long last_tracked = -1;     // step of the lifetime tracker's last sample (rank 0)
  double sampled_particles = 0.0;
  void check_shear_rate();
  void track_lifetimes();
};

}    // namespace LAMMPS_NS

#endif
