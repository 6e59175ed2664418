#include "chute_ed_measure.hpp"

#include <cmath>
#include <limits>

#include "bagnold/diagnostics/particles.hpp"
#include "bagnold/diagnostics/slab_json.hpp"

namespace bagnold::apps {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void put_series(ed::BinaryWriter& w, const diagnostics::BlockSeries& s) {
  const auto st = s.state();
  w.put<std::uint64_t>(st.block_size);
  w.put<std::uint64_t>(st.samples);
  w.put<std::uint64_t>(st.in_block);
  w.put(st.block_sum);
  w.put_vector(st.blocks);
}

void get_series(ed::BinaryReader& r, diagnostics::BlockSeries& s) {
  diagnostics::BlockSeries::State st{};
  st.block_size = r.get<std::uint64_t>();
  st.samples = r.get<std::uint64_t>();
  st.in_block = r.get<std::uint64_t>();
  st.block_sum = r.get<double>();
  st.blocks = r.get_vector<double>(std::uint64_t(1) << 32);
  if (st.block_size != s.block_size() || st.in_block >= st.block_size)
    throw ed::CheckpointError("chute measurement: block series of another block size");
  s.restore(st);
}
}  // namespace

ChuteMeasurement::ChuteMeasurement(const ChuteMeasureConfig& c, const ed::ChuteEngine& engine)
    : config_(c),
      engine_(engine),
      grid_{c.y_lo, c.y_hi, c.slabs, c.area, 0.0},
      averager_(grid_, c.bulk, c.block_samples),
      z_(c.block_samples),
      rate_(c.block_samples),
      virial_(6 * c.slabs, 0.0) {}

void ChuteMeasurement::on_collision(const ed::CollisionRecord& c) {
  const ed::Vec3& b = c.separation;
  const ed::Vec3& J = c.impulse;
  const double half[6] = {0.5 * b.x * J.x, 0.5 * b.y * J.y, 0.5 * b.z * J.z,
                          0.5 * b.x * J.y, 0.5 * b.x * J.z, 0.5 * b.y * J.z};
  // Both ends: r_ij (x) J_i = r_ji (x) J_j, so each end's half is the same.
  for (const std::size_t k : {c.i, c.j}) {
    if (engine_.frozen(k)) continue;
    const double y = engine_.position(k).y;
    const long s = grid_.index(y);
    if (s >= 0)
      for (int m = 0; m < 6; ++m) virial_[6 * static_cast<std::size_t>(s) + m] += half[m];
    if (config_.bulk.contains(y)) bulk_ends_ += 1.0;
  }
}

void ChuteMeasurement::sample() {
  const double dt = engine_.time() - interval_start_;
  std::vector<diagnostics::Particle> particles;
  particles.reserve(engine_.flowing());
  double in_bulk = 0.0;
  for (std::size_t i = 0; i < engine_.size(); ++i) {
    if (engine_.frozen(i)) continue;
    const ed::Vec3 r = engine_.position(i), v = engine_.velocity(i);
    particles.push_back({{r.x, r.y, r.z}, {v.x, v.y, v.z}, 0.5, 1.0, true});
    if (config_.bulk.contains(r.y)) in_bulk += 1.0;
  }
  diagnostics::SlabSums sums = diagnostics::sample_slabs(grid_, particles, particles.size(), {});
  for (std::size_t s = 0; s < grid_.slabs; ++s) {
    diagnostics::Sym6 w{};
    for (int m = 0; m < 6; ++m) w[m] = dt > 0 ? virial_[6 * s + m] / dt : 0.0;
    sums.add_virial(s, w);
  }
  averager_.add(sums);
  const double rate = in_bulk > 0 && dt > 0 ? bulk_ends_ / (in_bulk * dt) : kNaN;
  rate_.add(rate);
  z_.add(config_.tc > 0 ? rate * config_.tc : kNaN);
  std::fill(virial_.begin(), virial_.end(), 0.0);
  bulk_ends_ = 0.0;
  interval_start_ = engine_.time();
  ++count_;
  if (first_sample_ < 0) first_sample_ = count_;
  last_sample_ = count_;
}

std::string ChuteMeasurement::json() const {
  diagnostics::SlabRunInfo run;
  run.block_size = config_.block_samples;
  run.nevery = 1;
  run.dt = config_.sample_every;
  run.first_step = first_sample_;
  run.last_step = last_sample_;
  diagnostics::SlabContactSeries series;
  series.z = &z_;
  static const std::vector<double> no_pz;
  series.pz_sum = &no_pz;
  series.collision_rate = &rate_;
  return diagnostics::slab_json(averager_, run, series);
}

void ChuteMeasurement::save(ed::BinaryWriter& w) const {
  const auto st = averager_.state();
  w.put<std::uint64_t>(st.samples);
  w.put<std::uint64_t>(st.in_block);
  w.put_vector(st.run_sum);
  w.put_vector(st.block_sum);
  w.put<std::uint64_t>(st.block_fields.size());
  for (const auto& b : st.block_fields) w.put_vector(b);
  put_series(w, z_);
  put_series(w, rate_);
  w.put_vector(virial_);
  w.put(bulk_ends_);
  w.put(interval_start_);
  w.put(first_sample_);
  w.put(last_sample_);
  w.put(count_);
}

void ChuteMeasurement::load(ed::BinaryReader& r) {
  diagnostics::SlabAverager::State st;
  const std::uint64_t big = std::uint64_t(1) << 32;
  st.samples = r.get<std::uint64_t>();
  st.in_block = r.get<std::uint64_t>();
  st.run_sum = r.get_vector<double>(big);
  st.block_sum = r.get_vector<double>(big);
  const auto blocks = r.get<std::uint64_t>();
  if (blocks > big) throw ed::CheckpointError("chute measurement: implausible block count");
  for (std::uint64_t k = 0; k < blocks; ++k) st.block_fields.push_back(r.get_vector<double>(big));
  try {
    averager_.restore(st);
  } catch (const std::invalid_argument& e) {
    throw ed::CheckpointError(std::string("chute measurement: ") + e.what());
  }
  get_series(r, z_);
  get_series(r, rate_);
  virial_ = r.get_vector<double>(big);
  if (virial_.size() != 6 * grid_.slabs) throw ed::CheckpointError("chute measurement: virial of another slab grid");
  bulk_ends_ = r.get<double>();
  interval_start_ = r.get<double>();
  first_sample_ = r.get<long long>();
  last_sample_ = r.get<long long>();
  count_ = r.get<long long>();
  // As sample() leaves them: none sampled (-1, -1), or 1 <= first <= last <= count.
  const bool none = first_sample_ == -1 && last_sample_ == -1;
  if (count_ < 0 || (!none && !(1 <= first_sample_ && first_sample_ <= last_sample_ && last_sample_ <= count_)))
    throw ed::CheckpointError("chute measurement: sample numbers first " + std::to_string(first_sample_) + ", last " +
                              std::to_string(last_sample_) + " of " + std::to_string(count_) +
                              " are inconsistent (valid: both -1, or 1 <= first <= last <= count)");
}

}  // namespace bagnold::apps
