#ifndef LMP_COMPUTE_BAGNOLD_CONTACT_BASE_H
#define LMP_COMPUTE_BAGNOLD_CONTACT_BASE_H

// Shared part of compute bagnold/coord and bagnold/forceratio, in LAMMPS and
// LIGGGHTS alike: arguments (parsed by the core), per-particle contact
// tallies (count, young contacts, largest and second-largest |F|) from the
// granular pair's contacts, with ghost tallies merged into their owners by reverse
// communication when newton_pair is on (LIGGGHTS' pair gran with history
// requires it off: then each process tallies its owned atoms), and the global
// vector summed over processes.

#include <limits>
#include <string>
#include <vector>

#include "bagnold/diagnostics/contacts.hpp"
#include "bagnold/diagnostics/style_args.hpp"
#include "bagnold_adapter.h"
#include "compute.h"

namespace LAMMPS_NS {

class ComputeBagnoldContactBase : public Compute {
 public:
  // engine_args: what the engine's compute creator passes after lmp,
  // (narg, arg) in LAMMPS, (iarg, narg, arg) in LIGGGHTS. coord:
  // bagnold/coord's keywords (zmax, window) are accepted.
  template <class... EngineArgs>
  ComputeBagnoldContactBase(bool coord, class LAMMPS *lmp, EngineArgs &&...engine_args) :
      Compute(lmp, engine_args...)
  {
    parse(BagnoldAdapter::compute_arguments(engine_args...), coord);
  }
  void init() override;
  double compute_scalar() override;
  int pack_reverse_comm(int n, int first, double *buf) override;
  void unpack_reverse_comm(int n, int *list, double *buf) override;

 protected:
  std::string style_name;
  bagnold::diagnostics::ContactComputeArgs settings;
  std::vector<bagnold::diagnostics::Particle> particles;    // owned atoms
  std::vector<bagnold::diagnostics::ContactTally> tallies;  // owned + ghost atoms
  std::vector<double> values;                               // the global vector

  // Declares a global scalar (values[0]) and vector of `size` values.
  void declare_vector(int size);
  // Fills particles and the merged tallies for this step, young contacts
  // counted for young_window (NaN: the caller reads no young counts, so
  // tallies made for any window serve).
  void tally_contacts(double young_window = std::numeric_limits<double>::quiet_NaN());
  // The element-wise sum over all processes.
  std::vector<double> sum_over_ranks(const std::vector<double> &local) const;
  // values = v (v.size() == size_vector).
  void set_values(const std::vector<double> &v);

 private:
  void parse(const std::vector<std::string> &args, bool coord);
};

}    // namespace LAMMPS_NS

#endif
