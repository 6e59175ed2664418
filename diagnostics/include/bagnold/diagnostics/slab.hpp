#pragma once
// Slab profiles normal to y and the Bagnold coefficients of the bulk.
//
// Per sample, each slab collects from its selected particles (by centre):
// count, mass, solid volume, momentum, sum m v v, and half of the virial
// r_ij (x) F_ij of every contact of each of its particles (the per-atom
// split of LAMMPS' compute stress/atom, so the slab virials add up to the
// global pair virial). From the globally summed sample:
//   phi   = solid volume / slab volume
//   u     = momentum / mass
//   P_kin = (sum m v v - M u u) / V_slab   (peculiar velocities: slab mean removed)
//   P_con = sum of virial halves / V_slab
// P = P_kin + P_con is the LAMMPS pressure tensor convention
// (compression-positive; sigma = -P). Bagnold coefficients (SPEC):
//   B_ii = P_ii / gammadot^2,  B_xy = -P_xy / gammadot^2  (> 0 for gammadot > 0).
// gammadot per slab: central differences of the block-averaged u_x(y).
#include <cstddef>
#include <string>
#include <vector>

#include "bagnold/diagnostics/particles.hpp"
#include "bagnold/diagnostics/statistics.hpp"
#include "bagnold/schema/status.hpp"

namespace bagnold::diagnostics {

struct SlabGrid {
  double y_lo = 0.0;
  double y_hi = 1.0;
  std::size_t slabs = 1;
  double area = 1.0;            // Lx * Lz: slab volume = area * width
  double y_period = 0.0;        // > 0: wrap y into [y_lo, y_lo + y_period) first
  double width() const { return (y_hi - y_lo) / static_cast<double>(slabs); }
  double volume() const { return area * width(); }
  double center(std::size_t s) const { return y_lo + (static_cast<double>(s) + 0.5) * width(); }
  // Slab index of y, or -1 outside [y_lo, y_hi).
  long index(double y) const;
};

// Raw per-slab sums of one sample on one process; add across processes with
// merge() (or an MPI_Allreduce of data()), then convert with to_fields().
class SlabSums {
 public:
  static constexpr std::size_t kPerSlab = 18;  // n, mass, volume, p[3], mvv[6], virial[6]
  explicit SlabSums(std::size_t slabs);
  void add_particle(std::size_t slab, const Particle& p);
  void add_virial(std::size_t slab, const Sym6& w);  // already weighted
  void merge(const SlabSums& other);
  std::vector<double>& data() { return data_; }
  const std::vector<double>& data() const { return data_; }
  std::size_t slabs() const { return slabs_; }
  double at(std::size_t slab, std::size_t k) const { return data_[slab * kPerSlab + k]; }

 private:
  std::size_t slabs_;
  std::vector<double> data_;
};

// Per-process slab sums of one configuration: particles (owned ones only for
// kinetic terms: pass owned_particles = number of owned entries, the rest
// are ghosts used only for contact halves) and contacts.
SlabSums sample_slabs(const SlabGrid& grid, const std::vector<Particle>& particles,
                      std::size_t owned_particles, const std::vector<Contact>& contacts);

// The instantaneous fields of one slab.
struct SlabFields {
  double phi = 0.0;
  double density = 0.0;   // mass / volume
  Vec3 u{};
  Sym6 p_kin{};
  Sym6 p_con{};
  static constexpr std::size_t kValues = 17;  // phi, density, u[3], p_kin[6], p_con[6]
  void flatten_into(double* out) const;
  static SlabFields unflatten(const double* v);
};
std::vector<SlabFields> to_fields(const SlabGrid& grid, const SlabSums& sums);

// Time-averaged profile of one slab with gammadot and B_ij.
struct SlabProfile {
  double y = 0.0;
  SlabFields fields;
  Sym6 p{};               // p_kin + p_con
  double gammadot = 0.0;  // du_x/dy
  double bxx = 0.0, byy = 0.0, bzz = 0.0, bxy = 0.0;  // NaN where gammadot == 0
};
std::vector<SlabProfile> make_profile(const SlabGrid& grid, const std::vector<SlabFields>& mean_fields);

// Bulk values of one profile: slabs whose centre lies in bulk.
struct BulkValues {
  double phi = 0.0, ux = 0.0, gammadot = 0.0;
  Sym6 p{};
  double bxx = 0.0, byy = 0.0, bzz = 0.0, bxy = 0.0;
  double stress_ratio = 0.0;  // B_xy / B_yy = -P_xy / P_yy
};
// gammadot^2 of the bulk = mean over bulk slabs of their gammadot^2, so that
// B = <P> / <gammadot^2> is unbiased for a Bagnold profile (P ∝ gammadot^2).
BulkValues bulk_values(const std::vector<SlabProfile>& profile, const YRange& bulk);

// Height of the free surface: the highest y where phi falls to `fraction`
// of its maximum over the profile (linear interpolation between slab
// centres); NaN for an empty profile.
double free_surface(const std::vector<SlabProfile>& profile, double fraction = 0.5);

// A chute's status (schema::Status): steady, no-flow, accelerating, or
// no-steady-state when too few blocks were sampled to tell.
using schema::Status;

struct StatusCriteria {
  double min_gammadot = 1e-3;      // below: no flow (1/tau)
  double trend_sigmas = 3.0;       // a trend of the block-mean bulk u_x beyond this many errors...
  // ...and changing u_x by more than this fraction over the run. 0.15: a steady
  // quick chute's u_x wanders slowly, its fitted change over 30/60 tau windows
  // reaching 13 % (median 5-6 %; docs/accuracy.md "DE: run length",
  // scripts/accuracy/de_trend_noise.py); flows above the steady range change
  // by > 40 % in 35 tau. Whether B is believed rests on B_xy/B_yy = tan theta.
  double trend_relative = 0.15;
  std::size_t min_blocks = 4;
};

// Time average with blocks: feed one globally summed sample at a time.
class SlabAverager {
 public:
  SlabAverager(SlabGrid grid, YRange bulk, std::size_t block_size);
  void add(const SlabSums& global_sample);
  std::size_t samples() const { return samples_; }
  std::size_t blocks() const { return block_fields_.size(); }
  const SlabGrid& grid() const { return grid_; }
  const YRange& bulk() const { return bulk_; }
  void set_bulk(const YRange& bulk) { bulk_ = bulk; }
  // Mean over completed blocks (all samples so far if no block is complete).
  std::vector<SlabProfile> profile() const;
  // Bulk values per completed block.
  std::vector<BulkValues> block_bulk() const;
  // The block error of each slab's phi, gammadot, B_yy, B_xy and stress ratio
  // -P_xy/P_yy (schema::block_estimate over the profiles of the completed
  // blocks), for the local rheology slab by slab; NaN with fewer than 2
  // blocks, and where a block's value is not finite (no shear).
  struct SlabErrors {
    double phi = 0, gammadot = 0, byy = 0, bxy = 0, stress_ratio = 0;
  };
  std::vector<SlabErrors> slab_errors() const;
  // Everything the averager keeps besides its grid, bulk and block size, for
  // checkpoints (restored, it continues bitwise as the original).
  struct State {
    std::size_t samples = 0, in_block = 0;
    std::vector<double> run_sum, block_sum;
    std::vector<std::vector<double>> block_fields;
  };
  State state() const { return {samples_, in_block_, run_sum_, block_sum_, block_fields_}; }
  // Throws std::invalid_argument when the state is not of this grid.
  void restore(const State& s);

  struct Summary {
    Status status;
    BulkValues mean;           // of the mean profile
    Estimate phi, ux, gammadot, bxx, byy, bzz, bxy, stress_ratio;  // over blocks
    Estimate ux_trend;         // per block
  };
  Summary summary(const StatusCriteria& c = {}) const;

 private:
  SlabGrid grid_;
  YRange bulk_;
  std::size_t block_size_;
  std::size_t samples_ = 0;
  std::size_t in_block_ = 0;
  std::vector<double> run_sum_;    // all samples
  std::vector<double> block_sum_;  // current block
  std::vector<std::vector<double>> block_fields_;  // completed block means (flattened fields)
};

}  // namespace bagnold::diagnostics
