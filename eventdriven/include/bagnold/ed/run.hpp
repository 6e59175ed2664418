#pragma once
// A complete ED run as in the study (shared/SPEC.md "ED model"): random
// packing, equilibration, averaging over blocks, summary with error bars;
// checkpoint and resume. Lengths are in collisions per particle, i.e. total
// collisions / N.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "bagnold/ed/checkpoint_file.hpp"
#include "bagnold/ed/engine.hpp"
#include "bagnold/ed/initial_state.hpp"
#include "bagnold/ed/measurements/measurements.hpp"
#include "bagnold/schema/estimate.hpp"
#include "bagnold/schema/status.hpp"
#include "bagnold/schema/summary.hpp"

namespace bagnold::ed {

struct RunConfig {
  std::size_t n = 500;
  double phi = 0.55;
  double en = 0.9, et = 0.9;
  double shear = 1.0;           // gammadot; 0 = no shear (equilibrium or cooling)
  double tc = 0.0;              // TC model duration, in units of 1/gammadot (0 = off)
  std::uint64_t seed = 1;
  // Defaults: the study's 2e4 + 2e4. Measured (docs/accuracy.md
  // "ED: run lengths and error bars"): the start-up transient is ~50
  // collisions per particle, so 2e4 of equilibration is generous; 2e4 of
  // averaging gives B to 1.5 % (seed-to-seed), and blocks of >= 250
  // collisions per particle give honest error bars (`bagnold ed` picks the
  // block count accordingly; here it is the caller's).
  double equilibrate = 2e4;     // collisions per particle
  double average = 2e4;         // collisions per particle
  int blocks = 20;              // for the error bars
  double temperature0 = 0.0;    // initial T; 0 = gammadot^2 (sheared) or 1
  Vec3 aspect{1, 1, 1};         // L_y/L_x in .y, L_z/L_x in .z
  QueueKind queue = QueueKind::tournament_tree;
  bool rdf = true;              // sample g(r) (all pairs up to N = 2048)
};

// Throws InvalidInput naming the bad value and its range.
void check_run_config(const RunConfig& c);

using schema::Estimate;
using schema::Status;

// A sheared run whose collision-rate g_c over the averaging window exceeds
// this has jammed: the gaps close and the collision rate diverges without a
// particle meeting the 1e-9 collapse criterion (docs/accuracy.md "ED
// extremes": steady states, TC runs up to phi = 0.62 included, measured up to
// g_c ~ 1e3, the jammed phi = 0.60 packing 3e7). Reported as "collapsed".
constexpr double kJammedContactValue = 1e5;

// A sheared run whose dissipation falls below this fraction of the shear
// work B_xy is in no steady state ("no-steady-state"): heating (elastic
// e_n = 1, e_t = +-1 dissipate nothing) or a collapse in progress whose stress
// bursts the dissipation does not follow (phi = 0.577, N = 500, seed 1:
// 0.80, 0.56 and 0.017 of B_xy after 5e3, 1e4 and 2e4 collisions per particle).
// Steady runs balance the two to 0.96-1.00 (phi = 0.52-0.57, e_n = 0.9), the
// clustered e_n = 0.5 flow at phi = 0.55 to 0.92 (docs/accuracy.md "ED: the
// extremes").
constexpr double kSteadyDissipationFraction = 0.85;

// A run's result: the quantities of schema::EdSummary (the reported and
// written record, in the form it is written: no estimate without a completed
// block, no error without two, none of the g(r) quantities without g(r)),
// filled here except the theory columns (gc_torquato, gc_over_torquato: the
// engine knows no theory), and what else a run's file and the unsheared
// reports need. Stresses as Bagnold coefficients (B_ii = P_ii / gammadot^2,
// B_xy = -P_xy / gammadot^2) when sheared; T, Trot in gammadot^2 d^2 when
// sheared. B_xx/B_yy comes from the blocks' own ratios: its error includes
// the strong positive correlation of the two normal stresses (same
// collisions), which propagating Bxx_err and Byy_err as independent would
// overestimate. gc_rdf is the 60-bin extrapolation of SPEC, gc_rdf_fine the
// fit to the d/1000 histogram next to contact, gc_rdf_quadratic the 60 bins
// with a quadratic ln g through 5 bins.
//
// Pairs with r < 1.001 d: contact_speed_ratio is the mean inward normal speed
// <max(0, -g_n)> over all of them divided by the Maxwellian, uncorrelated
// sqrt(T/pi) the collision-rate formula assumes (1 in elastic equilibrium;
// 2 e_n/(1 + e_n) with molecular chaos, from the slower receding pairs), and
// contact_approaching the fraction approaching (chaos: e_n/(1 + e_n); 1/2
// elastic). gc_flux = gc_collision / contact_speed_ratio =
// nu / (4 pi n <max(0, -g_n)>): the contact value of g implied by the
// collision rate (the flux of pairs through r = d) with the measured contact
// velocities (docs/ed.md). dissipation: energy dissipated in collisions per
// unit volume and time over the averaging window, in Bagnold units
// (/gammadot^3 when sheared); steady simple shear balances it with the shear
// work: dissipation = B_xy. collisions_per_s counts this process only (a
// resumed run counts from the resume).
struct RunSummary : schema::EdSummary {
  RunConfig config;
  Vec3 box;
  std::uint64_t events = 0;
  double wall_seconds = 0.0;
  Estimate pressure;  // (P_xx + P_yy + P_zz)/3, raw units (the unsheared report's)
  double gc_rdf_decay_length = 0.0;
  double averaged_collisions_per_particle = 0.0;
  std::vector<double> rdf_r, rdf_g, rdf_fine_r, rdf_fine_g;
  // Per fine bin: fraction of the pairs approaching, and their mean |g_n|.
  std::vector<double> rdf_fine_approaching, rdf_fine_approach_speed;
  // Time series, one row per 10 collisions per particle: time, collisions per
  // particle, T, Trot (raw units).
  std::vector<double> series;
};

class Run {
 public:
  explicit Run(const RunConfig& config);
  ~Run();
  // Reads a checkpoint; throws CheckpointError naming the file on anything
  // missing, truncated, corrupt or foreign.
  static std::unique_ptr<Run> resume(const std::string& path);
  // The file format of save_checkpoint (magic, versions read), for tools that
  // build checkpoint files (tests/fuzz).
  static const CheckpointKind& checkpoint_kind();

  // Processes up to `chunk` collisions; returns true when the run is finished
  // (complete or collapsed).
  bool advance(std::uint64_t chunk);
  bool finished() const;
  double progress() const;  // 0..1
  RunSummary summary() const;
  // Atomic (schema::write_file_atomically); throws schema::WriteError.
  void save_checkpoint(const std::string& path) const;

  const Engine& engine() const { return *engine_; }
  const RunConfig& config() const { return config_; }
  std::uint64_t total_collisions() const { return end_; }

 private:
  Run() = default;
  struct Block {
    double pxx, pyy, pzz, pxy, T, Trot, nu, gc_rdf, gc_rdf_fine;
    double speed_ratio, approaching;  // bin 0 of the fine g(r), see RunSummary
    double gc_rdf_quadratic;
  };
  void attach();
  void take_sample();
  void close_block();
  void save(BinaryWriter& w) const;
  void load(BinaryReader& r, std::uint32_t version);

  RunConfig config_;
  std::unique_ptr<Engine> engine_;
  CollisionAccumulator window_;   // whole averaging window
  CollisionAccumulator block_;    // current block
  RadialDistribution rdf_, rdf_block_;
  KineticSample kin_sum_;         // sum of samples in the current block
  std::uint64_t kin_samples_ = 0;
  std::vector<Block> blocks_;
  std::vector<double> series_;
  std::uint64_t sample_every_ = 1, rdf_every_ = 1, series_every_ = 1;
  std::uint64_t equilibrate_end_ = 0, end_ = 0, next_block_ = 0;
  std::uint64_t next_sample_ = 0, next_rdf_ = 0, next_series_ = 0;
  double block_start_time_ = 0.0, average_start_time_ = 0.0;
  bool averaging_ = false;
  // Resumed from an older checkpoint format: the blocks from which the newer
  // per-block quantities exist, and whether the window's velocity sums are partial.
  std::size_t first_velocity_block_ = 0, first_quadratic_block_ = 0;
  bool window_velocities_partial_ = false;
  // Timing of this process (not checkpointed).
  double wall_seconds_ = 0.0, cpu_seconds_ = 0.0;
  std::uint64_t collisions_this_process_ = 0;
};

}  // namespace bagnold::ed
