#ifndef LMP_COMPUTE_BAGNOLD_CONTACT_BASE_H
#define LMP_COMPUTE_BAGNOLD_CONTACT_BASE_H

// Shared part of compute bagnold/coord and bagnold/forceratio: per-particle
// contact tallies (count, largest and second-largest |F|) from the granular
// pair's own list, with ghost tallies merged into their owners by reverse
// communication when newton_pair is on.

#include <string>
#include <vector>

#include "bagnold/diagnostics/contacts.hpp"
#include "compute.h"

namespace LAMMPS_NS {

class ComputeBagnoldContactBase : public Compute {
 public:
  ComputeBagnoldContactBase(class LAMMPS *lmp, int narg, char **arg);
  void init() override;
  int pack_reverse_comm(int n, int first, double *buf) override;
  void unpack_reverse_comm(int n, int *list, double *buf) override;

 protected:
  std::string style_name;
  bagnold::diagnostics::YRange range;
  std::vector<bagnold::diagnostics::Particle> particles;    // owned atoms
  std::vector<bagnold::diagnostics::ContactTally> tallies;  // owned + ghost atoms

  // Parses ylo/yhi at arg[iarg]; returns true and advances iarg if it did.
  bool parse_range_keyword(int &iarg, int narg, char **arg);
  // Fills particles, contacts and the merged tallies for this step.
  void tally_contacts();
};

}    // namespace LAMMPS_NS

#endif
