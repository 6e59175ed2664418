#include "bagnold/diagnostics/slab_recorder.hpp"

#include "bagnold/diagnostics/contacts.hpp"
#include "bagnold/diagnostics/slab_json.hpp"
#include "bagnold/diagnostics/slab_output.hpp"

namespace bagnold::diagnostics {

SlabRecorder::SlabRecorder(const SlabFixArgs& args)
    : args_(args),
      z_series_(static_cast<std::size_t>(args.block_size)),
      fr_series_(static_cast<std::size_t>(args.block_size)),
      fr_multi_series_(static_cast<std::size_t>(args.block_size)),
      collision_rate_series_(static_cast<std::size_t>(args.block_size)),
      bulk_vector_(kVector, 0.0) {
  grid_.y_lo = args.y_lo;
  grid_.y_hi = args.y_hi;
  grid_.slabs = static_cast<std::size_t>(args.slabs);
  averager_ = std::make_unique<SlabAverager>(grid_, args_.bulk, static_cast<std::size_t>(args_.block_size));
}

void SlabRecorder::set_box(double area, double y_period) {
  grid_.area = area;
  grid_.y_period = y_period;
  if (averager_->samples() == 0)
    averager_ = std::make_unique<SlabAverager>(grid_, args_.bulk, static_cast<std::size_t>(args_.block_size));
}

void SlabRecorder::add_slabs(const SlabSums& global, long long step) {
  averager_->add(global);
  if (first_step_ < 0) first_step_ = step;
  last_step_ = step;
}

void SlabRecorder::add_coordination(const double* v, int size_vector) {
  z_series_.add(v[0]);
  const std::size_t nz = static_cast<std::size_t>(size_vector - kCoordinationHead - kCoordinationTail);
  if (pz_sum_.empty()) pz_sum_.assign(nz, 0.0);
  for (std::size_t k = 0; k < nz; ++k) pz_sum_[k] += v[kCoordinationHead + k];
  collision_rate_series_.add(v[size_vector - 1]);
}

void SlabRecorder::add_force_ratio(const double* v) {
  fr_series_.add(v[0]);
  if (v[3] > 0) fr_multi_series_.add(v[1]);
}

YRange SlabRecorder::bulk_range(const std::vector<SlabProfile>& profile) const {
  const YRange r = slab_bulk_range(grid_, args_.bulk_given, args_.bulk, args_.exclude, profile);
  if (slabs_in(args_, r) == 0)
    throw ArgumentError("fix bagnold/slab",
                        "the bulk below the free surface is empty: ylo + exclude = " + schema::format_number(r.lo) +
                            " is not below surface - exclude = " + schema::format_number(r.hi) + " (free surface at " +
                            schema::format_number(free_surface(profile)) + ", exclude = " + schema::format_number(args_.exclude) +
                            "): the layer is thinner than 2 x exclude; give a smaller exclude or bulk lo hi");
  return r;
}

void SlabRecorder::refresh() {
  if (cached_samples_ == static_cast<long>(averager_->samples())) return;
  cached_samples_ = static_cast<long>(averager_->samples());
  profile_ = averager_->profile();
  averager_->set_bulk(bulk_range(profile_));
  bulk_vector_ = slab_bulk_vector(*averager_, profile_);
}

double SlabRecorder::vector(int i) {
  refresh();
  return bulk_vector_[static_cast<std::size_t>(i)];
}

double SlabRecorder::array(int slab, int column) {
  refresh();
  return slab_profile_column(profile_[static_cast<std::size_t>(slab)], column);
}

std::string SlabRecorder::json(double dt) const {
  SlabAverager copy = *averager_;
  copy.set_bulk(bulk_range(copy.profile()));
  SlabRunInfo run;
  run.block_size = static_cast<std::size_t>(args_.block_size);
  run.nevery = args_.nevery;
  run.dt = dt;
  run.first_step = first_step_;
  run.last_step = last_step_;
  SlabContactSeries series;
  if (!args_.coord_id.empty()) {
    series.z = &z_series_;
    series.pz_sum = &pz_sum_;
    series.collision_rate = &collision_rate_series_;
  }
  if (!args_.forceratio_id.empty()) {
    series.force_ratio = &fr_series_;
    series.force_ratio_multi = &fr_multi_series_;
  }
  return slab_json(copy, run, series);
}

}  // namespace bagnold::diagnostics
