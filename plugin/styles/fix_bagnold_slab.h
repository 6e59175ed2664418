#ifndef LMP_FIX_BAGNOLD_SLAB_H
#define LMP_FIX_BAGNOLD_SLAB_H

#include <string>
#include <vector>

#include "bagnold/diagnostics/slab_recorder.hpp"
#include "fix.h"

namespace LAMMPS_NS {

// fix ID group bagnold/slab Nevery ylo yhi nslab [bulk lo hi] [exclude D] [block N]
//     [coord c-ID] [forceratio c-ID] [file path.json]
// Time-averaged slab profiles normal to y (phi, u, kinetic and contact
// stress, gammadot, B_ij), bulk Bagnold coefficients with block-average
// errors and a flow status. docs/styles/fix_bagnold_slab.md
// Arguments, averages and outputs (also the JSON file) live in the core's
// SlabRecorder; this class samples the engine's atoms and contacts into it.
class FixBagnoldSlab : public Fix {
 public:
  FixBagnoldSlab(class LAMMPS *lmp, int narg, char **arg);
  int setmask() override;
  void init() override;
  void end_of_step() override;
  void post_run() override;
  double compute_vector(int i) override;
  double compute_array(int i, int j) override;

 private:
  std::string style_name;
  bagnold::diagnostics::SlabRecorder recorder;
  std::vector<bagnold::diagnostics::Particle> particles;
  class Compute *compute_by_id(const std::string &id) const;
};

}    // namespace LAMMPS_NS

#endif
