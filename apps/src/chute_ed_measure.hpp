#pragma once
// What fix bagnold/slab measures in the DE chute, measured in the ED chute:
// the same slabs, bulk, blocks and status test (diagnostics/slab.hpp), so the
// two chutes give one JSON summary and one ChuteSummary.
//
// Per sample interval dt_s (samples at fixed times):
// - the kinetic part from the flowing spheres at the sample time;
// - the collisional part from the collisions in the interval: half of
//   r_ij (x) J of each to the slab of each flowing end (the per-sphere split
//   of the DE fix, force times time = impulse), divided by dt_s: the time
//   average of the contact virial over the interval;
// - the collision rate per bulk sphere, nu_c = (collision ends at flowing
//   spheres in the bulk) / (bulk spheres x dt_s), and where a TC duration is
//   set, nu_c t_c: the mean number of contacts a sphere would have if each
//   collision lasted t_c (the ED estimate of the coordination number Z).
#include <cstddef>
#include <string>
#include <vector>

#include "bagnold/diagnostics/slab.hpp"
#include "bagnold/diagnostics/statistics.hpp"
#include "bagnold/ed/binary_io.hpp"
#include "bagnold/ed/chute_engine.hpp"

namespace bagnold::apps {

struct ChuteMeasureConfig {
  double y_lo = 2.0, y_hi = 50.0;  // slabs
  std::size_t slabs = 48;
  diagnostics::YRange bulk;
  double area = 50.0;              // L_x L_z
  double sample_every = 0.01;      // tau
  std::size_t block_samples = 300;
  double tc = 0.0;
};

class ChuteMeasurement : public ed::CollisionObserver {
 public:
  ChuteMeasurement(const ChuteMeasureConfig& c, const ed::ChuteEngine& engine);
  void on_collision(const ed::CollisionRecord& c) override;
  // Closes the interval that ends at the engine's present time.
  void sample();
  std::size_t samples() const { return averager_.samples(); }
  // The summary in fix bagnold/slab's JSON form.
  std::string json() const;
  void save(ed::BinaryWriter& w) const;
  void load(ed::BinaryReader& r);
  void start(double t) { interval_start_ = t; }
  const diagnostics::SlabAverager& averager() const { return averager_; }
  const diagnostics::SlabGrid& grid() const { return grid_; }

 private:
  ChuteMeasureConfig config_;
  const ed::ChuteEngine& engine_;
  diagnostics::SlabGrid grid_;
  diagnostics::SlabAverager averager_;
  diagnostics::BlockSeries z_, rate_;
  std::vector<double> virial_;  // 6 per slab: sums of half r_ij J over the interval
  double bulk_ends_ = 0.0;
  double interval_start_ = 0.0;
  long long first_sample_ = -1, last_sample_ = -1, count_ = 0;
};

}  // namespace bagnold::apps
