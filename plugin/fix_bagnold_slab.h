#ifndef LMP_FIX_BAGNOLD_SLAB_H
#define LMP_FIX_BAGNOLD_SLAB_H

#include <memory>
#include <string>
#include <vector>

#include "bagnold/diagnostics/slab.hpp"
#include "bagnold/diagnostics/statistics.hpp"
#include "fix.h"

namespace LAMMPS_NS {

// fix ID group bagnold/slab Nevery ylo yhi nslab [bulk lo hi] [exclude D] [block N]
//     [coord c-ID] [forceratio c-ID] [file path.json]
// Time-averaged slab profiles normal to y (phi, u, kinetic and contact
// stress, gammadot, B_ij), bulk Bagnold coefficients with block-average
// errors and a flow status. docs/styles/fix_bagnold_slab.md
class FixBagnoldSlab : public Fix {
 public:
  FixBagnoldSlab(class LAMMPS *lmp, int narg, char **arg);
  int setmask() override;
  void init() override;
  void end_of_step() override;
  void post_run() override;
  double compute_vector(int i) override;
  double compute_array(int i, int j) override;

  static constexpr int kColumns = 23;
  static constexpr int kVector = 10;

 private:
  std::string style_name;
  bagnold::diagnostics::SlabGrid grid;
  bool bulk_given = false;
  bagnold::diagnostics::YRange bulk;
  double exclude = 10.0;
  int block_size = 100;
  std::string coord_id, forceratio_id, file;
  std::unique_ptr<bagnold::diagnostics::SlabAverager> averager;
  bagnold::diagnostics::BlockSeries z_series, fr_series, fr_multi_series;
  std::vector<double> pz_sum;
  bigint first_step = -1, last_step = -1;

  std::vector<bagnold::diagnostics::Particle> particles;

  // Cached outputs, refreshed when samples change.
  long cached_samples = -1;
  std::vector<bagnold::diagnostics::SlabProfile> profile;
  std::vector<double> bulk_vector;
  void refresh();
  bagnold::diagnostics::YRange bulk_range(const std::vector<bagnold::diagnostics::SlabProfile> &p) const;
  void write_json() const;
};

}    // namespace LAMMPS_NS

#endif
