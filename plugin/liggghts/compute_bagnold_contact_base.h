#ifndef LMP_COMPUTE_BAGNOLD_CONTACT_BASE_H
#define LMP_COMPUTE_BAGNOLD_CONTACT_BASE_H

// Shared part of compute bagnold/coord and bagnold/forceratio in LIGGGHTS:
// arguments (parsed by the core), per-particle contact tallies (count,
// largest and second-largest |F|) from pair gran's contact forces, and the
// global vector summed over processes. pair gran with tangential history
// requires newton_pair off, so each process tallies its owned atoms only;
// with newton_pair on (history-free models) ghost tallies are
// reverse-communicated.

#include <string>
#include <vector>

#include "bagnold/diagnostics/contacts.hpp"
#include "bagnold/diagnostics/style_args.hpp"
#include "compute.h"

namespace LAMMPS_NS {

class ComputeBagnoldContactBase : public Compute {
 public:
  // with_zmax: bagnold/coord's zmax keyword is accepted.
  ComputeBagnoldContactBase(class LAMMPS *lmp, int &iarg, int narg, char **arg, bool with_zmax);
  void init() override;
  double compute_scalar() override;
  int pack_reverse_comm(int n, int first, double *buf) override;
  void unpack_reverse_comm(int n, int *list, double *buf) override;

 protected:
  std::string style_name;
  bagnold::diagnostics::ContactComputeArgs settings;
  std::vector<bagnold::diagnostics::Particle> particles;    // owned atoms
  std::vector<bagnold::diagnostics::Contact> contacts;
  std::vector<bagnold::diagnostics::ContactTally> tallies;  // owned + ghost atoms
  std::vector<double> values;                               // the global vector

  // Declares a global scalar (values[0]) and vector of `size` values.
  void declare_vector(int size);
  // Fills particles, contacts and the merged tallies for this step.
  void tally_contacts();
  // The element-wise sum over all processes.
  std::vector<double> sum_over_ranks(const std::vector<double> &local) const;
  // values = v (v.size() == size_vector).
  void set_values(const std::vector<double> &v);
};

}    // namespace LAMMPS_NS

#endif
