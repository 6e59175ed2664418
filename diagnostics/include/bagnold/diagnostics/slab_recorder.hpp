#pragma once
// Everything fix bagnold/slab keeps between steps, engine-independent: the
// slab averager, the block series of the coupled contact computes, the
// sampled steps, and the outputs (global vector, per-slab array, JSON file)
// derived from them. An engine adapter feeds it globally summed samples and
// forwards its outputs; the LAMMPS and LIGGGHTS fixes share it.
#include <memory>
#include <string>
#include <vector>

#include "bagnold/diagnostics/slab.hpp"
#include "bagnold/diagnostics/statistics.hpp"
#include "bagnold/diagnostics/style_args.hpp"

namespace bagnold::diagnostics {

class SlabRecorder {
 public:
  static constexpr int kColumns = 23;  // per-slab array columns (slab_profile_column)
  static constexpr int kVector = 10;   // global vector (slab_bulk_vector)

  explicit SlabRecorder(const SlabFixArgs& args);
  const SlabFixArgs& args() const { return args_; }
  const SlabGrid& grid() const { return grid_; }

  // The box: area Lx * Lz of a slab, y period (0: y not periodic). Before the
  // first sample the averager is rebuilt for it (the area enters the volumes).
  void set_box(double area, double y_period);
  // One sample: slab sums already added up over all processes.
  void add_slabs(const SlabSums& global, long long step);
  // The global vectors of compute bagnold/coord (size_vector values, laid out
  // as contacts.hpp's coordination_vector) and compute bagnold/forceratio at
  // the same step.
  void add_coordination(const double* coord_vector, int size_vector);
  void add_force_ratio(const double* forceratio_vector);

  double vector(int i);
  double array(int slab, int column);
  // The JSON summary (slab_json) for a run with time step dt.
  std::string json(double dt) const;

 private:
  SlabFixArgs args_;
  SlabGrid grid_;
  std::unique_ptr<SlabAverager> averager_;
  BlockSeries z_series_, fr_series_, fr_multi_series_;
  BlockSeries collision_rate_series_;  // NaN samples where the rate is not measured
  std::vector<double> pz_sum_;
  long long first_step_ = -1, last_step_ = -1;
  // Outputs, refreshed when the number of samples changes.
  long cached_samples_ = -1;
  std::vector<SlabProfile> profile_;
  std::vector<double> bulk_vector_;
  void refresh();
  // The bulk range for `profile`; ArgumentError when it contains no slab.
  YRange bulk_range(const std::vector<SlabProfile>& profile) const;
};

}  // namespace bagnold::diagnostics
